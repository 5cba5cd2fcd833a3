#!/usr/bin/env bash
# Scale benchmark (issues #9 speed acceptance, #12 item 4): every stage of flexhex on samples
# subdivided 8^K times (`flexhex subdivide`), timed as separate processes with /usr/bin/time -v
# (CPU = user + sys, wall, peak RSS) and with the stage times the commands report in --json.
#
#   scripts/scale_bench.sh [-b BIN] [-w WORKDIR] [-o OUT.tsv] [-l "0 1 2"] [-t "1e4 1e5"]
#                          [-q MAXTETS] [-n] SAMPLE.hexex...
#
#   -b  flexhex binary (default build/bin/flexhex)
#   -w  work directory for the subdivided and perturbed inputs (default /tmp/flexhex-scale;
#       never the repository: a 10^6-tet file is ~0.5 GB)
#   -o  output TSV (default WORKDIR/scale.tsv); rows are appended, one per process run
#   -l  subdivision levels per sample (default "0 1 2"; 3 gives ~10^6 tets from ~2k)
#   -t  quantize targets (default "1e4 1e5 1e6 1e7")
#   -q  run quantize only on inputs with at most this many tets (default: all)
#   -s  stages to run (default "info trace sanitize tmesh quantize")
#   -B  label of the binary in the `build` column (default: its path)
#
# Stages (each a fresh process on the same input):
#   info      `info F --json`: read + analysis (the JSON splits read / analysis)
#   trace     `tmesh F --retrace --json`: read, analysis, tracing from scratch (walls dropped),
#             T-mesh from the traced walls
#   sanitize  `sanitize P -o … --json` on P = scripts/perturb_hexex.py F (noise 1e-9, no walls)
#   tmesh     `tmesh F --validate --json`: read, analysis, T-mesh from the file's walls, validate
#   quantize  `quantize F --target T --json` per target (verification included)
# Columns: sample level tets stage target status cpu_s wall_s peak_kib read_s stage_s detail
# build load
# (stage_s: analysis for info, trace for trace, sanitize for sanitize, tmesh + validate for
# tmesh, solve + check for quantize; detail: a few JSON figures; build: -B; load: the 1-minute
# load average when the run ended — CPU times grow under contention on the shared machine).
# Summarize with scripts/scale_fit.py OUT.tsv (per-tet figures and log-log growth exponents).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
bin=build/bin/flexhex
work=/tmp/flexhex-scale
out=
levels="0 1 2"
targets="1e4 1e5 1e6 1e7"
quantizeMax=0
stages="info trace sanitize tmesh quantize"
label=
while getopts "b:w:o:l:t:q:s:B:" opt; do
  case $opt in
    b) bin=$OPTARG ;;
    w) work=$OPTARG ;;
    o) out=$OPTARG ;;
    l) levels=$OPTARG ;;
    t) targets=$OPTARG ;;
    q) quantizeMax=$OPTARG ;;
    s) stages=$OPTARG ;;
    B) label=$OPTARG ;;
    *) sed -n 2,31p "$0" >&2; exit 1 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "scale_bench.sh: no samples given" >&2; exit 1; }
[ -x "$bin" ] || { echo "scale_bench.sh: $bin is not executable" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "scale_bench.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
mkdir -p "$work"
out=${out:-$work/scale.tsv}
label=${label:-$bin}
[ -s "$out" ] || printf 'sample\tlevel\ttets\tstage\ttarget\tstatus\tcpu_s\twall_s\tpeak_kib\tread_s\tstage_s\tdetail\tbuild\tload\n' >"$out"

# json_field FILE EXPR: a Python expression over the JSON object j; empty if absent.
json_field() {
  python3 - "$1" "$2" <<'EOF'
import json, sys
try:
    j = json.load(open(sys.argv[1]))
    v = eval(sys.argv[2], {}, {"j": j})
    print("" if v is None else v)
except Exception:
    print("")
EOF
}

# run NAME LEVEL TETS STAGE TARGET READ_EXPR STAGE_EXPR DETAIL_EXPR -- COMMAND...
run() {
  local name=$1 level=$2 tets=$3 stage=$4 target=$5 readExpr=$6 stageExpr=$7 detailExpr=$8
  shift 9
  local timing=$work/.time json=$work/.json status=0
  nice /usr/bin/time -v -o "$timing" "$@" >"$json" 2>"$work/.stderr" || status=$?
  local user sys wall rss
  user=$(awk -F': ' '/User time/ {print $2}' "$timing")
  sys=$(awk -F': ' '/System time/ {print $2}' "$timing")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$timing" |
    awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }')
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$timing")
  local cpu
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$level" "$tets" \
    "$stage" "$target" "$status" "$cpu" "$wall" "$rss" "$(json_field "$json" "$readExpr")" \
    "$(json_field "$json" "$stageExpr")" "$(json_field "$json" "$detailExpr")" "$label" \
    "$(cut -d' ' -f1 /proc/loadavg)" >>"$out"
  echo "  $stage ${target:+target $target }: exit $status, ${cpu} s CPU, $((rss / 1024)) MiB" >&2
}

