#!/usr/bin/env bash
# `flexhex bench --shard I/N` + `--merge` (issue #14 item 7): a grid on generated inputs (no
# shared data) is run once whole and once as 3 shards through GNU parallel; the merged CSV must
# equal the whole one except for the timing columns (seconds, peak_memory_mb, *_seconds). Also:
# --merge refuses a missing shard, a shard given twice, a mismatched header and shards of
# different grids; a Slurm array
# numbered from 1 (--shard slurm) covers the grid. Usage: bench_shards.sh FLEXHEX
set -u
FLEXHEX=$1
WORK=$(mktemp -d "${TMPDIR:-/tmp}/flexhex-shards.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok:   $*"; }

command -v parallel >/dev/null || { echo "FAIL: GNU parallel is not installed (scripts/setup.sh installs it)"; exit 1; }
# The bench's output option (--csv; -o/--output once the options are renamed).
OUT=--csv
"$FLEXHEX" bench --help | grep -qF -- "--csv" || OUT=--output

# Run as if outside a Slurm job, whatever the environment.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_STEP
cd "$WORK" || exit 1
for k in 3 5; do
  "$FLEXHEX" generate prism --valence "$k" --walls --features -o "prism$k.hexex" >/dev/null || exit 1
done
"$FLEXHEX" generate box --size 2 2 2 --walls --features -o box.hexex >/dev/null || exit 1
printf 'file\ttets\nprism3.hexex\t0\nbox.hexex\t0\nprism5.hexex\t0\n' >index.tsv

# Columns that legitimately differ between two runs of the same grid. (awk splits at every
# comma: fine here, where no field is quoted — the inputs' names have no commas and no run fails.)
strip_timing() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = $i != "seconds" && $i != "peak_memory_mb" && $i !~ /_seconds$/ }
           { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line $i ","; print line }' "$1"
}

# check NAME BENCH_ARGS...: whole grid vs 3 shards through parallel, merged.
check() {
  local name=$1
  shift
  "$FLEXHEX" bench index.tsv "$@" "$OUT" "$name-whole.csv" >/dev/null 2>"$name-whole.err" ||
    { fail "$name: whole run"; cat "$name-whole.err"; return; }
  parallel --will-cite --halt now,fail=1 "$FLEXHEX" bench index.tsv "$@" --shard {}/3 "$OUT" "$name-part{}.csv" \
    ::: 0 1 2 >/dev/null 2>"$name-parts.err" || { fail "$name: shards"; cat "$name-parts.err"; return; }
  "$FLEXHEX" bench --merge "$name-part2.csv" "$name-part0.csv" "$name-part1.csv" "$OUT" "$name-merged.csv" \
    >/dev/null || { fail "$name: merge"; return; }
  local rows
  rows=$(($(wc -l <"$name-whole.csv") - 1))
  strip_timing "$name-whole.csv" >"$name-whole.txt"
  strip_timing "$name-merged.csv" >"$name-merged.txt"
  if [[ $rows -gt 0 ]] && diff "$name-whole.txt" "$name-merged.txt" >"$name.diff"; then
    ok "$name: $rows rows, 3 shards merged = whole (timing columns aside)"
  else
    fail "$name: merged differs from whole ($rows rows)"
    head -20 "$name.diff"
  fi
  # Each shard ran only its own rows (r mod 3 = I), not the whole grid.
  for i in 0 1 2; do
    awk -F, -v i="$i" 'NR > 1 { ++n; if ($1 % 3 != i) bad = 1 } END { exit (n == 0 || bad) }' \
      "$name-part$i.csv" || fail "$name: shard $i ran rows outside its slice (or none)"
  done
}

# 3 inputs × 2 modes × 2 targets = 12 quantize rows; 3 × 1 × 1 = 3 hexmesh rows.
check quantize --modes fixed flexible --targets 1 100
check hexmesh --hexmesh --modes flexible --targets 50

