#!/usr/bin/env bash
# Reproduces docs/density_mst_evaluation.md: the paper's evaluation of the density-MST clusterer (Mundhenk et al.
# 2004) on synthetic scenes, and the ARI on scikit-learn's bundled data sets.
#   scripts/evaluate_density_mst.sh [OUTPUT.md] [extra example_evaluation options, e.g. --replicates 2]
# Environment: CAIRN_BUILD_DIR (default build/evaluation, Release with -march=native), SKLEARN_DATA (default: Debian's
# python3-sklearn data folder), CAIRN_THREADS (default 1: results do not depend on it), CAIRN_JOBS (build jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${CAIRN_BUILD_DIR:-build/evaluation}"
sklearn="${SKLEARN_DATA:-/usr/lib/python3/dist-packages/sklearn/datasets/data}"
output="${1:-docs/density_mst_evaluation.md}"
shift || true
for file in iris.csv wine_data.csv breast_cancer.csv digits.csv.gz; do
  [[ -f "$sklearn/$file" ]] || { echo "evaluate_density_mst.sh: $sklearn/$file not found (apt-get install python3-sklearn)" >&2; exit 2; }
done
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCAIRN_NATIVE=ON > /dev/null
cmake --build "$build" --target example_evaluation --parallel "${CAIRN_JOBS:-2}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
gzip -dc "$sklearn/digits.csv.gz" > "$tmp/digits.csv"  # the only gzipped file; it has no first line of counts
"$build/examples/example_evaluation" --sklearn-dir "$sklearn" --digits "$tmp/digits.csv" \
  --threads "${CAIRN_THREADS:-1}" --output "$output" "$@"
echo "wrote $output"
