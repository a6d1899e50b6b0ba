# The tool's one grammar: the shared options (--input, --output, --delimiter, --exclude, --threads, --seed, --quiet,
# --max-memory), messages in the user's words with one prefix, labels that may be words, the columns in use only;
# sourced by cli_test.sh (expect, contains, $cairn, $data, $work).

# not_contains NAME FILE TEXT: FILE does not contain TEXT.
not_contains() {
  if grep -q -- "$3" "$2"; then
    failed=$((failed + 1))
    echo "FAILED: $1 ($2 contains '$3')"
  else
    passed=$((passed + 1))
  fi
}

# check NAME CONDITION...: a shell test.
check() {
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $name"; fi
}

scene=$data/scene_1.csv
roc_data=$data/roc_discrepancy.csv

# ---- one prefix, the subcommand's name -----------------------------------------------------------------
expect 2 "prefix names the subcommand" -- "$cairn" kmeans --input no_such.csv --k 2
contains "prefix is cairn kmeans" err.txt '^cairn kmeans: '
expect 2 "nested subcommand prefix" -- "$cairn" roc compare --input no_such.csv --score a --score2 b --label c
contains "prefix is cairn roc compare" err.txt '^cairn roc compare: '

# ---- unknown subcommands and misspelled flags -------------------------------------------------------------
reliability_row cli.tool.unknown_subcommand
expect 2 "unknown subcommand" -- "$cairn" clustr --input x.csv
contains "unknown subcommand says so" err.txt 'is not a cairn subcommand'
contains "unknown subcommand: did you mean" err.txt 'did you mean "cluster"?'
not_contains "unknown subcommand is not 'a subcommand is required'" err.txt 'A subcommand is required'
expect 2 "unknown nested subcommand" -- "$cairn" vocab biild
contains "unknown nested subcommand: did you mean" err.txt '^cairn vocab: subcommand = "biild": is not a subcommand of cairn vocab; did you mean "build"?'
reliability_row cli.tool.unknown_option
expect 2 "misspelled flag" -- "$cairn" roc --inptu "$roc_data" --score discrepancy_mm --label obstacle
contains "misspelled flag named" err.txt 'unknown option --inptu'
contains "misspelled flag: did you mean" err.txt 'did you mean "--input"?'
reliability_row cli.roc.unknown_column
expect 2 "misspelled column" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacel
contains "misspelled column: the flag" err.txt '^cairn roc: --label = "obstacel": no such column'
contains "misspelled column: did you mean" err.txt 'did you mean "obstacle"?'
expect 2 "misspelled exclude column" -- "$cairn" cluster --input "$scene" --exclude X
contains "misspelled exclude: did you mean" err.txt '--exclude = "X": no such column.*did you mean "x"?'
expect 2 "a subcommand is required" -- "$cairn" dcm
contains "needs a subcommand lists them" err.txt '^cairn dcm: needs a subcommand: fit'

# ---- --threads: capped at the hardware's threads, with a note unless --quiet -------------------------------
reliability_row cli.tool.threads_huge
expect 0 "threads above the hardware" -- "$cairn" kmeans --input "$scene" --k 2 --threads 100000 --output km.csv
contains "threads capped: a note" err.txt '^cairn kmeans: note: --threads 100000 is more than the [0-9]* hardware threads'
expect 0 "threads capped quietly" -- "$cairn" kmeans --input "$scene" --k 2 --threads 100000 --output km.csv --quiet
check "--quiet: nothing on stderr" test ! -s err.txt
reliability_row cli.tool.threads_negative
expect 2 "threads negative" -- "$cairn" tree --input "$scene" --threads -1
contains "threads negative: our words" err.txt '^cairn tree: --threads = "-1": must be a whole number >= 0$'
not_contains "threads negative: no 309-digit number" err.txt '17976931348623157'

# ---- --seed: negative is an error, not a wrap -------------------------------------------------------------
reliability_row cli.tool.seed_negative
expect 2 "seed -1" -- "$cairn" kmeans --input "$scene" --k 2 --seed -1
contains "seed -1 named" err.txt '^cairn kmeans: --seed = "-1": must be a whole number >= 0$'
expect 2 "seed in hex" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --seed 0x10
expect 0 "seed 2^64-1" -- "$cairn" kmeans --input "$scene" --k 2 --seed 18446744073709551615 --output km.csv
expect 2 "seed 2^64" -- "$cairn" kmeans --input "$scene" --k 2 --seed 18446744073709551616
contains "seed 2^64 is too large" err.txt 'is too large'

