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
  liburdfdom-dev liburdfdom-headers-dev liburdfdom-tools
  libyaml-cpp-dev
  libtorch-dev libopenblas0-pthread libjemalloc-dev
  libgloo-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libspdlog-dev libfmt-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  libmujoco-dev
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
[[ ${1:-} == --deps ]] && exit 0

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE"
cmake --build "$BUILD_DIR" -j"$(nproc)"
