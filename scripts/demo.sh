#!/usr/bin/env bash
# The main job: set up, build the cairn tool (release preset) and run `cairn demo`, the tour on bundled data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# ccache, when present, makes rebuilds of an unchanged translation unit free.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
cmake --preset release
cmake --build --preset release --target cairn_cli --parallel "${CAIRN_JOBS:-2}"
./build/release/bin/cairn demo --output-dir "${CAIRN_DEMO_OUTPUT:-build/demo}" "$@"
