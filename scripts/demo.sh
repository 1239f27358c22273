#!/usr/bin/env bash
# Sets up a fresh machine (packages, configure, build) and runs the main job: the pick-and-place
# pipeline on the built-in demo scene with the shipped IGML-P model.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
"${BUILD_DIR:-build}/bin/fewgrasp" run examples/pick_and_place/demo.yaml "$@"
