#!/usr/bin/env bash
# Builds the .hexex reader fuzz target (libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer,
# clang++) into build-fuzz and runs it on a copy of tests/fuzz/corpus.
#
#   scripts/fuzz.sh [SECONDS]     run for SECONDS (default 60)
#
# Exits non-zero if the fuzzer finds a crash, a sanitizer report, a timeout, an out-of-memory
# or a broken reader promise (see tests/fuzz/fuzz_hexex_reader.cpp); the input is then saved
# as build-fuzz/artifacts/crash-* (or timeout-*, oom-*). Reproduce with
#   build-fuzz/bin/fuzz_hexex_reader build-fuzz/artifacts/crash-...
# Inputs that reach new code are kept in build-fuzz/corpus across runs; copy the interesting
# small ones into tests/fuzz/corpus by hand.
set -euo pipefail

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [[ "$seconds" -eq 0 ]]; then
  echo "usage: $0 [SECONDS]  (a positive whole number, default 60)" >&2
  exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"

generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
# RelWithDebInfo without -DNDEBUG: optimised enough to fuzz fast, with assertions still on.
cmake -S "$root" -B "$build" "${generator[@]}" \
  -DFLEXHEX_BUILD_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
  -DFLEXHEX_BUILD_TESTS=OFF -DFLEXHEX_BUILD_CLI=OFF -DFLEXHEX_BUILD_BENCH=OFF -DFLEXHEX_BUILD_PYTHON=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g"
cmake --build "$build" --target fuzz_hexex_reader

corpus="$build/corpus"
artifacts="$build/artifacts"
mkdir -p "$corpus" "$artifacts"
cp "$root"/tests/fuzz/corpus/* "$corpus"/

# Tokens of the format, so that mutations produce plausible numbers, counts and separators.
dict="$build/hexex.dict"
cat >"$dict" <<'EOF'
"\x0a"
"\x0d\x0a"
" "
"\x09"
"/"
"-"
"+"
"."
"e"
"E"
"e-"
"0"
"1"
"-0"
"1/2"
"-1/3"
"0.5"
"1e-3"
"1e4096"
"1e-4097"
"0 0 0\x0a"
"0 0 0 1 0 0 0 1 0 0 0 1"
"0 1 2 3 "
"4294967295"
"18446744073709551615"
"18446744073709551616"
"268435457"
"\x00"
EOF

"$build/bin/fuzz_hexex_reader" \
  -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -dict="$dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
  "$corpus"
