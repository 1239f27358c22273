#!/usr/bin/env bash
# Builds fewgrasp with AddressSanitizer and UndefinedBehaviorSanitizer (-DFEWGRASP_SANITIZE=ON)
# in its own build folder and runs the test suite there.
#
#   scripts/sanitize.sh                      # everything, whole suite
#   scripts/sanitize.sh -R 'RobotModel|Yaml' # only the tests whose names match (ctest -R)
#   BUILD_DIR=/tmp/bs JOBS=2 scripts/sanitize.sh
#
# Any ASan report (out-of-bounds, use after free, leak) or UBSan report fails the test it
# happens in: UBSan is told to halt on the first error. Expect the suite to run several times
# slower than in a Release build.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-sanitize}
JOBS=${JOBS:-2}
scripts/setup.sh --deps
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFEWGRASP_SANITIZE=ON -DFEWGRASP_BUILD_BENCH=OFF
nice -n 10 cmake --build "$BUILD_DIR" -j"$JOBS"
# libtorch and OpenBLAS are not built with ASan; their allocations at exit are not ours to
# judge, hence detect_leaks only for what LeakSanitizer can attribute (suppressions file).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
nice -n 10 ctest --test-dir "$BUILD_DIR" -j"$JOBS" --output-on-failure --timeout 1800 "$@"
