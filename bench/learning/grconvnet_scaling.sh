#!/usr/bin/env bash
# Data-parallel GR-ConvNet training on this machine: steps/s of train_grconvnet.yaml's network
# (GR-ConvNet3, 32 channels, 224 x 224, batch 8) with 1 and 2 worker processes
# (fewgrasp train --nproc), and rank 0's time per step in collectives (batch norm statistics,
# the gradient sum, waiting for the other worker). The figures in docs/RESULTS.md ("Issue 26:
# GR-ConvNet data-parallel, NCCL") come from this script.
#   bench/learning/grconvnet_scaling.sh [BUILD_DIR] [STEPS]
# Both runs start from fresh weights in a temporary directory (removed at the end), on the tiny
# world (same 448 x 448 images as the default one), without validation; each process uses one
# torch thread (--threads 1).
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
STEPS=${2:-6}
B="$BUILD/bin/fewgrasp"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$B" -q dataset generate examples/datasets/tiny.yaml --out "$TMP/tiny" >/dev/null
sed -e "s|^  dataset: .*|  dataset: $TMP/tiny|" -e "s|^  validate_every: .*|  validate_every: 0|" -e "/^output:/d" \
    plugins/policy/grconvnet/train_grconvnet.yaml >"$TMP/train.yaml"

run() {  # run NAME NPROC -> "ms_per_step collective_ms"
  local log="$TMP/$1.log"
  "$B" train "$TMP/train.yaml" --output "$TMP/$1" --threads 1 --nproc "$2" --max-steps "$STEPS" >"$log" 2>&1 \
    || { cat "$log" >&2; exit 1; }
  # "grconvnet: N ms a step (S steps/s), ..." and "rank 0 of 2: C ms a step in collectives ..."
  local step_ms comm_ms
  step_ms=$(sed -n 's/.*grconvnet: \([0-9.]*\) ms a step.*/\1/p' "$log" | head -1)
  comm_ms=$(sed -n 's/.*rank 0 of [0-9]*: \([0-9.]*\) ms a step in collectives.*/\1/p' "$log" | head -1)
  echo "$step_ms ${comm_ms:-0}"
}

read -r s1 c1 < <(run one 1)
read -r s2 c2 < <(run two 2)
awk -v s1="$s1" -v s2="$s2" -v c2="$c2" -v steps="$STEPS" 'BEGIN {
  printf "steps per run: %d (train_grconvnet.yaml network, batch 8, --threads 1 per process)\n", steps
  printf "1 process: %.0f ms/step (%.3f steps/s, %.2f images/s)\n", s1, 1000/s1, 8000/s1
  printf "2 processes: %.0f ms/step (%.3f steps/s, %.2f images/s), %.0f ms of it in collectives on rank 0\n", s2, 1000/s2, 8000/s2, c2
  printf "speed-up %.2f, efficiency %.0f %%\n", s1/s2, 100*s1/s2/2
}'
