# `cairn vocab distances | build | assign | info | generate`; sourced by cli_test.sh (expect, contains, $cairn, $work).

# ---- distances on a hand-made table: set 7 = {(0,0), (1,0)}, set 3 = {(0,0)}, all at theta 1 -------------------
# Without the altitude penalty D(7, 3) = (0 + 1) / 2 = 0.5 and D(3, 7) = 0; rows in order of first appearance (7, 3).
printf 'set,theta,d0,d1\n7,1,0,0\n7,1,1,0\n3,1,0,0\n' >hand.csv
expect 0 "vocab distances none" -- "$cairn" vocab distances --features hand.csv --output d_none.csv --symmetrise none --no-altitude
contains "vocab distances none row 1" d_none.csv "^0,0.5$"
contains "vocab distances none row 2" d_none.csv "^0,0$"
contains "vocab distances JSON sets" out.txt '"sets": 2'
contains "vocab distances JSON labels" out.txt '"set_labels"'
expect 0 "vocab distances max" -- "$cairn" vocab distances --features hand.csv --output d_max.csv --symmetrise max --no-altitude
contains "vocab distances max row 2" d_max.csv "^0.5,0$"
expect 0 "vocab distances mean" -- "$cairn" vocab distances --features hand.csv --output d_mean.csv --symmetrise mean --no-altitude
contains "vocab distances mean" d_mean.csv "^0,0.25$"
expect 0 "vocab distances min" -- "$cairn" vocab distances --features hand.csv --output d_min.csv --symmetrise min --no-altitude
contains "vocab distances min" d_min.csv "^0,0$"
# With the penalty, equal angles multiply by f(0) = 1 + 4 exp(-7.5) = 1.0022125...
expect 0 "vocab distances altitude" -- "$cairn" vocab distances --features hand.csv --output d_alt.csv --symmetrise none
contains "vocab distances f(0)" d_alt.csv "^0,0.50110"
# Headerless: the first two columns are set and theta.
printf '7,1,0,0\n7,1,1,0\n3,1,0,0\n' >hand_noheader.csv
expect 0 "vocab distances headerless" -- "$cairn" vocab distances --features hand_noheader.csv --output d_nh.csv --symmetrise none --no-altitude
cmp -s d_none.csv d_nh.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: vocab distances headerless differs"; }

