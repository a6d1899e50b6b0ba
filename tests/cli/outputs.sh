# Output files of the `cairn` tool: written whole or not at all, never over an input, write errors reported.
# Sourced by cli_test.sh (expect, contains, $cairn, $data, $work).

# one_line NAME: the last command's stderr is exactly one line starting with "cairn <subcommand>: ".
one_line() {
  if [ "$(wc -l <"$work/err.txt")" -eq 1 ] && grep -q '^cairn\( [a-z][a-z-]*\)*: ' "$work/err.txt"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $1 (stderr: $(head -c 400 "$work/err.txt"))"
  fi
}

# same NAME FILE TEXT: FILE holds exactly TEXT (and a newline).
same() {
  if [ "$(cat "$2")" = "$3" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $1 ($2 holds '$(head -c 200 "$2")', expected '$3')"
  fi
}

# no_temporaries NAME: no ".*.tmp-*" file is left in the work folder.
no_temporaries() {
  if [ -z "$(find "$work" -maxdepth 1 -name '.*.tmp-*' -print -quit)" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $1 (left $(find "$work" -maxdepth 1 -name '.*.tmp-*' | head -3))"
  fi
}

printf 'x,y\n0,0\n1,1\n5,5\n6,6\n0,1\n5,6\n' >out_points.csv
cp out_points.csv out_points_copy.csv

# ---- a write error is exit 1 with one line, not a silent exit 0 --------------------------------------
if [ -w /dev/full ]; then
  expect 1 "tree --output /dev/full" -- "$cairn" tree --input out_points.csv --output /dev/full
  one_line "tree --output /dev/full: one line"
  contains "tree --output /dev/full: says why" "$work/err.txt" "could not be written"
  expect 1 "tree to a full standard output" -- sh -c "\"$cairn\" tree --input out_points.csv >/dev/full"
  expect 1 "cluster --plot /dev/full" -- "$cairn" cluster --input out_points.csv --output out_labels.csv --plot /dev/full
  one_line "cluster --plot /dev/full: one line"
  expect 1 "JSON summary to a full standard output" -- sh -c "\"$cairn\" dbscan --input out_points.csv --eps 2 --min-points 2 >/dev/full"
fi

# ---- an output that names an input is refused before anything is written ------------------------------
expect 2 "tree --output = --input" -- "$cairn" tree --input out_points.csv --output out_points.csv
cmp -s out_points.csv out_points_copy.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: tree overwrote its input"; }
expect 2 "cluster --plot = --input" -- "$cairn" cluster --input out_points.csv --plot out_points.csv
cmp -s out_points.csv out_points_copy.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: cluster --plot overwrote its input"; }
[ ! -s "$work/out.txt" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: cluster wrote labels before refusing --plot"; }
expect 2 "kmeans --output = --input (another spelling)" -- "$cairn" kmeans --input out_points.csv --k 2 --output ./out_points.csv
cmp -s out_points.csv out_points_copy.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: kmeans overwrote its input"; }

# ---- a missing folder or a folder as the output: exit 2 naming the path ------------------------------
expect 2 "tree --output in a missing folder" -- "$cairn" tree --input out_points.csv --output no_such_folder/tree.csv
contains "missing folder named" "$work/err.txt" "no_such_folder/tree.csv"
mkdir -p out_folder
expect 2 "tree --output a folder" -- "$cairn" tree --input out_points.csv --output out_folder
no_temporaries "no temporary after refusals"

# ---- an error leaves the previous output as it was; success replaces it whole -------------------------
echo OLD >out_previous.csv
printf 'x,y\n0,0\n1,nan\n' >out_nan.csv
expect 2 "tree on bad input keeps the previous output" -- "$cairn" tree --input out_nan.csv --output out_previous.csv
same "previous output intact after an error" out_previous.csv OLD
expect 0 "tree replaces the previous output" -- "$cairn" tree --input out_points.csv --output out_previous.csv
contains "replaced output complete" out_previous.csv "^5,"
no_temporaries "no temporary after success"

# ---- killed mid-write: the previous file is intact or the new one complete, never a truncated mix ------
awk 'BEGIN { srand(7); print "score,label"; for (i = 0; i < 300000; i++) printf "%.6f,%d\n", rand(), (rand() < 0.5) }' >out_big.csv
for delay in 0.05 0.2 0.5; do
  echo OLD >out_killed.csv
  timeout -s KILL "$delay" "$cairn" roc --input out_big.csv --score score --label label --output out_killed.csv >/dev/null 2>&1
  first=$(head -1 out_killed.csv)
  if [ "$first" = "OLD" ] && [ "$(wc -l <out_killed.csv)" -eq 1 ]; then
    passed=$((passed + 1))
  elif [ "$first" = "threshold,fall_out,recall,precision" ] && [ "$(tail -1 out_killed.csv | cut -d, -f2,3)" = "1,1" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: roc killed after ${delay}s left a partial out_killed.csv ($(wc -l <out_killed.csv) lines)"
  fi
done
rm -f "$work"/.out_killed.csv.tmp-*  # a SIGKILL cannot clean up its temporary; it is never the output itself

# ---- every output is checked before anything is written: a plot into a missing folder leaves no CSV ----
rm -f out_first.csv
expect 2 "cluster --plot in a missing folder" -- "$cairn" cluster --input out_points.csv --output out_first.csv --plot no_such_folder/p.svg
[ ! -e out_first.csv ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: cluster wrote --output before refusing --plot"; }
