// Inputs: the order-preserving score keys and the radix sort behind every ROC function, and bad input (one class
// only, NaN scores, negative weights, size mismatch, invalid labels and options) rejected at every entry point
// with a message naming the function, the argument and the value.
#include <cairn/roc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"
#include "support/messages.hpp"

TEMPLATE_TEST_CASE("score_key preserves order and equality; key_score inverts it", "[roc][keys]", float, double) {
  using T = TestType;
  using L = std::numeric_limits<T>;
  const std::vector<T> ascending{-L::infinity(), -L::max(),       T(-1e10), T(-1),  -L::min(), -L::denorm_min(),
                                 T(0),           L::denorm_min(), L::min(), T(0.1), T(1),      T(1e10),
                                 L::max(),       L::infinity()};
  for (std::size_t i = 0; i + 1 < ascending.size(); ++i) {
    INFO("i = " << i);
    CHECK(cairn::detail::score_key(ascending[i]) < cairn::detail::score_key(ascending[i + 1]));
  }
  for (const T v : ascending) CHECK(cairn::detail::key_score<T>(cairn::detail::score_key(v)) == v);
  CHECK(cairn::detail::score_key(T(-0.0)) == cairn::detail::score_key(T(0.0)));
}

TEMPLATE_TEST_CASE("score_key on integers", "[roc][keys]", std::int8_t, std::uint16_t, int, unsigned, long long,
                   std::uint64_t) {
  using T = TestType;
  using L = std::numeric_limits<T>;
  std::vector<T> ascending{L::min(), static_cast<T>(L::min() / 2), T(0), T(1), static_cast<T>(L::max() / 2), L::max()};
  ascending.erase(std::unique(ascending.begin(), ascending.end()), ascending.end());  // unsigned: min = min/2 = 0
  for (std::size_t i = 0; i + 1 < ascending.size(); ++i) {
    CHECK(cairn::detail::score_key(ascending[i]) < cairn::detail::score_key(ascending[i + 1]));
  }
  for (const T v : ascending) CHECK(cairn::detail::key_score<T>(cairn::detail::score_key(v)) == v);
}

TEMPLATE_TEST_CASE("radix_sort_bits equals std::sort, stable, payload carried", "[roc][radix]", std::uint32_t,
                   std::uint64_t) {
  using Key = TestType;
  cairn::Rng rng(91);
  std::vector<std::uint32_t> counts;
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{24}, std::size_t{25}, std::size_t{5000}}) {
    for (const unsigned bits : {1u, 9u, 13u, 24u, 25u, 37u, 64u}) {
      if (bits > sizeof(Key) * 8) continue;
      std::vector<Key> keys(n);
      std::vector<std::uint32_t> payload(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t r = rng();
        keys[i] = static_cast<Key>(bits >= 64 ? r : r & ((std::uint64_t{1} << bits) - 1));
        if (i % 3 == 0 && i > 0) keys[i] = keys[i - 1];  // ties, to check stability
        payload[i] = static_cast<std::uint32_t>(i);
      }
      std::vector<Key> expected = keys;
      std::sort(expected.begin(), expected.end());
      const std::vector<Key> original = keys;
      std::vector<Key> scratch(n);
      std::vector<std::uint32_t> payload_scratch(n);
      cairn::detail::radix_sort_bits<Key, std::uint32_t>(keys, scratch, bits, counts, payload, payload_scratch);
      INFO("n = " << n << ", bits " << bits);
      CHECK(keys == expected);
      bool stable = true;
      for (std::size_t i = 0; i < n; ++i) {
        stable = stable && original[payload[i]] == keys[i];
        if (i > 0 && keys[i] == keys[i - 1]) stable = stable && payload[i] > payload[i - 1];
      }
      CHECK(stable);
    }
  }
}

