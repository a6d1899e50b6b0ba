#!/usr/bin/env bash
# Reproduces docs/reinforce_evaluation.md: Peng & Bhanu's (1998, §5.1) comparison of local reinforcement learning,
# one global network, simple case-based learning and default parameters, on synthetic scenes segmented by a
# Phoenix-like segmenter (80 training and 420 test scenes), and the learning curves of their Fig. 7 as an SVG.
#   scripts/evaluate_reinforce.sh [OUTPUT.md] [extra example_reinforce_segmentation options, e.g. --seed 2]
# Environment: CAIRN_BUILD_DIR (default build/evaluation, Release with -march=native), CAIRN_THREADS (default 0 = all:
# results do not depend on it), CAIRN_JOBS (build jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${CAIRN_BUILD_DIR:-build/evaluation}"
output="${1:-docs/reinforce_evaluation.md}"
shift || true
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCAIRN_NATIVE=ON > /dev/null
cmake --build "$build" --target example_reinforce_segmentation --parallel "${CAIRN_JOBS:-2}"
plot="$(dirname "$output")/reinforce_evaluation.svg"
"$build/examples/example_reinforce_segmentation" --threads "${CAIRN_THREADS:-0}" --output "$output" --plot "$plot" "$@"
echo "wrote $output and $plot"
