#!/usr/bin/env python3
"""`flexhex quantize --coarsest --json` on every sample × mode, two runs in parallel.

Usage: coarsest_sweep.py FLEXHEX INDEX.tsv OUT.tsv [--modes M ...] [--objective O] [-- EXTRA...]
(default: modes fixed flexible padded, the CLI's default objective; EXTRA goes to every run).
Writes one TSV row per run: file, mode, exit code, hexes, hexes per target tried
(target:hexes, -1 = not verified or failed), quantize seconds (without reading the file),
wall seconds (with it), CPU seconds of the process (user + system, wait4), objective, whether the
arc candidate was taken, the seed of the coarsest restart taken (0: none), interior singular hex edges (valence != 4), verifier problems.
Used for quantize-coarsest-sweep.tsv; make_tables.py sweep turns it into markdown.
"""
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile
import time


def run(flexhex, path, mode, extra):
    t0 = time.time()
    cmd = [flexhex, "quantize", path, "--coarsest", "--mode", mode, "--json", "--quiet"] + extra
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        p = subprocess.Popen(cmd, stdout=out, stderr=err, text=True)
        try:
            _, status, usage = os.wait4(p.pid, 0)  # CPU of this process alone (threads share RUSAGE_CHILDREN)
        except BaseException:
            p.kill()
            raise
        p.returncode = os.waitstatus_to_exitcode(status)
        cpu = round(usage.ru_utime + usage.ru_stime, 2)
        out.seek(0)
        err.seek(0)
        stdout, stderr = out.read(), err.read()
    try:
        j = json.loads(stdout)
    except ValueError:
        return [mode, p.returncode, "", "", "", round(time.time() - t0, 2), cpu, "", "", "", "",
                stderr.strip().replace("\n", " ")[:200]]
    runs = " ".join("%g:%d" % (r["target"], r["hexes"]) for r in j.get("coarsest_runs", []))
    singular = sum(n for v, n in j.get("interior_edge_valence", {}).items() if v != "4")
    return [mode, p.returncode, j.get("hexes", ""), runs, round(j.get("seconds", 0), 3),
            round(time.time() - t0, 2), cpu, j.get("objective_kind", ""), j.get("arc_candidate", {}).get("taken", ""),
            j.get("coarsest_restarts", {}).get("taken", ""), singular, " | ".join(j.get("verify_problems", []))[:200]]


def main():
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    args = args[:args.index("--")] if "--" in args else args
    flexhex, index, out = args[0:3]
    modes = ["fixed", "flexible", "padded"]
    rest = args[3:]
    if "--modes" in rest:
        i = rest.index("--modes")
        modes = []
        for m in rest[i + 1:]:
            if m.startswith("--"):
                break
            modes.append(m)
    if "--objective" in rest:
        extra = ["--objective", rest[rest.index("--objective") + 1]] + extra
    base = os.path.dirname(os.path.abspath(index))
    files = [r["file"] for r in csv.DictReader(open(index), delimiter="\t")]
    jobs = [(f, m) for f in files for m in modes]
    with open(out, "w", newline="") as fo, concurrent.futures.ThreadPoolExecutor(2) as ex:
        w = csv.writer(fo, delimiter="\t")
        w.writerow(["file", "mode", "exit", "hexes", "runs", "quantize_s", "wall_s", "cpu_s",
                    "objective", "arc_candidate_taken", "restart_taken", "interior_singular_edges",
                    "problems"])
        for f, row in zip([f for f, _ in jobs],
                          ex.map(lambda j: run(flexhex, os.path.join(base, j[0]), j[1], extra), jobs)):
            w.writerow([f] + row)
            fo.flush()


if __name__ == "__main__":
    main()
