// Zones and refinement (Bonin-Font, Ortiz & Oliver 2010, §6.2, Table 1): a hand-computed four-zone scene with a fixed
// β, cost-optimal β, a reject band and an "all positive" zone, the overall row, weights, and the rule checks.
#include <cairn/roc.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "roc_test_support.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

struct Scene {
  std::vector<double> scores{5, 10, 15, 25, 22, 30, 50, 90, 100, 25, 40, 200, 300, 1, 2};
  std::vector<int> labels{0, 0, 1, 1, 0, 0, 0, 1, 1, 1, 0, 1, 1, 0, 1};
  std::vector<int> zones{0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 3, 3};
};

cairn::ZoneOptions scene_options() {
  return {.delta = 0.5,
          .single_beta = 21.0,
          .rules = {{.zone = 0, .threshold = cairn::ZoneThreshold::fixed, .beta = 12.0},
                    {.zone = 1, .reject = cairn::RejectBand{20.0, 85.0}},
                    {.zone = 3, .threshold = cairn::ZoneThreshold::all_positive}}};
}

}  // namespace

TEST_CASE("zone_report: the hand-computed scene, zone by zone", "[roc][zones]") {
  const Scene s;
  const auto report = cairn::zone_report(s.scores, s.labels, s.zones, scene_options());
  REQUIRE(report.zones.size() == 4);
  CHECK(report.single_beta == 21.0);
  const auto& z0 = report.zones[0];
  const auto& z1 = report.zones[1];
  const auto& z2 = report.zones[2];
  const auto& z3 = report.zones[3];
  CHECK(z0.zone == 0);
  CHECK(z3.zone == 3);
  // A unique β = 21 without refinement.
  CHECK(z0.samples == 4);
  CHECK(z0.fp_over_n == 0.0);
  CHECK(z0.fall_out == 0.0);
  CHECK(z0.recall == 0.5);
  CHECK(z1.fp_over_n == 0.5);
  CHECK(z1.fall_out == 1.0);
  CHECK(z1.recall == 1.0);
  CHECK(z2.fp_over_n == Approx(1.0 / 3.0));
  CHECK(z3.recall == 0.0);
  // Zone β: fixed 12; cost-optimal 50 (cost ½) and 40 (cost 0); all positive → −∞.
  CHECK(z0.beta == 12.0);
  CHECK(z1.beta == 50.0);
  CHECK(z2.beta == 40.0);
  CHECK(z3.beta == -std::numeric_limits<double>::infinity());
  // Refinement: zone 1's band [20, 85] leaves 22, 30, 50 (−) and 25 (+) unclassified.
  CHECK(z1.unclassified_negatives == 3);
  CHECK(z1.unclassified_positives == 1);
  CHECK(z1.refined.true_positives == 2);
  CHECK(z1.refined.false_positives == 0);
  CHECK(z1.fp_after_filter_over_n == 0.0);
  CHECK(z1.fall_out_refined == 0.0);
  CHECK(z1.recall_refined == Approx(2.0 / 3.0));
  CHECK(z0.recall_refined == 1.0);
  CHECK(z2.recall_refined == 1.0);
  CHECK(z2.fall_out_refined == 0.0);
  CHECK(z3.fp_after_filter_over_n == 0.5);
  CHECK(z3.fall_out_refined == 1.0);
  // AUC per zone without refinement.
  CHECK(z0.auc == 1.0);
  CHECK(z1.auc == Approx(7.0 / 9.0));
  CHECK(z2.auc == 1.0);
  CHECK(z3.auc == 1.0);
  // Overall: FP/N 4/15 → FPAF/N 1/15; fall-out 4/7 → 1/7; recall 6/8 → 7/8.
  const auto& all = report.overall;
  CHECK(all.samples == 15);
  CHECK(all.fp_over_n == Approx(4.0 / 15.0));
  CHECK(all.fall_out == Approx(4.0 / 7.0));
  CHECK(all.recall == Approx(6.0 / 8.0));
  CHECK(all.fp_after_filter_over_n == Approx(1.0 / 15.0));
  CHECK(all.fall_out_refined == Approx(1.0 / 7.0));
  CHECK(all.recall_refined == Approx(7.0 / 8.0));
  const std::vector<double> ones(s.scores.size(), 1.0);
  CHECK(all.auc == Approx(roc_test::brute_force_auc(s.scores, s.labels, ones)).epsilon(1e-14));
  CHECK(std::isnan(all.beta));
}

