# Component subcommands of the `cairn` tool; sourced by cli_test.sh (expect, contains, $cairn, $data, $work).

# ---- cairn tree ------------------------------------------------------------------------------------
expect 0 "tree" -- "$cairn" tree --input "$data/scene_1.csv" --output tree.csv
contains "tree header" tree.csv "index,density,parent,edge_length,subtree_size"
rows=$(($(wc -l <tree.csv) - 1))
[ "$rows" -eq 300 ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: tree rows $rows != 300"; }
roots=$(awk -F, 'NR > 1 && $3 == -1' tree.csv | wc -l)
[ "$roots" -eq 1 ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: tree has $roots roots"; }
# The root's subtree is the whole set.
root_size=$(awk -F, 'NR > 1 && $3 == -1 {print $5}' tree.csv)
[ "$root_size" = "300" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: root subtree $root_size"; }
expect 0 "tree sum_inverse" -- "$cairn" tree --input "$data/scene_1.csv" --density sum_inverse --output tree2.csv
expect 2 "tree unknown density" -- "$cairn" tree --input "$data/scene_1.csv" --density nearest
# Three hand-checked points on a line: 0, 1, 3. Densities 1/4, 1/3, 1/5: point 1 is the root,
# point 0 hangs on it with length 1, point 2 with length 2.
printf 'x\n0\n1\n3\n' >line.csv
expect 0 "tree by hand" -- "$cairn" tree --input line.csv --output line_tree.csv
contains "tree by hand: point 0" line_tree.csv "^0,0.25,1,1,1$"
contains "tree by hand: root" line_tree.csv "^1,0.333333333333333[0-9]*,-1,0,3$"
contains "tree by hand: point 2" line_tree.csv "^2,0.2,1,2,1$"
# --precision float: the table in float and the float kernels. Densities and lengths are float-rounded, but on the
# bundled scene_1 (and on the hand-checked line, whose values are exact in float) the tree is the same.
expect 0 "tree float" -- "$cairn" tree --input "$data/scene_1.csv" --precision float --output tree_float.csv
expect 0 "tree double" -- "$cairn" tree --input "$data/scene_1.csv" --precision double --output tree_double.csv
cmp -s tree.csv tree_double.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: tree --precision double is not the default"; }
cut -d, -f1,3,5 tree_float.csv >tree_float_parents.csv
cut -d, -f1,3,5 tree_double.csv >tree_double_parents.csv
cmp -s tree_float_parents.csv tree_double_parents.csv && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: tree float and double parents differ on scene_1"; }
cmp -s tree_float.csv tree_double.csv && { failed=$((failed + 1)); echo "FAILED: tree float wrote double densities"; } ||
  passed=$((passed + 1))
expect 0 "tree by hand, float" -- "$cairn" tree --input line.csv --precision float --output line_tree_float.csv
contains "tree by hand, float: point 0" line_tree_float.csv "^0,0.25,1,1,1$"
contains "tree by hand, float: point 2" line_tree_float.csv "^2,0.2,1,2,1$"
expect 2 "tree bad precision" -- "$cairn" tree --input "$data/scene_1.csv" --precision half
contains "tree bad precision names the option" err.txt '--precision = "half": must be float or double'
printf 'x\n0\n1e300\n' >too_big_for_float.csv
expect 2 "tree value beyond float" -- "$cairn" tree --input too_big_for_float.csv --precision float
contains "tree value beyond float names the cell" err.txt 'points\[1\]\[0\] = 1.*e+300: does not fit in float'

# ---- cairn cluster ---------------------------------------------------------------------------------
expect 0 "cluster" -- "$cairn" cluster --input "$data/scene_3.csv" --output labels.csv --plot scene.svg
contains "cluster labels header" labels.csv "index,label"
contains "cluster JSON summary" out.txt '"clusters"'
contains "cluster plot is SVG" scene.svg "<svg"
expect 0 "cluster with inf L" -- "$cairn" cluster --input "$data/scene_3.csv" --L1 inf --L2 inf --passes 1
expect 2 "cluster bad L" -- "$cairn" cluster --input "$data/scene_3.csv" --L1 banana
expect 2 "cluster bad passes" -- "$cairn" cluster --input "$data/scene_3.csv" --passes 0
expect 2 "cluster missing params file" -- "$cairn" cluster --input "$data/scene_3.csv" --params no_such.json
printf '{"C1": 1, "bogus": 2}\n' >bad_params.json
expect 2 "cluster unknown params key" -- "$cairn" cluster --input "$data/scene_3.csv" --params bad_params.json
# float and double give the same clusters on the bundled scene_1 (3 clusters; checked when this test was written).
expect 0 "cluster float" -- "$cairn" cluster --input "$data/scene_1.csv" --precision float --output labels_float.csv
contains "cluster float in the summary" out.txt '"precision": "float"'
expect 0 "cluster double" -- "$cairn" cluster --input "$data/scene_1.csv" --precision double --output labels_double.csv
contains "cluster double in the summary" out.txt '"precision": "double"'
contains "cluster double: 3 clusters" out.txt '"clusters": 3'
cmp -s labels_float.csv labels_double.csv && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: cluster float and double labels differ on scene_1"; }
expect 2 "cluster bad precision" -- "$cairn" cluster --input "$data/scene_1.csv" --precision Float
contains "cluster bad precision names the option" err.txt 'cairn cluster: --precision = "Float": must be float or double'

# ---- cairn train -----------------------------------------------------------------------------------
{
  echo "scene,$(head -1 "$data/scene_1.csv")"
  for s in 1 2 3 4; do tail -n +2 "$data/scene_$s.csv" | sed "s/^/$s,/"; done
} >scenes.csv
expect 0 "train" -- "$cairn" train --input scenes.csv --scene-column scene --counts "$data/scene_counts.csv" \
  --max-evaluations 60 --seed 3 --output params.json --quiet
contains "train writes parameters" params.json '"min_members"'
contains "train JSON summary" out.txt '"training_error"'
contains "train JSON says why the search stopped" out.txt '"stop": "\(target_reached\|max_evaluations\|max_restarts\|no_new_points\)"'
expect 0 "cluster with trained params" -- "$cairn" cluster --input "$data/scene_2.csv" --params params.json
cp out.txt first_train.txt
"$cairn" train --input scenes.csv --scene-column scene --counts "$data/scene_counts.csv" --max-evaluations 60 \
  --seed 3 --output params2.json --quiet >/dev/null 2>&1
cmp -s params.json params2.json && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: train not reproducible"; }
printf 'scene,count\n1,2\n2,3\n' >short_counts.csv
expect 2 "train scene without count" -- "$cairn" train --input scenes.csv --scene-column scene --counts short_counts.csv
expect 2 "train unknown scene column" -- "$cairn" train --input scenes.csv --scene-column room --counts "$data/scene_counts.csv"

# ---- cairn roc -------------------------------------------------------------------------------------
roc_data=$data/roc_discrepancy.csv
expect 0 "roc" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --max-fpr 0.1 \
  --output roc.csv --plot roc.svg
for key in '"n"' '"positives"' '"negatives"' '"auc"' '"auc_se_hanley_mcneil"' '"auc_var_delong"' '"auc_ci_delong"' '"auc_ci_hanley_mcneil"' \
  '"partial_auc"' '"average_precision"' '"best_threshold"'; do
  contains "roc JSON key $key" out.txt "$key"
done
contains "roc curve columns" roc.csv "threshold,fall_out,recall,precision"
contains "roc plot is SVG" roc.svg "<svg"
expect 0 "roc zones" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --zone zone --reject 1:20:85
contains "roc zones JSON" out.txt '"zones"'
expect 0 "roc bootstrap" -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --bootstrap 50 --seed 4
cp out.txt boot1.txt
"$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --bootstrap 50 --seed 4 >boot2.txt 2>/dev/null
cmp -s boot1.txt boot2.txt && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: roc bootstrap not reproducible"; }
expect 0 "roc compare" -- "$cairn" roc compare --input "$roc_data" --score discrepancy_mm --score2 discrepancy_mm \
  --label obstacle
contains "roc compare JSON" out.txt '"auc2"'
printf 's,l\n0.1,0\n0.4,0\n0.35,1\n0.8,1\n' >tiny.csv
expect 0 "roc on a hand-counted vector" -- "$cairn" roc --input tiny.csv --score s --label l
contains "roc on a hand-counted vector: AUC 0.75" out.txt '"auc": 0.75'
printf 's,l\n0.1,1\n0.4,1\n' >one_class.csv
expect 2 "roc one class" -- "$cairn" roc --input one_class.csv --score s --label l
expect 2 "roc unknown column" -- "$cairn" roc --input tiny.csv --score nope --label l
expect 2 "roc bad max-fpr" -- "$cairn" roc --input tiny.csv --score s --label l --max-fpr 1.5
