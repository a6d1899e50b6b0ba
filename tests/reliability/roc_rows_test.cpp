// Rows of docs/reliability.md for the ROC functions: each TEST_CASE is named by its row id and asserts the outcome
// the table documents (cmake/check_reliability.cmake checks that rows and tests match).
#include <cairn/roc.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;
using cairn::testing::outcome;

namespace {

// Four samples: positives score 0.9 and 0.3, negatives 0.8 and 0.1: AUC 3/4, average precision 5/6.
const std::vector<double> scores{0.9, 0.8, 0.3, 0.1};
const std::vector<int> labels{1, 0, 1, 0};

std::vector<double> same_weights(double w) { return std::vector<double>(4, w); }

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// input: no scores
TEST_CASE("lib.roc.auc.empty: auc of no scores throws invalid_input", "[reliability][roc]") {
  CHECK(invalid_input_message([] { (void)cairn::auc(std::vector<double>{}, std::vector<int>{}); }) ==
        "cairn::auc: scores: must not be empty");
}

// input: 4 scores, 2 labels
TEST_CASE("lib.roc.auc.size_mismatch: auc with fewer labels than scores throws invalid_input", "[reliability][roc]") {
  CHECK(invalid_input_message([] {
          (void)cairn::auc(std::vector<double>{0.1, 0.2, 0.3, 0.4}, std::vector<int>{0, 1});
        }) == "cairn::auc: labels.size() = 2: must equal scores.size() = 4");
}

// input: one sample (so one class)
TEST_CASE("lib.roc.auc.one_sample: auc of a single sample has one class only", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::auc(std::vector<double>{0.5}, std::vector<int>{1}); }) ==
        "invalid_input: cairn::auc: labels: no negative samples (1 positive, 0 negative samples): ROC analysis needs "
        "both classes");
}

// input: a NaN score
TEST_CASE("lib.roc.auc.nan_score: auc with a NaN score names it", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(std::vector<double>{0.9, not_a_number, 0.3, 0.1}, labels);
        }) == "invalid_input: cairn::auc: scores[1] = nan: must be finite");
}

// input: a −∞ score
TEST_CASE("lib.roc.auc.inf_score: auc with an infinite score names it", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(std::vector<double>{0.9, 0.8, -infinity, 0.1}, labels);
        }) == "invalid_input: cairn::auc: scores[2] = -inf: must be finite");
}

// input: a label 2 (neither class)
TEST_CASE("lib.roc.auc.label_not_a_class: auc with a label 2 names it", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, std::vector<int>{1, 0, 2, 0});
        }) ==
        "invalid_input: cairn::auc: labels[2] = 2: must be 0 or 1 (or -1/+1); for other label values use "
        "cairn::binary_labels(labels, positive)");
}

// input: only positives
TEST_CASE("lib.roc.auc.one_class: auc with only positives throws", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, std::vector<int>{1, 1, 1, 1});
        }) ==
        "invalid_input: cairn::auc: labels: no negative samples (4 positive, 0 negative samples): ROC analysis needs "
        "both classes");
}

// input: all scores tied
// outcome: 0.5
TEST_CASE("lib.roc.auc.all_tied: auc of tied scores is 0.5", "[reliability][roc]") {
  CHECK(cairn::auc(std::vector<double>{0.4, 0.4, 0.4, 0.4}, labels) == 0.5);
}

// entry: `auc` (weighted)
// input: weights of 1e300 (products overflow double); or 1e300 for positives and 1e-300 for negatives
// outcome: the AUC of equal weights (0.75 in the test): each class's weights are scaled by a power of two before the
// products
TEST_CASE("lib.roc.auc.weights_huge: weights of 1e300 give the AUC of equal weights", "[reliability][roc]") {
  CHECK(cairn::auc(scores, labels, same_weights(1e300)) == 0.75);
  CHECK(cairn::auc(scores, labels, std::vector<double>{1e300, 1e-300, 1e300, 1e-300}) == 0.75);
}

// entry: `auc` (weighted)
// input: weights of 1e-320 (products underflow to 0)
// outcome: the AUC of equal weights (0.75), as above
TEST_CASE("lib.roc.auc.weights_subnormal: weights of 1e-320 give the AUC of equal weights", "[reliability][roc]") {
  CHECK(cairn::auc(scores, labels, same_weights(1e-320)) == 0.75);
}

// entry: `auc` (weighted)
// input: four weights of 1e308 (their sum is inf)
TEST_CASE("lib.roc.auc.weights_sum_overflow: weights of 1e308 whose sum overflows throw", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::auc(scores, labels, same_weights(1e308)); }) ==
        "invalid_input: cairn::auc: sum(weights) = inf: must be at most half the largest double "
        "(8.9884656743115795e+307): divide the weights by a common factor");
}

