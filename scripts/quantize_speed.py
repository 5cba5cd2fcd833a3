#!/usr/bin/env python3
"""The benchmark of record for issue #12's line "`quantize --target 10000` on every 10k-tet
sample at least 5x faster than today's main in the same benchmark run" (docs/results/scale.md).

Usage: quantize_speed.py SAMPLES_DIR OUT.tsv --bin LABEL=FLEXHEX [--bin LABEL=FLEXHEX ...]
       [--target 10000] [--repeat 1] [--only SUBSTRING] [--json-dir DIR]
       quantize_speed.py --summary OUT.tsv [--table]

Runs `flexhex quantize SAMPLE --target N --json` with every binary on every sample of
SAMPLES_DIR/index.tsv, interleaved (bin1, bin2, ..., bin1, bin2, ... per sample and repeat) so
that a change of machine load hits all binaries alike. CPU = user + system time of that one
child, from os.wait4 (not /usr/bin/time); stderr (progress lines) goes to /dev/null, no
--quiet because the old binaries do not have it. One TSV row per run: sample, binary, repeat, cpu_s,
wall_s, exit, hexes. A sample's figure per binary is the minimum CPU over its repeats (the least
disturbed run). The summary gives, for every binary against the first one: median / min / max
per-sample speed-up and the CPU totals, and fails (exit 1) if a run did not exit 0 or the hex
counts of one sample differ between binaries.

--table also prints the per-sample figures as a Markdown table (CPU ms per binary, speed-ups of
the others against the first).

--json-dir DIR writes each binary's JSON of the first repeat without the timing and memory
fields (DIR/LABEL/SAMPLE.json, keys sorted) so that two builds' results can be compared
byte for byte (`diff -r DIR/main DIR/branch`).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

COLUMNS = ["sample", "binary", "repeat", "cpu_s", "wall_s", "exit", "hexes"]
# Fields that legitimately change from run to run (timing, memory); everything else must match.
VOLATILE = ("seconds", "memory", "_ms")


def strip_volatile(value):
    if isinstance(value, dict):
        return {k: strip_volatile(v) for k, v in value.items()
                if not any(s in k for s in VOLATILE)}
    if isinstance(value, list):
        return [strip_volatile(v) for v in value]
    return value


def run_one(cmd):
    """Runs cmd; returns (exit code, stdout, CPU seconds of that child, wall seconds)."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = proc.stdout.read()
    proc.stdout.close()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    return proc.returncode, out, usage.ru_utime + usage.ru_stime, wall


TETS = {}  # sample → tets, from index.tsv when the samples directory is known


def load_tets(samples):
    for line in open(os.path.join(samples, "index.tsv")).read().splitlines()[1:]:
        cols = line.split("\t")
        if len(cols) > 1:
            TETS[cols[0]] = cols[1]


def run(a):
    bins = []
    for spec in a.bin:
        label, _, path = spec.partition("=")
        if not path or not os.access(path, os.X_OK):
            sys.exit(f"quantize_speed: --bin {spec}: expected LABEL=EXECUTABLE")
        bins.append((label, path))
    files = [l.split("\t")[0] for l in
             open(os.path.join(a.samples, "index.tsv")).read().splitlines()[1:] if l]
    if a.only:
        files = [f for f in files if any(s in f for s in a.only)]
    with open(a.out, "w") as out:
        out.write("\t".join(COLUMNS) + "\n")
        for f in files:
            for rep in range(a.repeat):
                for label, path in bins:
                    code, stdout, cpu, wall = run_one(
                        [path, "quantize", os.path.join(a.samples, f), "--target", a.target,
                         "--json"])
                    hexes = ""
                    try:
                        d = json.loads(stdout)
                        hexes = d.get("hexes", "")
                        if a.json_dir and rep == 0:
                            dest = os.path.join(a.json_dir, label, f.replace("/", "__") + ".json")
                            os.makedirs(os.path.dirname(dest), exist_ok=True)
                            with open(dest, "w") as j:
                                json.dump(strip_volatile(d), j, indent=1, sort_keys=True)
                                j.write("\n")
                    except ValueError:
                        pass
                    out.write(f"{f}\t{label}\t{rep}\t{cpu:.3f}\t{wall:.3f}\t{code}\t{hexes}\n")
                    out.flush()
    return summary(a.out, a.table)


