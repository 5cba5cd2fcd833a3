#!/usr/bin/env bash
# Runs the test suite (unit tests, plus data tests when ../shared/data exists; tests labelled
# `slow` are left out — run them with: ctest --test-dir build -L slow). Extra arguments go to
# ctest, e.g. scripts/test.sh -L unit.
set -euo pipefail
cd "$(dirname "$0")/.."
exec ctest --test-dir build --output-on-failure -j "$(nproc)" -LE slow "$@"