// entry: `auc` (weighted)
// input: a weight −1
TEST_CASE("lib.roc.auc.weight_negative: a negative weight names it", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, labels, std::vector<double>{1, 1, -1, 1});
        }) == "invalid_input: cairn::auc: weights[2] = -1: must be >= 0");
}

// entry: `auc` (weighted)
// input: a NaN weight
TEST_CASE("lib.roc.auc.weight_nan: a NaN weight names it", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, labels, std::vector<double>{1, not_a_number, 1, 1});
        }) == "invalid_input: cairn::auc: weights[1] = nan: must be finite");
}

// entry: `auc` (weighted)
// input: every positive has weight 0 (dropped)
TEST_CASE("lib.roc.auc.weights_zero_class: zero weights on every positive leave one class", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, labels, std::vector<double>{0, 1, 0, 1});
        }) ==
        "invalid_input: cairn::auc: labels: no positive samples (0 positive, 2 negative samples): ROC analysis needs "
        "both classes");
}

// entry: `auc` (weighted)
// input: 3 weights for 4 scores
TEST_CASE("lib.roc.auc.weights_size_mismatch: three weights for four scores throw", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::auc(scores, labels, std::vector<double>{1, 1, 1});
        }) == "invalid_input: cairn::auc: weights.size() = 3: must equal scores.size() = 4");
}

// input: `max_fall_out` = 0
TEST_CASE("lib.roc.partial_auc.max_fall_out_zero: partial_auc up to fall-out 0 throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::partial_auc(scores, labels, cairn::PartialAucOptions{0.0}); }) ==
        "invalid_input: cairn::partial_auc: options.max_fall_out = 0: must be in (0, 1]");
}

// input: `max_fall_out` = NaN
TEST_CASE("lib.roc.partial_auc.max_fall_out_nan: partial_auc up to a NaN fall-out throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::partial_auc(scores, labels, cairn::PartialAucOptions{not_a_number}); }) ==
        "invalid_input: cairn::partial_auc: options.max_fall_out = nan: must be in (0, 1]");
}

// entry: `partial_auc` (weighted)
// input: weights of 1e300
// outcome: the same area and McClish value as unit weights
TEST_CASE("lib.roc.partial_auc.weights_huge: weighted partial AUC with weights of 1e300 is the unit-weight one",
          "[reliability][roc]") {
  const cairn::PartialAucOptions options{0.5};
  const auto unit = cairn::partial_auc(scores, labels, same_weights(1.0), options);
  const auto huge = cairn::partial_auc(scores, labels, same_weights(1e300), options);
  CHECK(huge.area == unit.area);
  CHECK(huge.standardized == unit.standardized);
}

// entry: `average_precision` (weighted)
// input: weights of 1e300, or of 1e-320
// outcome: the unit-weight value 5/6 (weights scaled by one power of two)
TEST_CASE("lib.roc.average_precision.weights_extreme: weights of 1e300 or 1e-320 give the unit-weight AP",
          "[reliability][roc]") {
  CHECK(cairn::average_precision(scores, labels) == Approx(5.0 / 6.0).epsilon(1e-15));
  CHECK(cairn::average_precision(scores, labels, same_weights(1e300)) == Approx(5.0 / 6.0).epsilon(1e-15));
  CHECK(cairn::average_precision(scores, labels, same_weights(1e-320)) == Approx(5.0 / 6.0).epsilon(1e-15));
}

// input: no scores
TEST_CASE("lib.roc.roc_curve.empty: roc_curve of no scores throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::roc_curve(std::vector<double>{}, std::vector<int>{}); }) ==
        "invalid_input: cairn::roc_curve: scores: must not be empty");
}

// input: all scores tied
// outcome: two vertices, (0, 0) and (1, 1): the diagonal
TEST_CASE("lib.roc.roc_curve.all_tied: roc_curve of tied scores is the diagonal", "[reliability][roc]") {
  const auto curve = cairn::roc_curve(std::vector<double>{0.4, 0.4, 0.4, 0.4}, labels);
  REQUIRE(curve.size() == 2);
  CHECK(curve.fall_out[0] == 0.0);
  CHECK(curve.recall[0] == 0.0);
  CHECK(curve.fall_out[1] == 1.0);
  CHECK(curve.recall[1] == 1.0);
}