# hexmesh rows carry the two-sided surface distance (fraction of the bbox diagonal, from the
# run's JSON); quantize rows leave it empty. The generated shapes are flat-faced, so every
# boundary vertex on the input surface keeps the distance tiny, but it must be a number.
surface_column() {
  awk -F, -v want="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "surface_hausdorff") c = i; next }
       { v = $c; if (want == "number" ? (v == "" || v + 0 != v || v < 0 || v > 0.05) : v != "") bad = 1; ++n }
       END { exit (c == 0 || n == 0 || bad) }' "$1"
}
surface_column hexmesh-whole.csv number && ok "hexmesh rows: surface_hausdorff is a distance" ||
  fail "hexmesh rows: surface_hausdorff missing or out of range"
surface_column quantize-whole.csv empty && ok "quantize rows: surface_hausdorff empty" ||
  fail "quantize rows: surface_hausdorff not empty"

# expect CODE FRAGMENT ARGS...: flexhex ARGS exits CODE with FRAGMENT on stderr.
expect() {
  local code=$1 fragment=$2
  shift 2
  "$FLEXHEX" "$@" >out.txt 2>err.txt
  local got=$?
  if [[ $got -ne $code ]] || ! grep -qF -- "$fragment" err.txt; then
    fail "flexhex $* -> exit $got (want $code): $(head -3 err.txt)"
  else
    ok "flexhex $* -> $got"
  fi
}
expect 3 "rows are missing" bench --merge quantize-part0.csv quantize-part2.csv "$OUT" m.csv
expect 3 "a shard given twice" bench --merge quantize-part0.csv quantize-part1.csv quantize-part1.csv \
  quantize-part2.csv "$OUT" m.csv
sed '1s/,hexes,/,hex_count,/' quantize-part1.csv >renamed.csv
expect 3 "the header differs" bench --merge quantize-part0.csv renamed.csv quantize-part2.csv "$OUT" m.csv
expect 3 "different runs" bench --merge quantize-part0.csv hexmesh-part1.csv "$OUT" m.csv
[[ -e m.csv ]] && fail "a refused merge wrote m.csv"
# Quoted fields (a path with a comma, a message with a comma, quotes and a line break) survive
# the merge verbatim and do not shift the row columns.
printf 'row,grid_rows,file,message\n1,3,"b,c.hexex",\n' >q1.csv
printf 'row,grid_rows,file,message\n2,3,c.hexex,"exit 3: x, ""y""\nz"\n0,3,a.hexex,\n' >q0.csv
printf 'row,grid_rows,file,message\n0,3,a.hexex,\n1,3,"b,c.hexex",\n2,3,c.hexex,"exit 3: x, ""y""\nz"\n' >q-want.csv
if "$FLEXHEX" bench --merge q0.csv q1.csv "$OUT" q.csv >/dev/null && cmp -s q.csv q-want.csv; then
  ok "quoted fields merged verbatim"
else
  fail "quoted fields: merged $(cat q.csv 2>/dev/null)"
fi
expect 1 "0-based" bench index.tsv --shard 3/3 "$OUT" x.csv
expect 1 "expected I/N" bench index.tsv --shard 2 "$OUT" x.csv

# A Slurm array numbered from 1 (--array=1-3): --shard slurm maps task id 2 to shard 1, the
# same rows as --shard 1/3.
SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 \
  "$FLEXHEX" bench index.tsv --modes fixed flexible --targets 1 100 --shard slurm "$OUT" slurm.csv \
  >/dev/null 2>&1 || fail "--shard slurm"
if [[ -s slurm.csv ]] && diff <(strip_timing slurm.csv) <(strip_timing quantize-part1.csv) >/dev/null; then
  ok "--shard slurm with task 2 of 1..3 runs shard 1/3"
else
  fail "--shard slurm with task 2 of 1..3 differs from shard 1/3"
fi
expect 1 "SLURM_ARRAY_TASK_ID is not set" bench index.tsv --shard slurm "$OUT" x.csv

echo "$failures failed"
[[ $failures -eq 0 ]]
