// Rows of docs/reliability.md for the measures (contingency tables, pair counting, entropy, segmentation outcomes,
// scatter and validity indices): each TEST_CASE is named by its row id and asserts the documented outcome.
#include <cairn/measure.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

const std::vector<int> truth{0, 0, 0, 1, 1, 1};
const std::vector<int> predicted{0, 0, 1, 1, 2, 2};

Eigen::MatrixXd six_points() {
  Eigen::MatrixXd x(6, 2);
  x << 0.0, 0.0, 0.1, 0.0, 0.0, 0.1, 5.0, 5.0, 5.1, 5.0, 5.0, 5.1;
  return x;
}

// A table of `rows` diagonal cells of `count` items each (labellings that agree), built without the items.
cairn::ContingencyTable diagonal_table(std::size_t rows, std::size_t count) {
  cairn::ContingencyTable table;
  for (std::size_t r = 0; r < rows; ++r) {
    table.cells.push_back({r, r, count});
    table.row_sums.push_back(count);
    table.column_sums.push_back(count);
    table.row_labels.push_back(static_cast<std::int64_t>(r));
    table.column_labels.push_back(static_cast<std::int64_t>(r));
  }
  table.total = rows * count;
  return table;
}

}  // namespace

// input: no labels
TEST_CASE("lib.measure.contingency_table.empty: a table of no labels throws", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::contingency_table(std::vector<int>{}, std::vector<int>{}); }) ==
        "invalid_input: cairn::contingency_table: truth: must not be empty");
}

// input: 6 truth labels, 3 predicted
TEST_CASE("lib.measure.contingency_table.size_mismatch: labellings of different lengths throw",
          "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::contingency_table(truth, std::vector<int>{0, 1, 2});
        }) == "invalid_input: cairn::contingency_table: predicted.size() = 3: must equal truth.size() = 6");
}

// input: one item
// outcome: Rand index 1 and adjusted Rand index 1 (no pairs: the labellings cannot disagree)
TEST_CASE("lib.measure.adjusted_rand_index.one_item: one item gives indices of 1", "[reliability][measure]") {
  const auto counts = cairn::pair_counts(std::vector<int>{4}, std::vector<int>{7});
  CHECK(cairn::rand_index(counts) == 1.0);
  CHECK(cairn::adjusted_rand_index(counts) == 1.0);
}

// input: both labellings put every item in one cluster
// outcome: 1 (identical partitions; the chance-corrected ratio is 0/0, defined as 1 as scikit-learn does)
TEST_CASE("lib.measure.adjusted_rand_index.one_cluster: one cluster on both sides gives 1", "[reliability][measure]") {
  CHECK(cairn::adjusted_rand_index(std::vector<int>(5, 0), std::vector<int>(5, 3)) == 1.0);
}

// entry: `pair_counts(table)`
// input: a synthetic table of two diagonal cells of 2·10⁹ items each (4·10⁹ items, counts past 2³¹)
// outcome: exact 64-bit pair counts (same_same = 2·C(2·10⁹, 2), different_different = (2·10⁹)²) and ARI exactly 1
TEST_CASE("lib.measure.pair_counts.past_2_31: pair counts of 4e9 synthetic items are exact", "[reliability][measure]") {
  const std::uint64_t m = 2'000'000'000;
  const auto counts = cairn::pair_counts(diagonal_table(2, m));
  CHECK(counts.same_same == m * (m - 1));  // 2 · m(m − 1)/2
  CHECK(counts.same_different == 0);
  CHECK(counts.different_same == 0);
  CHECK(counts.different_different == m * m);
  CHECK(cairn::adjusted_rand_index(counts) == 1.0);
}

// entry: `pair_counts(table)`
// input: a synthetic table of 5·10⁹ items (pair counts past 2⁶⁴ before the check)
TEST_CASE("lib.measure.pair_counts.past_2_32: more than 2^32 synthetic items throw", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::pair_counts(diagonal_table(5, 1'000'000'000)); }) ==
        "invalid_input: cairn::pair_counts: table.total = 5000000000: must be at most 4294967296 (2^32): the pair "
        "counts of more items overflow 64 bits");
}

// input: no counts
TEST_CASE("lib.measure.normalized_entropy.empty: entropy of no counts throws", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::normalized_entropy(std::vector<double>{}); }) ==
        "invalid_input: cairn::normalized_entropy: counts: must not be empty");
}

// input: a count −1
TEST_CASE("lib.measure.normalized_entropy.negative: a negative count throws", "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::normalized_entropy(std::vector<double>{1.0, -1.0});
        }) == "invalid_input: cairn::normalized_entropy: counts[1] = -1: must be finite and >= 0");
}

// input: a NaN count
TEST_CASE("lib.measure.normalized_entropy.nan: a NaN count throws", "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::normalized_entropy(std::vector<double>{1.0, not_a_number});
        }) == "invalid_input: cairn::normalized_entropy: counts[1] = nan: must be finite and >= 0");
}

// input: all counts 0
TEST_CASE("lib.measure.normalized_entropy.all_zero: all-zero counts throw", "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::normalized_entropy(std::vector<double>{0.0, 0.0});
        }) == "invalid_input: cairn::normalized_entropy: counts: all counts are 0: no distribution");
}

// input: one category
// outcome: 0
TEST_CASE("lib.measure.normalized_entropy.one_category: one category has entropy 0", "[reliability][measure]") {
  CHECK(cairn::normalized_entropy(std::vector<double>{5.0}) == 0.0);
}

