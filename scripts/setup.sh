#!/usr/bin/env bash
# Installs every dependency (Debian packages) and builds FlexHex (Release) into build/.
# Extra CMake arguments can be passed in FLEXHEX_CMAKE_ARGS (CI sets -DFLEXHEX_WERROR=ON).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git python3 python3-meshio python3-matplotlib
  parallel
  libgmp-dev libeigen3-dev coinor-libclp-dev coinor-libcbc-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format libclang-rt-14-dev ccache
  pybind11-dev python3-dev python3-numpy python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# shellcheck disable=SC2086
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release ${FLEXHEX_CMAKE_ARGS:-}
cmake --build build -j "$(nproc)"
echo "setup: built build/bin/flexhex"
