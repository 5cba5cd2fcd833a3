#!/usr/bin/env bash
# Tracing cost of perturbed input (issue #9, docs/results/trace.md "Cost"): every sample with its
# walls removed and relative noise 1e-9 on every parameter (scripts/perturb_hexex.py --seed 1),
# sanitized and traced by `tmesh --validate`, beside the exact original retraced
# (`tmesh --retrace --validate`). Prints a TSV row per sample: input tets, refined tets and trace
# seconds of both, sanitize seconds, validity and block counts of both.
# Usage: scripts/perturbed_trace.sh [DATA_DIR] [BIN] > runs.tsv   (EXACT=0 skips the originals)
set -uo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
bin=${2:-build/bin/flexhex}
exact=${EXACT:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fields() {
  python3 -c 'import json,sys
try:
  j=json.load(open(sys.argv[1]))
  r=lambda x: "-" if x is None else (round(x,3) if isinstance(x,float) else x)
  print(r(j.get("input_tets")), r(j.get("refined_tets")), r(j.get("trace_seconds")), r(j.get("sanitize_seconds")), r(j.get("valid")), r(j.get("blocks")))
except Exception: print("- - - - - -")' "$1"
}
printf 'file\tinput_tets\texact_refined\texact_trace_s\tperturbed_refined\tperturbed_trace_s\tsanitize_s\texact_valid\tperturbed_valid\texact_blocks\tperturbed_blocks\texit\n'
for f in $(tail -n +2 "$data/samples/index.tsv" | cut -f1); do
  python3 scripts/perturb_hexex.py "$data/samples/$f" "$tmp/p.hexex" --noise 1e-9 --seed 1
  er=- et=- ev=- eb=-
  if [ "$exact" = 1 ]; then
    $bin tmesh "$data/samples/$f" --retrace --validate --json -q > "$tmp/e.json" 2> /dev/null
    read -r _ er et _ ev eb < <(fields "$tmp/e.json")
  fi
  $bin tmesh "$tmp/p.hexex" --validate --json -q > "$tmp/p.json" 2> "$tmp/err"
  code=$?
  read -r n pr pt ps pv pb < <(fields "$tmp/p.json")
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$f" "$n" "$er" "$et" "$pr" "$pt" "$ps" "$ev" "$pv" "$eb" "$pb" "$code"
done
