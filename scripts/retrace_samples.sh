#!/usr/bin/env bash
# Retraces every sample (flexhex trace), validates the T-mesh of the traced walls and prints
# a TSV row per sample: blocks from the file's own walls, blocks traced, refined tets, times.
# Usage: scripts/retrace_samples.sh [DATA_DIR] > trace.tsv
set -uo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
bin=build/bin/flexhex
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'file\ttets\tfile_blocks\ttraced_blocks\tratio\trefined_tets\ttoroidal_cuts\tvalid\ttrace_s\tinfo_s\n'
inputs=$(tail -n +2 "$data/samples/index.tsv" | cut -f1 | sed "s|^|$data/samples/|")
inputs="$inputs $data/plain/hand.hexex $data/plain/fancy_ring.hexex"
for f in $inputs; do
  name=${f#"$data/"}
  fileBlocks=$($bin tmesh "$f" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["blocks"])' 2>/dev/null || echo -)
  infoS=$($bin info "$f" --json 2>/dev/null | python3 -c 'import json,sys; s=json.load(sys.stdin)["seconds"]; print(round(sum(v for k,v in s.items() if k!="total"),3))' 2>/dev/null || echo -)
  if ! $bin trace "$f" -o "$tmp/t.hexex" --json > "$tmp/trace.json" 2> "$tmp/err"; then
    printf '%s\t-\t%s\t-\t-\t-\t-\ttrace failed: %s\t-\t%s\n' "$name" "$fileBlocks" "$(head -c 200 "$tmp/err" | tr '\t\n' '  ')" "$infoS"
    continue
  fi
  read -r tets refined cuts traceS < <(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["input_tets"], j["refined_tets"], j["toroidal_cuts"], round(j["seconds"]["trace"],3))' "$tmp/trace.json")
  if $bin tmesh "$tmp/t.hexex" --validate --json > "$tmp/tm.json" 2> "$tmp/err"; then valid=true; else valid="false: $(head -c 200 "$tmp/err" | tr '\t\n' '  ')"; fi
  traced=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["blocks"])' "$tmp/tm.json" 2>/dev/null || echo -)
  ratio=$(python3 -c 'import sys; a,b=sys.argv[1:]; print(round(int(b)/int(a),2) if a.isdigit() and b.isdigit() else "-")' "$fileBlocks" "$traced")
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$tets" "$fileBlocks" "$traced" "$ratio" "$refined" "$cuts" "$valid" "$traceS" "$infoS"
done
