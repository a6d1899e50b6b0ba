// Uncertainty of the AUC: Hanley & McNeil's (1982) standard error, DeLong, DeLong & Clarke-Pearson's (1988)
// variance from placement values — computed in O(n log n) from one sort as in Sun & Xu (2014) —, the normal
// confidence intervals of both (ConfidenceInterval, the type bootstrap_auc_ci returns too), and DeLong's paired
// test of two scores on the same samples.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/math/normal.hpp"
#include "cairn/core/values.hpp"
#include "cairn/roc/area.hpp"
#include "cairn/roc/curve.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/radix_sort.hpp"
#include "cairn/roc/detail/ranking.hpp"

namespace cairn {

/// How a ConfidenceInterval was computed.
enum class CiMethod {
  delong,         ///< AUC ± z·SE with DeLong et al.'s (1988) variance
  hanley_mcneil,  ///< AUC ± z·SE with Hanley & McNeil's (1982) standard error
  bootstrap,      ///< percentile interval of stratified bootstrap replicates
};

/// A confidence interval for an AUC, the one result type of delong_ci, hanley_mcneil_ci and bootstrap_auc_ci.
struct ConfidenceInterval {
  double estimate = 0.0;        ///< the AUC of the data
  double lower = 0.0;           ///< normal methods: max(0, estimate − z·SE); bootstrap: the (1 − level)/2 quantile
  double upper = 0.0;           ///< normal methods: min(1, estimate + z·SE); bootstrap: the (1 + level)/2 quantile
  double level = 0.95;          ///< the coverage asked for, in (0, 1)
  double standard_error = 0.0;  ///< the SE of the method; bootstrap: the replicates' standard deviation
  CiMethod method = CiMethod::delong;
  std::vector<double> replicate_auc{};  ///< bootstrap only: replicate r's AUC at index r (empty otherwise)
};

/// Options of the normal-theory intervals (delong_ci, hanley_mcneil_ci).
struct ConfidenceOptions {
  double level = 0.95;  ///< coverage, in (0, 1); z = Φ⁻¹((1 + level)/2)
  ScoreDirection direction = ScoreDirection::higher_is_positive;
};

/// DeLong's estimate: the AUC, its variance S₁₀/m + S₀₁/n and standard error.
struct DelongEstimate {
  double auc = 0.0;
  double variance = 0.0;
  double standard_error = 0.0;
  std::size_t positives = 0;
  std::size_t negatives = 0;
};

/// DeLong's paired test of H₀: AUC₁ = AUC₂ for two scores of the same samples.
struct DelongTest {
  double auc1 = 0.0;
  double auc2 = 0.0;
  double difference = 0.0;  // auc1 − auc2
  double variance = 0.0;    // variance of the difference (covariance of the two AUCs included)
  double z = 0.0;           // difference / √variance (0 when both are 0; ±∞ when only the variance is 0)
  double p_value = 1.0;     // two-sided, 2 (1 − Φ(|z|))
};

namespace detail {

inline void check_level(std::string_view function, double level) {
  if (!(level > 0.0 && level < 1.0)) throw_invalid(function, "options.level", level, "must be in (0, 1)");
}

/// The normal interval estimate ± z·SE, z = Φ⁻¹((1 + level)/2), clipped to [0, 1].
inline ConfidenceInterval normal_interval(double estimate, double standard_error, double level, CiMethod method) {
  const double z = normal_quantile(0.5 + 0.5 * level);
  ConfidenceInterval ci;
  ci.estimate = estimate;
  ci.lower = std::clamp(estimate - z * standard_error, 0.0, 1.0);
  ci.upper = std::clamp(estimate + z * standard_error, 0.0, 1.0);
  ci.level = level;
  ci.standard_error = standard_error;
  ci.method = method;
  return ci;
}

inline void require_two_per_class(std::string_view function, std::size_t positives, std::size_t negatives) {
  if (positives < 2 || negatives < 2) {
    detail::throw_invalid(function, "labels",
                          "DeLong's variance needs at least 2 positive and 2 negative samples (got " +
                              std::to_string(positives) + " positive, " + std::to_string(negatives) + " negative)");
  }
}

template <class S, class P>
DelongEstimate delong_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  const std::size_t m = ranked.positives();
  const std::size_t n = ranked.negatives();
  const double auc = auc_from_ranked(ranked, direction);
  const auto md = static_cast<double>(m);
  const auto nd = static_cast<double>(n);
  double s10 = 0.0;
  double s01 = 0.0;
  double pos_above = 0.0;
  double neg_above = 0.0;
  for_each_group(ranked, direction, [&](auto, auto cp, auto cn) {
    const auto p = static_cast<double>(cp);
    const auto q = static_cast<double>(cn);
    const double v10 = (nd - neg_above - 0.5 * q) / nd;  // share of negatives a positive here beats
    const double v01 = (pos_above + 0.5 * p) / md;       // share of positives that beat a negative here
    s10 += p * (v10 - auc) * (v10 - auc);
    s01 += q * (v01 - auc) * (v01 - auc);
    pos_above += p;
    neg_above += q;
  });
  s10 /= md - 1.0;
  s01 /= nd - 1.0;
  DelongEstimate estimate;
  estimate.auc = auc;
  estimate.variance = s10 / md + s01 / nd;
  estimate.standard_error = std::sqrt(estimate.variance);
  estimate.positives = m;
  estimate.negatives = n;
  return estimate;
}

/// The ranking of one score with the sample index as payload, checked for DeLong (both classes, ≥ 2 each).
template <class S, class T>
RankedSamples<S, std::uint32_t> indexed_ranking(std::string_view function, std::string_view score_argument,
                                                std::span<const S> scores, const LabelView<T>& labels) {
  check_sizes(function, score_argument, scores, labels);
  // n < 2^32 is checked by build_ranking.
  auto ranked = build_ranking<S, std::uint32_t>(
      function, score_argument, scores, labels, [](std::size_t i) { return static_cast<std::uint32_t>(i); },
      [](std::size_t) { return true; });
  require_both_classes(function, ranked.positives(), ranked.negatives());
  require_two_per_class(function, ranked.positives(), ranked.negatives());
  return ranked;
}

/// Calls visit(sample, is_positive, placement) for every sample: V₁₀ for a positive (share of negatives it
/// beats, ties ½), V₀₁ for a negative (share of positives that beat it). O(n).
template <class S, class Visit>
void for_each_placement(const RankedSamples<S, std::uint32_t>& ranked, ScoreDirection direction, Visit&& visit) {
  const auto md = static_cast<double>(ranked.positives());
  const auto nd = static_cast<double>(ranked.negatives());
  const auto* e = ranked.elements.data();
  std::uint64_t above = 0;
  std::uint64_t neg_above = 0;
  for_each_group_range(ranked, direction, [&](std::size_t, std::size_t first, std::size_t last) {
    std::uint64_t cp = 0;
    for (std::size_t i = first; i < last; ++i) cp += e[i] & 1;
    const std::uint64_t cn = (last - first) - cp;
    const double v10 = (nd - static_cast<double>(neg_above) - 0.5 * static_cast<double>(cn)) / nd;
    const double v01 = (static_cast<double>(above) + 0.5 * static_cast<double>(cp)) / md;
    for (std::size_t i = first; i < last; ++i) {
      const bool positive = (e[i] & 1) != 0;
      visit(ranked.payload[i], positive, positive ? v10 : v01);
    }
    above += cp;
    neg_above += cn;
  });
}

}  // namespace detail