# ---- bounds that match the parameter files -----------------------------------------------------------------
expect 2 "passes 0" -- "$cairn" cluster --input "$scene" --passes 0
contains "passes 0: our words" err.txt '^cairn cluster: --passes = "0": must be a whole number from 1 to 1000$'
not_contains "passes 0: no CLI11 range text" err.txt 'not in range'
expect 2 "passes 1000000" -- "$cairn" cluster --input "$scene" --passes 1000000
contains "passes 1000000 bounded as in the params JSON" err.txt 'from 1 to 1000'
expect 2 "train passes 0" -- "$cairn" train --input x.csv --scene-column s --counts c.csv --passes 0
contains "train passes 0: our words" err.txt '^cairn train: --passes = "0": must be a whole number from 1 to 1000$'
expect 2 "bootstrap 20000000" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --bootstrap 20000000
contains "bootstrap bounded" err.txt '^cairn roc: --bootstrap = "20000000": must be a whole number from 0 to 1000000$'
reliability_row cli.roc.bootstrap_negative
expect 2 "bootstrap -1" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --bootstrap -1
contains "bootstrap -1: not an internal error" err.txt '^cairn roc: --bootstrap = "-1": must be a whole number'
expect 2 "k -1" -- "$cairn" kmeans --input "$scene" --k -1
contains "k -1 named" err.txt '^cairn kmeans: --k = "-1": must be a whole number >= 0$'

# ---- parameter files and folders that are not what they should be (exit 2, never "internal error") --------
mkdir -p params_dir
reliability_row cli.cluster.params_directory
expect 2 "params is a directory" -- "$cairn" cluster --input "$scene" --params params_dir
contains "params directory said" err.txt '^cairn cluster: --params = "params_dir": is a directory'
printf '{"C1": 1e400}\n' >huge_params.json
reliability_row cli.cluster.params_out_of_range
expect 2 "params with 1e400" -- "$cairn" cluster --input "$scene" --params huge_params.json
contains "params 1e400 said" err.txt 'out of the range of double'
not_contains "params 1e400: no internal error" err.txt 'internal error'
printf '{"passes": 1000000}\n' >many_passes.json
reliability_row cli.cluster.params_passes_huge
expect 2 "params passes 1000000" -- "$cairn" cluster --input "$scene" --params many_passes.json
: >not_a_folder
reliability_row cli.demo.output_dir_file
expect 2 "demo output-dir is a file" -- "$cairn" demo --output-dir not_a_folder
contains "demo output-dir said" err.txt '^cairn demo: --output-dir = "not_a_folder": is a file, not a folder'

# ---- --delimiter: , (default), ; and tab for every CSV input ---------------------------------------------
awk -F, 'BEGIN{OFS=";"} {$1=$1; print}' "$roc_data" >roc_semicolon.csv
awk -F, 'BEGIN{OFS="\t"} {$1=$1; print}' "$roc_data" >roc_tab.tsv
expect 0 "roc comma" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle
grep '"auc"' out.txt >auc_comma.txt
expect 0 "roc semicolon" -- "$cairn" roc --input roc_semicolon.csv --delimiter ';' --score discrepancy_mm --label obstacle
grep '"auc"' out.txt >auc_semicolon.txt
check "roc semicolon = comma" cmp -s auc_comma.txt auc_semicolon.txt
expect 0 "roc tab" -- "$cairn" roc --input roc_tab.tsv --delimiter '\t' --score discrepancy_mm --label obstacle
grep '"auc"' out.txt >auc_tab.txt
check "roc tab = comma" cmp -s auc_comma.txt auc_tab.txt
expect 0 "roc tab by name" -- "$cairn" roc --input roc_tab.tsv --delimiter tab --score discrepancy_mm --label obstacle
expect 2 "roc semicolon file read as comma" -- "$cairn" roc --input roc_semicolon.csv --score discrepancy_mm --label obstacle
awk -F, 'BEGIN{OFS=";"} {$1=$1; print}' "$scene" >scene_semicolon.csv
expect 0 "cluster semicolon" -- "$cairn" cluster --input scene_semicolon.csv --delimiter ';' --output labels_semi.csv
expect 0 "cluster comma" -- "$cairn" cluster --input "$scene" --output labels_comma.csv
check "cluster semicolon = comma" cmp -s labels_semi.csv labels_comma.csv
expect 2 "bad delimiter" -- "$cairn" cluster --input "$scene" --delimiter ab
contains "bad delimiter named" err.txt '^cairn cluster: --delimiter = "ab": must be one character'

# ---- --output -: standard output, never a file named "-" ------------------------------------------------
rm -f ./-
expect 0 "cluster --output -" -- "$cairn" cluster --input "$scene" --output -
contains "cluster --output -: labels on stdout" out.txt '^index,label$'
contains "cluster --output -: summary on stderr" err.txt '"clusters"'
check "no file named -" test ! -e ./-
expect 0 "roc --output -" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --output -
contains "roc --output -: curve on stdout" out.txt '^threshold,fall_out,recall,precision$'
contains "roc --output -: summary on stderr" err.txt '"auc"'
expect 0 "dbscan --output -" -- "$cairn" dbscan --input "$scene" --eps 0.5 --min-points 5 --output -
contains "dbscan --output -: labels on stdout" out.txt '^index,label$'
check "still no file named -" test ! -e ./-

