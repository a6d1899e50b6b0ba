// Stratified bootstrap CI: identical for 1 and 2 threads and across runs, seeded, stratified (every replicate
// keeps m and n), percentile quantiles of type 7, and close to DeLong's standard error on a large sample.
#include <cairn/roc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "roc_test_support.hpp"
#include "support/catch.hpp"

TEST_CASE("bootstrap_auc_ci: identical for 1 and 2 threads, and run to run", "[roc][bootstrap][threads]") {
  const auto data = roc_test::random_samples(61, 300, 12, 0.6);
  for (const bool weighted : {false, true}) {
    INFO((weighted ? "weighted" : "unweighted"));
    auto run = [&](int threads) {
      const cairn::BootstrapOptions options{.level = 0.9, .replicates = 203, .seed = 17, .threads = {threads}};
      return weighted ? cairn::bootstrap_auc_ci(data.scores, data.labels, data.weights, options)
                      : cairn::bootstrap_auc_ci(data.scores, data.labels, options);
    };
    const auto one = run(1);
    const auto two = run(2);
    const auto again = run(2);
    CHECK(one.replicate_auc == two.replicate_auc);
    CHECK(two.replicate_auc == again.replicate_auc);
    CHECK(one.lower == two.lower);
    CHECK(one.upper == two.upper);
    CHECK(one.standard_error == two.standard_error);
    CHECK(one.replicate_auc.size() == 203);
  }
}

TEST_CASE("bootstrap_auc_ci: seeds, quantiles and the estimate", "[roc][bootstrap]") {
  const auto data = roc_test::random_samples(62, 250, 30, 0.7);
  const auto a = cairn::bootstrap_auc_ci(data.scores, data.labels, {.replicates = 500, .seed = 1});
  const auto b = cairn::bootstrap_auc_ci(data.scores, data.labels, {.replicates = 500, .seed = 2});
  CHECK(a.replicate_auc != b.replicate_auc);
  CHECK(a.estimate == cairn::auc(data.scores, data.labels));
  CHECK(a.method == cairn::CiMethod::bootstrap);
  CHECK(a.level == 0.95);
  CHECK(a.replicate_auc.size() == 500);
  // The level goes through the options struct as for delong_ci: 90 % is narrower than 95 %, same replicates.
  const auto narrow = cairn::bootstrap_auc_ci(data.scores, data.labels, {.level = 0.9, .replicates = 500, .seed = 1});
  CHECK(narrow.replicate_auc == a.replicate_auc);
  CHECK(narrow.level == 0.9);
  CHECK(narrow.lower >= a.lower);
  CHECK(narrow.upper <= a.upper);
  std::vector<double> sorted = a.replicate_auc;
  std::sort(sorted.begin(), sorted.end());
  // Type 7: h = (R − 1) p; 499 · 0.025 = 12.475 → x[12] + 0.475 (x[13] − x[12]).
  CHECK(a.lower == Approx(sorted[12] + 0.475 * (sorted[13] - sorted[12])).epsilon(1e-15));
  CHECK(a.upper == Approx(sorted[486] + 0.525 * (sorted[487] - sorted[486])).epsilon(1e-15));
  CHECK(a.lower < a.estimate);
  CHECK(a.estimate < a.upper);
  CHECK(cairn::detail::quantile_type7(std::vector<double>{1, 2, 3, 4}, 0.5) == 2.5);
  CHECK(cairn::detail::quantile_type7(std::vector<double>{1, 2, 3, 4}, 1.0) == 4.0);
  CHECK(cairn::detail::quantile_type7(std::vector<double>{1, 2, 3, 4}, 0.0) == 1.0);
}

TEST_CASE("bootstrap_auc_ci: every replicate is stratified", "[roc][bootstrap]") {
  // With one positive and three negatives, a stratified replicate always holds that positive: its AUC is a
  // multiple of 1/3 (negatives beaten / 3), never the "no positive" failure of a plain bootstrap.
  const std::vector<double> scores{0.9, 0.1, 0.5, 0.95};
  const std::vector<int> labels{1, 0, 0, 0};
  const auto ci = cairn::bootstrap_auc_ci(scores, labels, {.replicates = 300, .seed = 3});
  for (const double a : ci.replicate_auc) {
    CHECK(a * 3.0 == Approx(std::round(a * 3.0)).margin(1e-12));  // (number of negatives beaten) / 3
    CHECK(a >= 0.0);
    CHECK(a <= 1.0);
  }
}