/// Hanley & McNeil's (1982) standard error of an AUC from `positives` and `negatives` samples:
/// √([A(1−A) + (m−1)(Q₁−A²) + (n−1)(Q₂−A²)] / (m n)), Q₁ = A/(2−A), Q₂ = 2A²/(1+A). O(1).
/// Throws cairn::invalid_input unless auc ∈ [0, 1] and both counts ≥ 1.
inline double hanley_mcneil_se(double auc_value, double positives, double negatives) {
  constexpr std::string_view function = "cairn::hanley_mcneil_se";
  if (!(auc_value >= 0.0 && auc_value <= 1.0)) detail::throw_invalid(function, "auc", auc_value, "must be in [0, 1]");
  if (!(positives >= 1.0) || !std::isfinite(positives)) {
    detail::throw_invalid(function, "positives", positives, "must be finite and >= 1");
  }
  if (!(negatives >= 1.0) || !std::isfinite(negatives)) {
    detail::throw_invalid(function, "negatives", negatives, "must be finite and >= 1");
  }
  const double a = auc_value;
  const double q1 = a / (2.0 - a);
  const double q2 = 2.0 * a * a / (1.0 + a);
  const double variance =
      (a * (1.0 - a) + (positives - 1.0) * (q1 - a * a) + (negatives - 1.0) * (q2 - a * a)) / (positives * negatives);
  return std::sqrt(std::max(variance, 0.0));
}

/// Hanley–McNeil standard error of the AUC of `scores` against `labels` (unweighted counts). O(n).
template <ScoreSequence S, LabelInput L>
double hanley_mcneil_se(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::hanley_mcneil_se", scores, labels);
  const double a = detail::auc_from_ranked(ranked, options.direction);
  return hanley_mcneil_se(a, static_cast<double>(ranked.positives()), static_cast<double>(ranked.negatives()));
}

/// DeLong's AUC variance S₁₀/m + S₀₁/n from the placement values (unweighted). O(n) after the radix sort
/// (O(n log n) with a comparison sort). Throws cairn::invalid_input as auc does, and when a class has fewer
/// than 2 samples.
template <ScoreSequence S, LabelInput L>
DelongEstimate delong(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::delong", scores, labels);
  detail::require_two_per_class("cairn::delong", ranked.positives(), ranked.negatives());
  return detail::delong_from_ranked(ranked, options.direction);
}

/// DeLong's variance of the AUC (see delong).
template <ScoreSequence S, LabelInput L>
double delong_variance(const S& scores, const L& labels, const RocOptions& options = {}) {
  return delong(scores, labels, options).variance;
}