TEMPLATE_TEST_CASE("ranking: buckets and groups for narrow, wide and tied score ranges", "[roc][ranking]", float,
                   double, std::int64_t) {
  using T = TestType;
  cairn::Rng rng(92);
  for (const int shape : {0, 1, 2, 3}) {
    const std::size_t n = 70000;  // several buckets
    std::vector<T> scores(n);
    std::vector<int> labels(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double z = cairn::standard_normal(rng);
      double v = 0;
      switch (shape) {
        case 0:
          v = z;
          break;  // wide, both signs
        case 1:
          v = 0.5 + 1e-6 * z;
          break;  // a very narrow range
        case 2:
          v = std::round(z * 3.0);
          break;  // heavy ties
        default:
          v = i % 1000 == 0 ? 1e12 * z : 1e-3 * z;
          break;  // a few huge outliers
      }
      scores[i] = static_cast<T>(std::is_integral_v<T> ? std::round(v * 1e6) : v);
      labels[i] = cairn::uniform01(rng) < 0.3 ? 1 : 0;
    }
    const auto l = cairn::detail::label_view(labels);
    const auto ranked =
        cairn::detail::rank_samples("test", std::span<const T>(scores), l, std::span<const cairn::detail::NoWeights>{});
    // Groups best first must come out in strictly descending key order with the right class counts.
    std::vector<std::pair<T, int>> expected(n);
    for (std::size_t i = 0; i < n; ++i) expected[i] = {scores[i], labels[i]};
    std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::size_t at = 0;
    bool ok = true;
    cairn::detail::for_each_group(ranked, cairn::ScoreDirection::higher_is_positive,
                                  [&](auto key, std::uint64_t cp, std::uint64_t cn) {
                                    const T s = cairn::detail::key_score<T>(key);
                                    std::uint64_t p = 0;
                                    std::uint64_t q = 0;
                                    for (; at < n && expected[at].first == s; ++at) (expected[at].second ? p : q) += 1;
                                    ok = ok && p == cp && q == cn && p + q > 0;
                                  });
    INFO("shape " << shape << ", buckets " << ranked.buckets());
    CHECK(ok);
    CHECK(at == n);
    CHECK(ranked.buckets() >= 1);
  }
}

namespace {

using cairn::testing::invalid_input_message;

const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
const std::vector<int> labels{0, 0, 1, 1};

}  // namespace

TEST_CASE("bad input: one class only", "[roc][bad-input]") {
  const std::vector<int> negatives{0, 0, 0, 0};
  CHECK(invalid_input_message([&] { (void)cairn::auc(scores, negatives); }) ==
        "cairn::auc: labels: no positive samples (0 positive, 4 negative samples): ROC analysis needs both classes");
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_curve(scores, std::vector<int>{1, 1, 1, 1});
        }) ==
        "cairn::roc_curve: labels: no negative samples (4 positive, 0 negative samples): ROC analysis needs both "
        "classes");
  // Zero weights remove the only positive.
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(scores, std::vector<int>{0, 0, 0, 1}, std::vector<double>{1, 1, 1, 0});
        }) ==
        "cairn::auc: labels: no positive samples (0 positive, 3 negative samples): ROC analysis needs both classes");
  CHECK(invalid_input_message([&] {
          (void)cairn::delong(scores, std::vector<int>{0, 0, 0, 1});
        }) ==
        "cairn::delong: labels: DeLong's variance needs at least 2 positive and 2 negative samples (got 1 positive, 3 "
        "negative)");
  CHECK(invalid_input_message([&] {
          (void)cairn::delong_test(scores, scores, std::vector<int>{1, 1, 1, 1});
        }).find("cairn::delong_test: labels: no negative samples") == 0);
  CHECK_THROWS_AS(cairn::best_threshold(scores, negatives), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::average_precision(scores, negatives), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::bootstrap_auc_ci(scores, negatives), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::partial_auc(scores, negatives, {.max_fall_out = 0.5}), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::zone_report(scores, negatives, std::vector<int>{0, 0, 1, 1}), cairn::invalid_input);
}

TEST_CASE("bad input: NaN and infinite scores", "[roc][bad-input]") {
  const std::vector<double> with_nan{0.1, NAN, 0.35, 0.8};
  CHECK(invalid_input_message([&] { (void)cairn::auc(with_nan, labels); }) ==
        "cairn::auc: scores[1] = nan: must be finite");
  const std::vector<float> with_inf{0.1f, 0.4f, 0.35f, std::numeric_limits<float>::infinity()};
  CHECK(invalid_input_message([&] { (void)cairn::roc_curve(with_inf, labels); }) ==
        "cairn::roc_curve: scores[3] = inf: must be finite");
  CHECK(invalid_input_message([&] { (void)cairn::delong_test(scores, with_nan, labels); }) ==
        "cairn::delong_test: scores2[1] = nan: must be finite");
  CHECK(invalid_input_message([&] { (void)cairn::confusion_at(with_nan, labels, 0.5); }) ==
        "cairn::confusion_at: scores[1] = nan: must be finite");
  CHECK(invalid_input_message([&] { (void)cairn::confusion_at(scores, labels, NAN); }) ==
        "cairn::confusion_at: beta = nan: must not be NaN");
  // A NaN score with zero weight is still rejected.
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(with_nan, labels, std::vector<double>{1, 0, 1, 1});
        }) == "cairn::auc: scores[1] = nan: must be finite");
}

