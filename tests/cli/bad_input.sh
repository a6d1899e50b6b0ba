# Bad input, subcommand by subcommand: the tool rows of docs/reliability.md ("## The `cairn` tool"), each row's
# test after its `reliability_row ID` line. Sourced by cli_test.sh (expect, contains, $cairn, $data, $work).
# Every subcommand reads one small table (columns a, b, y: small non-negative integers, y a 0/1 label, so that it
# also reads as word counts for `cairn dcm fit`) and the same table broken in each way.

mkdir -p bad_input && cd bad_input || exit 1
{
  echo 'a,b,y'
  for i in $(seq 1 20); do echo "$(((i * 7) % 11 + 1)),$(((i * 5) % 9 + 1)),$((i % 2))"; done
} >good.csv
: >empty.csv
echo 'a,b,y' >header_only.csv
{ head -3 good.csv; echo '4,5'; tail -n +4 good.csv; } >ragged.csv
{ head -4 good.csv; echo 'abc,5,1'; tail -n +5 good.csv; } >non_numeric.csv
{ printf '\357\273\277'; cat good.csv; } >bom.csv
sed 's/$/\r/' good.csv >crlf.csv
head -c -1 good.csv >no_newline.csv
{ echo '"a","b","y"'; head -2 good.csv | tail -1 | sed 's/^\([0-9]*\),/"\1",/'; tail -n +3 good.csv; } >quoted.csv
mkdir -p a_directory

# The result a run leaves: its --output file, else stdout without the lines that differ from run to run (times)
# or name the input file.
bad_input_result() { # SUB HAS_OUTPUT DEST
  if [ "$2" -eq 1 ]; then cp result.csv "$3"; else grep -v '"input"\|seconds\|"tree"\|"prune"\|"total"' out.txt >"$3"; fi
}
bad_input_run() { # CODE NAME SUB_ARGS FILE HAS_OUTPUT
  local out_args=""
  [ "$5" -eq 1 ] && out_args="--output result.csv"
  # shellcheck disable=SC2086
  expect "$1" "$2" -- "$cairn" $3 --input "$4" $out_args
}
# bad_input_reference SUB "ARGS" HAS_OUTPUT: the result on the good table, which the tolerated variants must equal.
bad_input_reference() {
  rm -f result.csv
  bad_input_run 0 "$1 good table" "$2" good.csv "$3"
  cp "$work/out.txt" out.txt
  bad_input_result "$1" "$3" "reference_$1.txt"
}
# bad_input_error SUB "ARGS" FILE TEXT: exit 2, one line on stderr holding TEXT.
bad_input_error() {
  bad_input_run 2 "$1 $3" "$2" "$3" 0
  contains "$1 $3: message" "$work/err.txt" "$4"
}
# bad_input_same SUB "ARGS" FILE HAS_OUTPUT: exit 0 and the good table's result.
bad_input_same() {
  rm -f result.csv
  bad_input_run 0 "$1 $3" "$2" "$3" "$4"
  cp "$work/out.txt" out.txt
  bad_input_result "$1" "$4" "result_$1.txt"
  if cmp -s "reference_$1.txt" "result_$1.txt"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $1 $3: the result differs from the good table's"
  fi
}
# bad_input_absurd SUB "ARGS" CODE TEXT: the good table with absurd parameters (ARGS), exit CODE, TEXT on stderr.
bad_input_absurd() {
  # shellcheck disable=SC2086
  expect "$3" "$1 absurd: $2" -- "$cairn" $2 --input good.csv
  contains "$1 absurd: $2: message" "$work/err.txt" "$4"
}

# ---- cairn roc ----
bad_input_reference roc "roc --score a --label y" 1
reliability_row cli.roc.empty_file
bad_input_error roc "roc --score a --label y" empty.csv 'empty file'
reliability_row cli.roc.header_only
bad_input_error roc "roc --score a --label y" header_only.csv 'header row but no data rows'
reliability_row cli.roc.ragged_row
bad_input_error roc "roc --score a --label y" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.roc.non_numeric
bad_input_error roc "roc --score a --label y" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.roc.bom
bad_input_same roc "roc --score a --label y" bom.csv 1
reliability_row cli.roc.crlf
bad_input_same roc "roc --score a --label y" crlf.csv 1
reliability_row cli.roc.no_final_newline
bad_input_same roc "roc --score a --label y" no_newline.csv 1
reliability_row cli.roc.quoted_field
bad_input_same roc "roc --score a --label y" quoted.csv 1
reliability_row cli.roc.directory
bad_input_error roc "roc --score a --label y" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.roc.absurd_parameter
bad_input_absurd roc "roc --score a --label y --bootstrap 20000000" 2 'must be a whole number from 0 to 1000000'

