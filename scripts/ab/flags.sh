#!/usr/bin/env bash
# Paired timing of the working tree's headers under two sets of compiler flags (default: plain -O3 against
# -O3 -march=native), in ONE process: scripts/ab/flags_driver.cpp's trial function is compiled in two translation
# units, one per side (namespaces renamed cairn_a / cairn_b as scripts/ab/run.sh does), and the two alternate.
#   scripts/ab/flags.sh scene                     # the 300 x 14 scene, tree + 2 pruning passes
#   scripts/ab/flags.sh scene_tree                # its tree alone
#   scripts/ab/flags.sh tree 20000 16 1           # a random 20000 x 16 float tree on 1 thread
#   AB_CXXFLAGS=-DAB_SCALAR=double AB_TRIALS=15 scripts/ab/flags.sh tree 20000 16 1   (AB_TRIALS: paired trials)
#   FLAGS_A="-O3" FLAGS_B="-O3 -march=native" scripts/ab/flags.sh scene
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flags_a=${FLAGS_A:--O3}; flags_b=${FLAGS_B:--O3 -march=native}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for name in a b; do
  upper=$(echo "$name" | tr '[:lower:]' '[:upper:]')
  mkdir -p "$work/$name"
  cp -r "$root/include/cairn" "$work/$name/cairn_$name"
  find "$work/$name" -type f -name '*.hpp' -exec sed -i \
    -e "s/namespace cairn\b/namespace cairn_$name/g" -e "s/\bcairn::/cairn_$name::/g" \
    -e "s|\"cairn/|\"cairn_$name/|g" -e "s|<cairn/|<cairn_$name/|g" -e "s/\bCAIRN_/CAIRN_${upper}_/g" {} +
done
compile() {  # compile NAME FLAGS
  # shellcheck disable=SC2086
  g++ -std=c++20 $2 -DNDEBUG -DEIGEN_MAX_ALIGN_BYTES=64 -DEIGEN_MAX_STATIC_ALIGN_BYTES=64 ${AB_CXXFLAGS:-} -DCAIRN_SOURCE_DIR="\"$root\"" -I"$work/$1" -isystem /usr/include/eigen3 \
    -DAB_NS=cairn_$1 -DAB_TRIAL=trial_$1 -DAB_ISA=isa_$1 "-DAB_HEADER_MST=<cairn_$1/cluster/density_mst.hpp>" \
    "-DAB_HEADER_CSV=<cairn_$1/io/csv.hpp>" -c "$root/scripts/ab/flags_driver.cpp" -o "$work/$1.o"
}
compile a "$flags_a" &
compile b "$flags_b" &
g++ -std=c++20 -O2 -DAB_PART_MAIN=1 -c "$root/scripts/ab/flags_driver.cpp" -o "$work/main.o"
wait
g++ "$work/main.o" "$work/a.o" "$work/b.o" -o "$work/ab"
echo "A = $flags_a, B = $flags_b: ${*:-scene}"
"$work/ab" "$@"