TEST_CASE("bad input: weights", "[roc][bad-input]") {
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(scores, labels, std::vector<double>{1, -0.5, 1, 1});
        }) == "cairn::auc: weights[1] = -0.5: must be >= 0");
  CHECK(invalid_input_message([&] {
          (void)cairn::average_precision(scores, labels, std::vector<double>{1, 1, NAN, 1});
        }) == "cairn::average_precision: weights[2] = nan: must be finite");
  CHECK(invalid_input_message([&] {
          (void)cairn::roc_curve(scores, labels, std::vector<double>{1, 1});
        }) == "cairn::roc_curve: weights.size() = 2: must equal scores.size() = 4");
}

TEST_CASE("bad input: sizes and empty input", "[roc][bad-input]") {
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(scores, std::vector<int>{0, 1});
        }) == "cairn::auc: labels.size() = 2: must equal scores.size() = 4");
  CHECK(invalid_input_message([&] { (void)cairn::auc(std::vector<double>{}, std::vector<int>{}); }) ==
        "cairn::auc: scores: must not be empty");
  CHECK(invalid_input_message([&] {
          (void)cairn::delong_test(scores, std::vector<double>{1, 2}, labels);
        }) == "cairn::delong_test: scores2.size() = 2: must equal scores1.size() = 4");
  CHECK(invalid_input_message([&] { (void)cairn::zone_report(scores, labels, std::vector<int>{1}); }) ==
        "cairn::zone_report: zones.size() = 1: must equal scores.size() = 4");
}

TEST_CASE("bad input: labels", "[roc][bad-input]") {
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(scores, std::vector<int>{0, 2, 1, 1});
        }) ==
        "cairn::auc: labels[1] = 2: must be 0 or 1 (or -1/+1); for other label values use "
        "cairn::binary_labels(labels, positive)");
  CHECK(invalid_input_message([&] {
          (void)cairn::auc(scores, std::vector<double>{0, 1, NAN, 1});
        }).find("cairn::auc: labels[2] = nan") == 0);
  const std::vector<double> float_classes{0.5, 2.5, NAN, 2.5};
  CHECK(invalid_input_message([&] { (void)cairn::auc(scores, cairn::binary_labels(float_classes, 2.5)); }) ==
        "cairn::auc: labels[2] = nan: must not be NaN");
  // With binary_labels, any other value is simply negative.
  const std::vector<int> three_classes{0, 2, 1, 1};
  CHECK(cairn::auc(scores, cairn::binary_labels(three_classes, 1)) == 0.75);
}

TEST_CASE("bad input: options", "[roc][bad-input]") {
  CHECK(invalid_input_message([&] { (void)cairn::partial_auc(scores, labels, {.max_fall_out = 0.0}); }) ==
        "cairn::partial_auc: options.max_fall_out = 0: must be in (0, 1]");
  CHECK(invalid_input_message([&] { (void)cairn::partial_auc(scores, labels, {.max_fall_out = 1.5}); }) ==
        "cairn::partial_auc: options.max_fall_out = 1.5: must be in (0, 1]");
  CHECK(invalid_input_message([&] { (void)cairn::delong_ci(scores, labels, {.level = 1.0}); }) ==
        "cairn::delong_ci: options.level = 1: must be in (0, 1)");
  CHECK(invalid_input_message([&] { (void)cairn::best_threshold(scores, labels, {.delta = -1.0}); }) ==
        "cairn::best_threshold: options.delta = -1: must be finite and >= 0");
  CHECK(invalid_input_message([&] { (void)cairn::bootstrap_auc_ci(scores, labels, {.replicates = 1}); }) ==
        "cairn::bootstrap_auc_ci: options.replicates = 1: must be >= 2");
  CHECK(invalid_input_message([&] { (void)cairn::bootstrap_auc_ci(scores, labels, {.level = 0.0}); }) ==
        "cairn::bootstrap_auc_ci: options.level = 0: must be in (0, 1)");
}

