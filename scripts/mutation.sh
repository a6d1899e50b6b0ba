#!/bin/sh
# Mutation testing of the named headers (scripts/mutation.py does the work; see its --help and docs/mutation.md):
#   scripts/mutation.sh include/cairn/core/random.hpp include/cairn/roc/bootstrap.hpp
#   scripts/mutation.sh --overlay --workers 2 --json build/mutation/random.json include/cairn/core/random.hpp
# Runs at low priority (nice -n 15) in its own build directory (build/mutation, Debug, ccache when present).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}" CCACHE_NOHASHDIR=1
fi
exec nice -n 15 /usr/bin/python3 "$here/mutation.py" "$@"