# ---- cairn tree ----
bad_input_reference tree "tree" 1
reliability_row cli.tree.empty_file
bad_input_error tree "tree" empty.csv 'empty file'
reliability_row cli.tree.header_only
bad_input_error tree "tree" header_only.csv 'header row but no data rows'
reliability_row cli.tree.ragged_row
bad_input_error tree "tree" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.tree.non_numeric
bad_input_error tree "tree" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.tree.bom
bad_input_same tree "tree" bom.csv 1
reliability_row cli.tree.crlf
bad_input_same tree "tree" crlf.csv 1
reliability_row cli.tree.no_final_newline
bad_input_same tree "tree" no_newline.csv 1
reliability_row cli.tree.quoted_field
bad_input_same tree "tree" quoted.csv 1
reliability_row cli.tree.directory
bad_input_error tree "tree" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.tree.missing_path
bad_input_error tree "tree" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.tree.absurd_parameter
bad_input_absurd tree "tree --threads 1000000" 0 'note: --threads 1000000 is more than the'

# ---- cairn cluster ----
bad_input_reference cluster "cluster" 1
reliability_row cli.cluster.empty_file
bad_input_error cluster "cluster" empty.csv 'empty file'
reliability_row cli.cluster.header_only
bad_input_error cluster "cluster" header_only.csv 'header row but no data rows'
reliability_row cli.cluster.ragged_row
bad_input_error cluster "cluster" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.cluster.non_numeric
bad_input_error cluster "cluster" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.cluster.bom
bad_input_same cluster "cluster" bom.csv 1
reliability_row cli.cluster.crlf
bad_input_same cluster "cluster" crlf.csv 1
reliability_row cli.cluster.no_final_newline
bad_input_same cluster "cluster" no_newline.csv 1
reliability_row cli.cluster.quoted_field
bad_input_same cluster "cluster" quoted.csv 1
reliability_row cli.cluster.directory
bad_input_error cluster "cluster" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.cluster.missing_path
bad_input_error cluster "cluster" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.cluster.absurd_parameter
bad_input_absurd cluster "cluster --passes 1000000" 2 'must be a whole number from 1 to 1000'

# ---- cairn kmeans ----
bad_input_reference kmeans "kmeans --k 2" 1
reliability_row cli.kmeans.empty_file
bad_input_error kmeans "kmeans --k 2" empty.csv 'empty file'
reliability_row cli.kmeans.header_only
bad_input_error kmeans "kmeans --k 2" header_only.csv 'header row but no data rows'
reliability_row cli.kmeans.ragged_row
bad_input_error kmeans "kmeans --k 2" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.kmeans.non_numeric
bad_input_error kmeans "kmeans --k 2" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.kmeans.bom
bad_input_same kmeans "kmeans --k 2" bom.csv 1
reliability_row cli.kmeans.crlf
bad_input_same kmeans "kmeans --k 2" crlf.csv 1
reliability_row cli.kmeans.no_final_newline
bad_input_same kmeans "kmeans --k 2" no_newline.csv 1
reliability_row cli.kmeans.quoted_field
bad_input_same kmeans "kmeans --k 2" quoted.csv 1
reliability_row cli.kmeans.directory
bad_input_error kmeans "kmeans --k 2" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.kmeans.missing_path
bad_input_error kmeans "kmeans --k 2" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.kmeans.absurd_parameter
bad_input_absurd kmeans "kmeans --k 0" 2 'k = 0'

# ---- cairn choose-k ----
bad_input_reference choose-k "choose-k --k-max 3" 0
reliability_row cli.choose_k.empty_file
bad_input_error choose-k "choose-k --k-max 3" empty.csv 'empty file'
reliability_row cli.choose_k.header_only
bad_input_error choose-k "choose-k --k-max 3" header_only.csv 'header row but no data rows'
reliability_row cli.choose_k.ragged_row
bad_input_error choose-k "choose-k --k-max 3" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.choose_k.non_numeric
bad_input_error choose-k "choose-k --k-max 3" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.choose_k.bom
bad_input_same choose-k "choose-k --k-max 3" bom.csv 0
reliability_row cli.choose_k.crlf
bad_input_same choose-k "choose-k --k-max 3" crlf.csv 0
reliability_row cli.choose_k.no_final_newline
bad_input_same choose-k "choose-k --k-max 3" no_newline.csv 0
reliability_row cli.choose_k.quoted_field
bad_input_same choose-k "choose-k --k-max 3" quoted.csv 0
reliability_row cli.choose_k.directory
bad_input_error choose-k "choose-k --k-max 3" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.choose_k.missing_path
bad_input_error choose-k "choose-k --k-max 3" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.choose_k.absurd_parameter
bad_input_absurd choose-k "choose-k --k-max 1000000" 2 'k_max'

