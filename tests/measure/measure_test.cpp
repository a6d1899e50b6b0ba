// Tests for include/cairn/measure/ (contingency.hpp, pair_counting.hpp, segmentation.hpp): contingency table, pair
// counts, Rand and adjusted Rand index (hand-computed values and scikit-learn's adjusted_rand_score via
// scripts/fixtures/ari_sklearn.py), and the segmentation outcomes of Mundhenk et al. 2004 §3.1.
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cairn/measure.hpp"
#include "cairn/core/random.hpp"
#include "support/catch.hpp"

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

template <class T>
std::vector<T> parse_numbers(const std::string& text) {
  std::vector<T> values;
  std::istringstream in(text);
  T v;
  while (in >> v) values.push_back(v);
  return values;
}

/// Brute force over all pairs: the oracle for pair_counts.
cairn::PairCounts brute_force_pairs(const std::vector<int>& a, const std::vector<int>& b) {
  cairn::PairCounts c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const bool same_a = a[i] == a[j];
      const bool same_b = b[i] == b[j];
      if (same_a && same_b) ++c.same_same;
      if (same_a && !same_b) ++c.same_different;
      if (!same_a && same_b) ++c.different_same;
      if (!same_a && !same_b) ++c.different_different;
    }
  }
  return c;
}

}  // namespace

TEST_CASE("contingency_table: rows, columns, sparse cells and sums", "[validity]") {
  const std::vector<int> truth{2, 2, 2, -1, -1, 5};
  const std::vector<std::size_t> predicted{0, 0, 1, 1, 1, 1};
  const auto table = cairn::contingency_table(truth, predicted);
  CHECK(table.row_labels == std::vector<std::int64_t>{-1, 2, 5});
  CHECK(table.column_labels == std::vector<std::int64_t>{0, 1});
  CHECK(table.total == 6);
  CHECK(table.row_sums == std::vector<std::size_t>{2, 3, 1});
  CHECK(table.column_sums == std::vector<std::size_t>{2, 4});
  REQUIRE(table.cells.size() == 4);
  CHECK(table.count(0, 0) == 0);
  CHECK(table.count(0, 1) == 2);
  CHECK(table.count(1, 0) == 2);
  CHECK(table.count(1, 1) == 1);
  CHECK(table.count(2, 1) == 1);
  CHECK(table.count(2, 0) == 0);
}

TEST_CASE("adjusted_rand_index: hand-computed values", "[validity]") {
  // Contingency rows {2,1,0}, {0,2,1}, {0,0,3}: Σ C(n_ij,2) = 5, rows 9, columns 1+3+6 = 10, C(9,2) = 36.
  // ARI = (5 − 9·10/36) / ((9 + 10)/2 − 9·10/36) = 2.5 / 7; Rand = (5 + 22) / 36 = 0.75.
  const std::vector<int> truth{0, 0, 0, 1, 1, 1, 2, 2, 2};
  const std::vector<int> predicted{0, 0, 1, 1, 1, 2, 2, 2, 2};
  const auto pairs = cairn::pair_counts(truth, predicted);
  CHECK(pairs.same_same == 5);
  CHECK(pairs.same_different == 4);
  CHECK(pairs.different_same == 5);
  CHECK(pairs.different_different == 22);
  CHECK(cairn::adjusted_rand_index(truth, predicted) == Approx(2.5 / 7.0).epsilon(1e-15));
  CHECK(cairn::rand_index(pairs) == Approx(0.75).epsilon(1e-15));

  SECTION("a renaming of the labels does not change the index") {
    const std::vector<long> renamed{7, 7, -4, -4, -4, 0, 0, 0, 0};
    CHECK(cairn::adjusted_rand_index(truth, renamed) == cairn::adjusted_rand_index(truth, predicted));
    CHECK(cairn::adjusted_rand_index(truth, truth) == 1.0);
  }
  SECTION("degenerate partitions follow scikit-learn's convention") {
    const std::vector<int> one_cluster(6, 4);
    const std::vector<int> singletons{0, 1, 2, 3, 4, 5};
    CHECK(cairn::adjusted_rand_index(one_cluster, one_cluster) == 1.0);
    CHECK(cairn::adjusted_rand_index(singletons, singletons) == 1.0);
    CHECK(cairn::adjusted_rand_index(one_cluster, singletons) == 0.0);
    CHECK(cairn::adjusted_rand_index(std::vector<int>{3}, std::vector<int>{9}) == 1.0);
  }
  SECTION("the symmetric opposite of a split: ARI = −0.5 bound reached by 2×2 anti-diagonal") {
    // truth {0,0,1,1}, predicted {0,1,0,1}: TP = 0, FN = 2, FP = 2, TN = 2 → 2(0 − 4)/((2)(4) + (2)(4)) = −0.5.
    CHECK(cairn::adjusted_rand_index(std::vector<int>{0, 0, 1, 1}, std::vector<int>{0, 1, 0, 1}) == -0.5);
  }
}

TEST_CASE("pair_counts equals a brute-force pair oracle on random labellings", "[validity]") {
  std::uint64_t state = 12345;
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial) * 7;
    std::vector<int> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = static_cast<int>(cairn::splitmix64(state) % (1 + static_cast<std::uint64_t>(trial % 5)));
      b[i] = static_cast<int>(cairn::splitmix64(state) % (1 + static_cast<std::uint64_t>(trial % 7))) - 2;
    }
    const auto fast = cairn::pair_counts(a, b);
    const auto slow = brute_force_pairs(a, b);
    INFO("trial " << trial << " n " << n);
    CHECK(fast.same_same == slow.same_same);
    CHECK(fast.same_different == slow.same_different);
    CHECK(fast.different_same == slow.different_same);
    CHECK(fast.different_different == slow.different_different);
  }
}

