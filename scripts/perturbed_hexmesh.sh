#!/usr/bin/env bash
# The issue-9 acceptance run for inexact input: every sample with its walls removed and relative
# noise 1e-9 on every parameter (scripts/perturb_hexex.py), then `hexmesh --target T` in each
# mode. Prints a TSV row per run: file, mode, exit code, hexes, sanitized, traced, min SJ,
# singular edges of the sanitized map vs the exact original (sanitize --json), seconds.
# Usage: scripts/perturbed_hexmesh.sh [TARGET] [DATA_DIR] > runs.tsv
set -uo pipefail
cd "$(dirname "$0")/.."
target=${1:-1000}
data=${2:-../shared/data}
bin=build/bin/flexhex
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
singular() { $bin info "$1" --json 2>/dev/null | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)["singular_edges"], sort_keys=True).replace(" ",""))' 2>/dev/null || echo -; }
printf 'file\tmode\texit\thexes\tsanitized\ttraced\tmin_sj\tsame_singular_edges\tseconds\n'
for f in $(tail -n +2 "$data/samples/index.tsv" | cut -f1); do
  python3 scripts/perturb_hexex.py "$data/samples/$f" "$tmp/p.hexex" --noise 1e-9 --seed 1
  same=-
  if $bin sanitize "$tmp/p.hexex" -o "$tmp/s.hexex" > /dev/null 2>&1; then
    [ "$(singular "$tmp/s.hexex")" = "$(singular "$data/samples/$f")" ] && same=true || same=false
  fi
  for mode in fixed flexible padded; do
    start=$(date +%s.%N)
    $bin hexmesh "$tmp/p.hexex" --target "$target" --mode "$mode" -o "$tmp/out.vtk" --json > "$tmp/j" 2> "$tmp/e"
    code=$?
    secs=$(python3 -c "import sys; print(round($(date +%s.%N) - $start, 2))")
    read -r hexes san tr sj < <(python3 -c 'import json,sys
try:
  j=json.load(open(sys.argv[1])); print(j.get("hexes","-"), j.get("sanitized","-"), j.get("traced","-"), round(j["quality"]["min_scaled_jacobian"],3))
except Exception: print("- - - -")' "$tmp/j")
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$f" "$mode" "$code" "$hexes" "$san" "$tr" "$sj" "$same" "$secs"
  done
done
