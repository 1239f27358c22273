#!/usr/bin/env bash
# Installs fewgrasp's Debian dependencies (idempotent: skips what is present) and
# configures and builds the project in ./build (Release).
#   scripts/setup.sh            install packages, configure, build
#   scripts/setup.sh --deps     install packages only
#   BUILD_DIR=... BUILD_TYPE=... scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-features2d-dev
  libfcl-dev libccd-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  liburdfdom-dev liburdfdom-headers-dev liburdfdom-tools libtinyxml-dev
  libyaml-cpp-dev
  libtorch-dev libopenblas0-pthread libjemalloc-dev
  libgloo-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libspdlog-dev libfmt-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  libmujoco-dev
  libcpp-httplib-dev nlohmann-json3-dev
  clang-14 libclang-rt-14-dev   # scripts/sanitize.sh and scripts/fuzz.sh: ASan/UBSan + libFuzzer build
  chromium nodejs
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} packages already installed"
fi
# The browser tests of `fewgrasp serve` (tests/serve/browser) drive chromium with puppeteer-core
# from the npm registry. Debian's nodejs comes without npm (a separate package); a nodejs that
# carries its own npm (NodeSource's) must not get Debian's.
if ! command -v npm >/dev/null; then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends npm
fi
if [[ ! -d tests/serve/browser/node_modules/puppeteer-core ]]; then
  (cd tests/serve/browser && npm ci --no-audit --no-fund --ignore-scripts) ||
    echo "setup: npm ci failed in tests/serve/browser: the browser tests will be skipped"
fi
[[ ${1:-} == --deps ]] && exit 0

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE"
cmake --build "$BUILD_DIR" -j"$(nproc)"