for sample in "$@"; do
  name=$(basename "$sample" .hexex)
  for level in $levels; do
    input=$work/$name.L$level.hexex
    if [ "$level" = 0 ]; then
      input=$sample
    elif [ ! -s "$input" ]; then
      nice "$bin" subdivide "$sample" -o "$input" --levels "$level" >/dev/null
    fi
    tets=$(awk 'NR == 1 { n = $1 } NR == n + 2 { print $1; exit }' "$input")
    echo "$name level $level: $tets tets" >&2
    for stage in $stages; do
      case $stage in
        info)
          run "$name" "$level" "$tets" info "" 'j["seconds"]["read"]' \
            'j["seconds"]["transitions"] + j["seconds"]["singularities"] + j["seconds"]["features"]' \
            '"curves=%d nodes=%d" % (j["singular_curves"], j["singular_nodes"])' -- \
            "$bin" info "$input" --json
          ;;
        trace)
          run "$name" "$level" "$tets" trace "" 'j["seconds"]["read"]' 'j["seconds"]["trace"]' \
            '"blocks=%d file_blocks=%s refined_tets=%d valid=%s" % (j["blocks"], j.get("file_blocks"), j["refined_tets"], j["valid"])' -- \
            "$bin" tmesh "$input" --retrace --json
          ;;
        sanitize)
          perturbed=$work/$name.L$level.perturbed.hexex
          [ -s "$perturbed" ] || nice python3 "$here/perturb_hexex.py" "$input" "$perturbed"
          run "$name" "$level" "$tets" sanitize "" 'j["seconds"]["read"]' 'j["seconds"]["sanitize"]' \
            '"residual %.3g -> %.3g" % (j["residual_before"], j["residual_after"])' -- \
            "$bin" sanitize "$perturbed" -o "$work/.sanitized.hexex" --json
          rm -f "$work/.sanitized.hexex"
          ;;
        tmesh)
          run "$name" "$level" "$tets" tmesh "" 'j["seconds"]["read"]' \
            'j["seconds"]["tmesh"] + j["seconds"]["validate"]' \
            '"analysis=%.3f tmesh=%.3f validate=%.3f blocks=%d valid=%s" % (j["seconds"]["analysis"], j["seconds"]["tmesh"], j["seconds"]["validate"], j["blocks"], j["valid"])' -- \
            "$bin" tmesh "$input" --validate --json
          ;;
        quantize)
          if [ "$quantizeMax" -gt 0 ] && [ "$tets" -gt "$quantizeMax" ]; then continue; fi
          for target in $targets; do
            run "$name" "$level" "$tets" quantize "$target" 'j["seconds_detail"]["prepare"]' \
              'j["seconds_detail"]["solve"] + j["seconds_detail"]["check"]' \
              '"hexes=%d solve=%.3f check=%.3f" % (j["hexes"], j["seconds_detail"]["solve"], j["seconds_detail"]["check"])' -- \
              "$bin" quantize "$input" --target "$target" --json
          done
          ;;
        *) echo "scale_bench.sh: unknown stage $stage" >&2; exit 1 ;;
      esac
    done
  done
done
echo "rows in $out" >&2
