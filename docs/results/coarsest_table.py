#!/usr/bin/env python3
"""The coarsest-layout table (issue #10 item 4) from `flexhex bench --targets coarsest` CSVs.

    coarsest_table.py INDEX.tsv RUNS.csv [RUNS.csv ...] [--relax RELAX.csv]

Later CSVs override earlier rows of the same (file, mode). Prints a markdown table: per sample
the paper's coarsest hex counts (index.tsv columns 7-9) beside ours per mode (↓ below, ↑ above
the paper), the input's singular curves and the flexible result's (all / interior, counted as
the analysis counts the input's), the same with relaxation if --relax is given, and the CPU
seconds of each mode's whole `quantize --coarsest` process; then a summary.
"""
import argparse
import csv
import statistics

MODES = ("fixed", "flexible", "padded")


def load(paths):
    rows = {}
    for p in paths:
        with open(p, newline="") as f:
            for r in csv.DictReader(f):
                rows[(r["file"], r["mode"])] = r
    return rows


def paper(index):
    out = {}
    with open(index, newline="") as f:
        lines = list(csv.reader(f, delimiter="\t"))
    for cols in lines[1:]:
        vals = [int(c) if c.strip() else None for c in (cols + [""] * 10)[7:10]]
        out[cols[0]] = dict(zip(MODES, vals))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("index")
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--relax", help="flexible coarsest runs with --relax N")
    a = ap.parse_args()
    runs = load(a.csv)
    relax = load([a.relax]) if a.relax else {}
    ref = paper(a.index)
    head = "| model | fixed: paper / ours | flexible: paper / ours | padded: paper / ours | " \
           "singular curves: input / flexible (all, interior)"
    head += " | flexible with relax: hexes, curves" if relax else ""
    head += " | CPU s fixed / flexible / padded |"
    print(head)
    print("|---" * (head.count("|") - 1) + "|")
    tally = {m: [0, 0, 0] for m in MODES}  # below, equal, above
    cpu = []
    fails = []
    for model in ref:
        cells = [model]
        for m in MODES:
            r = runs.get((model, m))
            p = ref[model][m]
            if r is None or r["status"] != "ok":
                cells.append(f"{p if p is not None else '–'} / {'–' if r is None else r['status']}")
                if r is not None:
                    fails.append((model, m, r["status"]))
                continue
            h = int(r["hexes"])
            mark = ""
            if p is not None:
                mark = " ↓" if h < p else (" ↑" if h > p else "")
                tally[m][0 if h < p else (2 if h > p else 1)] += 1
            cells.append(f"{p if p is not None else '–'} / {h}{mark}")
        fl = runs.get((model, "flexible"))
        if fl:
            cells.append(f"{fl.get('input_singular_curves', '')} / {fl.get('singular_curves', '')}, "
                         f"{fl.get('interior_singular_curves', '')}")
        else:
            cells.append("–")
        if relax:
            rr = relax.get((model, "flexible"))
            cells.append(f"{rr['hexes']}, {rr.get('singular_curves', '')}" if rr else "–")
        secs = []
        for m in MODES:
            r = runs.get((model, m))
            secs.append(r.get("cpu_seconds", "") if r else "")
            if r and r.get("cpu_seconds"):
                cpu.append(float(r["cpu_seconds"]))
        cells.append(" / ".join(s and f"{float(s):.1f}" for s in secs))
        print("| " + " | ".join(cells) + " |")
    print()
    for m in MODES:
        b, e, h = tally[m]
        print(f"- {m}: below the paper on {b}, equal on {e}, above on {h} of {b + e + h} samples "
              "with a paper figure")
    if cpu:
        print(f"- CPU seconds per `quantize --coarsest` process: median {statistics.median(cpu):.2f}, "
              f"max {max(cpu):.2f} over {len(cpu)} runs")
    if fails:
        print(f"- failed runs: {fails}")


if __name__ == "__main__":
    main()
