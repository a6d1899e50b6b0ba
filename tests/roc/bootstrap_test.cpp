// Stratified bootstrap CI: identical for 1 and 2 threads and across runs, seeded, stratified (every replicate
// keeps m and n), percentile quantiles of type 7, and close to DeLong's standard error on a large sample.
#include <cairn/roc.hpp>

#include <algorithm>
#include <cmath>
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
