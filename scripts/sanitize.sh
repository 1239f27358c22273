#!/usr/bin/env bash
# Builds fewgrasp with run-time checks in its own build folder and runs the test suite there.
#
# Two kinds of checks:
#   default        AddressSanitizer and UndefinedBehaviorSanitizer (-DFEWGRASP_SANITIZE=ON),
#                  build folder build-sanitize. With clang 14 (the default compiler here) the
#                  same build also carries libFuzzer's coverage instrumentation
#                  (-DFEWGRASP_FUZZ=ON), so scripts/fuzz.sh reuses it for the harnesses of
#                  tests/fuzz instead of compiling everything a second time; in the test
#                  programs the coverage hooks are the sanitizer runtime's empty defaults.
#                  Built at -O1 -gline-tables-only (reports have file:line, compiles fast),
#                  with NDEBUG as in Release; no benchmarks and no Python bindings (see below).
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
#   scripts/sanitize.sh --configure-only     # configure build-sanitize and stop (fuzz.sh uses it)
#   scripts/sanitize.sh --test-only -E Browser # run ctest on what build-sanitize holds (no setup, no build)
#   BUILD_DIR=/tmp/bs JOBS=2 NICE=10 scripts/sanitize.sh
#   CXX=g++ scripts/sanitize.sh              # ASan+UBSan with GCC (no fuzzer instrumentation)
#   TARGETS="test_core test_dataset" scripts/sanitize.sh -R 'Core|Dataset'   # build only these
#
# Any ASan report (out-of-bounds, use after free, leak) or UBSan report fails the test it
# happens in: UBSan is told to halt on the first error. A failed libstdc++ assertion aborts the
# test process with the violated condition and the source line. Expect the suite to run several
# times slower than in a Release build. The Python bindings are left out of the sanitizer build
# (-DFEWGRASP_BUILD_PYTHON=OFF): an ASan extension module only loads into a python3 started with
# the ASan runtime preloaded, which is not how pytest runs them; their C++ code is the library's,
# which the C++ tests cover.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'
  exit 0
fi
MODE=sanitize
CONFIGURE_ONLY=0
TEST_ONLY=0
while [[ ${1:-} == --assertions || ${1:-} == --configure-only || ${1:-} == --test-only ]]; do
  [[ $1 == --assertions ]] && MODE=assertions
  [[ $1 == --configure-only ]] && CONFIGURE_ONLY=1
  [[ $1 == --test-only ]] && TEST_ONLY=1
  shift
done
JOBS=${JOBS:-2}
NICE=${NICE:-10}
((TEST_ONLY)) || scripts/setup.sh --deps
if ((TEST_ONLY)); then
  if [[ $MODE == assertions ]]; then BUILD_DIR=${BUILD_DIR:-build-assert}; else BUILD_DIR=${BUILD_DIR:-build-sanitize}; fi
elif [[ $MODE == assertions ]]; then
  BUILD_DIR=${BUILD_DIR:-build-assert}
  # Build type None: no per-configuration flags (so no NDEBUG); the flags are all ours.
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 -D_GLIBCXX_ASSERTIONS" -DFEWGRASP_BUILD_BENCH=OFF
else
  BUILD_DIR=${BUILD_DIR:-build-sanitize}
  CXX=${CXX:-clang++-14}
  fuzz=OFF lines=-g1  # GCC's nearest to clang's line tables
  [[ $(basename "$CXX") == clang++* ]] && fuzz=ON lines=-gline-tables-only
  # Build type None: the flags are all ours (-DNDEBUG as Release has it).
  cmake -S . -B "$BUILD_DIR" -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 $lines -DNDEBUG" \
    -DFEWGRASP_SANITIZE=ON -DFEWGRASP_FUZZ=$fuzz -DFEWGRASP_BUILD_BENCH=OFF -DFEWGRASP_BUILD_PYTHON=OFF
fi
((CONFIGURE_ONLY)) && exit 0
# shellcheck disable=SC2086  # TARGETS is a list of target names
((TEST_ONLY)) || nice -n "$NICE" cmake --build "$BUILD_DIR" -j"$JOBS" ${TARGETS:+--target $TARGETS}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
# libtorch, OpenBLAS and libgomp are not built with ASan; the allocations they keep until exit
# are not ours to judge (scripts/sanitize.supp names them and nothing else).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
nice -n "$NICE" ctest --test-dir "$BUILD_DIR" -j"$JOBS" --output-on-failure --timeout 1800 "$@"
