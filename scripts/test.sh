#!/usr/bin/env bash
# The whole test suite: set up, configure the default preset (Debug), build, run every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default
cmake --build --preset default --parallel "${CAIRN_JOBS:-2}"
ctest --preset default --parallel "${CAIRN_JOBS:-2}"
