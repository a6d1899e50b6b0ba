#!/usr/bin/env bash
# Reproduces docs/vocab_evaluation.md: the evaluation of Rituerto et al. (2016, §4) — Table 1 (normalized entropy of
# the objects over classes and words), Fig. 6 (accuracy and S' against th_S, epsilon and K, with Fig. 5's clustering
# results), Fig. 9 (object precision/recall against th_M with and without the altitude) — on synthetic ceiling-camera
# sequences (include/cairn/datasets/ceiling_camera.hpp), with the SVG plots next to the page.
#   scripts/evaluate_vocab.sh [OUTPUT.md] [extra example_vocab_evaluation options, e.g. --quick]
# Environment: CAIRN_BUILD_DIR (default build/evaluation, Release with -march=native), CAIRN_THREADS (default 0 = all:
# results do not depend on it), CAIRN_JOBS (build jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${CAIRN_BUILD_DIR:-build/evaluation}"
output="${1:-docs/vocab_evaluation.md}"
shift || true
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCAIRN_NATIVE=ON > /dev/null
cmake --build "$build" --target example_vocab_evaluation --parallel "${CAIRN_JOBS:-2}"
plots="$(dirname "$output")"
"$build/examples/example_vocab_evaluation" --threads "${CAIRN_THREADS:-0}" --output "$output" --plots "$plots" "$@"
echo "wrote $output and $plots/vocab_evaluation_fig*.svg"
