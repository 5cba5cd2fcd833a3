#!/usr/bin/env python3
"""The block-structured sweep of docs/results/block-structured.md.

Usage: block_structured_sweep.py FLEXHEX SAMPLES_DIR OUT.tsv [--layout-target 1]
       [--target 10000] [--mode flexible] [--layout-retries K] [--layout-rules refinable|chord]

Runs `flexhex hexmesh SAMPLE --block-structured L --target N --mode M --json` on every sample
of SAMPLES_DIR/index.tsv (one at a time, 600 s each) and writes one TSV row per sample, then
prints the summary (valid count, min/mean scaled Jacobian over the valid ones).
"""
import argparse
import json
import os
import resource
import subprocess
import tempfile
import time

COLUMNS = ["file", "exit", "layout_blocks", "layout_valid", "layout_min_sj", "sheets",
           "max_sheet_count", "hexes", "verified", "valid", "below_min_quality", "placed_min_sj",
           "min_sj", "mean_sj", "seconds", "message", "layout_target", "fallback", "attempts", "cpu_seconds",
           "layout_mode", "at_requested_target"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("flexhex")
    ap.add_argument("samples")
    ap.add_argument("out")
    ap.add_argument("--layout-target", default="1")
    ap.add_argument("--target", default="10000")
    ap.add_argument("--mode", default="flexible")
    ap.add_argument("--layout-retries", default=None, help="default: the CLI's")
    ap.add_argument("--layout-rules", default=None, help="default: the CLI's")
    ap.add_argument("--min-quality", default=None,
                    help="default: the CLI's (1e-6); a floor above it makes the rungs go on "
                         "past a valid but poorer mesh")
    a = ap.parse_args()
    files = [l.split("\t")[0] for l in open(os.path.join(a.samples, "index.tsv")).read().splitlines()[1:] if l]
    extra = []
    if a.layout_retries is not None:
        extra += ["--layout-retries", a.layout_retries]
    if a.layout_rules is not None:
        extra += ["--layout-rules", a.layout_rules]
    if a.min_quality is not None:
        extra += ["--min-quality", a.min_quality]
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for f in files:
            start = time.time()
            used = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu0 = used.ru_utime + used.ru_stime
            try:
                r = subprocess.run([a.flexhex, "hexmesh", os.path.join(a.samples, f),
                                    "--block-structured", a.layout_target, "--target", a.target,
                                    "--mode", a.mode, "-o", os.path.join(work, "m.vtk"),
                                    "--layout-output", os.path.join(work, "l.vtk"), "--json", "--quiet"] + extra,
                                   capture_output=True, text=True, timeout=600)
                code, out, err = r.returncode, r.stdout, r.stderr
            except subprocess.TimeoutExpired:
                code, out, err = "timeout", "", "timeout after 600 s"
            try:
                j = json.loads(out)
            except ValueError:
                j = {}
            q, lq, pq = j.get("quality", {}), j.get("layout_quality", {}), j.get("placed", {})
            lines = err.strip().splitlines()
            # Every attempt, the kept one last: "target:blocks:valid", prefixed "kind/mode/" for a
            # same-target rung or the ladder (kind cut: with its cut rows, "cut3").
            def attempt(a):
                s = f"{a['layout_target']}:{a['layout_blocks']}:{a['valid']}"
                if a.get("kind", "requested") == "requested":
                    return s
                kind = {"cut": f"cut{a.get('cut_rows', '')}", "stricter_mode": "mode",
                        "finer_target": "target"}.get(a["kind"], a["kind"])
                return f"{kind}/{a.get('mode')}/{s}"
            attempts = " ".join(attempt(a) for a in j.get("layout_attempts", []))
            rows.append([f, code, j.get("layout_blocks"), j.get("layout_valid"),
                         lq.get("min_scaled_jacobian"), j.get("sheets"), j.get("max_sheet_count"),
                         j.get("hexes"), j.get("verified"), j.get("valid"),
                         j.get("below_min_quality"), pq.get("min_scaled_jacobian"),
                         q.get("min_scaled_jacobian"), q.get("mean_scaled_jacobian"),
                         round(time.time() - start, 2), lines[-1] if lines else "",
                         j.get("layout_target"), j.get("layout_fallback"), attempts])
            used = resource.getrusage(resource.RUSAGE_CHILDREN)
            rows[-1].append(round(used.ru_utime + used.ru_stime - cpu0, 2))
            rows[-1] += [j.get("layout_mode"), j.get("layout_at_requested_target")]
            print("\t".join(str(x) for x in rows[-1]), flush=True)
    with open(a.out, "w") as o:
        o.write("\t".join(COLUMNS) + "\n")
        for row in rows:
            o.write("\t".join("" if x is None else (f"{x:.4g}" if isinstance(x, float) else str(x))
                              for x in row) + "\n")
    valid = [r for r in rows if r[9]]
    print(f"valid {len(valid)} / {len(rows)}, at the layout target asked for (first attempt or a "
          f"same-target rung) {sum(1 for r in valid if r[21])}, first attempt "
          f"{sum(1 for r in valid if not r[17])}")
    if valid:
        print(f"min SJ over valid: min {min(r[12] for r in valid):.3f}, "
              f"median {sorted(r[12] for r in valid)[len(valid) // 2]:.3f}; "
              f"mean SJ: mean {sum(r[13] for r in valid) / len(valid):.3f}")


if __name__ == "__main__":
    main()