// input: `categories` below the table's columns
TEST_CASE("lib.measure.row_normalized_entropy.too_few_categories: fewer categories than columns throw",
          "[reliability][measure]") {
  const auto table = cairn::contingency_table(truth, predicted);
  CHECK(outcome([&] { (void)cairn::row_normalized_entropy(table, 2); }) ==
        "invalid_input: cairn::row_normalized_entropy: categories = 2: must be >= table.columns() = 3");
}

// input: `part_share` = 0
TEST_CASE("lib.measure.segmentation_outcomes.zero_share: part_share 0 throws", "[reliability][measure]") {
  const auto table = cairn::contingency_table(truth, predicted);
  CHECK(outcome([&] { (void)cairn::segmentation_outcomes(table, cairn::SegmentationOptions{0.0}); }) ==
        "invalid_input: cairn::segmentation_outcomes: options.part_share = 0: must be in (0, 1]");
}

// input: `part_share` = NaN
TEST_CASE("lib.measure.segmentation_outcomes.nan_share: part_share NaN throws", "[reliability][measure]") {
  const auto table = cairn::contingency_table(truth, predicted);
  CHECK(outcome([&] { (void)cairn::segmentation_outcomes(table, cairn::SegmentationOptions{not_a_number}); }) ==
        "invalid_input: cairn::segmentation_outcomes: options.part_share = nan: must be in (0, 1]");
}

// input: 6 points, 5 labels
TEST_CASE("lib.measure.cluster_scatter.size_mismatch: labels of another size throw", "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::cluster_scatter(six_points(), std::vector<int>{0, 0, 0, 1, 1});
        }) == "invalid_input: cairn::cluster_scatter: labels.size() = 5: must equal points.size() = 6");
}

// input: coordinates near ±1e200
TEST_CASE("lib.measure.cluster_scatter.overflow: coordinates near 1e200 throw", "[reliability][measure]") {
  CHECK(
      outcome([] { (void)cairn::cluster_scatter(six_points() * 1e200, truth); }) ==
      "invalid_input: cairn::cluster_scatter: points[1][0] = 1.0000000000000001e+199: magnitude must be at most "
      "1.94e+153 for 6 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: one cluster
TEST_CASE("lib.measure.calinski_harabasz.one_cluster: one cluster throws", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::calinski_harabasz(six_points(), std::vector<int>(6, 0)); }) ==
        "invalid_input: cairn::calinski_harabasz: clusters = 1: must be in [2, points - 1] = [2, 5]");
}

// input: two clusters of identical points (within-cluster scatter 0)
// outcome: 1 (scikit-learn's convention for tr(W) = 0)
TEST_CASE("lib.measure.calinski_harabasz.zero_within: clusters of repeated points give 1", "[reliability][measure]") {
  Eigen::MatrixXd x(4, 1);
  x << 0.0, 0.0, 1.0, 1.0;
  CHECK(cairn::calinski_harabasz(x, std::vector<int>{0, 0, 1, 1}) == 1.0);
}

// input: six singletons (K = n)
TEST_CASE("lib.measure.silhouette.singletons: n distinct labels throw", "[reliability][measure]") {
  CHECK(outcome([] {
          (void)cairn::silhouette(six_points(), std::vector<int>{0, 1, 2, 3, 4, 5});
        }) ==
        "invalid_input: cairn::silhouette_samples: labels (distinct values) = 6: must be in [2, points - 1] = [2, 5]");
}

// input: a NaN coordinate
TEST_CASE("lib.measure.silhouette.nan: a NaN coordinate is named", "[reliability][measure]") {
  Eigen::MatrixXd x = six_points();
  x(1, 1) = not_a_number;
  CHECK(outcome([&] { (void)cairn::silhouette(x, truth); }) ==
        "invalid_input: cairn::silhouette_samples: points[1][1] = nan: must be finite");
}

// input: coordinates near ±1e200
TEST_CASE("lib.measure.silhouette.overflow: coordinates near 1e200 throw", "[reliability][measure]") {
  CHECK(
      outcome([] { (void)cairn::silhouette(six_points() * 1e200, truth); }) ==
      "invalid_input: cairn::silhouette_samples: points[1][0] = 1.0000000000000001e+199: magnitude must be at most "
      "1.94e+153 for 6 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: two clusters of identical points
// outcome: 1 for every point (a = 0, b > 0)
TEST_CASE("lib.measure.silhouette.identical_within: clusters of repeated points have silhouette 1",
          "[reliability][measure]") {
  Eigen::MatrixXd x(4, 1);
  x << 0.0, 0.0, 1.0, 1.0;
  CHECK(cairn::silhouette(x, std::vector<int>{0, 0, 1, 1}) == 1.0);
}

// input: thread count −1
TEST_CASE("lib.measure.silhouette.threads_negative: a thread count of -1 throws", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::silhouette(six_points(), truth, cairn::Euclidean{}, cairn::Threads{-1}); }) ==
        "invalid_input: cairn::silhouette_samples: threads.count = -1: must be >= 0");
}

// input: one cluster
TEST_CASE("lib.measure.davies_bouldin.one_cluster: one cluster throws", "[reliability][measure]") {
  CHECK(outcome([] { (void)cairn::davies_bouldin(six_points(), std::vector<int>(6, 0)); }) ==
        "invalid_input: cairn::davies_bouldin: labels (distinct values) = 1: must be in [2, points - 1] = [2, 5]");
}

// input: coordinates near ±1e200
TEST_CASE("lib.measure.davies_bouldin.overflow: coordinates near 1e200 throw", "[reliability][measure]") {
  CHECK(
      outcome([] { (void)cairn::davies_bouldin(six_points() * 1e200, truth); }) ==
      "invalid_input: cairn::davies_bouldin: points[1][0] = 1.0000000000000001e+199: magnitude must be at most "
      "1.94e+153 for 6 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}