TEST_CASE("zone_report: default single β is the overall cost optimum; weights scale the counts", "[roc][zones]") {
  const Scene s;
  cairn::ZoneOptions options = scene_options();
  options.single_beta.reset();
  const auto report = cairn::zone_report(s.scores, s.labels, s.zones, options);
  CHECK(report.single_beta == cairn::best_threshold(s.scores, s.labels, {.delta = 0.5}).threshold);
  const std::vector<double> twos(s.scores.size(), 2.0);
  const auto weighted = cairn::zone_report(s.scores, s.labels, s.zones, twos, options);
  CHECK(weighted.single_beta == report.single_beta);
  for (std::size_t k = 0; k < report.zones.size(); ++k) {
    CHECK(weighted.zones[k].samples == 2 * report.zones[k].samples);
    CHECK(weighted.zones[k].beta == report.zones[k].beta);
    CHECK(weighted.zones[k].fp_after_filter_over_n == report.zones[k].fp_after_filter_over_n);
    CHECK(weighted.zones[k].recall_refined == report.zones[k].recall_refined);
  }
  // Lower-is-positive on negated scores and negated bands: the same table.
  std::vector<double> negated;
  for (const double v : s.scores) negated.push_back(-v);
  cairn::ZoneOptions mirrored = scene_options();
  mirrored.direction = cairn::ScoreDirection::lower_is_positive;
  mirrored.single_beta = -21.0;
  mirrored.rules[0].beta = -12.0;
  mirrored.rules[1].reject = cairn::RejectBand{-85.0, -20.0};
  const auto m = cairn::zone_report(negated, s.labels, s.zones, mirrored);
  const auto r = cairn::zone_report(s.scores, s.labels, s.zones, scene_options());
  for (std::size_t k = 0; k < r.zones.size(); ++k) {
    CHECK(m.zones[k].beta == -r.zones[k].beta);
    CHECK(m.zones[k].fp_over_n == r.zones[k].fp_over_n);
    CHECK(m.zones[k].recall_refined == r.zones[k].recall_refined);
    CHECK(m.zones[k].unclassified_negatives == r.zones[k].unclassified_negatives);
  }
}

TEST_CASE("zone_report: a rule for an absent zone gives an empty row; one-class zones have NaN AUC", "[roc][zones]") {
  const Scene s;
  cairn::ZoneOptions options = scene_options();
  options.rules.push_back({.zone = 7, .threshold = cairn::ZoneThreshold::fixed, .beta = 1.0});
  std::vector<int> zones = s.zones;
  zones[2] = 5;  // a zone with one negative... and one positive only → one class
  const auto report = cairn::zone_report(s.scores, s.labels, zones, options);
  REQUIRE(report.zones.size() == 6);
  CHECK(report.zones[4].zone == 5);
  CHECK(std::isnan(report.zones[4].auc));
  CHECK(report.zones[5].zone == 7);
  CHECK(report.zones[5].samples == 0);
  CHECK(std::isnan(report.zones[5].fp_over_n));
}

TEST_CASE("zone_report: bad rules and sizes are rejected with the argument named", "[roc][zones][bad-input]") {
  const Scene s;
  auto message = [&](const cairn::ZoneOptions& options, const std::vector<int>& zones) {
    return cairn::testing::invalid_input_message([&] { (void)cairn::zone_report(s.scores, s.labels, zones, options); });
  };
  cairn::ZoneOptions twice = scene_options();
  twice.rules.push_back({.zone = 1});
  CHECK(message(twice, s.zones) == "cairn::zone_report: options.rules[3].zone = 1: appears twice");
  cairn::ZoneOptions reversed = scene_options();
  reversed.rules[1].reject = cairn::RejectBand{85.0, 20.0};
  CHECK(message(reversed, s.zones) ==
        "cairn::zone_report: options.rules[1].reject = [85, 20]: must be an interval lower <= upper");
  cairn::ZoneOptions nan_beta = scene_options();
  nan_beta.rules[0].beta = std::numeric_limits<double>::quiet_NaN();
  CHECK(message(nan_beta, s.zones) == "cairn::zone_report: options.rules[0].beta = nan: must not be NaN");
  CHECK(message(scene_options(), std::vector<int>{0, 1}) ==
        "cairn::zone_report: zones.size() = 2: must equal scores.size() = 15");
}