// entry: `roc_curve` (weighted)
// input: weights of 1e-320
// outcome: the unit-weight fall-out and recall, exactly
TEST_CASE("lib.roc.roc_curve.weights_subnormal: roc_curve with weights of 1e-320 has the unit-weight rates",
          "[reliability][roc]") {
  const auto unit = cairn::roc_curve(scores, labels, same_weights(1.0));
  const auto tiny = cairn::roc_curve(scores, labels, same_weights(1e-320));
  CHECK(tiny.fall_out == unit.fall_out);
  CHECK(tiny.recall == unit.recall);
}

// input: only negatives
TEST_CASE("lib.roc.precision_recall_curve.one_class: precision_recall_curve with only negatives throws",
          "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::precision_recall_curve(scores, std::vector<int>{0, 0, 0, 0});
        }) ==
        "invalid_input: cairn::precision_recall_curve: labels: no positive samples (0 positive, 4 negative samples): "
        "ROC analysis needs both classes");
}

// input: β = NaN
TEST_CASE("lib.roc.confusion_at.nan_beta: confusion_at a NaN threshold throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::confusion_at(scores, labels, not_a_number); }) ==
        "invalid_input: cairn::confusion_at: beta = nan: must not be NaN");
}

// input: only positives
// outcome: the counts (TP 2, FN 2 in the test); fall-out NaN (no negatives): documented, no throw
TEST_CASE("lib.roc.confusion_at.one_class: confusion_at with only positives has NaN fall-out", "[reliability][roc]") {
  const auto c = cairn::confusion_at(scores, std::vector<int>{1, 1, 1, 1}, 0.5);
  CHECK(c.true_positives == 2.0);
  CHECK(c.false_negatives == 2.0);
  CHECK(std::isnan(c.fall_out()));
}

// input: δ = −1
TEST_CASE("lib.roc.best_threshold.delta_negative: best_threshold with delta -1 throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::best_threshold(scores, labels, cairn::ThresholdOptions{-1.0}); }) ==
        "invalid_input: cairn::best_threshold: options.delta = -1: must be finite and >= 0");
}

// input: δ = ∞
TEST_CASE("lib.roc.best_threshold.delta_inf: best_threshold with an infinite delta throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::best_threshold(scores, labels, cairn::ThresholdOptions{infinity}); }) ==
        "invalid_input: cairn::best_threshold: options.delta = inf: must be finite and >= 0");
}

// input: all scores tied
// outcome: β = the tied score, J = 0, nothing classified positive (ties go to the fewest positives)
TEST_CASE("lib.roc.youden_threshold.all_tied: youden_threshold of tied scores classifies nothing positive",
          "[reliability][roc]") {
  const auto choice = cairn::youden_threshold(std::vector<double>{0.4, 0.4, 0.4, 0.4}, labels);
  CHECK(choice.threshold == 0.4);
  CHECK(choice.objective == 0.0);
  CHECK(choice.confusion.true_positives == 0.0);
}

// entry: `hanley_mcneil_se(auc, m, n)`
// input: AUC 1.5
TEST_CASE("lib.roc.hanley_mcneil_se.auc_out_of_range: hanley_mcneil_se of an AUC of 1.5 throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::hanley_mcneil_se(1.5, 10.0, 10.0); }) ==
        "invalid_input: cairn::hanley_mcneil_se: auc = 1.5: must be in [0, 1]");
}

// entry: `hanley_mcneil_se(auc, m, n)`
// input: 0 positives
TEST_CASE("lib.roc.hanley_mcneil_se.zero_count: hanley_mcneil_se with no positives throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::hanley_mcneil_se(0.7, 0.0, 10.0); }) ==
        "invalid_input: cairn::hanley_mcneil_se: positives = 0: must be finite and >= 1");
}

// input: one positive, three negatives
TEST_CASE("lib.roc.delong.one_positive: delong with a single positive throws", "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::delong(scores, std::vector<int>{1, 0, 0, 0});
        }) ==
        "invalid_input: cairn::delong: labels: DeLong's variance needs at least 2 positive and 2 negative samples (got "
        "1 positive, 3 negative)");
}

// input: level = 1
TEST_CASE("lib.roc.delong_ci.level_one: delong_ci at level 1 throws", "[reliability][roc]") {
  CHECK(outcome([] { (void)cairn::delong_ci(scores, labels, cairn::ConfidenceOptions{1.0}); }) ==
        "invalid_input: cairn::delong_ci: options.level = 1: must be in (0, 1)");
}

// input: scores2 shorter than scores1
TEST_CASE("lib.roc.delong_test.size_mismatch: delong_test with scores of different lengths throws",
          "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::delong_test(scores, std::vector<double>{0.1, 0.2}, labels);
        }) == "invalid_input: cairn::delong_test: scores2.size() = 2: must equal scores1.size() = 4");
}