/// Normal confidence interval AUC ± z·√var_DeLong, z = Φ⁻¹((1 + level)/2), clipped to [0, 1] (as pROC's
/// ci.auc(method = "delong")); `standard_error` is DeLong's. `cairn::delong_ci(s, l)` is the 95 % interval,
/// `cairn::delong_ci(s, l, {.level = 0.99})` another. O(n). Throws cairn::invalid_input as delong does, and
/// unless options.level ∈ (0, 1).
template <ScoreSequence S, LabelInput L>
ConfidenceInterval delong_ci(const S& scores, const L& labels, const ConfidenceOptions& options = {}) {
  detail::check_level("cairn::delong_ci", options.level);
  const auto ranked = detail::rank_input("cairn::delong_ci", scores, labels);
  detail::require_two_per_class("cairn::delong_ci", ranked.positives(), ranked.negatives());
  const DelongEstimate estimate = detail::delong_from_ranked(ranked, options.direction);
  return detail::normal_interval(estimate.auc, estimate.standard_error, options.level, CiMethod::delong);
}

/// Normal confidence interval AUC ± z·SE_Hanley–McNeil, z = Φ⁻¹((1 + level)/2), clipped to [0, 1], from the
/// unweighted counts of the two classes (see hanley_mcneil_se). O(n). Throws cairn::invalid_input as auc does,
/// and unless options.level ∈ (0, 1).
template <ScoreSequence S, LabelInput L>
ConfidenceInterval hanley_mcneil_ci(const S& scores, const L& labels, const ConfidenceOptions& options = {}) {
  detail::check_level("cairn::hanley_mcneil_ci", options.level);
  const auto ranked = detail::rank_input("cairn::hanley_mcneil_ci", scores, labels);
  const double a = detail::auc_from_ranked(ranked, options.direction);
  const double se =
      hanley_mcneil_se(a, static_cast<double>(ranked.positives()), static_cast<double>(ranked.negatives()));
  return detail::normal_interval(a, se, options.level, CiMethod::hanley_mcneil);
}

/// DeLong's paired test comparing the AUCs of `scores1` and `scores2` on the same samples and `labels`
/// (pROC's roc.test(method = "delong", paired = TRUE)). O(n): two rankings with the sample index as payload,
/// O(n) memory. Throws cairn::invalid_input for a size mismatch, non-finite scores, invalid labels, or a
/// class with fewer than 2 samples.
template <ScoreSequence S1, ScoreSequence S2, LabelInput L>
DelongTest delong_test(const S1& scores1, const S2& scores2, const L& labels, const RocOptions& options = {}) {
  constexpr std::string_view function = "cairn::delong_test";
  const auto a = values_view(scores1);
  const auto b = values_view(scores2);
  const auto l = detail::label_view(labels);
  if (a.size() != 0) detail::require_same_size(function, "scores2", b.size(), "scores1", a.size());
  // Both scores' placements in sample order (scattered writes pipeline far better than gathered reads), then
  // one sequential pass pairs them.
  detail::Buffer<double> placement1(l.size());
  detail::Buffer<double> placement2(l.size());
  double auc1 = 0.0;
  {
    const auto ranked = detail::indexed_ranking(function, "scores1", a.span(), l);
    auc1 = detail::auc_from_ranked(ranked, options.direction);
    detail::for_each_placement(ranked, options.direction, [&](std::uint32_t i, bool, double v) { placement1[i] = v; });
  }
  const auto ranked2 = detail::indexed_ranking(function, "scores2", b.span(), l);
  const double auc2 = detail::auc_from_ranked(ranked2, options.direction);
  detail::for_each_placement(ranked2, options.direction, [&](std::uint32_t i, bool, double v) { placement2[i] = v; });
  double s10[3] = {0.0, 0.0, 0.0};  // Σ d1², Σ d2², Σ d1·d2 over positives
  double s01[3] = {0.0, 0.0, 0.0};  // the same over negatives
  for (std::size_t i = 0; i < l.size(); ++i) {
    const double d1 = placement1[i] - auc1;
    const double d2 = placement2[i] - auc2;
    double* sums = l.is_positive(i) ? s10 : s01;
    sums[0] += d1 * d1;
    sums[1] += d2 * d2;
    sums[2] += d1 * d2;
  }
  const auto md = static_cast<double>(ranked2.positives());
  const auto nd = static_cast<double>(ranked2.negatives());
  const double variance =
      (s10[0] + s10[1] - 2.0 * s10[2]) / ((md - 1.0) * md) + (s01[0] + s01[1] - 2.0 * s01[2]) / ((nd - 1.0) * nd);
  DelongTest test;
  test.auc1 = auc1;
  test.auc2 = auc2;
  test.difference = auc1 - auc2;
  test.variance = std::max(variance, 0.0);
  if (test.variance > 0.0) {
    test.z = test.difference / std::sqrt(test.variance);
  } else if (test.difference == 0.0) {
    test.z = 0.0;
  } else {
    test.z = test.difference > 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  }
  test.p_value = std::erfc(std::abs(test.z) / std::numbers::sqrt2);
  return test;
}

}  // namespace cairn
