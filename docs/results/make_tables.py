#!/usr/bin/env python3
"""Markdown tables from `flexhex bench` CSVs, beside the paper's figures (samples/index.tsv).

Usage: make_tables.py fixed   FIXED.csv EXACT.csv INDEX.tsv > quantize-fixed.md
       make_tables.py coarsest COARSEST.csv INDEX.tsv      > quantize-coarsest.md
       make_tables.py targets TARGETS.csv                   > quantize-flexible-targets.md
       make_tables.py hexmesh HEXMESH.csv                   > hexmesh.md (table only)
       make_tables.py sweep SWEEP.tsv INDEX.tsv             > the --coarsest table of
                                                              quantize-coarsest.md (from
                                                              coarsest_sweep.py)
"""
import csv
import sys
from collections import defaultdict


def rel(path):
    return path.split("samples/")[-1]


def load_index(path):
    return {r["file"]: r for r in csv.DictReader(open(path), delimiter="\t")}


def cmp_mark(ours, paper):
    if not ours or not paper:
        return ""
    o, p = int(ours), int(paper)
    return "=" if o == p else ("lower" if o < p else "higher")


def fixed(fixed_csv, exact_csv, index_tsv):
    idx = load_index(index_tsv)
    runs = defaultdict(dict)
    for r in csv.DictReader(open(fixed_csv)):
        runs[rel(r["file"])][r["target"]] = r
    exact = defaultdict(dict)
    for r in csv.DictReader(open(exact_csv)):
        exact[rel(r["file"])][r["target"]] = r
    targets = ["1", "100", "10000", "1000000"]
    print("| model | paper V_fix_min | ours (target 1) | vs paper | verified | " +
          " | ".join(f"V_q @ {t} (s)" for t in targets[1:]) + " | exact @ 1: V_q, s, gap |")
    print("|---|---|---|---|---|" + "---|" * (len(targets) - 1) + "---|")
    counts = defaultdict(int)
    for f in idx:
        d = runs.get(f, {})
        one = d.get("1", {})
        mark = cmp_mark(one.get("hexes"), idx[f]["paper_v_fix_min"])
        counts[mark or "no paper figure"] += 1
        cells = [f"{d[t]['hexes']} ({float(d[t]['seconds']):.2f})" if t in d else "" for t in targets[1:]]
        e = exact.get(f, {}).get("1")
        if e and e["status"] == "ok":
            gap = "optimal" if e["solver_status"] == "optimal" else e["solver_status"]
            ex = f"{e['hexes']}, {float(e['seconds']):.2f}, {gap}"
        else:
            ex = e["status"] if e else ""
        print(f"| {f} | {idx[f]['paper_v_fix_min']} | {one.get('hexes', '')} ({float(one.get('seconds', 0)):.2f} s) | "
              f"{mark} | {one.get('verified', '')} | " + " | ".join(cells) + f" | {ex} |")
    print()
    print("Summary (target 1 vs paper): " + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))


def coarsest(coarsest_csv, index_tsv):
    idx = load_index(index_tsv)
    runs = defaultdict(dict)
    for r in csv.DictReader(open(coarsest_csv)):
        runs[rel(r["file"])][(r["mode"], r["objective"])] = r
    cols = [("fixed", "paper_v_fix_min"), ("flexible", "paper_v_flex_min"), ("padded", "paper_v_pad_min")]
    head = []
    for mode, _ in cols:
        head += [f"{mode} paper", f"{mode} arc", f"{mode} feature"]
    print("| model | " + " | ".join(head) + " | padded ≥ flexible | all verified | max s |")
    print("|---|" + "---|" * (len(head) + 3))
    tally = defaultdict(lambda: defaultdict(int))
    for f in idx:
        d = runs.get(f, {})
        cells = []
        ok = True
        secs = 0.0
        for mode, key in cols:
            paper = idx[f][key]
            cells.append(paper)
            for obj in ("arc", "feature"):
                r = d.get((mode, obj))
                if not r:
                    cells.append("")
                    continue
                ok = ok and r["verified"] == "true" and r["status"] == "ok"
                secs = max(secs, float(r["seconds"]))
                mark = cmp_mark(r["hexes"], paper)
                tally[(mode, obj)][mark or "no paper figure"] += 1
                cells.append(r["hexes"] + ({"lower": " ↓", "higher": " ↑"}.get(mark, "")))
        def best(mode):
            vals = [int(d[(mode, o)]["hexes"]) for o in ("arc", "feature") if (mode, o) in d and d[(mode, o)]["hexes"]]
            return min(vals) if vals else None
        pf, pp = best("flexible"), best("padded")
        order = "" if pf is None or pp is None else ("yes" if pp >= pf else "NO")
        print(f"| {f} | " + " | ".join(cells) + f" | {order} | {'yes' if ok else 'NO'} | {secs:.2f} |")
    print()
    print("↓ below the paper's figure, ↑ above (verified results only count; see the notes).")
    print()
    for (mode, obj), t in sorted(tally.items()):
        print(f"- {mode}, {obj} objective: " + ", ".join(f"{k}: {v}" for k, v in sorted(t.items())))


