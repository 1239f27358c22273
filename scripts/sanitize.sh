#!/usr/bin/env bash
# Builds fewgrasp with run-time checks in its own build folder and runs the test suite there.
#
# Two kinds of checks:
#   default        AddressSanitizer and UndefinedBehaviorSanitizer (-DFEWGRASP_SANITIZE=ON),
#                  build folder build-sanitize
#   --assertions   libstdc++'s own checks (-D_GLIBCXX_ASSERTIONS): bounds of operator[] on
#                  vector/array/string/deque, front()/back() of empty containers, and the
#                  preconditions of many algorithms. These catch an index that is out of range
#                  but still inside the same allocation (e.g. element 2 of a std::array<T, 2>
#                  that sits inside a struct), which ASan cannot see. Built at -O1 without -g
#                  (fast to compile, suite still runs in minutes) and without NDEBUG, so the
#                  project's own assert()s are on too. Build folder build-assert.
#
#   scripts/sanitize.sh                      # ASan+UBSan, everything, whole suite
#   scripts/sanitize.sh -R 'RobotModel|Yaml' # only the tests whose names match (ctest -R)
#   scripts/sanitize.sh --assertions         # _GLIBCXX_ASSERTIONS, whole suite
#   BUILD_DIR=/tmp/bs JOBS=2 scripts/sanitize.sh
#
# Any ASan report (out-of-bounds, use after free, leak) or UBSan report fails the test it
# happens in: UBSan is told to halt on the first error. A failed libstdc++ assertion aborts the
# test process with the violated condition and the source line. Expect the suite to run several
# times slower than in a Release build.
set -euo pipefail
cd "$(dirname "$0")/.."
MODE=sanitize
if [[ ${1:-} == --assertions ]]; then
  MODE=assertions
  shift
fi
JOBS=${JOBS:-2}
scripts/setup.sh --deps
if [[ $MODE == assertions ]]; then
  BUILD_DIR=${BUILD_DIR:-build-assert}
  # Build type None: no per-configuration flags (so no NDEBUG); the flags are all ours.
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 -D_GLIBCXX_ASSERTIONS" -DFEWGRASP_BUILD_BENCH=OFF
else
  BUILD_DIR=${BUILD_DIR:-build-sanitize}
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFEWGRASP_SANITIZE=ON \
    -DFEWGRASP_BUILD_BENCH=OFF
fi
nice -n "${NICE:-10}" cmake --build "$BUILD_DIR" -j"$JOBS"
# libtorch and OpenBLAS are not built with ASan; their allocations at exit are not ours to
# judge, hence detect_leaks only for what LeakSanitizer can attribute (suppressions file).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
nice -n "${NICE:-10}" ctest --test-dir "$BUILD_DIR" -j"$JOBS" --output-on-failure --timeout 1800 "$@"
