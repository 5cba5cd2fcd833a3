#!/usr/bin/env python3
"""The paper's §6.4 comparison table from `flexhex bench` CSVs (issue #13 item 3).

    flexhex bench index.tsv --modes fixed flexible padded --objectives arc feature \
        --targets coarsest 1 10 100 1000 10000 100000 1000000 --csv runs.csv
    scripts/compare_sweep.py runs.csv [more.csv ...] [--markdown]

A variant is (objective, mode), e.g. feat,flex. For every model, target V_l and comparison
q (baseline) vs q' (ours), the paper's measures (§6.3) are

  accuracy gain   (|V_q - r_q| - |V_q' - r_q'|) / V_l'   where r = max(V_l, V_min of that variant)
  distortion      d_feature(q) / d_feature(q')

V_min is the fewest hexes the variant reached on the model (its `coarsest` row if the CSV has
one, else its smallest count over the targets); the paper uses it as the reference "where V_l is
below the lowest achieved quantized volume of the method" so that a fixed-singularity method is
not punished for being unable to reach the coarse targets. Our reading of the formula with two
different references: each variant's relative error |V - r| / r is taken against its own r, and
the gain is the difference of the two relative errors (with r = V_l for both it is exactly the
paper's formula). Below the table, the *ceiling* of each comparison is the baseline's own mean
relative error: the gain if ours hit its reference exactly on every pair, i.e. the most any
objective could show against that baseline. A distortion ratio is only formed when both d_feature are positive; pairs
where either run failed or is unverified are skipped and counted.

Coarse targets are 1, 10, 100 and fine 1000 ... 1e6, as in the paper.
"""
import argparse
import csv
import math
import statistics
import sys
from collections import defaultdict

COMPARISONS = [  # (ours, baseline, paper's accuracy gain / distortion ratio: all, coarse, fine)
    (("feature", "flexible"), ("arc", "fixed"), "+17% / +30% / +7%", "5.3× / 9.0× / 2.6×"),
    (("feature", "padded"), ("arc", "fixed"), "+10% / +16% / +5%", "3.9× / 6.0× / 2.3×"),
    (("feature", "flexible"), ("arc", "flexible"), "+2.0% (all)", "≈1.6× (not given)"),
    (("feature", "fixed"), ("arc", "fixed"), "+5.0% (all)", "–"),
]
SHORT = {"arc": "arc", "feature": "feat", "fixed": "fix", "flexible": "flex", "padded": "pad"}


def name(variant):
    return f"q_{SHORT[variant[0]]},{SHORT[variant[1]]}"


def load(paths):
    runs = {}  # (model, objective, mode, target) -> row
    for path in paths:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                key = (row["file"], row["objective"], row["mode"], row["target"])
                runs[key] = row
    return runs


def usable(row):
    return (row is not None and row.get("status") == "ok" and row.get("verified") == "true"
            and row.get("hexes") not in (None, ""))


def vmin(runs, model, variant):
    counts = [int(r["hexes"]) for (m, o, md, t), r in runs.items()
              if m == model and (o, md) == variant and usable(r)]
    coarsest = runs.get((model, variant[0], variant[1], "coarsest"))
    if usable(coarsest):
        return int(coarsest["hexes"])
    return min(counts) if counts else None


def summarize(values):
    if not values:
        return "–"
    return f"{100 * statistics.mean(values):+.1f}% (median {100 * statistics.median(values):+.1f}%)"


def ratio_summary(values):
    if not values:
        return "–"
    return f"{statistics.mean(values):.2f}× (median {statistics.median(values):.2f}×)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--markdown", action="store_true", help="print a markdown table")
    args = ap.parse_args()
    runs = load(args.csv)
    models = sorted({k[0] for k in runs})
    targets = sorted({k[3] for k in runs if k[3] != "coarsest"}, key=float)
    lines = []
    header = ("| comparison | paper: accuracy (all / coarse / fine) | ours: all | coarse | fine "
              "| wins / ties / losses | paper: distortion | ours: all | coarse | fine | pairs (skipped) |")
    lines.append(header)
    lines.append("|---" * (header.count("|") - 1) + "|")
    ceilings = []
    for ours, base, paper_acc, paper_dist in COMPARISONS:
        acc = defaultdict(list)
        ceiling = defaultdict(list)
        dist = defaultdict(list)
        wins = ties = losses = skipped = 0
        for model in models:
            vmin_ours, vmin_base = vmin(runs, model, ours), vmin(runs, model, base)
            for t in targets:
                a = runs.get((model, ours[0], ours[1], t))
                b = runs.get((model, base[0], base[1], t))
                if not (usable(a) and usable(b)):
                    if a is not None or b is not None:
                        skipped += 1
                    continue
                vl = float(t)
                r_a, r_b = max(vl, vmin_ours), max(vl, vmin_base)
                err_a = abs(int(a["hexes"]) - r_a) / r_a
                err_b = abs(int(b["hexes"]) - r_b) / r_b
                gain = err_b - err_a
                group = "coarse" if vl <= 100 else "fine"
                for g in ("all", group):
                    acc[g].append(gain)
                    ceiling[g].append(err_b)
                da, db = float(a["d_feature"] or "nan"), float(b["d_feature"] or "nan")
                if da > 0 and db > 0 and math.isfinite(da) and math.isfinite(db):
                    for g in ("all", group):
                        dist[g].append(db / da)
                if abs(gain) < 1e-12:
                    ties += 1
                elif gain > 0:
                    wins += 1
                else:
                    losses += 1
        lines.append(
            f"| {name(ours)} vs {name(base)} | {paper_acc} | {summarize(acc['all'])} | "
            f"{summarize(acc['coarse'])} | {summarize(acc['fine'])} | {wins} / {ties} / {losses} | "
            f"{paper_dist} | {ratio_summary(dist['all'])} | {ratio_summary(dist['coarse'])} | "
            f"{ratio_summary(dist['fine'])} | {len(acc['all'])} ({skipped}) |")
        if acc["all"]:
            ceilings.append(f"| {name(ours)} vs {name(base)} | " + " | ".join(
                f"{100 * statistics.mean(ceiling[g]):+.1f}%" if ceiling[g] else "–"
                for g in ("all", "coarse", "fine")) + " |")
    lines += ["", "| ceiling of the accuracy gain (baseline's mean error) | all | coarse | fine |",
              "|---|---|---|---|"] + ceilings
    out = "\n".join(lines) + "\n"
    if not args.markdown:
        out = out.replace("| ", "  ").replace(" |", "")
    sys.stdout.write(out)
    sys.stdout.write(f"models {len(models)}, targets {' '.join(targets)}\n")


if __name__ == "__main__":
    main()
