#!/usr/bin/env bash
# Data-parallel meta-training on this machine: steps/s of igml_p_compact.yaml's network with 1
# and 2 worker processes (fewgrasp train --nproc), and the time per step spent summing the
# meta-gradient. The figures in docs/RESULTS.md ("Issue 26") come from this script.
#   bench/learning/distributed_scaling.sh [BUILD_DIR] [STEPS]
# Four runs, each from a fresh output folder in a temporary directory (removed at the end), on the
# tiny world (same 448 x 448 images as the default one; only loading depends on its size):
#   strong scaling: tasks_per_step 2 with 1 process, then with 2 (one task each);
#   weak scaling:   tasks_per_step 1 with 1 process, tasks_per_step 2 with 2 (one task each).
# Every process uses one torch thread (--threads 1) plus its image-loading thread.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
STEPS=${2:-40}
B="$BUILD/bin/fewgrasp"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# The tiny world with 5 meta-training examples per task: igml_p_compact takes 1 support + 4 queries.
sed -e "s/^    training: 4/    training: 5/" examples/datasets/tiny.yaml >"$TMP/tiny.yaml"
"$B" -q dataset generate "$TMP/tiny.yaml" --out "$TMP/tiny" >/dev/null

config() {  # config TASKS_PER_STEP -> path of a copy of igml_p_compact.yaml for this bench
  local f="$TMP/igml_p_compact_t$1.yaml"
  sed -e "s|^  dataset: .*|  dataset: $TMP/tiny|" -e "s|^  tasks_per_step: .*|  tasks_per_step: $1|" \
      -e "s|^  validation_tasks: .*|  validation_tasks: 0|" -e "/^output:/d" examples/training/igml_p_compact.yaml >"$f"
  echo "$f"
}

run() {  # run NAME TASKS NPROC -> "ms_per_step collective_ms"
  local log="$TMP/$1.log"
  "$B" train "$(config "$2")" --output "$TMP/$1" --threads 1 --nproc "$3" --max-steps "$STEPS" >"$log" 2>&1 \
    || { cat "$log" >&2; exit 1; }
  # "per step: L ms loading ..., W ms waiting for images, N ms network and validation"
  local step_ms comm_ms
  step_ms=$(sed -n 's/.*per step: [0-9.]* ms loading[^,]*, \([0-9.]*\) ms waiting for images, \([0-9.]*\) ms network.*/\1 \2/p' "$log" \
            | head -1 | awk '{print $1 + $2}')
  comm_ms=$(sed -n 's/.*rank 0 of [0-9]*: \([0-9.]*\) ms a step in collectives.*/\1/p' "$log" | head -1)
  echo "$step_ms ${comm_ms:-0}"
}

read -r s1 c1 < <(run strong1 2 1)
read -r s2 c2 < <(run strong2 2 2)
read -r w1 d1 < <(run weak1 1 1)
read -r w2 d2 < <(run weak2 2 2)
awk -v s1="$s1" -v s2="$s2" -v c2="$c2" -v w1="$w1" -v w2="$w2" -v d2="$d2" -v steps="$STEPS" 'BEGIN {
  printf "steps per run: %d (igml_p_compact network, --threads 1 per process)\n", steps
  printf "strong, 2 tasks a step: 1 process %.1f ms/step (%.2f steps/s); 2 processes %.1f ms/step (%.2f steps/s), %.1f ms of it in collectives\n", s1, 1000/s1, s2, 1000/s2, c2
  printf "strong: speed-up %.2f, efficiency %.0f %%\n", s1/s2, 100*s1/s2/2
  printf "weak, 1 task per process: 1 process %.1f ms/step (%.2f tasks/s); 2 processes %.1f ms/step (%.2f tasks/s), %.1f ms in collectives\n", w1, 1000/w1, w2, 2000/w2, d2
  printf "weak: efficiency %.0f %%\n", 100*w1/w2
}'