TEST_CASE("adjusted_rand_index equals scikit-learn's adjusted_rand_score (tests/fixtures/ari_sklearn.csv)",
          "[validity]") {
  std::ifstream in(CAIRN_SOURCE_DIR "/tests/fixtures/ari_sklearn.csv");
  REQUIRE(in.good());
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split(line, ';');
    REQUIRE(fields.size() == 6);
    const auto truth = parse_numbers<long long>(fields[1]);
    const auto predicted = parse_numbers<long long>(fields[2]);
    const double sklearn_ari = std::stod(fields[3]);
    const double sklearn_rand = std::stod(fields[4]);
    const auto ordered = parse_numbers<std::uint64_t>(fields[5]);  // C00 C01 C10 C11 over ordered pairs
    REQUIRE(ordered.size() == 4);
    INFO(fields[0]);
    const auto pairs = cairn::pair_counts(truth, predicted);
    CHECK(2 * pairs.different_different == ordered[0]);
    CHECK(2 * pairs.different_same == ordered[1]);
    CHECK(2 * pairs.same_different == ordered[2]);
    CHECK(2 * pairs.same_same == ordered[3]);
    CHECK(cairn::adjusted_rand_index(truth, predicted) == Approx(sklearn_ari).margin(1e-14));
    CHECK(cairn::rand_index(pairs) == Approx(sklearn_rand).margin(1e-14));
    ++cases;
  }
  CHECK(cases >= 15);
}

TEST_CASE("validity indices accept Eigen vectors and reject bad input", "[validity]") {
  Eigen::VectorXi truth(4);
  truth << 0, 0, 1, 1;
  Eigen::Matrix<long, Eigen::Dynamic, 1> predicted(4);
  predicted << 3, 3, 3, 1;
  const std::vector<int> same_truth{0, 0, 1, 1};
  const std::vector<long> same_predicted{3, 3, 3, 1};
  CHECK(cairn::adjusted_rand_index(truth, predicted) == cairn::adjusted_rand_index(same_truth, same_predicted));

  const std::vector<int> empty;
  CHECK_THROWS_AS(cairn::adjusted_rand_index(empty, empty), cairn::invalid_input);
  CHECK_THROWS_WITH(cairn::adjusted_rand_index(same_truth, std::vector<int>{1, 2, 3}),
                    Catch::Contains("cairn::contingency_table") && Catch::Contains("predicted.size() = 3") &&
                        Catch::Contains("truth.size() = 4"));
  CHECK_THROWS_WITH(cairn::count_segmentation_outcomes(same_truth, same_truth, {.part_share = 0.0}),
                    Catch::Contains("part_share = 0"));
  CHECK_THROWS_AS(cairn::count_segmentation_outcomes(same_truth, same_truth, {.part_share = 1.5}),
                  cairn::invalid_input);
}

TEST_CASE("segmentation outcomes: exact, split in two, merged, split in three or more", "[validity]") {
  // Object 0: 10 items all in cluster 0 → exact (cluster 0 holds nothing of any other object).
  // Object 1: 10 items, 6 in cluster 1 and 4 in cluster 2 → split in two (40 % ≥ 20 %).
  // Objects 2 and 3: 5 + 5 items together in cluster 3 → both merged.
  // Object 4: 10 items as 4 + 3 + 3 in clusters 4, 5, 6 → split in three or more.
  // Object 5: 10 items, 9 in cluster 7 and 1 in cluster 0 (10 % < 20 %) → exact; the stray item does not make
  //           cluster 0 a part of object 5, so object 0 stays exact too.
  // Object 6: 10 items in 10 singleton clusters → no part at all → split in three or more.
  std::vector<int> truth, predicted;
  auto add = [&](int object, int cluster, int count) {
    for (int i = 0; i < count; ++i) {
      truth.push_back(object);
      predicted.push_back(cluster);
    }
  };
  add(0, 0, 10);
  add(1, 1, 6);
  add(1, 2, 4);
  add(2, 3, 5);
  add(3, 3, 5);
  add(4, 4, 4);
  add(4, 5, 3);
  add(4, 6, 3);
  add(5, 7, 9);
  add(5, 0, 1);
  for (int c = 0; c < 10; ++c) add(6, 100 + c, 1);
  const auto outcomes = cairn::segmentation_outcomes(cairn::contingency_table(truth, predicted));
  using O = cairn::SegmentationOutcome;
  CHECK(outcomes == std::vector<O>{O::exact, O::split_in_two, O::merged, O::merged, O::split_in_three_or_more, O::exact,
                                   O::split_in_three_or_more});
  const auto counts = cairn::count_segmentation_outcomes(truth, predicted);
  CHECK(counts.exact == 2);
  CHECK(counts.split_in_two == 1);
  CHECK(counts.merged == 2);
  CHECK(counts.split_in_three_or_more == 2);
  CHECK(counts.total() == 7);

  SECTION("a larger part share turns the small fragments into noise") {
    // part_share 0.45: object 1's 4-item fragment (40 %) is no longer a part → exact; object 4 keeps no part at
    // all (40 % and 30 % < 45 %) → split in three or more; objects 2 and 3 (100 % each in cluster 3) stay merged.
    const auto strict = cairn::count_segmentation_outcomes(truth, predicted, {.part_share = 0.45});
    CHECK(strict.exact == 3);
    CHECK(strict.split_in_two == 0);
    CHECK(strict.merged == 2);
    CHECK(strict.split_in_three_or_more == 2);
  }
}
