#!/usr/bin/env bash
# The whole test suite: set up, configure the default preset (Debug), build, run every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# ccache, when present, makes rebuilds of an unchanged translation unit free.
if command -v ccache >/dev/null 2>&1; then export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"; fi
cmake --preset default
cmake --build --preset default --parallel "${CAIRN_JOBS:-2}"
ctest --preset default --parallel "${CAIRN_JOBS:-2}"