# ---- cairn dbscan ----
bad_input_reference dbscan "dbscan --eps 1 --min-points 2" 1
reliability_row cli.dbscan.empty_file
bad_input_error dbscan "dbscan --eps 1 --min-points 2" empty.csv 'empty file'
reliability_row cli.dbscan.header_only
bad_input_error dbscan "dbscan --eps 1 --min-points 2" header_only.csv 'header row but no data rows'
reliability_row cli.dbscan.ragged_row
bad_input_error dbscan "dbscan --eps 1 --min-points 2" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.dbscan.non_numeric
bad_input_error dbscan "dbscan --eps 1 --min-points 2" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.dbscan.bom
bad_input_same dbscan "dbscan --eps 1 --min-points 2" bom.csv 1
reliability_row cli.dbscan.crlf
bad_input_same dbscan "dbscan --eps 1 --min-points 2" crlf.csv 1
reliability_row cli.dbscan.no_final_newline
bad_input_same dbscan "dbscan --eps 1 --min-points 2" no_newline.csv 1
reliability_row cli.dbscan.quoted_field
bad_input_same dbscan "dbscan --eps 1 --min-points 2" quoted.csv 1
reliability_row cli.dbscan.directory
bad_input_error dbscan "dbscan --eps 1 --min-points 2" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.dbscan.missing_path
bad_input_error dbscan "dbscan --eps 1 --min-points 2" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.dbscan.absurd_parameter
bad_input_absurd dbscan "dbscan --eps -1 --min-points 2" 2 'eps'

# ---- cairn agglomerative ----
bad_input_reference agglomerative "agglomerative --clusters 2" 1
reliability_row cli.agglomerative.empty_file
bad_input_error agglomerative "agglomerative --clusters 2" empty.csv 'empty file'
reliability_row cli.agglomerative.header_only
bad_input_error agglomerative "agglomerative --clusters 2" header_only.csv 'header row but no data rows'
reliability_row cli.agglomerative.ragged_row
bad_input_error agglomerative "agglomerative --clusters 2" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.agglomerative.non_numeric
bad_input_error agglomerative "agglomerative --clusters 2" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.agglomerative.bom
bad_input_same agglomerative "agglomerative --clusters 2" bom.csv 1
reliability_row cli.agglomerative.crlf
bad_input_same agglomerative "agglomerative --clusters 2" crlf.csv 1
reliability_row cli.agglomerative.no_final_newline
bad_input_same agglomerative "agglomerative --clusters 2" no_newline.csv 1
reliability_row cli.agglomerative.quoted_field
bad_input_same agglomerative "agglomerative --clusters 2" quoted.csv 1
reliability_row cli.agglomerative.directory
bad_input_error agglomerative "agglomerative --clusters 2" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.agglomerative.missing_path
bad_input_error agglomerative "agglomerative --clusters 2" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.agglomerative.absurd_parameter
bad_input_absurd agglomerative "agglomerative --clusters 0" 2 '--clusters = 0: must be in 1 ... 20'

# ---- cairn reduce ----
bad_input_reference reduce "reduce" 1
reliability_row cli.reduce.empty_file
bad_input_error reduce "reduce" empty.csv 'empty file'
reliability_row cli.reduce.header_only
bad_input_error reduce "reduce" header_only.csv 'header row but no data rows'
reliability_row cli.reduce.ragged_row
bad_input_error reduce "reduce" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.reduce.non_numeric
bad_input_error reduce "reduce" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.reduce.bom
bad_input_same reduce "reduce" bom.csv 1
reliability_row cli.reduce.crlf
bad_input_same reduce "reduce" crlf.csv 1
reliability_row cli.reduce.no_final_newline
bad_input_same reduce "reduce" no_newline.csv 1
reliability_row cli.reduce.quoted_field
bad_input_same reduce "reduce" quoted.csv 1
reliability_row cli.reduce.directory
bad_input_error reduce "reduce" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.reduce.missing_path
bad_input_error reduce "reduce" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.reduce.absurd_parameter
bad_input_absurd reduce "reduce --components 1000" 2 'components'

# ---- cairn dcm ----
bad_input_reference dcm "dcm fit" 0
reliability_row cli.dcm.empty_file
bad_input_error dcm "dcm fit" empty.csv 'empty file'
reliability_row cli.dcm.header_only
bad_input_error dcm "dcm fit" header_only.csv 'header row but no data rows'
reliability_row cli.dcm.ragged_row
bad_input_error dcm "dcm fit" ragged.csv 'ragged.csv:4:[0-9]*: row has 2 fields, expected 3'
reliability_row cli.dcm.non_numeric
bad_input_error dcm "dcm fit" non_numeric.csv 'non_numeric.csv:5:[0-9]*: field 1 (column "a") = "abc": not a number'
reliability_row cli.dcm.bom
bad_input_same dcm "dcm fit" bom.csv 0
reliability_row cli.dcm.crlf
bad_input_same dcm "dcm fit" crlf.csv 0
reliability_row cli.dcm.no_final_newline
bad_input_same dcm "dcm fit" no_newline.csv 0
reliability_row cli.dcm.quoted_field
bad_input_same dcm "dcm fit" quoted.csv 0
reliability_row cli.dcm.directory
bad_input_error dcm "dcm fit" a_directory 'a_directory: cannot read: is a directory'
reliability_row cli.dcm.missing_path
bad_input_error dcm "dcm fit" no_such_input.csv 'no_such_input.csv: no such file'
reliability_row cli.dcm.absurd_parameter
bad_input_absurd dcm "dcm fit --max-iterations -5" 2 '--max-iterations = "-5": must be a whole number >= 0'
cd "$work" || exit 1
