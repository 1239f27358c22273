#!/usr/bin/env bash
# Sets up a fresh machine (packages, configure, build) and runs the whole test suite.
#   scripts/test.sh                 everything
#   scripts/test.sh -R Pipeline     extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" --timeout 900 "$@"
