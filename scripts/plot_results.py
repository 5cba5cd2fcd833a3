#!/usr/bin/env python3
"""Plots `flexhex bench` CSVs as the paper's comparisons (PNG and SVG).

    scripts/plot_results.py KIND CSV... [--index index.tsv] [--out DIR] [--name STEM]

KIND:
  coarsest    hexes of the `coarsest` (or smallest-target) runs against the paper's coarsest
              counts (index.tsv columns paper_v_fix_min, paper_v_flex_min, paper_v_pad_min,
              joined on the file name), one panel per mode      -> STEM-coarsest-vs-paper
  accuracy    resolution accuracy per target: |V_q - R| / R with R = max(V_l, V_min), V_min the
              fewest hexes of that file and mode among the given rows (the paper's §6.3
              reference for a method that cannot reach V_l); and the gain of each mode over
              fixed, as the paper's (|V_fix - R_fix| - |V_q - R_q|) / V_l   -> STEM-accuracy
  distortion  d_feature and d_arc per target and mode (box plots) -> STEM-distortion
  stages      seconds per stage (prepare, quantize, verify, place, improve, certify, write;
              older CSVs: the run's total and improve) per mode  -> STEM-stages
  quality     histograms of the per-run minimum and mean scaled Jacobian of the final meshes
              (`bench --hexmesh` rows; per run, not per hex)     -> STEM-quality
  objectives  the feature objective against the arc objective on the same file, mode and target
              (paper §6.4 "Feature-based objective"): d_feature(feature) / d_feature(arc) and the
              hex counts, per target                              -> STEM-objectives
  all         every kind the rows support (the others are skipped with a note)

Several CSVs are read as one table (e.g. fixed and flexible sweeps run separately). Only rows
with status "ok" or "invalid mesh" (for quality) count; the title of every plot gives how many.
Uses matplotlib (Debian: python3-matplotlib) with the Agg backend: no display needed.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

try:
    import matplotlib
except ImportError:
    # Debian's python3-matplotlib belongs to /usr/bin/python3; the python3 first on PATH may be
    # another one (pyenv). Try the system interpreter once before giving up.
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != os.path.realpath(
            "/usr/bin/python3") and not os.environ.get("FLEXHEX_PLOT_REEXEC"):
        os.environ["FLEXHEX_PLOT_REEXEC"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)] + sys.argv[1:])
    sys.exit("plot_results: matplotlib is missing (apt install python3-matplotlib)")

matplotlib.use("Agg")
# Text stays text in the SVGs (smaller, searchable) and reruns give identical files.
matplotlib.rcParams["svg.fonttype"] = "none"
matplotlib.rcParams["svg.hashsalt"] = "flexhex"
import matplotlib.pyplot as plt  # noqa: E402

MODES = ["fixed", "flexible", "padded"]
PAPER_COLUMN = {"fixed": "paper_v_fix_min", "flexible": "paper_v_flex_min", "padded": "paper_v_pad_min"}
COLORS = {"fixed": "#4c72b0", "flexible": "#dd8452", "padded": "#55a868"}
STAGES = ["prepare", "quantize", "verify", "place", "improve", "certify", "write"]


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                r["_source"] = os.path.basename(path)
                rows.append(r)
    return rows


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def ok_rows(rows):
    return [r for r in rows if r.get("status") == "ok" and number(r.get("hexes")) is not None]


def modes_in(rows):
    present = {r["mode"] for r in rows}
    return [m for m in MODES if m in present] + sorted(present - set(MODES))


def save(fig, out, stem, written):
    os.makedirs(out, exist_ok=True)
    for ext in ("png", "svg"):
        path = os.path.join(out, f"{stem}.{ext}")
        fig.savefig(path, dpi=110 if ext == "png" else None, bbox_inches="tight",
                    metadata={"Date": None} if ext == "svg" else None)
        written.append(path)
    plt.close(fig)


def numeric_targets(rows):
    return sorted({number(r["target"]) for r in rows if number(r["target"]) is not None})


def target_label(t):
    return f"{t:g}" if t < 1e4 else f"1e{round(math.log10(t))}" if math.log10(t).is_integer() else f"{t:.0e}"


# ---- coarsest vs paper ----------------------------------------------------------------------

def plot_coarsest(rows, index_path, out, stem, written):
    if not index_path:
        return "needs --index (index.tsv with the paper's counts)"
    with open(index_path, newline="") as f:
        index = {r["file"]: r for r in csv.DictReader(f, delimiter="\t")}
    rows = ok_rows(rows)
    # Per file and mode: the coarsest runs, or else the smallest numeric target's runs (the
    # fewest hexes among them: the paper's "lowest achieved").
    best = {}
    for r in rows:
        key = (r["file"], r["mode"])
        rank = 0 if r["target"] == "coarsest" else 1
        h = int(float(r["hexes"]))
        if key not in best or (rank, h) < best[key][:2]:
            best[key] = (rank, h)
    modes = [m for m in modes_in(rows) if m in PAPER_COLUMN]
    if not modes:
        return "no fixed/flexible/padded rows"
    fig, axes = plt.subplots(1, len(modes), figsize=(4.2 * len(modes), 4.2), squeeze=False)
    any_point = False
    for ax, mode in zip(axes[0], modes):
        xs, ys = [], []
        for (file, m), (_, h) in best.items():
            paper = number(index.get(file, {}).get(PAPER_COLUMN[mode]))
            if m == mode and paper is not None and paper > 0:
                xs.append(paper)
                ys.append(h)
        if not xs:
            ax.set_title(f"{mode}: no model with a paper figure")
            continue
        any_point = True
        below = sum(y < x for x, y in zip(xs, ys))
        equal = sum(y == x for x, y in zip(xs, ys))
        above = len(xs) - below - equal
        lo, hi = min(xs + ys) / 1.5, max(xs + ys) * 1.5
        ax.plot([lo, hi], [lo, hi], color="0.6", lw=1, zorder=1)
        ax.scatter(xs, ys, s=18, color=COLORS.get(mode, "k"), alpha=0.8, zorder=2)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_aspect("equal")
        ax.set_xlabel("paper: coarsest hexes (Tables 1–3)")
        ax.set_ylabel("flexhex: coarsest hexes")
        ax.set_title(f"{mode}: {len(xs)} models\nbelow {below} · equal {equal} · above {above}")
        ax.grid(True, which="both", alpha=0.2)
    if not any_point:
        plt.close(fig)
        return "no file of the CSV has a paper figure in the index"
    fig.suptitle("Coarsest layouts against the paper (below the diagonal: fewer hexes)", y=1.02)
    save(fig, out, f"{stem}-coarsest-vs-paper", written)
    return None


# ---- accuracy and distortion per target -----------------------------------------------------

def per_target(rows):
    """{(mode, target): [row]} over numeric targets, and V_min per (file, mode)."""
    vmin = {}
    groups = defaultdict(list)
    for r in rows:
        h = number(r["hexes"])
        key = (r["file"], r["mode"])
        vmin[key] = min(vmin.get(key, h), h)
        t = number(r["target"])
        if t is not None:
            groups[(r["mode"], t)].append(r)
    return groups, vmin


def mode_boxes(ax, data, k, nmodes, mode, width):
    """Box plots of one mode's values per target, the k-th of nmodes side by side, labelled."""
    pos = [i + (k - (nmodes - 1) / 2) * width for i in range(len(data))]
    box(ax, data, pos, COLORS.get(mode, "0.5"), width * 0.9)
    ax.plot([], [], color=COLORS.get(mode, "0.5"), lw=6, alpha=0.6,
            label=f"{mode} ({sum(map(len, data))} runs)")