def summary(path, table=False):
    rows = [dict(zip(COLUMNS, l.split("\t"))) for l in open(path).read().splitlines()[1:] if l]
    labels = list(dict.fromkeys(r["binary"] for r in rows))
    best, hexes, bad = {}, {}, []
    for r in rows:
        key = (r["sample"], r["binary"])
        best[key] = min(best.get(key, float("inf")), float(r["cpu_s"]))
        hexes.setdefault(r["sample"], set()).add(r["hexes"])
        if r["exit"] != "0":
            bad.append(f"{r['sample']} {r['binary']}: exit {r['exit']}")
    for s, h in hexes.items():
        if len(h) != 1:
            bad.append(f"{s}: hex counts differ {sorted(h)}")
    samples = list(dict.fromkeys(r["sample"] for r in rows))
    base = labels[0]
    print(f"{len(samples)} samples, binaries {', '.join(labels)}; "
          f"equal hex counts on {sum(len(hexes[s]) == 1 for s in samples)}/{len(samples)}")
    for label in labels:
        total = sum(best[(s, label)] for s in samples)
        line = f"{label:>8}: total {total:.2f} s CPU, median {statistics.median(best[(s, label)] for s in samples):.3f} s"
        if label != base:
            ups = sorted(best[(s, base)] / best[(s, label)] for s in samples)
            slowest = min(samples, key=lambda s: best[(s, base)] / best[(s, label)])
            line += (f"; speed-up vs {base}: median {statistics.median(ups):.2f}x, "
                     f"min {ups[0]:.2f}x ({os.path.basename(slowest)}), max {ups[-1]:.2f}x, "
                     f"total {sum(best[(s, base)] for s in samples) / total:.2f}x")
        if labels.index(label) >= 2:  # and against the second binary (e.g. branch vs main)
            second = labels[1]
            ups = sorted(best[(s, second)] / best[(s, label)] for s in samples)
            line += (f"; vs {second}: median {statistics.median(ups):.2f}x, min {ups[0]:.2f}x, "
                     f"max {ups[-1]:.2f}x")
        print(line)
    if table:
        print("\n| sample | tets | " + " | ".join(f"{l} ms" for l in labels) + " | " +
              " | ".join(f"{l} vs {base}" for l in labels[1:]) + " |")
        print("|---|---:|" + "---:|" * (2 * len(labels) - 1))
        for s in samples:
            cells = [f"{1000 * best[(s, l)]:.0f}" for l in labels]
            cells += [f"{best[(s, base)] / best[(s, l)]:.2f}x" for l in labels[1:]]
            print(f"| {s} | {TETS.get(s, '')} | " + " | ".join(cells) + " |")
    for b in bad:
        print("PROBLEM:", b)
    return 1 if bad else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("samples", nargs="?", help="SAMPLES_DIR (with --summary: optional, for tets)")
    p.add_argument("out", nargs="?")
    p.add_argument("--bin", action="append", default=[])
    p.add_argument("--target", default="10000")
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--only", action="append", help="run only samples containing this string")
    p.add_argument("--json-dir")
    p.add_argument("--summary")
    p.add_argument("--table", action="store_true")
    a = p.parse_args()
    if a.samples and os.path.isdir(a.samples):
        load_tets(a.samples)
    if a.summary:
        return summary(a.summary, a.table)
    if not (a.samples and a.out and a.bin):
        p.error("SAMPLES_DIR, OUT.tsv and at least one --bin are required")
    return run(a)


if __name__ == "__main__":
    sys.exit(main())
