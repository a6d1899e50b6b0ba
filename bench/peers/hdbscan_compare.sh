#!/usr/bin/env bash
# Side by side: the density-MST clusterer's stability preset (cairn::DensityMstParameters::stability_selection()) and the paper preset
# (DensityMstParameters::paper(), the defaults) against HDBSCAN (R's dbscan::hdbscan, minPts = 10) on scikit-learn's comparison
# data sets, z-scored, and on 50 seeds of three clean Gaussian blobs. The tables of docs/density_mst.md ("Defaults").
#   bench/peers/hdbscan_compare.sh [WORK_DIR]     (default: a temporary directory, removed afterwards)
# Needs Debian's python3-sklearn (/usr/bin/python3), r-cran-dbscan (Rscript) and g++ with Eigen 3.
# Steps: hdbscan_data.py writes the CSV files and the classes; hdbscan_run.R clusters them with HDBSCAN;
# hdbscan_driver.cpp (compiled here, -O2) clusters them with cairn::prune; hdbscan_score.py prints the ARI table.
# Extra arguments for the driver (e.g. parameters to try) go in CAIRN_DRIVER_ARGS="--set C1=2".
set -euo pipefail
cd "$(dirname "$0")/../.."
if [[ $# -ge 1 ]]; then
  work="$1"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi
/usr/bin/python3 bench/peers/hdbscan_data.py "$work"
Rscript bench/peers/hdbscan_run.R 10 "$work" "$work"/*.csv
"${CXX:-g++}" -std=c++20 -O2 -Iinclude -I/usr/include/eigen3 bench/peers/hdbscan_driver.cpp -o "$work/hdbscan_driver"
"$work/hdbscan_driver" --stability "$work" stability ${CAIRN_DRIVER_ARGS:-} "$work"/*.csv
"$work/hdbscan_driver" --paper "$work" paper "$work"/*.csv
echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(uname -m), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
/usr/bin/python3 bench/peers/hdbscan_score.py "$work" hdbscan stability paper
