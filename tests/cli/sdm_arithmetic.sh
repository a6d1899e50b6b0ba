# `cairn sdm` on the arithmetic memory (byte vectors, L1 activation): the file it writes, recall, follow, info and
# bad input; sourced by cli_test.sh (expect, contains, $cairn, $work).

# A route of 25 views of 2 byte values, 20 apart in L1 (10 per value): with radius 4 the access balls of two views
# never meet, so each read returns the next view exactly (learning rate 1: a write leaves the datum).
awk 'BEGIN { for (t = 0; t < 25; t++) print 10 * t + 5 "," 250 - 10 * t }' >sdma_route.csv
sed -n 5p sdma_route.csv >sdma_cue.csv
expect 0 "sdm store arithmetic --sequence" -- "$cairn" sdm store --input sdma_route.csv --encoding arithmetic \
  --locations 20000 --radius 4 --rate 1 --sequence --seed 5 --output sdma_route.sdm
contains "sdm store arithmetic: 24 writes" out.txt '"writes": 24'
[ "$(head -c 8 sdma_route.sdm)" = "CAIRNASD" ] && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: sdm store arithmetic did not write the arithmetic SDM format"; }
expect 0 "sdm follow arithmetic" -- "$cairn" sdm follow --memory sdma_route.sdm --cue sdma_cue.csv \
  --output sdma_followed.csv
contains "sdm follow arithmetic reaches the end" out.txt '"stop": "end_of_sequence"'
contains "sdm follow arithmetic takes 20 steps" out.txt '"steps": 20'
tail -n +5 sdma_route.csv | cmp -s - sdma_followed.csv && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: sdm follow arithmetic views differ from the route"; }
expect 0 "sdm follow arithmetic --max-steps" -- "$cairn" sdm follow --memory sdma_route.sdm --cue sdma_cue.csv \
  --max-steps 3
contains "sdm follow arithmetic stops at the step limit" out.txt '"stop": "step_limit"'
printf '5,5\n' >sdma_far.csv
expect 0 "sdm follow arithmetic from a far cue" -- "$cairn" sdm follow --memory sdma_route.sdm --cue sdma_far.csv
contains "sdm follow arithmetic: lost" out.txt '"stop": "lost_too_far_from_every_view"'
expect 0 "sdm recall arithmetic route: successors" -- "$cairn" sdm recall --memory sdma_route.sdm \
  --input sdma_cue.csv --output sdma_next.csv
[ "$(cat sdma_next.csv)" = "$(sed -n 6p sdma_route.csv)" ] && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: sdm recall on an arithmetic route did not give the next view"; }
expect 0 "sdm info arithmetic route" -- "$cairn" sdm info --memory sdma_route.sdm
contains "sdm info arithmetic: encoding" out.txt '"encoding": "arithmetic"'
contains "sdm info arithmetic: sequence" out.txt '"sequence": true'
contains "sdm info arithmetic: items" out.txt '"items_stored": 25'
contains "sdm info arithmetic: radius" out.txt '"radius": 4'

# Items at their own addresses, recalled by iterated reads from cues one value off: the first read returns the
# item (every written location near the cue holds it), the second confirms the fixed point.
awk 'BEGIN { for (k = 0; k < 10; k++) print 25 * k + 5 "," 230 - 20 * k }' >sdma_items.csv
awk -F, '{ print $1 + 1 "," $2 }' sdma_items.csv >sdma_noisy.csv
expect 0 "sdm store arithmetic items" -- "$cairn" sdm store --input sdma_items.csv --encoding arithmetic \
  --locations 20000 --radius 4 --rate 1 --seed 6 --output sdma_items.sdm
expect 0 "sdm recall arithmetic --iterate" -- "$cairn" sdm recall --memory sdma_items.sdm --input sdma_noisy.csv \
  --iterate 5 --output sdma_recalled.csv
contains "sdm recall arithmetic converges" out.txt '"not_converged": 0'
cmp -s sdma_items.csv sdma_recalled.csv && passed=$((passed + 1)) ||
  { failed=$((failed + 1)); echo "FAILED: sdm recall arithmetic did not restore the items"; }
expect 0 "sdm recall arithmetic, one read" -- "$cairn" sdm recall --memory sdma_items.sdm --input sdma_noisy.csv \
  --output sdma_once.csv
contains "sdm recall arithmetic, one read: not a fixed point yet" out.txt '"not_converged": 10'
expect 0 "sdm info arithmetic items" -- "$cairn" sdm info --memory sdma_items.sdm
contains "sdm info arithmetic items: 10 stored" out.txt '"items_stored": 10'
contains "sdm info arithmetic items: not a sequence" out.txt '"sequence": false'

# Bad input: one line on stderr, exit 2.
expect 2 "sdm follow arithmetic items memory" -- "$cairn" sdm follow --memory sdma_items.sdm --cue sdma_cue.csv
contains "sdm follow arithmetic items memory message" err.txt 'was not stored with --sequence'
printf '1,2,3\n' >sdma_wide.csv
expect 2 "sdm recall arithmetic wrong width" -- "$cairn" sdm recall --memory sdma_items.sdm --input sdma_wide.csv \
  --output x.csv
contains "sdm recall arithmetic wrong width message" err.txt 'address.size() = 3: must equal address_values = 2'
expect 2 "sdm follow arithmetic wrong width" -- "$cairn" sdm follow --memory sdma_route.sdm --cue sdma_wide.csv
printf '300,1\n' >sdma_big.csv
expect 2 "sdm recall arithmetic value > 255" -- "$cairn" sdm recall --memory sdma_items.sdm --input sdma_big.csv \
  --output x.csv
contains "sdm recall arithmetic value message" err.txt 'must be in \[0, 255\]'
head -c 200 sdma_items.sdm >sdma_truncated.sdm
expect 2 "sdm info arithmetic truncated file" -- "$cairn" sdm info --memory sdma_truncated.sdm
contains "sdm info arithmetic truncated message" err.txt 'truncated'
expect 2 "sdm recall arithmetic --iterate 0" -- "$cairn" sdm recall --memory sdma_items.sdm --input sdma_noisy.csv \
  --iterate 0 --output x.csv