# ---- generate, build, info, assign ------------------------------------------------------------------
expect 0 "vocab generate" -- "$cairn" vocab generate --output feat.csv --truth feat_truth.csv --waypoints 4 --image-column
contains "vocab generate header" feat.csv "^set,image,theta,d0,d1,"
contains "vocab generate truth header" feat_truth.csv "^row,frame,object,instance,kind$"
contains "vocab generate JSON" out.txt '"sets"'
expect 0 "vocab build dbscan" -- "$cairn" vocab build --features feat.csv --epsilon 0.15 --words 60 --output v.bin
contains "vocab build JSON classes" out.txt '"classes"'
contains "vocab build JSON clustering" out.txt '"clustering": "dbscan"'
expect 0 "vocab build agglomerative" -- "$cairn" vocab build --features feat.csv --clustering agglomerative --threshold 0.2 --words 60 --output va.bin
contains "vocab build agglomerative JSON" out.txt '"linkage": "complete"'
expect 0 "vocab build kmeans" -- "$cairn" vocab build --features feat.csv --kmeans --words 40 --output vk.bin
contains "vocab build kmeans JSON" out.txt '"words": 40'
expect 0 "vocab info" -- "$cairn" vocab info --vocabulary v.bin
contains "vocab info version" out.txt '"format_version": 1'
contains "vocab info epsilon" out.txt '"epsilon": 0.15'
expect 0 "vocab assign" -- "$cairn" vocab assign --vocabulary v.bin --features feat.csv --match-threshold 0.3 --output assigned.csv --histograms h.csv
contains "vocab assign header" assigned.csv "^row,word,class,nearest,distance$"
contains "vocab assign JSON images by the image column" out.txt '"image_column": "image"'
frames=$(cut -d, -f2 feat.csv | tail -n +2 | sort -u | wc -l)
rows=$(wc -l <h.csv)
[ "$rows" -eq "$frames" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: vocab assign wrote $rows histograms for $frames frames"; }
# The histograms feed the surprise detector (dense, one row per image); sparse triples too.
expect 0 "vocab assign sparse" -- "$cairn" vocab assign --vocabulary v.bin --features feat.csv --histograms hs.csv --sparse
contains "vocab assign sparse header" hs.csv "^row,word,count$"
# Same result for any thread count; a vocabulary built twice is the same file.
expect 0 "vocab assign one thread" -- "$cairn" vocab assign --vocabulary v.bin --features feat.csv --match-threshold 0.3 --output assigned1.csv --threads 1
cmp -s assigned.csv assigned1.csv && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: vocab assign depends on the thread count"; }
expect 0 "vocab build again" -- "$cairn" vocab build --features feat.csv --epsilon 0.15 --words 60 --output v2.bin --threads 1
cmp -s v.bin v2.bin && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: vocab build is not reproducible"; }

# ---- bad input: one line on stderr, exit 2 ----------------------------------------------------------
expect 2 "vocab no subcommand" -- "$cairn" vocab
expect 2 "vocab distances no features" -- "$cairn" vocab distances --output x.csv
expect 2 "vocab distances no output" -- "$cairn" vocab distances --features hand.csv
expect 2 "vocab distances bad symmetrise" -- "$cairn" vocab distances --features hand.csv --output x.csv --symmetrise sideways
contains "vocab distances bad symmetrise message" err.txt "must be one of none, max, mean, min"
printf 'set,theta\n0,1\n' >no_descriptor.csv
expect 2 "vocab no descriptor column" -- "$cairn" vocab distances --features no_descriptor.csv --output x.csv
printf 'set,theta,d0\n0,nan,1\n' >nan_theta.csv
expect 2 "vocab theta NaN" -- "$cairn" vocab distances --features nan_theta.csv --output x.csv
printf 'set,theta,d0\n0.5,1,1\n' >fraction_set.csv
expect 2 "vocab fractional set" -- "$cairn" vocab distances --features fraction_set.csv --output x.csv
printf 'set,theta,d0,d1\n0,1,1,2\n0,1,1\n' >ragged_features.csv
expect 2 "vocab descriptors of different lengths" -- "$cairn" vocab distances --features ragged_features.csv --output x.csv
: >empty_features.csv
expect 2 "vocab empty features" -- "$cairn" vocab build --features empty_features.csv --output x.bin
expect 2 "vocab build K = 0" -- "$cairn" vocab build --features feat.csv --words 0 --output x.bin
expect 2 "vocab build negative epsilon" -- "$cairn" vocab build --features feat.csv --epsilon -1 --output x.bin
contains "vocab build negative epsilon message" err.txt "epsilon"
expect 2 "vocab build bad clustering" -- "$cairn" vocab build --features feat.csv --clustering spectral --output x.bin
expect 2 "vocab assign no vocabulary" -- "$cairn" vocab assign --features feat.csv
expect 2 "vocab assign missing vocabulary" -- "$cairn" vocab assign --vocabulary no_such.bin --features feat.csv
expect 2 "vocab assign bad threshold" -- "$cairn" vocab assign --vocabulary v.bin --features feat.csv --match-threshold abc
expect 2 "vocab assign wrong dimension" -- "$cairn" vocab assign --vocabulary v.bin --features hand.csv
# A corrupted vocabulary file: one byte flipped in the words, and a truncated file.
cp v.bin corrupt.bin
printf '\x55' | dd of=corrupt.bin bs=1 seek=200 conv=notrunc 2>/dev/null
expect 2 "vocab info corrupted" -- "$cairn" vocab info --vocabulary corrupt.bin
expect 2 "vocab assign corrupted" -- "$cairn" vocab assign --vocabulary corrupt.bin --features feat.csv
head -c 100 v.bin >truncated.bin
expect 2 "vocab info truncated" -- "$cairn" vocab info --vocabulary truncated.bin
expect 2 "vocab info not a vocabulary" -- "$cairn" vocab info --vocabulary hand.csv
