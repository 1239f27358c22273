#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz and runs each on its seed corpus.
#
# The harnesses link -fsanitize=fuzzer against the library of scripts/sanitize.sh's build
# (build-sanitize/: clang 14, ASan + UBSan + libFuzzer coverage on every target), so the
# fuzzers and the sanitized test suite share one build: whichever runs first compiles it.
#
#   scripts/fuzz.sh                        # every harness, 1,000,000 executions each
#   RUNS=100000 scripts/fuzz.sh fuzz_urdf  # one harness, fewer executions
#   PARALLEL=2 scripts/fuzz.sh             # two harnesses at a time (an idle machine)
#   MAX_TIME=600 scripts/fuzz.sh           # also stop each harness after 600 s (libFuzzer -max_total_time)
#   BUILD_DIR=/tmp/bs JOBS=2 NICE=15 scripts/fuzz.sh
#   scripts/fuzz.sh --list                 # the harnesses and their limits
#   scripts/fuzz.sh --no-build fuzz_png    # run what build-sanitize/fuzz/ already holds
#
# Each harness runs with -rss_limit_mb=2048, -timeout=10 (an input that allocates or hangs is a
# finding too) and a -max_len fitted to what it reads (MAX_LEN overrides it for every harness).
# Corpora grow in BUILD_DIR/corpus/<harness>/ (the seeds in tests/fuzz/corpus/ are never
# written to), so a second run goes on from where the first stopped; a finding leaves
# crash-*/leak-*/timeout-*/oom-* files in BUILD_DIR/findings/<harness>/ and makes the script
# exit non-zero, as does a harness stopped by MAX_TIME before RUNS. Each run's full libFuzzer
# output is BUILD_DIR/findings/<harness>.<UTC time>.log (the latest also as <harness>.log); its
# last lines (stat::number_of_executed_units) are the execution count docs/RESULTS.md reports,
# summed over the runs of a harness. A finding is fixed at its root, with a
# regression test in the reader's own test file and the reproducer copied to the seed corpus.
#
# The builds run at `nice -n 10` (NICE_BUILD), the fuzzers at `nice -n 15` (NICE): they fill idle
# CPU and give way to other work. clang-14 and its fuzzer runtime (libclang-rt-14-dev) come
# with scripts/setup.sh's packages (sanitize.sh installs what is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
# harness  max_len: the seeds' size with room to grow (the UR5 URDF is 10 kB, the others < 3 kB).
declare -A MAX_LENS=(
  [fuzz_pipeline_yaml]=8192 [fuzz_dataset_label]=4096 [fuzz_dataset_task]=4096
  [fuzz_good_grasps_csv]=4096 [fuzz_urdf]=16384 [fuzz_robot_yaml]=8192 [fuzz_png]=4096
  [fuzz_checkpoint]=8192
)
ALL=(fuzz_pipeline_yaml fuzz_dataset_label fuzz_dataset_task fuzz_good_grasps_csv fuzz_urdf fuzz_robot_yaml
     fuzz_png fuzz_checkpoint)
case ${1:-} in
  -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
  --list) for h in "${ALL[@]}"; do echo "$h -max_len=${MAX_LENS[$h]} seeds tests/fuzz/corpus/${h#fuzz_}"; done; exit 0 ;;
esac
BUILD=1
if [[ ${1:-} == --no-build ]]; then BUILD=0; shift; fi
BUILD_DIR=${BUILD_DIR:-build-sanitize}
RUNS=${RUNS:-1000000}
JOBS=${JOBS:-2}
PARALLEL=${PARALLEL:-1}
HARNESSES=("$@")
((${#HARNESSES[@]} == 0)) && HARNESSES=("${ALL[@]}")
for h in "${HARNESSES[@]}"; do
  [[ -n ${MAX_LENS[$h]:-} ]] || { echo "fuzz.sh: no harness '$h' (scripts/fuzz.sh --list)" >&2; exit 2; }
done

if ((BUILD)); then
  BUILD_DIR=$BUILD_DIR CXX=clang++-14 scripts/sanitize.sh --configure-only
  nice -n "${NICE_BUILD:-10}" cmake --build "$BUILD_DIR" -j"$JOBS" --target "${HARNESSES[@]}"
fi

# Leaks are findings, except what uninstrumented libtorch/OpenBLAS keep (scripts/sanitize.supp);
# UBSan reports stop the run like ASan's.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

run_one() {
  local h=$1 corpus="$BUILD_DIR/corpus/$1" findings="$BUILD_DIR/findings/$1"
  mkdir -p "$corpus" "$findings"
  local seeds="tests/fuzz/corpus/${h#fuzz_}"
  local log
  log="$BUILD_DIR/findings/$h.$(date -u +%Y%m%dT%H%M%S).log"
  echo "== $h: $RUNS executions${MAX_TIME:+ or $MAX_TIME s} (seeds: $seeds, -max_len=${MAX_LEN:-${MAX_LENS[$h]}})"
  nice -n "${NICE:-15}" "$BUILD_DIR/fuzz/$h" "$corpus" "$seeds" -runs="$RUNS" ${MAX_TIME:+-max_total_time=$MAX_TIME} \
    -max_len="${MAX_LEN:-${MAX_LENS[$h]}}" -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$findings/" \
    -print_final_stats=1 > "$log" 2>&1 || true
  cp "$log" "$BUILD_DIR/findings/$h.log"
  grep -E '^(#[0-9]+ *DONE|==[0-9]+==ERROR|SUMMARY|stat::number_of_executed_units)' "$log" | sed "s/^/$h: /" || true
}

status=0
running=0
for h in "${HARNESSES[@]}"; do
  run_one "$h" &
  running=$((running + 1))
  if ((running >= PARALLEL)); then wait -n || true; running=$((running - 1)); fi
done
wait || true
for h in "${HARNESSES[@]}"; do
  if ls "$BUILD_DIR/findings/$h"/crash-* "$BUILD_DIR/findings/$h"/leak-* "$BUILD_DIR/findings/$h"/timeout-* \
        "$BUILD_DIR/findings/$h"/oom-* > /dev/null 2>&1; then
    echo "!! $h: findings in $BUILD_DIR/findings/$h"; status=1
  elif (($(sed -n 's/^stat::number_of_executed_units: *//p' "$BUILD_DIR/findings/$h.log" | tail -n 1 | grep . || echo 0) < RUNS)); then
    echo "!! $h: stopped before $RUNS executions (see $BUILD_DIR/findings/$h.log)"; status=1
  fi
done
exit $status
