#!/usr/bin/env bash
# CLI-level checks of bad options and limits: every case runs build/bin/flexhex and checks the
# exit code (README "Exit codes") and a fragment of the message. Usage: cli_exit_codes.sh FLEXHEX
set -u
FLEXHEX=$1
WORK=$(mktemp -d "${TMPDIR:-/tmp}/flexhex-cli.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
failures=0

# expect CODE FRAGMENT ARGS...: runs flexhex ARGS, wants exit CODE and FRAGMENT in stderr.
expect() {
  local code=$1 fragment=$2
  shift 2
  "$FLEXHEX" "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  if [[ $got -ne $code ]] || { [[ -n $fragment ]] && ! grep -qF -- "$fragment" "$WORK/err"; }; then
    echo "FAIL: flexhex $* -> exit $got (want $code), stderr:"
    sed 's/^/    /' "$WORK/err" | head -5
    failures=$((failures + 1))
  else
    echo "ok:   flexhex $* -> $got"
  fi
}

BOX="$WORK/box.hexex"
"$FLEXHEX" generate box --size 2 2 2 --walls -o "$BOX" >/dev/null || { echo "generate failed"; exit 1; }

# Targets: non-finite, overflowing, beyond --max-hexes or beyond the machine → exit 1.
expect 1 "not a finite number" quantize "$BOX" --target nan
expect 1 "not a finite number" quantize "$BOX" --target inf
expect 1 "exceeds the limit of 5e+07" quantize "$BOX" --target 1e20
expect 1 "exceeds the limit of 5e+07" quantize "$BOX" --target 1e300
expect 1 "not a finite number" quantize "$BOX" --target 1e400
expect 1 "of memory" hexmesh "$BOX" --target 1e9 -o "$WORK/m.vtk"
expect 1 "does not fit into memory" quantize "$BOX" --target 1e11 --max-hexes 1e12
expect 1 "out of range" quantize "$BOX" --target 10 --max-hexes 1e13
expect 1 "is out of range" quantize "$BOX" --target -3
# NaN, infinity and meaningless negatives for every floating option.
expect 1 "not a finite number" quantize "$BOX" --time-limit nan
expect 1 "out of range" quantize "$BOX" --time-limit -1
expect 1 "not a finite number" hexmesh "$BOX" --min-quality nan -o "$WORK/m.vtk"
expect 1 "out of range" hexmesh "$BOX" --min-quality 2 -o "$WORK/m.vtk"
expect 1 "out of range" hexmesh "$BOX" --max-sweeps -1 -o "$WORK/m.vtk"
expect 1 "binary only" hexmesh "$BOX" --ascii -o "$WORK/m.vtu"
expect 1 "use .vtk, .vtu, .mesh or .msh" hexmesh "$BOX" -o "$WORK/m.vtx"
expect 1 "not a finite number" info "$BOX" --tolerance nan
expect 1 "out of range" info "$BOX" --tolerance -1e-3
expect 1 "not a finite number" tmesh "$BOX" --scale nan
expect 1 "not a finite number" tmesh "$BOX" --scale inf
expect 1 "out of range" tmesh "$BOX" --scale 0
expect 1 "index-bounds" quantize "$BOX" --index-bounds nan 2
expect 1 "not a finite number" bench "$BOX" --targets nan -o "$WORK/b.csv"
expect 1 "not a finite number" bench "$BOX" --time-limit inf -o "$WORK/b.csv"
expect 1 "out of range" generate box --size 0 1 1 -o "$WORK/g.hexex"
expect 1 "not a number" generate box --scale nan -o "$WORK/g.hexex"
expect 1 "not a finite number" sanitize "$BOX" -o "$WORK/s.hexex" --max-residual nan
expect 1 "not a finite number" sanitize "$BOX" -o "$WORK/s.hexex" --max-deviation inf
expect 1 "not a finite number" sanitize "$BOX" -o "$WORK/s.hexex" --tolerance nan
expect 1 "not a finite number" trace "$BOX" -o "$WORK/t.hexex" --tolerance inf
expect 1 "not a finite number" tmesh "$BOX" --tolerance nan
expect 1 "not a finite number" quantize "$BOX" --tolerance nan
expect 1 "not a finite number" hexmesh "$BOX" --tolerance inf -o "$WORK/m.vtk"
expect 1 "not a finite number" bench "$BOX" --tolerance nan -o "$WORK/b.csv"
expect 1 "out of range" hexmesh "$BOX" --max-iterations -5 -o "$WORK/m.vtk"
expect 1 "not a finite number" hexmesh "$BOX" --max-hexes nan -o "$WORK/m.vtk"
expect 1 "not a finite number" generate prism --side nan -o "$WORK/g.hexex"
expect 1 "not a finite number" generate prism --height inf -o "$WORK/g.hexex"
# -o/--output is the one spelling of an output file; a required one is still required.
expect 1 "--output is required" bench "$BOX"
expect 1 "--output is required" sanitize "$BOX"
expect 1 "too large" generate box --scale 1e400 -o "$WORK/g.hexex"
# Range messages are compact (no DBL_MAX with 300 digits).
"$FLEXHEX" info "$BOX" --tolerance -1 2>"$WORK/err" >/dev/null
if [[ $(wc -c <"$WORK/err") -gt 200 ]]; then
  echo "FAIL: long range message: $(cat "$WORK/err")"
  failures=$((failures + 1))
fi
# Sane values still work.
expect 0 "" quantize "$BOX" --target 8 --time-limit 30
expect 0 "" tmesh "$BOX" --scale 2
expect 0 "" info "$BOX" --tolerance 0

# Messages on odd input.
expect 3 "NUL byte" info /dev/zero
# Coordinates beyond double-safe scales are refused at read time (exit 3).
awk 'NR==1{n=$1; print; next} NR<=n+1{printf "%.17g %.17g %.17g\n", $1*1e150, $2*1e150, $3*1e150; next} {print}' "$BOX" >"$WORK/big.hexex"
expect 3 "scale the mesh down" quantize "$WORK/big.hexex" --target 8

# A failed write keeps the previous file: the output folder is a file, so nothing can be
# created there; the existing output elsewhere is untouched by a run that fails.
echo previous >"$WORK/q.txt"
expect 1 "exceeds the limit" quantize "$BOX" --target 1e20 -o "$WORK/q.txt"
grep -qx previous "$WORK/q.txt" || { echo "FAIL: q.txt changed"; failures=$((failures + 1)); }
expect 2 "cannot create" generate box -o "$WORK/q.txt/sub.hexex"
expect 0 "" quantize "$BOX" --target 8 --output "$WORK/q.txt"
# subdivide: levels outside 1..8 or NaN are usage errors, a missing input an I/O error; the
# result has 8^K times the tets (the 2x2x2 box: 48 tets) and reads back.
expect 1 "out of range" subdivide "$BOX" -o "$WORK/sub.hexex" --levels 0
expect 1 "out of range" subdivide "$BOX" -o "$WORK/sub.hexex" --levels 9
expect 1 "not a finite number" subdivide "$BOX" -o "$WORK/sub.hexex" --levels nan
expect 2 "cannot open" subdivide "$WORK/missing.hexex" -o "$WORK/sub.hexex"
expect 0 "" subdivide "$BOX" -o "$WORK/sub.hexex" --levels 2
if "$FLEXHEX" info "$WORK/sub.hexex" --json --quiet | grep -q '"tets": 3072,'; then
  echo "ok:   subdivide --levels 2 -> 3072 tets"
else
  echo "FAIL: subdivide --levels 2 of a 48-tet box did not give 3072 readable tets"
  failures=$((failures + 1))
fi
# The deprecated spellings still work (hidden from --help).
expect 0 "" quantize "$BOX" --target 8 --out "$WORK/q_old.txt"
grep -q "^# arc q" "$WORK/q_old.txt" || { echo "FAIL: quantize --out wrote nothing"; failures=$((failures + 1)); }
expect 0 "" bench "$BOX" --targets 8 --csv "$WORK/b_old.csv"
grep -q "^row,grid_rows,file,mode" "$WORK/b_old.csv" || { echo "FAIL: bench --csv wrote nothing"; failures=$((failures + 1)); }
if "$FLEXHEX" quantize --help | grep -q -- "--out "; then
  echo "FAIL: the deprecated --out is shown in quantize --help"; failures=$((failures + 1))
fi
# Defaults are shown in --help (from the library structs).
"$FLEXHEX" hexmesh --help | grep -q -- "--min-quality.*=1e-06" ||
  { echo "FAIL: hexmesh --help shows no --min-quality default"; failures=$((failures + 1)); }
"$FLEXHEX" quantize --help | grep -q -- "--time-limit.*=600" ||
  { echo "FAIL: quantize --help shows no --time-limit default"; failures=$((failures + 1)); }
grep -q "^# arc q" "$WORK/q.txt" || { echo "FAIL: q.txt not replaced"; failures=$((failures + 1)); }
leftovers=$(find "$WORK" -name '.*.tmp-*' | wc -l)
[[ $leftovers -eq 0 ]] || { echo "FAIL: $leftovers temporary files left"; failures=$((failures + 1)); }

# Progress: stage lines and lazy iterations on stderr, only the results on stdout; --quiet
# silences stderr.
PRISM="$WORK/prism.hexex"
"$FLEXHEX" generate prism --valence 3 --walls -o "$PRISM" >/dev/null
"$FLEXHEX" hexmesh "$PRISM" --target 100 -o "$WORK/p.vtk" --json >"$WORK/out" 2>"$WORK/err"
if ! python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$WORK/out"; then
  echo "FAIL: hexmesh --json stdout is not one JSON object"; failures=$((failures + 1))
fi
for line in "read …" "tmesh done (" "quantize: lazy iteration 1:" "improve done (" "write done ("; do
  grep -qF -- "$line" "$WORK/err" ||
    { echo "FAIL: no progress line '$line' on stderr"; failures=$((failures + 1)); }
done
"$FLEXHEX" quantize "$PRISM" --coarsest --quiet >"$WORK/out" 2>"$WORK/err"
if [[ -s "$WORK/err" ]] || ! grep -q "^quantization" "$WORK/out"; then
  echo "FAIL: quantize --quiet: stderr $(head -c 200 "$WORK/err")"; failures=$((failures + 1))
else
  echo "ok:   quantize --quiet -> stderr empty, results on stdout"
fi
"$FLEXHEX" quantize "$PRISM" --coarsest >/dev/null 2>"$WORK/err"
grep -q "quantize: target 0.01, lazy iteration 1" "$WORK/err" ||
  { echo "FAIL: coarsest progress does not name the target"; failures=$((failures + 1)); }

# Index bounds the input breaks (issue #10): with 0 … 2 every valence-3 curve and convex edge
# is out of bounds by itself; such singularities may stay (paper §4.3.2), only not get worse.
# Both ran into exit 5 (the verifier refused every layout); now verified layouts, exit 0.
for args in "3 3|--coarsest --index-bounds 0 2" "6 6|--target 0.01 --mode padded --index-bounds -1 1"; do
  "$FLEXHEX" generate pair --pair ${args%%|*} -o "$WORK/pair.hexex" >/dev/null
  # shellcheck disable=SC2086
  expect 0 "" quantize "$WORK/pair.hexex" ${args#*|} --verify --quiet
done

# Out of memory is exit 8, not an internal error: a 64³ box needs GBs; give it 300 MB.
( ulimit -v 300000 && exec "$FLEXHEX" generate box --size 64 64 64 -o "$WORK/huge.hexex" ) \
  >"$WORK/out" 2>"$WORK/err"
got=$?
if [[ $got -ne 8 ]] || ! grep -q "out of memory" "$WORK/err"; then
  echo "FAIL: out of memory -> exit $got: $(head -c 300 "$WORK/err")"
  failures=$((failures + 1))
else
  echo "ok:   out of memory -> 8"
fi
[[ ! -e "$WORK/huge.hexex" ]] || { echo "FAIL: partial huge.hexex written"; failures=$((failures + 1)); }

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
