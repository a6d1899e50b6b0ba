// Thresholds: confusion counts at any β (s > β positive), the cost-optimal β of FP + δ·FN (Bonin-Font, Ortiz &
// Oliver 2010, "A visual navigation strategy based on inverse perspective transformation", eq. 18) with
// and without weights, Youden's J, and the tie rule (fewest positives), against brute-force scans.
#include <cairn/roc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "roc_test_support.hpp"
#include "support/catch.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Candidate {
  double beta;
  double tp, fp, fn, tn;
};

// Every β that gives a different classification: each distinct score (s > β) and −∞; best (fewest positives) first.
std::vector<Candidate> brute_force_candidates(const std::vector<double>& s, const std::vector<int>& y,
                                              const std::vector<double>& w) {
  std::vector<double> cuts(s);
  std::sort(cuts.begin(), cuts.end(), std::greater<>());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  cuts.push_back(-inf);
  std::vector<Candidate> out;
  for (const double beta : cuts) {
    Candidate c{beta, 0, 0, 0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool predicted = s[i] > beta;
      if (y[i] == 1) (predicted ? c.tp : c.fn) += w[i];
      if (y[i] == 0) (predicted ? c.fp : c.tn) += w[i];
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

TEST_CASE("confusion_at: counts, recall, fall-out, precision at any β", "[roc][threshold]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  const auto c = cairn::confusion_at(scores, labels, 0.35);  // positive: 0.4 (−), 0.8 (+)
  CHECK(c.true_positives == 1);
  CHECK(c.false_positives == 1);
  CHECK(c.true_negatives == 1);
  CHECK(c.false_negatives == 1);
  CHECK(c.recall() == 0.5);
  CHECK(c.fall_out() == 0.5);
  CHECK(c.precision() == 0.5);
  const auto none = cairn::confusion_at(scores, labels, 0.8);  // s > 0.8: nothing
  CHECK(none.true_positives + none.false_positives == 0);
  CHECK(none.precision() == 1.0);
  const auto all = cairn::confusion_at(scores, labels, -inf);
  CHECK(all.recall() == 1.0);
  CHECK(all.fall_out() == 1.0);
  const auto lower = cairn::confusion_at(scores, labels, 0.38, {.direction = cairn::ScoreDirection::lower_is_positive});
  CHECK(lower.true_positives == 1);   // 0.35
  CHECK(lower.false_positives == 1);  // 0.1
  const auto weighted = cairn::confusion_at(scores, labels, std::vector<double>{1, 2, 3, 4}, 0.35);
  CHECK(weighted.true_positives == 4);
  CHECK(weighted.false_positives == 2);
  CHECK(weighted.false_negatives == 3);
  CHECK(weighted.true_negatives == 1);
  // One class only is allowed here: the missing class's rate is NaN.
  const auto only_negative = cairn::confusion_at(scores, std::vector<int>{0, 0, 0, 0}, 0.2);
  CHECK(std::isnan(only_negative.recall()));
  CHECK(only_negative.fall_out() == 0.75);
}

TEST_CASE("best_threshold: the cost FP + δ·FN of Bonin-Font et al. (2010, eq. 18) on the known vectors",
          "[roc][threshold]") {
  // Tied 6-sample case: vertices (FP, FN) = (0,3) (0,2) (1,1) (2,0) (3,0): with δ = ½ the costs are
  // 1.5, 1, 1.5, 2, 3 → β = 0.6 (0.8 alone positive).
  const std::vector<double> scores{0.1, 0.4, 0.4, 0.8, 0.6, 0.6};
  const std::vector<int> labels{0, 0, 1, 1, 0, 1};
  const auto b = cairn::best_threshold(scores, labels, {.delta = 0.5});
  CHECK(b.threshold == 0.6);
  CHECK(b.objective == 1.0);
  CHECK(b.confusion.true_positives == 1);
  CHECK(b.confusion.false_negatives == 2);
  CHECK(b.recall == Approx(1.0 / 3.0));
  CHECK(b.fall_out == 0.0);
  CHECK(b.precision == 1.0);
  // δ = 2: costs 6, 4, 3, 2, 3 → β = 0.1 (only 0.1 negative).
  CHECK(cairn::best_threshold(scores, labels, {.delta = 2.0}).threshold == 0.1);
  // δ = 1: costs 3, 2, 2, 2, 3: a three-way tie → the fewest positives, β = 0.6.
  const auto tie = cairn::best_threshold(scores, labels, {.delta = 1.0});
  CHECK(tie.threshold == 0.6);
  CHECK(tie.objective == 2.0);
  // δ = 0: never pay for a false negative → classify nothing positive, β = the highest score.
  CHECK(cairn::best_threshold(scores, labels, {.delta = 0.0}).threshold == 0.8);
  // Lower is positive: the mirrored problem gives the mirrored β.
  std::vector<double> negated;
  for (const double s : scores) negated.push_back(-s);
  CHECK(cairn::best_threshold(negated, labels, {.delta = 0.5, .direction = cairn::ScoreDirection::lower_is_positive})
            .threshold == -0.6);
}

TEST_CASE("best_threshold and youden_threshold equal brute-force scans (ties to fewest positives)",
          "[roc][threshold][oracle]") {
  for (const std::uint64_t seed : {71u, 72u, 73u, 74u}) {
    const auto data = roc_test::random_samples(seed, 160, 5, 0.9);
    for (const bool weighted : {false, true}) {
      const std::vector<double> w = weighted ? data.weights : std::vector<double>(data.scores.size(), 1.0);
      const auto candidates = brute_force_candidates(data.scores, data.labels, w);
      for (const double delta : {0.5, 1.0, 2.0}) {
        INFO("seed " << seed << (weighted ? " weighted" : "") << " delta " << delta);
        std::size_t best = 0;
        for (std::size_t k = 1; k < candidates.size(); ++k) {
          const auto& c = candidates[k];
          const auto& b = candidates[best];
          if (c.fp + delta * c.fn < b.fp + delta * b.fn - 1e-9) best = k;
        }
        const auto choice = weighted ? cairn::best_threshold(data.scores, data.labels, data.weights, {.delta = delta})
                                     : cairn::best_threshold(data.scores, data.labels, {.delta = delta});
        CHECK(choice.threshold == candidates[best].beta);
        CHECK(choice.objective == Approx(candidates[best].fp + delta * candidates[best].fn).margin(1e-9));
        CHECK(choice.confusion.false_positives == Approx(candidates[best].fp).margin(1e-9));
        const auto from_curve = cairn::best_threshold(
            weighted ? cairn::roc_curve(data.scores, data.labels, data.weights, {.drop_collinear = true})
                     : cairn::roc_curve(data.scores, data.labels, {.drop_collinear = true}),
            {.delta = delta});
        CHECK(from_curve.threshold == choice.threshold);
      }
      std::size_t best = 0;
      auto j = [&](const Candidate& c) { return c.tp / (c.tp + c.fn) - c.fp / (c.fp + c.tn); };
      for (std::size_t k = 1; k < candidates.size(); ++k) {
        if (j(candidates[k]) > j(candidates[best]) + 1e-12) best = k;
      }
      const auto youden = weighted ? cairn::youden_threshold(data.scores, data.labels, data.weights)
                                   : cairn::youden_threshold(data.scores, data.labels);
      CHECK(youden.threshold == candidates[best].beta);
      CHECK(youden.objective == Approx(j(candidates[best])).margin(1e-12));
      CHECK(youden.objective == Approx(youden.recall - youden.fall_out).margin(1e-15));
      CHECK(cairn::youden_threshold(cairn::roc_curve(data.scores, data.labels, w)).threshold == youden.threshold);
    }
  }
}

TEST_CASE("best_threshold: all positives beat all negatives → β between the classes, zero cost", "[roc][threshold]") {
  const std::vector<float> scores{10, 20, 30, 40, 50};
  const std::vector<int> labels{0, 0, 1, 1, 1};
  const auto b = cairn::best_threshold(scores, labels);
  CHECK(b.threshold == 20.0);  // the largest score classified negative: s > 20 positive
  CHECK(b.objective == 0.0);
  CHECK(b.recall == 1.0);
  CHECK(b.fall_out == 0.0);
  const auto all_positive = cairn::best_threshold(std::vector<double>{1, 2}, std::vector<int>{1, 0}, {.delta = 5.0});
  CHECK(all_positive.threshold == -inf);  // 1 FP (cost 1) beats 1 FN (cost 5): everything positive
  // A computed curve takes the same options struct; the default δ is 0.5 there too.
  const auto curve = cairn::roc_curve(scores, labels);
  CHECK(cairn::best_threshold(curve).threshold == b.threshold);
  CHECK(cairn::best_threshold(curve, {.delta = 0.5}).objective == b.objective);
}

TEST_CASE("Confusion: += adds cell by cell", "[roc][threshold]") {
  cairn::Confusion total{1, 2, 3, 4};
  total += cairn::Confusion{10, 20, 30, 40};
  CHECK(total.true_positives == 11);
  CHECK(total.false_positives == 22);
  CHECK(total.true_negatives == 33);
  CHECK(total.false_negatives == 44);
  CHECK(total.positives() == 55);
  CHECK(total.negatives() == 55);
  // Counts at β over two halves of the data add up to the counts over all of it.
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8, 0.5, 0.2};
  const std::vector<int> labels{0, 0, 1, 1, 1, 0};
  const std::vector<double> first(scores.begin(), scores.begin() + 3), second(scores.begin() + 3, scores.end());
  const std::vector<int> first_labels(labels.begin(), labels.begin() + 3),
      second_labels(labels.begin() + 3, labels.end());
  cairn::Confusion halves = cairn::confusion_at(first, first_labels, 0.3);
  halves += cairn::confusion_at(second, second_labels, 0.3);
  const cairn::Confusion all = cairn::confusion_at(scores, labels, 0.3);
  CHECK(halves.true_positives == all.true_positives);
  CHECK(halves.false_positives == all.false_positives);
  CHECK(halves.true_negatives == all.true_negatives);
  CHECK(halves.false_negatives == all.false_negatives);
}