TEST_CASE("bootstrap_auc_ci: the standard error agrees with DeLong's on a large sample", "[roc][bootstrap]") {
  const auto data = roc_test::random_samples(63, 2000, 40, 0.8);
  const auto boot = cairn::bootstrap_auc_ci(data.scores, data.labels, {.replicates = 400, .seed = 5});
  const auto delong = cairn::delong(data.scores, data.labels);
  // 400 replicates estimate an SD to about ±7 % (1/√(2·400)); allow 20 %.
  CHECK(boot.standard_error == Approx(delong.standard_error).epsilon(0.2));
  const auto ci = cairn::delong_ci(data.scores, data.labels, {.level = 0.95});
  CHECK(boot.lower == Approx(ci.lower).margin(0.02));
  CHECK(boot.upper == Approx(ci.upper).margin(0.02));
}

TEST_CASE("bootstrap_auc_ci: every sample of each class can be drawn, with the right probabilities",
          "[roc][bootstrap]") {
  // Two positives (scores 3, 1) and two negatives (2, 0). A replicate draws 2 positives and 2 negatives uniformly
  // with replacement: 16 equally likely ordered draws, enumerated here, give the exact law of the replicate AUC
  // (0.25 with probability 1/16 … 1 with probability 1/16). A resampler that never picks some sample (an index
  // range one short) misses values or shifts the frequencies.
  const std::vector<double> scores{3, 2, 1, 0};
  const std::vector<int> labels{1, 0, 1, 0};
  const double pos[] = {3, 1};
  const double neg[] = {2, 0};
  std::map<double, double> law;  // replicate AUC → probability
  for (const int p1 : {0, 1}) {
    for (const int p2 : {0, 1}) {
      for (const int n1 : {0, 1}) {
        for (const int n2 : {0, 1}) {
          double beaten = 0;
          for (const double p : {pos[p1], pos[p2]}) {
            for (const double n : {neg[n1], neg[n2]}) beaten += p > n ? 1.0 : 0.0;
          }
          law[beaten / 4.0] += 1.0 / 16.0;
        }
      }
    }
  }
  REQUIRE(law.size() == 4);  // 0.25, 0.5, 0.75, 1
  const std::size_t replicates = 4000;
  const std::vector<double> unit_weights{1, 1, 1, 1};
  for (const bool weighted : {false, true}) {
    INFO((weighted ? "weighted" : "unweighted"));
    const cairn::BootstrapOptions options{.replicates = replicates, .seed = 77};
    const auto ci = weighted ? cairn::bootstrap_auc_ci(scores, labels, unit_weights, options)
                             : cairn::bootstrap_auc_ci(scores, labels, options);
    CHECK(ci.estimate == 0.75);
    std::map<double, double> seen;
    for (const double a : ci.replicate_auc) {
      const double value = std::round(a * 4.0) / 4.0;
      CHECK(a == Approx(value).margin(1e-12));
      seen[value] += 1.0;
    }
    for (const auto& [value, probability] : law) {
      INFO("replicate AUC " << value << ", probability " << probability);
      const double count = seen[value];
      // Binomial(R, p): 5 standard deviations.
      const double sd = std::sqrt(static_cast<double>(replicates) * probability * (1 - probability));
      CHECK(std::abs(count - static_cast<double>(replicates) * probability) < 5 * sd);
    }
    CHECK(seen.size() == law.size());
  }
}

TEST_CASE("bootstrap_auc_ci: the replicates' mean is the estimate and standard_error their sample s.d.",
          "[roc][bootstrap]") {
  // E[replicate AUC] is the data's AUC for the stratified bootstrap (every positive–negative pair is equally
  // likely in a replicate). standard_error is the sample standard deviation, with R − 1 in the denominator.
  const auto data = roc_test::random_samples(64, 60, 8, 0.5);
  for (const std::size_t replicates : {std::size_t{2}, std::size_t{10}, std::size_t{3000}}) {
    INFO("R = " << replicates);
    const auto ci = cairn::bootstrap_auc_ci(data.scores, data.labels, {.replicates = replicates, .seed = 9});
    REQUIRE(ci.replicate_auc.size() == replicates);
    double mean = 0;
    for (const double a : ci.replicate_auc) mean += a;
    mean /= static_cast<double>(replicates);
    double squares = 0;
    for (const double a : ci.replicate_auc) squares += (a - mean) * (a - mean);
    const double sd = std::sqrt(squares / static_cast<double>(replicates - 1));
    CHECK(ci.standard_error == Approx(sd).epsilon(1e-12));
    if (replicates == 3000) CHECK(std::abs(mean - ci.estimate) < 5 * sd / std::sqrt(3000.0));
  }
  // Two replicates: the s.d. is |a − b| / √2.
  const auto two = cairn::bootstrap_auc_ci(data.scores, data.labels, {.replicates = 2, .seed = 4});
  CHECK(two.standard_error ==
        Approx(std::abs(two.replicate_auc[0] - two.replicate_auc[1]) / std::sqrt(2.0)).epsilon(1e-12));
}
