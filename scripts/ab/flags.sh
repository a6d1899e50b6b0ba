#!/usr/bin/env bash
# The working tree's headers built twice with different compiler flags (default: plain -O3 against
# -O3 -march=native) and run alternately, ROUNDS times each (default 5), on one workload of flags_driver.cpp;
# prints every run and the two minima with their ratio. Examples:
#   scripts/ab/flags.sh scene
#   scripts/ab/flags.sh tree 20000 16 1
#   AB_CXXFLAGS=-DAB_SCALAR=double scripts/ab/flags.sh tree 20000 16 1
#   FLAGS_A="-O3" FLAGS_B="-O3 -march=native" ROUNDS=7 scripts/ab/flags.sh scene
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flags_a=${FLAGS_A:--O3}; flags_b=${FLAGS_B:--O3 -march=native}; rounds=${ROUNDS:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build() {  # build FLAGS OUT
  # shellcheck disable=SC2086
  g++ -std=c++20 $1 -DNDEBUG ${AB_CXXFLAGS:-} -DCAIRN_SOURCE_DIR="\"$root\"" -I"$root/include" -isystem /usr/include/eigen3 \
    "$root/scripts/ab/flags_driver.cpp" -o "$2"
}
build "$flags_a" "$work/a" &
build "$flags_b" "$work/b" &
wait
echo "A = $flags_a, B = $flags_b: $*"
for _ in $(seq "$rounds"); do
  "$work/a" "$@" | sed 's/^/A /' | tee -a "$work/a.log"
  "$work/b" "$@" | sed 's/^/B /' | tee -a "$work/b.log"
done
min() { awk '{ v = $(NF - 1); if (m == "" || v < m) m = v } END { print m }' "$1"; }
a=$(min "$work/a.log"); b=$(min "$work/b.log")
echo "minima: A $a, B $b; A / B = $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", a / b }')"
