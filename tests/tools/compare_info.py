#!/usr/bin/env python3
"""Compare `flexhex info --json FILE` with the independent reference checker on one file.

Usage: compare_info.py FLEXHEX_BINARY FILE
Exit 0 if every shared figure agrees, 1 otherwise (the differences are printed).
"""
import json
import os
import subprocess
import sys
from fractions import Fraction

KEYS = [
    "vertices", "tets", "faces", "edges", "boundary_faces", "wall_facets", "blocks_from_walls",
    "nonidentity_transitions", "singular_curves", "singular_nodes",
    "feature_vertices", "feature_edges", "feature_faces",
    "explicit_feature_vertices", "explicit_feature_edges", "explicit_feature_faces",
    "feature_curves", "feature_surfaces",
    "unaligned_singular_edges", "unaligned_feature_edges", "unaligned_feature_faces",
]


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def index_counts(d):
    # Keys like "-1", "+1", "1": compare as integers.
    return {int(k): v for k, v in d.items()}


def main():
    binary, path = sys.argv[1], sys.argv[2]
    ours = run_json([binary, "info", "--json", path])
    ref = run_json([sys.executable, os.path.join(os.path.dirname(__file__), "hexex_reference.py"), path])
    diffs = []
    for key in KEYS:
        if ours.get(key) != ref.get(key):
            diffs.append(f"{key}: flexhex {ours.get(key)!r} vs reference {ref.get(key)!r}")
    for kind in ("interior", "boundary"):
        a = index_counts(ours["singular_edges"][kind])
        b = index_counts(ref["singular_edges"][kind])
        if a != b:
            diffs.append(f"singular_edges.{kind}: flexhex {a} vs reference {b}")
    if Fraction(ours["param_volume_exact"]) != Fraction(ref["param_volume_exact"]):
        diffs.append("param_volume_exact differs")
    if diffs:
        print(f"{path}: {len(diffs)} difference(s)")
        for d in diffs:
            print("  " + d)
        return 1
    print(f"{path}: {len(KEYS) + 3} figures agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
