# `cairn reinforce train` and `cairn reinforce demo`; sourced by cli_test.sh (expect, contains, $cairn, $data, $work).

# ---- cairn reinforce train ---------------------------------------------------------------------------
# Three tight blobs of 4 rows; 4 parameter indices (b = 2). Blob 1 wants index 3, blob 2 index 0, blob 3 index 2;
# every row's best reward is 1, so oracle_reward = 1, and case-based learning (exhaustive over 4 indices for each
# region's case) must reach it: mean_reward = 1.
printf 'x,y\n0,0\n0.2,0.1\n0.1,0.3\n0.3,0.2\n10,0\n10.2,0.1\n10.1,0.3\n10.3,0.2\n0,10\n0.2,10.1\n0.1,10.3\n0.3,10.2\n' >rf_features.csv
{
  echo 'r0,r1,r2,r3'
  for _ in 1 2 3 4; do echo '0.1,0.2,0.4,1'; done
  for _ in 1 2 3 4; do echo '1,0.4,0.2,0.1'; done
  for _ in 1 2 3 4; do echo '0.1,0.4,1,0.4'; done
} >rf_rewards.csv
expect 0 "reinforce train cbl" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_rewards.csv \
  --method cbl --k-min 2 --k-max 5 --output rf_choices.csv
contains "reinforce cbl method" out.txt '"method": "cbl"'
contains "reinforce cbl regions = 3 blobs" out.txt '"regions": 3'
contains "reinforce cbl reaches the oracle" out.txt '"mean_reward": 1.0'
contains "reinforce oracle reward" out.txt '"oracle_reward": 1.0'
contains "reinforce choices header" rf_choices.csv '^index,choice,reward$'
contains "reinforce choice of row 0 (blob 1 wants 3)" rf_choices.csv '^0,3,1$'
contains "reinforce choice of row 4 (blob 2 wants 0)" rf_choices.csv '^4,0,1$'
contains "reinforce choice of row 8 (blob 3 wants 2)" rf_choices.csv '^8,2,1$'
expect 0 "reinforce train local" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_rewards.csv \
  --k-min 2 --k-max 5 --sweeps 80 --seed 3 --test rf_features.csv --test-rewards rf_rewards.csv
contains "reinforce local method" out.txt '"method": "local"'
contains "reinforce local regions" out.txt '"regions": 3'
# Every region finds its blob's best index and stops at R_th = 1 long before the 80 sweeps.
contains "reinforce local sweeps" out.txt '"sweeps": '
contains "reinforce local learns every row's best index" out.txt '"mean_reward": 1.0'
contains "reinforce local test reward" out.txt '"test_mean_reward": 1.0'
contains "reinforce local test oracle" out.txt '"test_oracle_reward": 1.0'
contains "reinforce progress on stderr" err.txt 'region 0 sweep 1: mean reward'
expect 0 "reinforce train global" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_rewards.csv \
  --method global --sweeps 20
contains "reinforce global one region" out.txt '"regions": 1'
contains "reinforce global sweeps" out.txt '"sweeps": 20'
# Bad input: exit 2, one line.
printf 'r0,r1,r2\n' >rf_three.csv
for _ in 1 2 3 4 5 6 7 8 9 10 11 12; do echo '0,0,1' >>rf_three.csv; done
expect 2 "reinforce rewards not 2^b columns" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_three.csv
contains "reinforce 2^b message" err.txt 'must be a power of two'
sed 's/^0.1,0.2,0.4,1$/0.1,0.2,0.4,1.5/' rf_rewards.csv >rf_big.csv
expect 2 "reinforce reward above 1" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_big.csv
contains "reinforce reward range message" err.txt 'rewards must be in \[0, 1\]'
head -n 5 rf_rewards.csv >rf_short.csv
expect 2 "reinforce rows disagree" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_short.csv
expect 2 "reinforce empty K range" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_rewards.csv \
  --k-min 4 --k-max 3
contains "reinforce empty K range message" err.txt 'the range of K is empty'
expect 2 "reinforce bad method" -- "$cairn" reinforce train --input rf_features.csv --rewards rf_rewards.csv \
  --method bandit
printf 'x\n1\n2\n3\n' >rf_narrow.csv
expect 2 "reinforce test of another width" -- "$cairn" reinforce train --input rf_features.csv \
  --rewards rf_rewards.csv --test rf_narrow.csv --test-rewards rf_short.csv
expect 2 "reinforce --test without --test-rewards" -- "$cairn" reinforce train --input rf_features.csv \
  --rewards rf_rewards.csv --test rf_features.csv
expect 2 "reinforce missing rewards file" -- "$cairn" reinforce train --input rf_features.csv --rewards no_such.csv
expect 2 "reinforce no subcommand" -- "$cairn" reinforce

# ---- cairn reinforce demo ----------------------------------------------------------------------------
expect 0 "reinforce demo" -- "$cairn" reinforce demo --plot rf_curves.svg --threads 2
contains "reinforce demo local" out.txt '"method": "local"'
contains "reinforce demo global" out.txt '"method": "global"'
contains "reinforce demo cbl" out.txt '"method": "CBL"'
contains "reinforce demo default" out.txt '"method": "default"'
contains "reinforce demo test reward" out.txt '"test_mean_reward"'
contains "reinforce demo plot is SVG" rf_curves.svg '<svg'
