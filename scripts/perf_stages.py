#!/usr/bin/env python3
"""Share of `perf` samples per pipeline stage of a flexhex run (docs/results/scale.md, #12).

Usage: perf record -F 2500 --call-graph dwarf,32768 -o P.data -- flexhex quantize ...
       perf script -i P.data --comm flexhex > P.script
       perf_stages.py P.script [Q.script ...]      (a Markdown table, one column per file)

A sample counts for the first stage (in the order below) that any frame of its stack names;
samples whose stack does not unwind to a stage (GMP's internal frames often break DWARF
unwinding) are listed as unattributed, not guessed.
"""
import collections
import os
import sys

STAGES = [
    ("read (io::readHexex)", ["io::readHexex"]),
    ("analysis", ["analysis::analyzeMap", "pipeline::analyzeOrSanitize"]),
    ("tmesh: Volume6Sum (mesh)", ["Volume6Sum"]),
    ("tmesh: patch halves", ["collectPatchHalves"]),
    ("tmesh: other", ["tmesh::buildFromWalls"]),
    ("quantize: Cbc MIP", ["solveMip"]),
    ("quantize: ISP, solver other", ["solve::"]),
    ("quantize: objective, checks", ["quant::quantize"]),
    ("verify", ["hex::verifyQuantization"]),
    ("json, cli", ["runQuantize", "printJson"]),
    ("start-up (ld.so, static init)", ["ld-linux", "_dl_start", "_GLOBAL__sub_I", "call_init"]),
    ("main, other", [" main+"]),
]
OTHER = ["kernel, unattributed", "unattributed (stack not unwound)"]


def classify(path):
    counts, total, block = collections.Counter(), 0, []

    def flush():
        nonlocal total
        if not block:
            return
        total += 1
        text = "\n".join(block[1:])
        for name, patterns in STAGES:
            if any(p in text for p in patterns):
                counts[name] += 1
                return
        counts[OTHER[0] if "kernel" in text else OTHER[1]] += 1

    for line in open(path):
        if line.strip():
            block.append(line.strip())
        else:
            flush()
            block = []
    flush()
    return counts, total


def main():
    files = sys.argv[1:]
    if not files:
        sys.exit(__doc__)
    results = [classify(f) for f in files]
    names = [os.path.basename(f).removesuffix(".script") for f in files]
    print("| stage | " + " | ".join(names) + " |")
    print("|---|" + "---:|" * len(files))
    for stage in [s for s, _ in STAGES] + OTHER:
        print(f"| {stage} | " + " | ".join(f"{100 * c[stage] / max(n, 1):.0f}%" for c, n in results)
              + " |")
    print("| samples | " + " | ".join(str(n) for _, n in results) + " |")


if __name__ == "__main__":
    main()
