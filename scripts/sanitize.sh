#!/usr/bin/env bash
# The sanitizer pass of CI (.ci/run runs it after scripts/test.sh); docs/performance.md, "Sanitizers", says what it
# covers and what it costs.
# 1. AddressSanitizer + UndefinedBehaviorSanitizer: the `asan` preset (RelWithDebInfo, build/asan). Scope
#    CAIRN_ASAN_SCOPE=full (the default): every test that runs cairn code — the unit tests, the examples and the
#    tool's end-to-end test; the header, docs, compile-fail, consumer and cross-compiled kernel tests only compile
#    code, and the default pass of scripts/test.sh already runs them. CAIRN_ASAN_SCOPE=unit: the unit-test
#    executables only (no examples, no tool), about two thirds of the build.
# 2. ThreadSanitizer: the `tsan` preset (RelWithDebInfo, build/tsan), building only cairn_test_threads (every
#    parallel function of the library at 1, 2, 3 and 7 threads on a pool of 8, and concurrent readers of fitted
#    models and ROC results) and cairn_test_core (the thread pool's own tests), the latter run with pools of 2 and
#    8 threads (CAIRN_MAX_THREADS).
# Any report fails the run: abort_on_error / halt_on_error, -fno-sanitize-recover=all.
# CAIRN_SANITIZE=asan or tsan runs one of the two (default: both). CAIRN_JOBS: build and test jobs (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache as in scripts/test.sh: paths relative to the checkout, so that another clone of the same sources hits.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
jobs="${CAIRN_JOBS:-2}"
which="${CAIRN_SANITIZE:-all}"
scope="${CAIRN_ASAN_SCOPE:-full}"
case "$which" in all | asan | tsan) ;; *) echo "sanitize.sh: CAIRN_SANITIZE must be all, asan or tsan" >&2; exit 2 ;; esac
case "$scope" in full | unit) ;; *) echo "sanitize.sh: CAIRN_ASAN_SCOPE must be full or unit" >&2; exit 2 ;; esac

# The build targets of a configured build directory whose names match an extended regular expression.
targets_matching() {
  cmake --build "$1" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p' | grep -E "$2" || true
}

if [ "$which" != tsan ]; then
  start=$SECONDS
  cmake --preset asan >/dev/null
  if [ "$scope" = full ]; then
    pattern='^(cairn_test_.*|example_.*|cairn_cli)$'
    labels='unit|example|cli'
  else
    pattern='^(cairn_test_.*)$'
    labels='unit'
  fi
  mapfile -t asan_targets < <(targets_matching build/asan "$pattern")
  # Examples that CTest does not run (examples/<name>/ctest_args.txt says "skip") need not be built.
  for i in "${!asan_targets[@]}"; do
    name="${asan_targets[$i]#example_}"
    if [ "$name" != "${asan_targets[$i]}" ] && grep -qx skip "examples/$name/ctest_args.txt" 2>/dev/null; then
      unset 'asan_targets[i]'
    fi
  done
  if [ "${#asan_targets[@]}" -eq 0 ]; then  # a generator without the help target: build everything
    cmake --build --preset asan --parallel "$jobs"
  else
    cmake --build --preset asan --parallel "$jobs" --target "${asan_targets[@]}"
  fi
  built=$((SECONDS - start))
  ctest --preset asan --parallel "$jobs" --label-regex "^($labels)\$"
  echo "sanitize.sh: ASan+UBSan ($scope) built in $built s, tested in $((SECONDS - start - built)) s"
fi

if [ "$which" != asan ]; then
  start=$SECONDS
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan --parallel "$jobs" --target cairn_test_threads cairn_test_core
  built=$((SECONDS - start))
  # tests/threads sizes its own pool (8 threads) and runs every function at 1, 2, 3 and 7 threads.
  ctest --preset tsan --parallel "$jobs" -R '^threads$'
  for pool in 2 8; do
    CAIRN_MAX_THREADS=$pool ctest --preset tsan -R '^core$'
  done
  echo "sanitize.sh: ThreadSanitizer built in $built s, tested in $((SECONDS - start - built)) s"
fi
