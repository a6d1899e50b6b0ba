// roc_summary: every figure equals the separate call's (auc, hanley_mcneil_ci, delong, delong_ci,
// average_precision, best_threshold, partial_auc, roc_curve) on random data with ties and weights, in both
// directions; a class of one sample leaves DeLong empty; bad options are named.
#include <cairn/roc.hpp>

#include <vector>

#include "roc/roc_test_support.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;

namespace {

void check_curve_equal(const cairn::RocCurve& a, const cairn::RocCurve& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.thresholds == b.thresholds);
  CHECK(a.fall_out == b.fall_out);
  CHECK(a.recall == b.recall);
  CHECK(a.true_positives == b.true_positives);
  CHECK(a.false_positives == b.false_positives);
}

void check_choice_equal(const cairn::ThresholdChoice& a, const cairn::ThresholdChoice& b) {
  CHECK(a.threshold == b.threshold);
  CHECK(a.objective == b.objective);
  CHECK(a.recall == b.recall);
  CHECK(a.fall_out == b.fall_out);
  CHECK(a.confusion.false_positives == b.confusion.false_positives);
  CHECK(a.confusion.false_negatives == b.confusion.false_negatives);
}

}  // namespace

TEST_CASE("roc_summary equals the separate calls, unweighted, both directions", "[roc][summary]") {
  for (const auto direction : {cairn::ScoreDirection::higher_is_positive, cairn::ScoreDirection::lower_is_positive}) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const auto data = roc_test::random_samples(seed, 500 + 97 * seed, 12, 0.8);
      const auto& s = data.scores;
      const auto& l = data.labels;
      INFO("seed " << seed << ", direction " << static_cast<int>(direction));
      const auto sum = cairn::roc_summary(
          s, l, {.direction = direction, .level = 0.9, .delta = 0.7, .max_fall_out = 0.3, .curve = true});
      const cairn::RocOptions o{.direction = direction};
      CHECK(sum.auc == cairn::auc(s, l, o));
      CHECK(sum.auc_unweighted == sum.auc);
      const auto hm = cairn::hanley_mcneil_ci(s, l, {.level = 0.9, .direction = direction});
      CHECK(sum.hanley_mcneil.lower == hm.lower);
      CHECK(sum.hanley_mcneil.upper == hm.upper);
      CHECK(sum.hanley_mcneil.standard_error == hm.standard_error);
      const auto dl = cairn::delong(s, l, o);
      REQUIRE(sum.delong.has_value());
      CHECK(sum.delong->variance == dl.variance);
      const auto dci = cairn::delong_ci(s, l, {.level = 0.9, .direction = direction});
      REQUIRE(sum.delong_ci.has_value());
      CHECK(sum.delong_ci->lower == dci.lower);
      CHECK(sum.delong_ci->upper == dci.upper);
      CHECK(sum.average_precision == cairn::average_precision(s, l, o));
      check_choice_equal(sum.best, cairn::best_threshold(s, l, {.delta = 0.7, .direction = direction}));
      REQUIRE(sum.partial.has_value());
      const auto p = cairn::partial_auc(s, l, {.max_fall_out = 0.3, .direction = direction});
      CHECK(sum.partial->area == p.area);
      CHECK(sum.partial->standardized == p.standardized);
      REQUIRE(sum.curve.has_value());
      check_curve_equal(*sum.curve, cairn::roc_curve(s, l, {.direction = direction}));
      std::size_t positives = 0;
      for (const int y : l) positives += static_cast<std::size_t>(y);
      CHECK(sum.positives == positives);
      CHECK(sum.negatives == l.size() - positives);
      CHECK(sum.positive_weight == static_cast<double>(positives));
    }
  }
}

TEST_CASE("roc_summary with weights: weighted figures from the weights, uncertainty from the counts",
          "[roc][summary]") {
  const auto data = roc_test::random_samples(7, 800, 10, 1.0);
  const auto& s = data.scores;
  const auto& l = data.labels;
  const auto& w = data.weights;
  const auto sum = cairn::roc_summary(s, l, w, {.curve = true});
  CHECK(sum.auc == cairn::auc(s, l, w));
  CHECK(sum.auc != sum.auc_unweighted);
  CHECK(sum.auc_unweighted == cairn::auc(s, l));
  CHECK(sum.average_precision == cairn::average_precision(s, l, w));
  check_choice_equal(sum.best, cairn::best_threshold(s, l, w));
  check_curve_equal(*sum.curve, cairn::roc_curve(s, l, w));
  CHECK(sum.delong->variance == cairn::delong(s, l).variance);
  CHECK(sum.hanley_mcneil.standard_error == cairn::hanley_mcneil_ci(s, l).standard_error);
  double pw = 0, nw = 0;
  for (std::size_t i = 0; i < s.size(); ++i) (l[i] == 1 ? pw : nw) += w[i];
  CHECK(sum.positive_weight == Approx(pw).epsilon(1e-12));
  CHECK(sum.negative_weight == Approx(nw).epsilon(1e-12));
  CHECK_FALSE(sum.partial.has_value());
}

TEST_CASE("roc_summary: one positive sample leaves DeLong empty; the curve only on request", "[roc][summary]") {
  const std::vector<double> s{0.1, 0.4, 0.35, 0.8, 0.2};
  const std::vector<int> l{0, 0, 0, 1, 0};
  const auto sum = cairn::roc_summary(s, l);
  CHECK(sum.auc == 1.0);
  CHECK_FALSE(sum.delong.has_value());
  CHECK_FALSE(sum.delong_ci.has_value());
  CHECK_FALSE(sum.curve.has_value());
  CHECK(sum.positives == 1);
  CHECK(sum.negatives == 4);
}

TEST_CASE("roc_summary: bad input and options are named", "[roc][summary][bad-input]") {
  const std::vector<double> s{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> l{0, 0, 1, 1};
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_summary(s, std::vector<int>{0, 1});
        }) == "cairn::roc_summary: labels.size() = 2: must equal scores.size() = 4");
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_summary(s, l, {.level = 1.0});
        }).starts_with("cairn::roc_summary: options.level = 1"));
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_summary(s, l, {.delta = -1.0});
        }).starts_with("cairn::roc_summary: options.delta = -1"));
  CHECK(invalid_input_message([&] { (void)cairn::roc_summary(s, l, {.max_fall_out = 0.0}); }) ==
        "cairn::roc_summary: options.max_fall_out = 0: must be in (0, 1]");
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_summary(s, std::vector<int>{1, 1, 1, 1});
        }).starts_with("cairn::roc_summary: labels"));
}