def targets(targets_csv):
    runs = defaultdict(dict)
    for r in csv.DictReader(open(targets_csv)):
        runs[rel(r["file"])][r["target"]] = r
    ts = sorted({t for d in runs.values() for t in d}, key=float)
    print("| model | " + " | ".join(f"{t}: V_q (s)" for t in ts) + " |")
    print("|---|" + "---|" * len(ts))
    worst = 0.0
    failures = 0
    for f in sorted(runs):
        cells = []
        for t in ts:
            r = runs[f].get(t)
            if not r:
                cells.append("")
                continue
            if r["status"] != "ok" or r["verified"] != "true":
                failures += 1
                cells.append(r["status"])
                continue
            worst = max(worst, float(r["seconds"]))
            cells.append(f"{r['hexes']} ({float(r['seconds']):.2f})")
        print(f"| {f} | " + " | ".join(cells) + " |")
    print()
    print(f"Failures: {failures}; slowest run: {worst:.2f} s.")


def hexmesh(hexmesh_csv):
    runs = defaultdict(dict)
    for r in csv.DictReader(open(hexmesh_csv)):
        runs[rel(r["file"])][(r["mode"], r["target"])] = r
    keys = sorted({k for d in runs.values() for k in d}, key=lambda k: (["fixed", "flexible", "padded"].index(k[0]), float(k[1])))
    print("Per run: hexes, final min scaled Jacobian (placed min in brackets); ✗ = not written "
          "(a hex below 1e-6 after untangling).")
    print()
    print("| model | " + " | ".join(f"{m} @ {t}" for m, t in keys) + " |")
    print("|---|" + "---|" * len(keys))
    tally = defaultdict(lambda: [0, 0, 0, 0.0])  # runs, valid, placed invalid, worst seconds
    for f in sorted(runs):
        cells = []
        for k in keys:
            r = runs[f].get(k)
            if not r:
                cells.append("")
                continue
            t = tally[k]
            t[0] += 1
            t[3] = max(t[3], float(r["seconds"]))
            if not r["min_sj"]:
                cells.append(r["status"])
                continue
            valid = r["valid_mesh"] == "true"
            t[1] += valid
            t[2] += r["placed_non_positive"] not in ("", "0")
            cells.append(f"{r['hexes']}: {float(r['min_sj']):.2f} ({float(r['placed_min_sj']):.2f})" + ("" if valid else " ✗"))
        print(f"| {f} | " + " | ".join(cells) + " |")
    print()
    for k in keys:
        runs_, valid, placed_bad, worst = tally[k]
        print(f"- {k[0]} @ {k[1]}: {valid}/{runs_} valid meshes written; {placed_bad} placements "
              f"had inverted hexes; slowest run {worst:.1f} s")


def sweep(sweep_tsv, index_tsv):
    """quantize --coarsest per mode beside the paper's V_fix/V_flex/V_pad (Tables 1-3)."""
    idx = load_index(index_tsv)
    runs = defaultdict(dict)
    for r in csv.DictReader(open(sweep_tsv), delimiter="\t"):
        runs[r["file"]][r["mode"]] = r
    modes = [("fixed", "paper_v_fix_min"), ("flexible", "paper_v_flex_min"),
             ("padded", "paper_v_pad_min")]
    tally = {m: {"=": 0, "lower": 0, "higher": 0, "failed": 0} for m, _ in modes}
    order_bad, slowest, over10 = [], (0.0, ""), 0
    print("| model | fixed: paper / ours | flexible: paper / ours | padded: paper / ours | "
          "flexible at target 1 | interior singular hex edges (flexible) | s (slowest mode) |")
    print("|---|---|---|---|---|---|---|")
    for f in idx:
        cells, counts = [], {}
        for m, col in modes:
            r = runs[f].get(m)
            if not r or r["exit"] != "0":
                tally[m]["failed"] += 1
                cells.append(f"{idx[f][col] or '–'} / ✗ ({r['exit'] if r else 'missing'})")
                continue
            counts[m] = int(r["hexes"])
            mark = cmp_mark(r["hexes"], idx[f][col])
            if mark:
                tally[m][mark] += 1
            arrow = {"lower": " ↓", "higher": " ↑"}.get(mark, "")
            cells.append(f"{idx[f][col] or '–'} / {r['hexes']}{arrow}")
        if len(counts) == 3 and not (counts["fixed"] >= counts["padded"] >= counts["flexible"]):
            order_bad.append(f)
        flex = runs[f].get("flexible", {})
        at_one = ""
        for item in flex.get("runs", "").split():
            t, h = item.split(":")
            if float(t) == 1:
                at_one = h
        secs = max((float(runs[f][m]["quantize_s"] or 0) for m, _ in modes if m in runs[f]),
                   default=0)
        over10 += secs > 10
        if secs > slowest[0]:
            slowest = (secs, f)
        print(f"| {f} | " + " | ".join(cells) +
              f" | {at_one} | {flex.get('interior_singular_edges', '')} | {secs:.1f} |")
    print()
    print("| mode | equal | below the paper | above the paper | failed |")
    print("|---|---|---|---|---|")
    for m, _ in modes:
        t = tally[m]
        print(f"| {m} | {t['=']} | {t['lower']} | {t['higher']} | {t['failed']} |")
    print()
    print(f"- fixed ≥ padded ≥ flexible violated on: {', '.join(order_bad) or 'no model'}")
    print(f"- slowest: {slowest[1]} ({slowest[0]:.1f} s quantize time, all three targets); "
          f"{over10} model(s) above 10 s in some mode")


if __name__ == "__main__":
    {"fixed": fixed, "coarsest": coarsest, "targets": targets, "hexmesh": hexmesh,
     "sweep": sweep}[sys.argv[1]](*sys.argv[2:])
