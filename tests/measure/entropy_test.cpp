// Contingency tables of true against predicted labels (cairn::contingency_table, any number of classes) and
// normalized entropy (Rituerto et al. 2016, eq. 11).
#include <cairn/measure.hpp>
#include <cairn/roc.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

TEST_CASE("contingency_table: three true classes against two predicted", "[measure][contingency]") {
  const std::vector<int> truth{2, 0, 1, 1, 2, 0, 2};
  const std::vector<int> predicted{8, 7, 7, 8, 8, 7, 7};
  const auto table = cairn::contingency_table(truth, predicted);
  CHECK(table.row_labels == std::vector<std::int64_t>{0, 1, 2});
  CHECK(table.column_labels == std::vector<std::int64_t>{7, 8});
  CHECK(table.count(0, 0) == 2);
  CHECK(table.count(0, 1) == 0);
  CHECK(table.count(1, 0) == 1);
  CHECK(table.count(1, 1) == 1);
  CHECK(table.count(2, 0) == 1);
  CHECK(table.count(2, 1) == 2);
  CHECK(table.row_sums == std::vector<std::size_t>{2, 2, 3});
  CHECK(table.column_sums == std::vector<std::size_t>{4, 3});
  CHECK(table.total == 7);
}

TEST_CASE("contingency_table: the confusion matrix of a threshold", "[measure][contingency]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  std::vector<int> predicted;
  for (const double s : scores) predicted.push_back(s > 0.35 ? 1 : 0);
  const auto table = cairn::contingency_table(labels, predicted);
  const auto c = cairn::confusion_at(scores, labels, 0.35);
  CHECK(static_cast<double>(table.count(1, 1)) == c.true_positives);
  CHECK(static_cast<double>(table.count(0, 1)) == c.false_positives);
  CHECK(static_cast<double>(table.count(0, 0)) == c.true_negatives);
  CHECK(static_cast<double>(table.count(1, 0)) == c.false_negatives);
}

TEST_CASE("normalized_entropy: uniform, concentrated, hand-computed", "[measure][entropy]") {
  CHECK(cairn::normalized_entropy(std::vector<int>{5, 5, 5, 5}) == Approx(1.0).epsilon(1e-15));
  CHECK(cairn::normalized_entropy(std::vector<int>{0, 9, 0}) == 0.0);
  CHECK(cairn::normalized_entropy(std::vector<int>{3}) == 0.0);
  // f = (½, ¼, ¼, 0): H = ½·1 + 2·¼·2 = 1.5 bits; / log₂ 4 = 0.75.
  CHECK(cairn::normalized_entropy(std::vector<double>{2, 1, 1, 0}) == Approx(0.75).epsilon(1e-15));
  CHECK(cairn::normalized_entropy(std::vector<double>{0.5, 0.25, 0.25, 0}) == Approx(0.75).epsilon(1e-15));
  // Two of three categories, ½ each: 1 / log₂ 3.
  CHECK(cairn::normalized_entropy(std::vector<int>{4, 4, 0}) == Approx(1.0 / std::log2(3.0)).epsilon(1e-15));
  // Per object (row) over the words (columns): object 0 → words (7, 8, 9) counts (2, 1, 1); object 1 → (0, 0, 2).
  const auto table = cairn::contingency_table(std::vector<int>{0, 0, 0, 0, 1, 1}, std::vector<int>{7, 7, 8, 9, 9, 9});
  const auto rows = cairn::row_normalized_entropy(table);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0] == Approx(1.5 / std::log2(3.0)).epsilon(1e-15));
  CHECK(rows[1] == 0.0);
  CHECK(rows[0] == Approx(cairn::normalized_entropy(std::vector<int>{2, 1, 1})).epsilon(1e-15));
}

TEST_CASE("normalized_entropy: bad input is rejected with the argument named", "[measure][entropy][bad-input]") {
  const auto message = [](auto&& f) { return cairn::testing::invalid_input_message(f); };
  CHECK(message([] {
          (void)cairn::normalized_entropy(std::vector<int>{1, -2});
        }) == "cairn::normalized_entropy: counts[1] = -2: must be finite and >= 0");
  CHECK(message([] {
          (void)cairn::normalized_entropy(std::vector<double>{1, NAN});
        }) == "cairn::normalized_entropy: counts[1] = nan: must be finite and >= 0");
  CHECK(message([] {
          (void)cairn::normalized_entropy(std::vector<int>{0, 0});
        }) == "cairn::normalized_entropy: counts: all counts are 0: no distribution");
  CHECK(message([] { (void)cairn::normalized_entropy(std::vector<int>{}); }) ==
        "cairn::normalized_entropy: counts: must not be empty");
  CHECK(message([] {
          (void)cairn::contingency_table(std::vector<int>{1, 2}, std::vector<int>{1});
        }) == "cairn::contingency_table: predicted.size() = 1: must equal truth.size() = 2");
}
