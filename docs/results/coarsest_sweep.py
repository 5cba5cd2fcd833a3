#!/usr/bin/env python3
"""`flexhex quantize --coarsest --json` on every sample × mode, two runs in parallel.

Usage: coarsest_sweep.py FLEXHEX INDEX.tsv OUT.tsv
Writes one TSV row per run: file, mode, exit code, hexes, hexes per target tried
(target:hexes, -1 = not verified or failed), quantize seconds (without reading the file),
wall seconds (with it), interior singular hex edges (valence != 4), verifier problems.
Used for quantize-coarsest-sweep.tsv; make_tables.py sweep turns it into markdown.
"""
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import time


def run(flexhex, path, mode):
    t0 = time.time()
    try:
        p = subprocess.run([flexhex, "quantize", path, "--coarsest", "--mode", mode, "--json", "--quiet"],
                           capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        return [mode, "timeout", "", "", "", round(time.time() - t0, 2), "", ""]
    try:
        j = json.loads(p.stdout)
    except ValueError:
        return [mode, p.returncode, "", "", "", round(time.time() - t0, 2), "",
                p.stderr.strip().replace("\n", " ")[:200]]
    runs = " ".join("%g:%d" % (r["target"], r["hexes"]) for r in j.get("coarsest_runs", []))
    singular = sum(n for v, n in j.get("interior_edge_valence", {}).items() if v != "4")
    return [mode, p.returncode, j.get("hexes", ""), runs, round(j.get("seconds", 0), 3),
            round(time.time() - t0, 2), singular, " | ".join(j.get("verify_problems", []))[:200]]


def main():
    flexhex, index, out = sys.argv[1:4]
    base = os.path.dirname(os.path.abspath(index))
    files = [r["file"] for r in csv.DictReader(open(index), delimiter="\t")]
    jobs = [(f, m) for f in files for m in ("fixed", "flexible", "padded")]
    with open(out, "w", newline="") as fo, concurrent.futures.ThreadPoolExecutor(2) as ex:
        w = csv.writer(fo, delimiter="\t")
        w.writerow(["file", "mode", "exit", "hexes", "runs", "quantize_s", "wall_s",
                    "interior_singular_edges", "problems"])
        for f, row in zip([f for f, _ in jobs],
                          ex.map(lambda j: run(flexhex, os.path.join(base, j[0]), j[1]), jobs)):
            w.writerow([f] + row)
            fo.flush()


if __name__ == "__main__":
    main()