// input: 1 replicate
TEST_CASE("lib.roc.bootstrap_auc_ci.one_replicate: one bootstrap replicate throws", "[reliability][roc]") {
  cairn::BootstrapOptions options;
  options.replicates = 1;
  CHECK(outcome([&] { (void)cairn::bootstrap_auc_ci(scores, labels, options); }) ==
        "invalid_input: cairn::bootstrap_auc_ci: options.replicates = 1: must be >= 2");
}

// input: SIZE_MAX replicates (a −1 cast to `std::size_t`)
TEST_CASE("lib.roc.bootstrap_auc_ci.replicates_overflow: SIZE_MAX replicates (a -1 cast) throw limit_exceeded",
          "[reliability][roc]") {
  cairn::BootstrapOptions options;
  options.replicates = std::numeric_limits<std::size_t>::max();
  CHECK(outcome([&] { (void)cairn::bootstrap_auc_ci(scores, labels, options); }) ==
        "limit_exceeded: cairn::bootstrap_auc_ci: bootstrap replicates of 18446744073709551615 × 16 bytes overflows "
        "std::size_t");
}

// input: 100 000 replicates under a memory limit of 1 MB
TEST_CASE("lib.roc.bootstrap_auc_ci.replicates_over_limit: replicates past the memory limit throw limit_exceeded",
          "[reliability][roc]") {
  const cairn::testing::MemoryLimit limit(1'000'000);
  cairn::BootstrapOptions options;
  options.replicates = 100'000;
  CHECK(outcome([&] { (void)cairn::bootstrap_auc_ci(scores, labels, options); }) ==
        "limit_exceeded: cairn::bootstrap_auc_ci: bootstrap replicates of 1.6 MB exceeds the memory limit of 1.0 MB");
}

// input: thread count −1
TEST_CASE("lib.roc.bootstrap_auc_ci.threads_negative: a thread count of -1 throws", "[reliability][roc]") {
  cairn::BootstrapOptions options;
  options.threads.count = -1;
  CHECK(outcome([&] { (void)cairn::bootstrap_auc_ci(scores, labels, options); }) ==
        "invalid_input: cairn::bootstrap_auc_ci: options.threads.count = -1: must be >= 0");
}

// input: thread count 10⁶
// outcome: capped at the hardware's threads: the one-thread replicates, bit for bit
TEST_CASE("lib.roc.bootstrap_auc_ci.threads_million: 10^6 threads give the one-thread result", "[reliability][roc]") {
  cairn::BootstrapOptions options;
  options.replicates = 200;
  options.threads.count = 1;
  const auto one = cairn::bootstrap_auc_ci(scores, labels, options);
  options.threads.count = 1'000'000;
  const auto many = cairn::bootstrap_auc_ci(scores, labels, options);
  CHECK(many.replicate_auc == one.replicate_auc);
}

// entry: `bootstrap_auc_ci` (weighted)
// input: weights of 1e300
// outcome: estimate 0.75 and the unit-weight replicates, bit for bit (weights scaled per class)
TEST_CASE("lib.roc.bootstrap_auc_ci.weights_huge: weighted bootstrap with weights of 1e300 has finite replicates",
          "[reliability][roc]") {
  cairn::BootstrapOptions options;
  options.replicates = 200;
  const auto unit = cairn::bootstrap_auc_ci(scores, labels, same_weights(1.0), options);
  const auto huge = cairn::bootstrap_auc_ci(scores, labels, same_weights(1e300), options);
  CHECK(huge.estimate == 0.75);
  CHECK(huge.replicate_auc == unit.replicate_auc);
}

// input: 2 zone ids for 4 scores
TEST_CASE("lib.roc.zone_report.zones_size_mismatch: zone_report with fewer zone ids than scores throws",
          "[reliability][roc]") {
  CHECK(outcome([] {
          (void)cairn::zone_report(scores, labels, std::vector<int>{1, 2});
        }) == "invalid_input: cairn::zone_report: zones.size() = 2: must equal scores.size() = 4");
}

// input: a reject band [0.8, 0.2]
TEST_CASE("lib.roc.zone_report.reject_reversed: a reject band with lower > upper throws", "[reliability][roc]") {
  cairn::ZoneOptions options;
  options.rules.push_back(cairn::ZoneRule{1, cairn::ZoneThreshold::cost_optimal, 0.0, cairn::RejectBand{0.8, 0.2}});
  CHECK(outcome([&] {
          (void)cairn::zone_report(scores, labels, std::vector<int>{1, 1, 1, 1}, options);
        }) ==
        "invalid_input: cairn::zone_report: options.rules[0].reject = [0.80000000000000004, 0.20000000000000001]: must "
        "be an interval lower <= upper");
}
