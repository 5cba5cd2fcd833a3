#!/usr/bin/env python3
"""The before/after quality check of docs/results/hexmesh.md "Speed" (issue #11).

Usage: speed_sweep.py FLEXHEX SAMPLES_DIR OUT.tsv [--target 10000] [--mode fixed]
       [--keep DIR]
       speed_sweep.py --compare BEFORE.tsv AFTER.tsv

Runs `flexhex hexmesh SAMPLE --target N --mode M --json` on every sample of
SAMPLES_DIR/index.tsv, one at a time, and writes one TSV row per sample: exit code, valid,
min/mean scaled Jacobian, L-BFGS iterations, CPU seconds (user + system of the child) and peak
RSS, the untangler's phases; --keep DIR keeps the meshes (DIR/SAMPLE.vtk) to compare bytes. --compare prints the medians, valid counts and CPU totals of two such files side by side,
and the samples whose result differs.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import tempfile

COLUMNS = ["file", "exit", "valid", "hexes", "min_sj", "mean_sj", "iterations", "cpu_s",
           "peak_mib", "phases"]


def child_cpu():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def run(a):
    files = [l.split("\t")[0] for l in
             open(os.path.join(a.samples, "index.tsv")).read().splitlines()[1:] if l]
    with tempfile.TemporaryDirectory() as tmp, open(a.out, "w") as out:
        work = a.keep or tmp
        out.write("\t".join(COLUMNS) + "\n")
        for f in files:
            before = child_cpu()
            r = subprocess.run([a.flexhex, "hexmesh", os.path.join(a.samples, f), "--target",
                                a.target, "--mode", a.mode, "-o",
                                os.path.join(work, os.path.basename(f)[:-6] + ".vtk"),
                                "--json", "--quiet"], capture_output=True, text=True,
                               timeout=900)
            cpu = child_cpu() - before
            row = {"file": f, "exit": r.returncode, "cpu_s": f"{cpu:.2f}"}
            try:
                d = json.loads(r.stdout)
                row.update(valid=int(bool(d.get("valid"))), hexes=d.get("hexes"),
                           min_sj=d["quality"]["min_scaled_jacobian"],
                           mean_sj=d["quality"]["mean_scaled_jacobian"],
                           iterations=d["improve"]["iterations"],
                           peak_mib=f"{d['peak_memory_bytes'] / 2**20:.0f}",
                           phases="; ".join(d["improve"]["phases"]))
            except (ValueError, KeyError, TypeError):
                row.update(valid=0)
            out.write("\t".join(str(row.get(c, "")) for c in COLUMNS) + "\n")
            out.flush()


def load(path):
    lines = open(path).read().splitlines()
    head = lines[0].split("\t")
    return {r["file"]: r for r in (dict(zip(head, l.split("\t"))) for l in lines[1:] if l)}


def compare(before_path, after_path):
    b, a = load(before_path), load(after_path)
    print(f"{'':24} {'before':>10} {'after':>10}")
    def stats(rows):
        ok = [r for r in rows.values() if r["valid"] == "1"]
        num = lambda k: [float(r[k]) for r in rows.values() if r[k] not in ("", "None")]
        return {"valid": len(ok), "runs": len(rows),
                "median min SJ": statistics.median(num("min_sj")),
                "median mean SJ": statistics.median(num("mean_sj")),
                "CPU total s": sum(num("cpu_s")),
                "CPU median s": statistics.median(num("cpu_s")),
                "CPU max s": max(num("cpu_s")),
                "iterations total": sum(num("iterations"))}
    sb, sa = stats(b), stats(a)
    for k in sb:
        print(f"{k:24} {sb[k]:>10.4g} {sa[k]:>10.4g}")
    for f in b:
        if f in a and (b[f]["min_sj"], b[f]["mean_sj"], b[f]["valid"]) != (
                a[f]["min_sj"], a[f]["mean_sj"], a[f]["valid"]):
            print(f"differs: {f}: valid {b[f]['valid']}→{a[f]['valid']}, min SJ "
                  f"{float(b[f]['min_sj']):.4f}→{float(a[f]['min_sj']):.4f}, mean SJ "
                  f"{float(b[f]['mean_sj']):.4f}→{float(a[f]['mean_sj']):.4f}, CPU "
                  f"{b[f]['cpu_s']}→{a[f]['cpu_s']} s, iterations "
                  f"{b[f]['iterations']}→{a[f]['iterations']}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("flexhex", nargs="?")
    ap.add_argument("samples", nargs="?")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--target", default="10000")
    ap.add_argument("--mode", default="fixed")
    ap.add_argument("--keep")
    ap.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"))
    a = ap.parse_args()
    if a.compare:
        compare(*a.compare)
    else:
        run(a)


if __name__ == "__main__":
    main()
