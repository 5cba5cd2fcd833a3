#!/usr/bin/env python3
"""Run hexex_reference.py on several .hexex files and print one summary line per file.

Usage:
    python3 summarize_reference.py [--tolerance EPS] FILE... > reference_results_summary.txt

For human reading only (not a golden file).  Standard library only.
"""

import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "hexex_reference.py")

# diagnostics that are informational (shown only when something else is unusual)
INFORMATIONAL = ("has_wall_section", "has_feature_section", "max_angle_rounding",
                 "wall_facets_on_boundary", "sharp_edges", "crease_edges",
                 "feature_face_count_edges", "feature_curve_transported",
                 "feature_curve_breaks_singular", "feature_curve_breaks_axis")


def fmt_counts(d):
    if not d:
        return "-"
    return ",".join("%s:%d" % (k, d[k]) for k in sorted(d, key=int))


def label(path):
    parent = os.path.basename(os.path.dirname(os.path.abspath(path)))
    return "%s/%s" % (parent, os.path.basename(path))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tolerance", default=None)
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    print("# hexex_reference.py results (one line per file; human reading only)")
    print("# sing_int / sing_bnd = singular edges by index (quarter turns), interior / boundary")
    print("# F v/e/f = feature vertices/edges/faces (complete sets); expl = explicit ones")
    for path in args.files:
        cmd = [sys.executable, CHECKER, path]
        if args.tolerance is not None:
            cmd += ["--tolerance", args.tolerance]
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True)
        if proc.returncode != 0:
            print("%-42s EXIT %d: %s" % (label(path), proc.returncode, proc.stderr.strip()))
            continue
        d = json.loads(proc.stdout)
        se = d["singular_edges"]
        line = ("%-42s V=%d T=%d faces=%d edges=%d bfaces=%d vol=%.6g walls=%d blocks=%d "
                "nonid_trans=%d sing_int=%s sing_bnd=%s holonomy=%d nodes=%d curves=%d "
                "F v/e/f=%d/%d/%d expl=%d/%d/%d fcurves=%d fsurfs=%d "
                "unaligned s/fe/ff=%d/%d/%d max_res=%g t=%.2fs" % (
                    label(path), d["vertices"], d["tets"], d["faces"], d["edges"],
                    d["boundary_faces"], d["param_volume"], d["wall_facets"],
                    d["blocks_from_walls"], d["nonidentity_transitions"],
                    fmt_counts(se["interior"]), fmt_counts(se["boundary"]),
                    d["nonidentity_holonomy_edges"], d["singular_nodes"],
                    d["singular_curves"], d["feature_vertices"], d["feature_edges"],
                    d["feature_faces"], d["explicit_feature_vertices"],
                    d["explicit_feature_edges"], d["explicit_feature_faces"],
                    d["feature_curves"], d["feature_surfaces"],
                    d["unaligned_singular_edges"], d["unaligned_feature_edges"],
                    d["unaligned_feature_faces"], d["max_residual"], d["seconds"]))
        diag = {k: v for k, v in d.get("diagnostics", {}).items()
                if k not in INFORMATIONAL and v}
        if diag:
            line += " diag=" + json.dumps(diag, sort_keys=True).replace(" ", "")
        print(line)
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
