#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang 14 (ASan + UBSan + coverage) in
# build-fuzz/ and runs each on its seed corpus.
#
#   scripts/fuzz.sh                       # every harness, 1,000,000 executions each
#   RUNS=100000 scripts/fuzz.sh fuzz_urdf # one harness, fewer executions
#   JOBS=2 BUILD_DIR=/tmp/bf scripts/fuzz.sh
#
# Installs clang-14 and its fuzzer runtime (libclang-rt-14-dev) from Debian if missing; the
# normal build needs neither. Corpora grow in build-fuzz/corpus/<harness>/ (the seeds in
# tests/fuzz/corpus/ are never written to); a finding leaves crash-*/leak-*/timeout-* files
# in build-fuzz/findings/<harness>/ and makes the script exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-fuzz}
RUNS=${RUNS:-1000000}
JOBS=${JOBS:-2}
HARNESSES=("$@")
if ((${#HARNESSES[@]} == 0)); then
  HARNESSES=(fuzz_pipeline_yaml fuzz_dataset_label fuzz_dataset_task fuzz_good_grasps_csv fuzz_urdf fuzz_robot_yaml
             fuzz_png fuzz_checkpoint)
fi

missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
scripts/setup.sh --deps

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DFEWGRASP_FUZZ=ON -DFEWGRASP_BUILD_BENCH=OFF
nice -n 10 cmake --build "$BUILD_DIR" -j"$JOBS" --target "${HARNESSES[@]}"

status=0
for h in "${HARNESSES[@]}"; do
  corpus="$BUILD_DIR/corpus/$h"; findings="$BUILD_DIR/findings/$h"
  mkdir -p "$corpus" "$findings"
  seeds="tests/fuzz/corpus/${h#fuzz_}"
  echo "== $h: $RUNS executions (seeds: $seeds)"
  # -rss_limit_mb and -timeout: a harness that allocates or hangs on an input is a finding too.
  if ! nice -n 10 "$BUILD_DIR/fuzz/$h" "$corpus" "$seeds" -runs="$RUNS" -max_len=65536 -rss_limit_mb=2048 -timeout=10 \
      -artifact_prefix="$findings/" -print_final_stats=1 2>&1 | tee "$BUILD_DIR/findings/$h.log" | grep -E '^(#[0-9]+ *DONE|Done|==[0-9]+==ERROR|SUMMARY|stat::number_of_executed_units)'; then
    :
  fi
  if ls "$findings"/crash-* "$findings"/leak-* "$findings"/timeout-* "$findings"/oom-* > /dev/null 2>&1; then
    echo "!! $h: findings in $findings"; status=1
  fi
done
exit $status
