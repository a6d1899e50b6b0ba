#!/usr/bin/env bash
# End-to-end tests of the `cairn` tool: exit codes, one-line errors on stderr, outputs that parse.
# Usage: cli_test.sh CAIRN_BINARY SOURCE_DIR WORK_DIR
set -u
cairn=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
data=$src/examples/data
passed=0
failed=0

# expect CODE NAME -- COMMAND...: runs COMMAND, checks its exit code; on an expected error (2) also checks
# that stderr is exactly one line starting with "cairn: " or "cairn <subcommand>: ".
expect() {
  local code=$1 name=$2
  shift 3
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  local ok=1
  if [ "$got" -ne "$code" ]; then ok=0; fi
  if [ "$code" -eq 2 ]; then
    local lines
    lines=$(wc -l <"$work/err.txt")
    if [ "$lines" -ne 1 ] || ! grep -q '^cairn\( [a-z][a-z-]*\)*: ' "$work/err.txt"; then ok=0; fi
  fi
  if [ $ok -eq 1 ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $name (exit $got, expected $code)"
    echo "  stdout: $(head -c 400 "$work/out.txt")"
    echo "  stderr: $(head -c 400 "$work/err.txt")"
  fi
}

# reliability_row ID: the assertions that follow are the test of row ID of docs/reliability.md (the CTest
# docs.reliability_rows checks that every row has its test).
reliability_row() {
  current_row=$1
}

# contains NAME FILE TEXT: FILE contains TEXT.
contains() {
  if grep -q -- "$3" "$2"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $1 ($2 does not contain '$3')"
  fi
}

# ---- the tool itself -------------------------------------------------------------------------------
expect 0 "help" -- "$cairn" --help
contains "help lists demo" "$work/out.txt" "demo"
expect 0 "version" -- "$cairn" --version
contains "version string" "$work/out.txt" "cairn 0.1.0"
expect 2 "no subcommand" -- "$cairn"
expect 2 "unknown subcommand" -- "$cairn" frobnicate
expect 2 "unknown option" -- "$cairn" demo --no-such-option

# ---- bad CSV input is one line on stderr, exit 2 -------------------------------------------------
printf 'a,b\n1,2\n3,x\n' >bad_field.csv
printf 'a,b\n1,2\n3\n' >ragged.csv
printf 'a,b\n1,2\nnan,4\n' >nan.csv
: >empty.csv
for_each_csv_command() {
  # Subcommands that take --input FILE and need nothing else to get as far as reading it.
  for sub in "$@"; do
    if "$cairn" "$sub" --help >/dev/null 2>&1; then
      expect 2 "$sub: missing file" -- "$cairn" "$sub" --input no_such_file.csv
      expect 2 "$sub: bad field" -- "$cairn" "$sub" --input bad_field.csv
      contains "$sub: bad field names file:line:column" "$work/err.txt" "bad_field.csv:3:3"
      expect 2 "$sub: ragged row" -- "$cairn" "$sub" --input ragged.csv
      expect 2 "$sub: NaN" -- "$cairn" "$sub" --input nan.csv
      expect 2 "$sub: empty file" -- "$cairn" "$sub" --input empty.csv
    fi
  done
}
for_each_csv_command tree cluster
reliability_row cli.roc.missing_input
expect 2 "roc: missing file" -- "$cairn" roc --input no_such_file.csv --score s --label l
contains "roc: missing file is named" "$work/err.txt" "no_such_file.csv"
contains "roc: missing file says so" "$work/err.txt" "no such file"

# ---- component subcommands -------------------------------------------------------------------------
# components.sh holds the density-tree, clustering, training and ROC commands; every other tests/cli/*.sh is one
# component's commands (each sourced in name order, with the same helpers).
for part in "$src"/tests/cli/*.sh; do
  case "$(basename "$part")" in cli_test.sh) continue ;; esac
  # shellcheck source=/dev/null
  . "$part"
done

# ---- the tour --------------------------------------------------------------------------------------
expect 0 "demo" -- "$cairn" demo --output-dir "$work/demo"
contains "demo finishes" "$work/out.txt" "cairn demo: done"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