# ---- messages: control bytes and NUL escaped, never raw nor cut ------------------------------------------
printf 'a,b\n1,2\n3,x\000y\033z\n' >nul_cell.csv
reliability_row cli.cluster.control_bytes
expect 2 "NUL in a cell" -- "$cairn" cluster --input nul_cell.csv
contains "NUL shown escaped, message not cut" err.txt 'x\\0y\\x1bz'
check "no raw escape byte on stderr" bash -c "! grep -q $'\\033' err.txt"

# ---- labels: --positive, words, mixed -1/0/1 -------------------------------------------------------------
reliability_row cli.roc.positive_absent
expect 2 "positive never occurs" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --positive 7
contains "positive 7 never occurs" err.txt '^cairn roc: --positive = "7": never occurs in the --label column "obstacle"'
contains "positive 7 lists the values" err.txt 'values: "0", "1"'
printf 's,y\n0.1,-1\n0.4,0\n0.35,1\n0.8,1\n' >mixed_labels.csv
reliability_row cli.roc.mixed_labels
expect 2 "mixed -1/0/1 labels" -- "$cairn" roc --input mixed_labels.csv --score s --label y
contains "mixed labels rejected" err.txt 'holds -1, 0 and 1'
printf 'id,radius,texture,diagnosis\na,1.0,2.0,benign\nb,2.0,1.5,malignant\nc,1.5,1.0,benign\nd,3.0,2.5,malignant\ne,0.5,0.5,benign\n' >words.csv
expect 0 "roc with word labels" -- "$cairn" roc --input words.csv --score radius --label diagnosis --positive malignant
contains "word labels: AUC 1" out.txt '"auc": 1.0'
contains "word labels: 2 positives" out.txt '"positives": 2'
reliability_row cli.roc.text_labels_without_positive
expect 2 "word labels without --positive" -- "$cairn" roc --input words.csv --score radius --label diagnosis
contains "word labels: asks for --positive" err.txt 'labels are text; name the positive class with --positive VALUE (values: "benign", "malignant")'
expect 2 "word labels: positive misspelled" -- "$cairn" roc --input words.csv --score radius --label diagnosis --positive malignnat
contains "positive misspelled: did you mean" err.txt 'did you mean "malignant"?'

# ---- only the columns in use are parsed ---------------------------------------------------------------
expect 0 "kmeans excludes text columns" -- "$cairn" kmeans --input words.csv --exclude id,diagnosis --k 2 --output w.csv
contains "kmeans on the numeric columns" out.txt '"dimension": 2'
expect 0 "cluster excludes a text column" -- "$cairn" cluster --input words.csv --exclude id,diagnosis --output w.csv
reliability_row cli.cluster.text_in_used_column
expect 2 "cluster with a text column in use" -- "$cairn" cluster --input words.csv --exclude id
contains "text in a used column: row and column" err.txt 'words.csv:2:[0-9]*: field 4 (column "diagnosis") = "benign": not a number'
expect 0 "cluster --truth with words" -- "$cairn" cluster --input words.csv --exclude id --truth diagnosis --output w.csv
contains "truth: ARI in the summary" out.txt '"adjusted_rand_index"'
contains "truth: not a feature" out.txt '"dimension": 2'
# Two groups with their truth: the printed ARI is scikit-learn's adjusted_rand_score of the labels written.
awk 'BEGIN{print "x,y,group"; for(i=0;i<40;i++){print i%7*0.01 "," int(i/7)*0.01 ",left"; print 10+i%7*0.01 "," int(i/7)*0.01 ",right"}}' >two_groups.csv
expect 0 "cluster truth on two groups" -- "$cairn" cluster --input two_groups.csv --truth group --min-members 5 --output g.csv
if /usr/bin/python3 -c 'import sklearn' 2>/dev/null; then
  check "two groups: the ARI is scikit-learn's" /usr/bin/python3 - two_groups.csv g.csv out.txt <<'PY'
import csv, json, sys
from sklearn.metrics import adjusted_rand_score
truth = [r["group"] for r in csv.DictReader(open(sys.argv[1]))]
labels = [int(r["label"]) for r in csv.DictReader(open(sys.argv[2]))]
printed = json.load(open(sys.argv[3]))["truth"]["adjusted_rand_index"]
sys.exit(0 if abs(printed - adjusted_rand_score(truth, labels)) < 1e-12 and printed < 1 else 1)
PY
fi
expect 2 "truth misspelled" -- "$cairn" cluster --input two_groups.csv --truth grpup
contains "truth misspelled: did you mean" err.txt '^cairn cluster: --truth = "grpup": no such column.*did you mean "group"?'

