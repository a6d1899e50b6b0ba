#!/usr/bin/env bash
# Paired A/B timing of two revisions of the headers in ONE process, for changes too small to see by running two
# binaries one after the other on this shared VM (its speed drifts by up to 2x between minutes).
#
#   scripts/ab/run.sh REV_A REV_B [DRIVER.cpp]      e.g.  scripts/ab/run.sh HEAD~1 HEAD
#
# Each revision's include/ is exported with `git archive` and renamed (namespace cairn -> cairn_a / cairn_b,
# include paths cairn/ -> cairn_a/ / cairn_b/, macros CAIRN_ -> CAIRN_A_ / CAIRN_B_), so both compile into one
# binary without ODR clashes. The driver (default: scripts/ab/scene_ab.cpp, the 300 x 14 scene end to end)
# alternates the two 200 times and prints both minima and how often B was faster. Uncommitted changes: pass
# WORKTREE as a revision to use the working tree's include/.
# AB_CXXFLAGS adds compiler flags (e.g. -DAB_SCALAR=double for tree_ab.cpp). AB_MARCH replaces -march=native
# (AB_MARCH= compiles for the baseline target, as a build without -march does; the kernels then pick their
# instruction set at run time). To compare compiler flags rather than revisions, see scripts/ab/flags.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
a=${1:?revision A}; b=${2:?revision B}; driver=${3:-$root/scripts/ab/scene_ab.cpp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
variant() {  # variant REV NAME
  local rev=$1 name=$2 upper
  upper=$(echo "$name" | tr '[:lower:]' '[:upper:]')
  mkdir -p "$work/$name/src" "$work/$name/include"
  if [ "$rev" = WORKTREE ]; then cp -r "$root/include" "$work/$name/src/"; else git -C "$root" archive "$rev" include | tar -x -C "$work/$name/src"; fi
  cp -r "$work/$name/src/include/cairn" "$work/$name/include/cairn_$name"
  find "$work/$name/include" -type f -name '*.hpp' -exec sed -i \
    -e "s/namespace cairn\b/namespace cairn_$name/g" -e "s/\bcairn::/cairn_$name::/g" \
    -e "s|\"cairn/|\"cairn_$name/|g" -e "s|<cairn/|<cairn_$name/|g" -e "s/\bCAIRN_/CAIRN_${upper}_/g" {} +
}
variant "$a" a
variant "$b" b
g++ -std=c++20 -O3 ${AB_MARCH--march=native} -DNDEBUG ${AB_CXXFLAGS:-} -DCAIRN_SOURCE_DIR="\"$root\"" -I"$work/a/include" -I"$work/b/include" \
  -isystem /usr/include/eigen3 "$driver" -o "$work/ab"
echo "A = $a, B = $b"
"$work/ab"