def target_axis(ax, targets):
    ax.set_xticks(range(len(targets)))
    ax.set_xticklabels([target_label(t) for t in targets])
    ax.set_xlabel("target hexes V_ℓ")


def box(ax, data, positions, color, width):
    if not any(data):
        return
    keep = [(d, p) for d, p in zip(data, positions) if d]
    bp = ax.boxplot([d for d, _ in keep], positions=[p for _, p in keep], widths=width,
                    patch_artist=True, showfliers=True, flierprops={"markersize": 3})
    for patch in bp["boxes"]:
        patch.set_facecolor(color)
        patch.set_alpha(0.6)
    for med in bp["medians"]:
        med.set_color("k")


def plot_accuracy(rows, out, stem, written):
    rows = ok_rows(rows)
    groups, vmin = per_target(rows)
    targets = numeric_targets(rows)
    if not targets:
        return "no numeric targets"
    modes = modes_in(rows)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / len(modes)
    gap = {}
    for k, mode in enumerate(modes):
        data = []
        for t in targets:
            vals = []
            for r in groups.get((mode, t), []):
                ref = max(t, vmin[(r["file"], mode)])
                g = abs(number(r["hexes"]) - ref) / ref
                vals.append(g)
                gap[(r["file"], mode, t)] = (abs(number(r["hexes"]) - ref), t)
            data.append(vals)
        mode_boxes(ax, data, k, len(modes), mode, width)
    target_axis(ax, targets)
    ax.set_ylabel("|V_q − R| / R,  R = max(V_ℓ, V_min)")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_ylim(bottom=0)
    ax.set_title("Resolution accuracy per target (lower is better;\n"
                 "0 by definition where V_ℓ ≤ V_min, the fewest hexes of the rows)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    # The paper's relative measure against fixed, per target: mean over the models run in both.
    others = [m for m in modes if m != "fixed"]
    if "fixed" in modes and others:
        w2 = 0.8 / len(others)
        for k, mode in enumerate(others):
            means = []
            for t in targets:
                vals = [(gap[(f, "fixed", t)][0] - gap[(f, mode, t)][0]) / t
                        for (f, m, tt) in gap if m == mode and tt == t and (f, "fixed", t) in gap]
                means.append(sum(vals) / len(vals) if vals else float("nan"))
            pos = [i + (k - (len(others) - 1) / 2) * w2 for i in range(len(targets))]
            bars = ax2.bar(pos, [100 * m for m in means], width=w2 * 0.9,
                           color=COLORS.get(mode, "0.5"), alpha=0.8, label=mode)
            ax2.bar_label(bars, fmt="%.2g", fontsize=7)
        ax2.axhline(0, color="k", lw=0.8)
        ax2.set_xticks(range(len(targets)))
        ax2.set_xticklabels([target_label(t) for t in targets])
        ax2.set_xlabel("target hexes V_ℓ")
        ax2.set_ylabel("mean (|V_fix − R_fix| − |V_q − R_q|) / V_ℓ  [%]")
        ax2.set_title("Closer to the target than fixed (paper §6.4: q_feat,flex\n"
                      "17% on average, 30% at 10⁰–10², 7% at 10³–10⁶)", fontsize=10)
        ax2.legend(fontsize=8)
        ax2.grid(True, axis="y", alpha=0.3)
    else:
        ax2.set_axis_off()
        ax2.text(0.5, 0.5, "no fixed rows to compare against", ha="center", va="center")
    save(fig, out, f"{stem}-accuracy", written)
    return None


def plot_distortion(rows, out, stem, written):
    rows = [r for r in ok_rows(rows) if number(r.get("d_feature")) is not None]
    groups, _ = per_target(rows)
    targets = numeric_targets(rows)
    if not targets:
        return "no numeric targets with d_feature"
    modes = modes_in(rows)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / len(modes)
    for ax, key, label in ((axes[0], "d_feature", "feature distortion d_feature (paper eq. 7)"),
                           (axes[1], "d_arc", "arc distortion d_arc = Σ (q − ℓ)²")):
        for k, mode in enumerate(modes):
            data = [[number(r[key]) for r in groups.get((mode, t), []) if number(r.get(key)) is not None]
                    for t in targets]
            mode_boxes(ax, data, k, len(modes), mode, width)
        target_axis(ax, targets)
        ax.set_yscale("symlog", linthresh=1e-2)
        ax.set_ylim(bottom=0)
        ax.set_title(label)
        ax.legend(fontsize=8)
        ax.grid(True, axis="y", alpha=0.3)
    save(fig, out, f"{stem}-distortion", written)
    return None


# ---- time per stage -------------------------------------------------------------------------

def plot_stages(rows, out, stem, written):
    rows = ok_rows(rows)
    columns = [s for s in STAGES if any(number(r.get(f"{s}_seconds")) is not None for r in rows)]
    have_stages = len(columns) > 1
    if not have_stages:  # an older CSV: the whole run (child process) and improve only
        columns = ["total"] + (["improve"] if any(number(r.get("improve_seconds")) for r in rows) else [])
    if not rows:
        return "no ok rows"

    def value(r, s):
        return number(r.get("seconds")) if s == "total" else number(r.get(f"{s}_seconds"))

    modes = modes_in(rows)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / len(modes)
    for k, mode in enumerate(modes):
        mrows = [r for r in rows if r["mode"] == mode]
        data = [[max(value(r, s), 1e-6) for r in mrows if value(r, s) is not None] for s in columns]
        pos = [i + (k - (len(modes) - 1) / 2) * width for i in range(len(columns))]
        box(ax, data, pos, COLORS.get(mode, "0.5"), width * 0.9)
        ax.plot([], [], color=COLORS.get(mode, "0.5"), lw=6, alpha=0.6, label=f"{mode} ({len(mrows)} runs)")
        if not have_stages:
            continue
        # Share of the summed stage time (all runs of the mode); the stages are disjoint.
        sums = [sum(d) for d in data]
        total = sum(sums) or 1
        bottom = 0
        for s, v in zip(columns, sums):
            ax2.bar(k, 100 * v / total, bottom=bottom, color=plt.cm.tab10(columns.index(s)),
                    label=s if k == 0 else None)
            bottom += 100 * v / total
    ax.set_xticks(range(len(columns)))
    ax.set_xticklabels(columns)
    ax.set_yscale("log")
    ax.set_ylabel("seconds per run")
    ax.set_title("Time per stage" + ("" if have_stages else " (older CSV: whole run and improve only)"))
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    if have_stages:
        ax2.set_xticks(range(len(modes)))
        ax2.set_xticklabels(modes)
        ax2.set_ylabel("% of the summed stage time")
        ax2.set_title("Where the time goes")
        ax2.legend(fontsize=8, loc="center left", bbox_to_anchor=(1, 0.5))
    else:
        ax2.set_axis_off()
        ax2.text(0.5, 0.5, "no per-stage columns in this CSV\n(bench writes *_seconds since #14)",
                 ha="center", va="center")
    save(fig, out, f"{stem}-stages", written)
    return None


# ---- quality histograms ---------------------------------------------------------------------

def plot_quality(rows, out, stem, written):
    rows = [r for r in rows if r.get("status") in ("ok", "invalid mesh") and number(r.get("min_sj")) is not None]
    if not rows:
        return "no rows with min_sj (bench --hexmesh)"
    modes = modes_in(rows)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    bins = [i / 20 - 1 for i in range(41)]
    for ax, key, label in ((axes[0], "min_sj", "minimum scaled Jacobian per mesh"),
                           (axes[1], "mean_sj", "mean scaled Jacobian per mesh")):
        for mode in modes:
            vals = [number(r[key]) for r in rows if r["mode"] == mode and number(r.get(key)) is not None]
            invalid = sum(1 for r in rows if r["mode"] == mode and r.get("valid_mesh") == "false")
            ax.hist(vals, bins=bins, histtype="step", lw=1.8, color=COLORS.get(mode, "0.5"),
                    label=f"{mode}: {len(vals)} meshes, {invalid} invalid")
        ax.axvline(0, color="k", lw=0.8, ls=":")
        ax.set_xlim(-1, 1)
        ax.set_xlabel(label)
        ax.set_ylabel("meshes")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(True, alpha=0.2)
    targets = sorted({r["target"] for r in rows}, key=lambda t: number(t) or -1)
    fig.suptitle(f"Final mesh quality (targets {', '.join(targets)})")
    save(fig, out, f"{stem}-quality", written)
    return None


# ---- feature vs arc objective ---------------------------------------------------------------

def plot_objectives(rows, out, stem, written):
    rows = ok_rows(rows)
    by = {}
    for r in rows:
        by[(r["file"], r["mode"], r["target"], r.get("objective", "arc"))] = r
    pairs = [(a, by[(f, m, t, "feature")]) for (f, m, t, o), a in by.items()
             if o == "arc" and (f, m, t, "feature") in by]
    pairs = [(a, b) for a, b in pairs if number(a.get("d_feature")) is not None and number(b.get("d_feature")) is not None]
    if not pairs:
        return "no file × mode × target run with both the arc and the feature objective"
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    targets = sorted({a["target"] for a, _ in pairs}, key=lambda t: number(t) or 0)
    marks = "osD^v<>p*"
    for k, t in enumerate(targets):
        tp = [(a, b) for a, b in pairs if a["target"] == t]
        xs = [number(a["d_feature"]) for a, _ in tp]
        ys = [number(b["d_feature"]) for _, b in tp]
        lower = sum(y < x for x, y in zip(xs, ys))
        same = sum(y == x for x, y in zip(xs, ys))
        ax.scatter([max(x, 1e-4) for x in xs], [max(y, 1e-4) for y in ys], s=18, marker=marks[k % len(marks)],
                   label=f"target {t}: {len(tp)} runs, lower {lower}, same {same}, higher {len(tp) - lower - same}")
        ratio = [y / x for x, y in zip(xs, ys) if x > 0]
        ax2.hist(ratio, bins=30, histtype="step", lw=1.5, label=f"target {t}")
    lo = min(max(number(a["d_feature"]), 1e-4) for a, _ in pairs) / 1.5
    hi = max(max(number(a["d_feature"]), number(b["d_feature"])) for a, b in pairs) * 1.5
    ax.plot([lo, hi], [lo, hi], color="0.6", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("d_feature with the arc objective")
    ax.set_ylabel("d_feature with the feature objective")
    ax.set_title("Feature distortion: feature vs arc objective\n(below the diagonal: the feature objective helps)",
                 fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.2)
    ax2.axvline(1, color="k", lw=0.8)
    ax2.set_xlabel("d_feature(feature) / d_feature(arc)  (< 1: better)")
    ax2.set_ylabel("runs")
    ax2.legend(fontsize=8)
    ax2.set_title(f"{len(pairs)} paired runs, modes {', '.join(sorted({a['mode'] for a, _ in pairs}))}",
                  fontsize=10)
    save(fig, out, f"{stem}-objectives", written)
    return None


KINDS = {
    "coarsest": lambda rows, a, w: plot_coarsest(rows, a.index, a.out, a.name, w),
    "accuracy": lambda rows, a, w: plot_accuracy(rows, a.out, a.name, w),
    "distortion": lambda rows, a, w: plot_distortion(rows, a.out, a.name, w),
    "stages": lambda rows, a, w: plot_stages(rows, a.out, a.name, w),
    "quality": lambda rows, a, w: plot_quality(rows, a.out, a.name, w),
    "objectives": lambda rows, a, w: plot_objectives(rows, a.out, a.name, w),
}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kind", choices=list(KINDS) + ["all"])
    p.add_argument("csv", nargs="+", help="bench CSVs (read as one table)")
    p.add_argument("--index", help="index.tsv with the paper's counts (for coarsest)")
    p.add_argument("--out", default=".", help="output folder (default: .)")
    p.add_argument("--name", help="file stem (default: the first CSV's name)")
    a = p.parse_args(argv)
    if not a.name:
        a.name = os.path.splitext(os.path.basename(a.csv[0]))[0]
    try:
        rows = read_rows(a.csv)
    except (OSError, csv.Error) as e:
        print(f"plot_results: cannot read the CSVs: {e}", file=sys.stderr)
        return 2
    if not rows:
        print("plot_results: no rows", file=sys.stderr)
        return 1
    written = []
    kinds = list(KINDS) if a.kind == "all" else [a.kind]
    for kind in kinds:
        why = KINDS[kind](rows, a, written)
        if why:
            print(f"plot_results: {kind}: skipped ({why})", file=sys.stderr)
            if a.kind != "all":
                return 1
    for path in written:
        print(path)
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main())
