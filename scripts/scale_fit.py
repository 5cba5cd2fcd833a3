#!/usr/bin/env python3
"""Summarize a scripts/scale_bench.sh TSV: per sample, stage (and quantize target) the CPU time,
peak memory, µs and bytes per tet at each size, and the growth exponent b of a least-squares
fit cpu ≈ a·tets^b (and peak ≈ a·tets^b) over the sizes with at least --min-tets tets.

    scripts/scale_fit.py SCALE.tsv [MORE.tsv ...] [--min-tets 5000] [--markdown]

Plain python3, no third-party modules.
"""
import argparse
import csv
import math
from collections import defaultdict


def fit(xs, ys):
    """Slope of log y over log x (least squares); None for fewer than 2 points."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tsv")
    ap.add_argument("--min-tets", type=int, default=5000,
                    help="fit only sizes with at least this many tets (default 5000)")
    ap.add_argument("--markdown", action="store_true", help="print Markdown tables")
    ap.add_argument("more", nargs="*", help="further TSVs of the same format")
    args = ap.parse_args()

    groups = defaultdict(list)
    for path in [args.tsv] + args.more:
        with open(path) as f:
            for row in csv.DictReader(f, delimiter="\t"):
                # Rows of different binaries (the `build` column, if any) are fitted apart.
                key = (row["sample"], row.get("build") or "", row["stage"], row["target"])
                groups[key].append(row)

    sep = " | " if args.markdown else "\t"
    head = ["sample", "build", "stage", "target", "tets", "status", "cpu s", "µs/tet", "peak MiB",
            "KiB/tet", "stage s", "cpu exp", "mem exp"]
    if args.markdown:
        print("| " + sep.join(head) + " |")
        print("|" + "---|" * len(head))
    else:
        print(sep.join(head))
    for key in sorted(groups):
        rows = sorted(groups[key], key=lambda r: int(r["tets"]))
        ok = [r for r in rows if r["status"] == "0" and int(r["tets"]) >= args.min_tets]
        tets = [int(r["tets"]) for r in ok]
        cpuExp = fit(tets, [float(r["cpu_s"]) for r in ok])
        memExp = fit(tets, [float(r["peak_kib"]) for r in ok])
        for i, r in enumerate(rows):
            n = int(r["tets"])
            cpu = float(r["cpu_s"])
            peak = float(r["peak_kib"])
            cells = [r["sample"], r.get("build") or "", r["stage"], r["target"] or "–", str(n), r["status"],
                     "%.2f" % cpu, "%.1f" % (1e6 * cpu / n), "%.0f" % (peak / 1024),
                     "%.2f" % (peak / n), r["stage_s"] and "%.3f" % float(r["stage_s"]) or "–",
                     "%.2f" % cpuExp if (cpuExp is not None and i == len(rows) - 1) else "",
                     "%.2f" % memExp if (memExp is not None and i == len(rows) - 1) else ""]
            print(("| " + sep.join(cells) + " |") if args.markdown else sep.join(cells))


if __name__ == "__main__":
    main()
