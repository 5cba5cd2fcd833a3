#!/usr/bin/env bash
# Renders the plots embedded in docs/results/*.md from the CSVs in this folder into img/
# (PNG and SVG): docs/results/make_plots.sh [path/to/samples/index.tsv]
set -euo pipefail
cd "$(dirname "$0")"
INDEX=${1:-../../../shared/data/samples/index.tsv}
PLOT=../../scripts/plot_results.py
# Coarsest layouts through the whole job (geometry rules, global untangler, certificate).
python3 $PLOT coarsest coarsest-hexmesh-merged.csv --index "$INDEX" --out img --name coarsest
python3 $PLOT quality coarsest-hexmesh-merged.csv --out img --name coarsest
# The whole job at targets 1, 10³, 10⁵ in the three modes (hexmesh.md).
python3 $PLOT accuracy hexmesh.csv --out img --name hexmesh
python3 $PLOT distortion hexmesh.csv --out img --name hexmesh
python3 $PLOT quality hexmesh.csv --out img --name hexmesh
# Quantization only: fixed (exact solver) and flexible over targets 1 … 10⁶.
python3 $PLOT accuracy quantize-fixed-exact.csv quantize-flexible-targets.csv --out img --name quantize-targets
python3 $PLOT distortion quantize-fixed-exact.csv quantize-flexible-targets.csv --out img --name quantize-targets
# Arc against feature objective: at target 1 in three modes, and the λ change at 10⁴, 10⁵.
python3 $PLOT objectives quantize-coarsest.csv --out img --name quantize-coarsest
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
awk 'BEGIN { print "file,mode,objective,target,hexes,d_feature,d_arc,status" }
     { split($0, p, " [|] "); split(p[1], h, " "); split(p[2], a, " "); split(p[3], f, " ")
       print h[1] ",fixed,arc," h[2] "," a[2] "," a[3] "," a[4] ",ok"
       print h[1] ",fixed,feature," h[2] "," f[2] "," f[3] "," f[4] ",ok" }' feature-lambda.txt >"$tmp"
python3 $PLOT objectives "$tmp" --out img --name feature-lambda
# Time per stage: the whole job at 10³ with per-stage columns (bench --shard 0/2 + 1/2, merged).
python3 $PLOT stages hexmesh-stages-1000.csv --out img --name hexmesh-stages-1000
python3 $PLOT quality hexmesh-stages-1000.csv --out img --name hexmesh-stages-1000
