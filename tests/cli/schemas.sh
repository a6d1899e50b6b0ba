# Every subcommand's JSON summary against its JSON Schema (docs/schemas/<subcommand>.schema.json), validated by
# python3-jsonschema; sourced by cli_test.sh (expect, contains, $cairn, $data, $work). Makes its own inputs.

mkdir -p schemas && cd schemas || exit 1
rm -f ./*.json
# summary NAME WHERE -- COMMAND...: runs COMMAND (exit 0 expected) and keeps its summary, from stdout or stderr
# (WHERE), as NAME.N.json; NAME is the schema's name (roc, roc_compare, sdm_store, ...).
summary_count=0
summary() {
  local name=$1 where=$2
  shift 3
  expect 0 "schema run: $name" -- "$@"
  summary_count=$((summary_count + 1))
  if [ "$where" = stderr ]; then cp "$work/err.txt" "$name.$summary_count.json"; else cp "$work/out.txt" "$name.$summary_count.json"; fi
}

roc_data=$data/roc_discrepancy.csv
scene=$data/scene_1.csv
summary roc stdout -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --quiet
summary roc stdout -- "$cairn" roc --input "$roc_data" --score discrepancy_mm --label obstacle --zone zone \
  --reject 1:20:85 --bootstrap 50 --max-fpr 0.2 --weight u --quiet
summary roc_compare stdout -- "$cairn" roc compare --input "$roc_data" --score discrepancy_mm --score2 discrepancy_raw_mm \
  --label obstacle --quiet
summary cluster stdout -- "$cairn" cluster --input "$scene" --output c.csv
summary cluster stderr -- "$cairn" cluster --input "$scene" --standardize --preset paper
printf 'x,y,g\n0,0,a\n0,1,a\n1,0,a\n1,1,a\n9,9,b\n9,10,b\n10,9,b\n10,10,b\n' >truth.csv
summary cluster stdout -- "$cairn" cluster --input truth.csv --truth g --min-members 2 --output c.csv
summary kmeans stdout -- "$cairn" kmeans --input "$scene" --k 3 --output k.csv
summary kmeans stderr -- "$cairn" kmeans --input "$scene" --k 2
summary choose_k stdout -- "$cairn" choose-k --input "$scene" --k-max 4
summary dbscan stdout -- "$cairn" dbscan --input "$scene" --eps 0.5 --min-points 5
summary agglomerative stdout -- "$cairn" agglomerative --input "$scene" --clusters 3
summary agglomerative stdout -- "$cairn" agglomerative --input "$scene" --threshold 0.5 --linkage ward
summary reduce stdout -- "$cairn" reduce --input "$scene" --components 2 --output r.csv
summary reduce stdout -- "$cairn" reduce --input "$scene" --exclude x,y --method ica --components 3 --seed 1 --output r.csv
{
  echo "scene,$(head -1 "$scene")"
  for s in 1 2; do tail -n +2 "$data/scene_$s.csv" | sed "s/^/$s,/"; done
} >scenes.csv
printf 'scene,count\n1,2\n2,3\n' >counts.csv
summary train stdout -- "$cairn" train --input scenes.csv --scene-column scene --counts counts.csv --max-evaluations 20
printf 'w0,w1,w2,w3\n3,0,1,0\n2,1,0,0\n0,4,2,1\n1,1,1,0\n5,0,0,2\n0,2,3,0\n' >dcm.csv
summary dcm_fit stdout -- "$cairn" dcm fit --input dcm.csv
summary dcm_fit stdout -- "$cairn" dcm fit --input dcm.csv --method edcm
summary surprise_route stdout -- "$cairn" surprise route --output route.csv --visits 4 --seed 2
summary surprise stdout -- "$cairn" surprise --input route.csv --sparse --samples 10 --output s.csv
summary vocab_generate stdout -- "$cairn" vocab generate --output feat.csv --waypoints 3
summary vocab_distances stdout -- "$cairn" vocab distances --input feat.csv --output d.csv
summary vocab_build stdout -- "$cairn" vocab build --input feat.csv --epsilon 0.15 --words 30 --output v.bin
summary vocab_info stdout -- "$cairn" vocab info --vocabulary v.bin
summary vocab_assign stdout -- "$cairn" vocab assign --vocabulary v.bin --input feat.csv --output a.csv
awk 'BEGIN { srand(3); for (r = 0; r < 6; r++) { line = ""; for (c = 0; c < 64; c++) line = line (c ? "," : "") int(rand() * 2); print line } }' >bits.csv
head -1 bits.csv >cue.csv
summary sdm_store stdout -- "$cairn" sdm store --input bits.csv --locations 500 --radius 28 --output m.sdm
summary sdm_recall stdout -- "$cairn" sdm recall --memory m.sdm --input bits.csv --output recalled.csv
summary sdm_store stdout -- "$cairn" sdm store --input bits.csv --locations 500 --radius 28 --sequence --output seq.sdm
summary sdm_follow stdout -- "$cairn" sdm follow --memory seq.sdm --input cue.csv --max-steps 4 --output f.csv
summary sdm_info stdout -- "$cairn" sdm info --memory m.sdm
summary sdm_theory stdout -- "$cairn" sdm theory --bits 1000 --radius 451 --locations 1000
printf 'x,y\n0,0\n0.2,0.1\n0.1,0.3\n10,0\n10.2,0.1\n10.1,0.3\n' >rf.csv
printf 'r0,r1\n1,0\n1,0\n1,0\n0,1\n0,1\n0,1\n' >rf_rewards.csv
summary reinforce_train stdout -- "$cairn" reinforce train --input rf.csv --rewards rf_rewards.csv --method cbl --k-max 3 --sweeps 20
summary reinforce_demo stdout -- "$cairn" reinforce demo --plot ''

if /usr/bin/python3 -c 'import jsonschema' 2>/dev/null; then
  if /usr/bin/python3 "$src/tests/cli/validate_schemas.py" "$src/docs/schemas" . >"$work/schemas.txt" 2>&1; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: JSON summaries against docs/schemas:"
    sed 's/^/  /' "$work/schemas.txt"
  fi
else
  echo "SKIPPED: JSON Schema validation (python3-jsonschema is not installed: /usr/bin/python3 -c 'import jsonschema' fails)"
fi
cd "$work" || exit 1