# ---- --reject on a zone that does not exist -------------------------------------------------------------
reliability_row cli.roc.reject_missing_zone
expect 2 "reject on a missing zone" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --zone zone --reject 9:20:85
contains "reject: the zone does not occur" err.txt 'zone 9 does not occur in the --zone column "zone"'
expect 0 "reject on a zone that exists" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --zone zone --reject 1:20:85

# ---- roc --direction auto|higher|lower -------------------------------------------------------------------
printf 'distance,hit\n1,1\n2,1\n3,0\n4,1\n5,0\n6,0\n' >lower.csv
expect 0 "direction auto picks lower" -- "$cairn" roc --input lower.csv --score distance --label hit
contains "direction auto: said on stderr" err.txt '^cairn roc: note: --direction auto: lower --score distance means positive'
contains "direction auto: in the summary" out.txt '"direction": "lower"'
# Positives 1, 2, 4 against negatives 3, 5, 6 with low = positive: 8 of 9 pairs ordered, AUC 8/9.
contains "direction auto: AUC 8/9" out.txt '"auc": 0.888888888888888'
expect 0 "direction higher" -- "$cairn" roc --input lower.csv --score distance --label hit --direction higher
contains "direction higher: AUC 1/9" out.txt '"auc": 0.111111111111111'
check "direction given: no note" test ! -s err.txt
expect 0 "direction auto quiet" -- "$cairn" roc --input lower.csv --score distance --label hit --quiet
check "direction auto quiet: no note" test ! -s err.txt
expect 0 "lower-is-positive alias" -- "$cairn" roc --input lower.csv --score distance --label hit --lower-is-positive
contains "lower-is-positive = direction lower" out.txt '"direction": "lower"'
expect 2 "direction misspelled" -- "$cairn" roc --input lower.csv --score distance --label hit --direction up

# ---- cluster --standardize, --preset paper -----------------------------------------------------------
# y scaled by 1000 dominates the distances; z-scored, the result equals the unscaled file's.
awk -F, 'NR == 1 {print; next} {OFS=","; $2 = $2 * 1000; print}' two_groups.csv >two_groups_scaled.csv
expect 0 "standardize" -- "$cairn" cluster --input two_groups_scaled.csv --truth group --standardize --min-members 5 --output g1.csv
contains "standardize said in the summary" out.txt '"standardized": true'
expect 0 "standardize unscaled" -- "$cairn" cluster --input two_groups.csv --truth group --standardize --min-members 5 --output g2.csv
check "standardize: scale does not matter" cmp -s g1.csv g2.csv
expect 0 "preset paper" -- "$cairn" cluster --input "$scene" --preset paper --output p.csv
contains "preset paper in the summary" out.txt '"preset": "paper"'
contains "preset paper: C1 1.5" out.txt '"C1": 1.5'
contains "preset paper: min_members 10" out.txt '"min_members": 10.0'
expect 2 "preset misspelled" -- "$cairn" cluster --input "$scene" --preset papr
contains "preset misspelled: did you mean" err.txt 'did you mean "paper"?'

# ---- --max-memory -------------------------------------------------------------------------------------
reliability_row cli.cluster.max_memory
expect 2 "max-memory too small for the input" -- "$cairn" cluster --input "$scene" --max-memory 1000
contains "max-memory: the size and the limit" err.txt '^cairn cluster: memory to read .*scene_1.csv of .* exceeds the memory limit of 1.0 kB'
expect 0 "max-memory 4G" -- "$cairn" cluster --input "$scene" --max-memory 4G --output m.csv
expect 0 "max-memory 500M" -- "$cairn" kmeans --input "$scene" --k 2 --max-memory 500M --output m.csv
expect 2 "max-memory not a size" -- "$cairn" cluster --input "$scene" --max-memory lots
contains "max-memory: our words" err.txt '^cairn cluster: --max-memory = "lots": must be a size such as 4G'

# ---- progress: only on a terminal, never under --quiet -----------------------------------------------
# scenes.csv is written by components.sh (the four bundled scenes with a scene column).
train_args="--input scenes.csv --scene-column scene --counts $data/scene_counts.csv --max-evaluations 30"
expect 0 "train: no progress off a terminal" -- "$cairn" train $train_args
check "train off a terminal: stderr empty" test ! -s err.txt
if command -v script >/dev/null 2>&1; then
  script -qec "$cairn train $train_args >/dev/null" tty.txt >/dev/null 2>&1
  contains "train on a terminal: progress with a total" tty.txt 'cairn train: evaluation [0-9]*/30'
  script -qec "$cairn train $train_args --quiet >/dev/null" tty_quiet.txt >/dev/null 2>&1
  not_contains "train on a terminal, --quiet: no progress" tty_quiet.txt 'evaluation [0-9]'
fi
