#!/usr/bin/env bash
# Builds one libFuzzer target of tests/fuzz with the `fuzz` preset (Clang, -fsanitize=fuzzer,address,undefined)
# and runs it for SECONDS on its seed corpus, new inputs going to a scratch folder (the committed corpus is only
# read). Prints the executions reached and the rate. A finding is saved as build/fuzz/findings/TARGET/crash-* (or
# leak-*, timeout-*): minimise it, fix the bug, and keep the input as tests/fuzz/corpus/TARGET/crash_<what> so the
# replay test fuzz.TARGET guards it from then on (docs/fuzzing.md).
#
# Usage: scripts/fuzz.sh TARGET SECONDS [extra libFuzzer flags...]
#        TARGET is one of: csv_reader csv_number density_mst_json cli sdm_file arithmetic_sdm_file vocabulary_file
#        density_tree roc density_mst
# Environment: FUZZ_JOBS (default 1) runs that many fuzzing processes at once (-fork); NICE (default 15);
# FUZZ_NO_BUILD=1 runs the binary already built; BUILD_JOBS (default 2) for the build.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
target=$1
seconds=$2
shift 2

root=$(cd "$(dirname "$0")/.." && pwd)
corpus=$root/tests/fuzz/corpus/$target
if [[ ! -d $corpus ]]; then
  echo "fuzz.sh: no corpus for target '$target' ($corpus)" >&2
  exit 2
fi
build=$root/build/fuzz
scratch=$build/scratch/$target
findings=$build/findings/$target
mkdir -p "$scratch" "$findings"

export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake --preset fuzz -S "$root" -B "$build" >/dev/null
fi
if [[ -z ${FUZZ_NO_BUILD:-} ]]; then
  cmake --build "$build" --target "cairn_fuzz_$target" -j"${BUILD_JOBS:-2}"
fi
binary=$build/tests/fuzz/cairn_fuzz_$target

log=$build/findings/$target.log
jobs=${FUZZ_JOBS:-1}
fork=()
if [[ $jobs -gt 1 ]]; then fork=(-fork="$jobs" -ignore_crashes=0); fi
echo "fuzz.sh: $target for ${seconds}s (corpus $corpus, new inputs in $scratch, findings in $findings)"
set +e
# The targets work in folders of their own; absolute paths keep libFuzzer's files where they belong.
(cd "$scratch" && nice -n "${NICE:-15}" "$binary" -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$findings/" -timeout=60 -rss_limit_mb=2048 "${fork[@]}" "$@" "$scratch" "$corpus" \
  </dev/null) 2>&1 | tee "$log" | grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|ERROR|SUMMARY|Test unit written|fuzz property'
status=${PIPESTATUS[0]}
set -e
execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' | tail -1)
rate=$(grep -Eo 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -Eo '[0-9]+$' | tail -1)
if [[ -z $execs ]]; then
  # -fork mode prints no final stats: take the last status line.
  execs=$(grep -Eo '^#[0-9]+' "$log" | tail -1 | tr -d '#')
  rate=$(( ${execs:-0} / (seconds > 0 ? seconds : 1) ))
fi
echo "fuzz.sh: $target: ${execs:-0} executions in ${seconds}s (${rate:-0} exec/s), exit status $status"
ls "$findings" | grep -q . && echo "fuzz.sh: FINDINGS in $findings:" && ls "$findings"
exit "$status"