TEST_CASE("ranking: weighted AUC on the large-input path equals a std::sort reference", "[roc][ranking][weights]") {
  cairn::Rng rng(93);
  const std::size_t n = 90000;
  std::vector<float> scores(n);
  std::vector<int> labels(n);
  std::vector<double> weights(n);
  for (std::size_t i = 0; i < n; ++i) {
    labels[i] = cairn::uniform01(rng) < 0.35 ? 1 : 0;
    scores[i] = static_cast<float>(std::round((cairn::standard_normal(rng) + 0.7 * labels[i]) * 200.0) / 200.0);
    weights[i] = cairn::uniform01(rng) < 0.05 ? 0.0 : cairn::uniform_real(rng, 0.2, 3.0);
  }
  // Reference: sort (score, index), walk the tie groups from the top.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  double above = 0.0;
  double negatives = 0.0;
  double u = 0.0;
  for (std::size_t i = 0; i < n;) {
    double p = 0.0;
    double q = 0.0;
    std::size_t j = i;
    for (; j < n && scores[order[j]] == scores[order[i]]; ++j) (labels[order[j]] == 1 ? p : q) += weights[order[j]];
    u += q * (above + 0.5 * p);
    above += p;
    negatives += q;
    i = j;
  }
  CHECK(cairn::auc(scores, labels, weights) == Approx(u / (above * negatives)).epsilon(1e-12));
  const auto curve = cairn::roc_curve(scores, labels, weights);
  CHECK(cairn::auc(curve) == Approx(u / (above * negatives)).epsilon(1e-12));
  CHECK(curve.positives == Approx(above).epsilon(1e-12));
}

TEST_CASE("ranking: inputs over 4 MiB (huge-page buffers) give the exact AUC", "[roc][ranking][large]") {
  cairn::Rng rng(94);
  const std::size_t n = 1100000;
  std::vector<float> grid(n);  // integer scores 0..1999: a narrow key range
  std::vector<float> wide(n);  // normal scores: a wide key range, both signs
  std::vector<std::uint8_t> labels(n);
  std::vector<std::uint64_t> count[2] = {std::vector<std::uint64_t>(2000, 0), std::vector<std::uint64_t>(2000, 0)};
  std::vector<float> by_class[2];
  for (std::size_t i = 0; i < n; ++i) {
    labels[i] = cairn::uniform01(rng) < 0.45 ? 1 : 0;
    const double z = cairn::standard_normal(rng) + 0.6 * labels[i];
    grid[i] = static_cast<float>(std::clamp(std::round(1000.0 + 300.0 * z), 0.0, 1999.0));
    wide[i] = static_cast<float>(z);
    ++count[labels[i]][static_cast<std::size_t>(grid[i])];
    by_class[labels[i]].push_back(wide[i]);
  }
  // Grid: U = Σ_v positives(v) · (negatives below v + ½ negatives at v), by counting.
  double u = 0.0;
  double below = 0.0;
  for (std::size_t v = 0; v < 2000; ++v) {
    u += static_cast<double>(count[1][v]) * (below + 0.5 * static_cast<double>(count[0][v]));
    below += static_cast<double>(count[0][v]);
  }
  const auto m = static_cast<double>(by_class[1].size());
  const auto q = static_cast<double>(by_class[0].size());
  CHECK(cairn::auc(grid, labels) == Approx(u / (m * q)).epsilon(1e-14));
  // Wide: sort each class, merge.
  std::sort(by_class[0].begin(), by_class[0].end());
  std::sort(by_class[1].begin(), by_class[1].end());
  double wide_u = 0.0;
  std::size_t j = 0;
  std::size_t k = 0;
  for (const float p : by_class[1]) {
    while (j < by_class[0].size() && by_class[0][j] < p) ++j;
    k = std::max(k, j);
    while (k < by_class[0].size() && by_class[0][k] == p) ++k;
    wide_u += static_cast<double>(j) + 0.5 * static_cast<double>(k - j);
  }
  CHECK(cairn::auc(wide, labels) == Approx(wide_u / (m * q)).epsilon(1e-14));
  CHECK(cairn::delong(wide, labels).auc == Approx(wide_u / (m * q)).epsilon(1e-14));
}

TEST_CASE("the input concepts: which score, weight and label types the ROC functions take", "[roc][concepts]") {
  // Checked at run time (CHECK, not static_assert), so that a wrong concept fails a test rather than the build.
  CHECK(cairn::ScoreSequence<std::vector<double>>);
  CHECK(cairn::ScoreSequence<std::vector<int>>);
  CHECK(cairn::ScoreSequence<Eigen::VectorXf>);
  CHECK_FALSE(cairn::ScoreSequence<std::vector<long double>>);  // no order-preserving key for long double
  CHECK_FALSE(cairn::ScoreSequence<std::vector<std::string>>);  // a sequence, but not of numbers
  CHECK_FALSE(cairn::ScoreSequence<double>);
  CHECK(cairn::WeightSequence<std::vector<float>>);
  CHECK_FALSE(cairn::WeightSequence<std::vector<std::string>>);
  CHECK_FALSE(cairn::WeightSequence<int>);
  CHECK(cairn::LabelInput<std::vector<int>>);
  CHECK_FALSE(cairn::LabelInput<std::vector<std::string>>);  // names need cairn::binary_labels
  CHECK(cairn::LabelInput<cairn::BinaryLabels<std::vector<std::string>>>);
}
