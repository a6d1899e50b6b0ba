// Areas: AUC by the trapezoid rule (= Mann–Whitney U / (m n), ties counted ½; Hanley & McNeil 1982), partial AUC
// up to a maximum fall-out with the McClish (1989) standardisation, and average precision as a step sum.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "cairn/core/error.hpp"
#include "cairn/core/values.hpp"
#include "cairn/roc/curve.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/ranking.hpp"

namespace cairn {

/// Options of partial_auc.
struct PartialAucOptions {
  double max_fall_out = 1.0;  ///< upper end of the fall-out range [0, max_fall_out], in (0, 1]; 1: the AUC
  ScoreDirection direction = ScoreDirection::higher_is_positive;  ///< not used for a computed curve
};

/// Partial area under the ROC curve over fall-out ∈ [0, max_fall_out].
struct PartialAuc {
  double area = 0.0;          // ∫₀^max recall d(fall-out), in [0, max_fall_out]
  double standardized = 0.0;  // McClish: ½(1 + (area − max²/2) / (max − max²/2)); 0.5 chance, 1 perfect
  double max_fall_out = 1.0;  //   (scikit-learn's roc_auc_score(max_fpr=...)); equals the AUC when max = 1
};

namespace detail {

/// Mann–Whitney AUC from the ranking: Σ over groups of negatives × (positives above + ½ positives tied).
/// Exact integer arithmetic when unweighted.
template <class S, class P>
double auc_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  if constexpr (!RankedSamples<S, P>::weighted) {
    return static_cast<double>(twice_mann_whitney_u(ranked, direction)) /
           (2.0 * static_cast<double>(ranked.positives()) * static_cast<double>(ranked.negatives()));
  } else {
    // Each class's weights scaled by a power of two (its largest into [0.5, 1)): the ratio is unchanged, and
    // weights of 1e300 or 1e-320 give no inf or 0 products (the AUC would be inf/inf or 0/0 = NaN).
    const ClassWeightScales scales = class_weight_scales(ranked);
    double above = 0.0;
    double negatives = 0.0;
    double u = 0.0;
    for_each_group(ranked, direction, [&](auto, double group_p, double group_q) {
      const double p = scales.positive(group_p);
      const double q = scales.negative(group_q);
      u += q * (above + 0.5 * p);
      above += p;
      negatives += q;
    });
    return u / (above * negatives);
  }
}

inline double mcclish(double area, double max_fall_out) {
  if (max_fall_out >= 1.0) return area;
  const double min_area = 0.5 * max_fall_out * max_fall_out;
  return 0.5 * (1.0 + (area - min_area) / (max_fall_out - min_area));
}

inline void check_max_fall_out(std::string_view function, double max_fall_out) {
  if (!(max_fall_out > 0.0 && max_fall_out <= 1.0)) {
    throw_invalid(function, "options.max_fall_out", max_fall_out, "must be in (0, 1]");
  }
}

/// Accumulates the area under a piecewise-linear curve given vertex by vertex, up to x = limit.
struct PartialArea {
  double limit;
  double x = 0.0;
  double y = 0.0;
  double area = 0.0;
  bool done = false;

  void add(double next_x, double next_y) {
    if (done) return;
    if (next_x <= limit) {
      area += (next_x - x) * (next_y + y) * 0.5;
      x = next_x;
      y = next_y;
      return;
    }
    const double y_limit = y + (next_y - y) * (limit - x) / (next_x - x);
    area += (limit - x) * (y_limit + y) * 0.5;
    done = true;
  }
};

template <class S, class P>
PartialAuc partial_auc_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction, double max_fall_out) {
  const ClassTotals totals = class_totals(ranked, direction);
  PartialArea accumulator{max_fall_out};
  double tp = 0.0;
  double fp = 0.0;
  for_each_group(ranked, direction, [&](auto, auto cp, auto cn) {
    tp += static_cast<double>(cp);
    fp += static_cast<double>(cn);
    accumulator.add(fp / totals.negatives, tp / totals.positives);
  });
  return PartialAuc{accumulator.area, mcclish(accumulator.area, max_fall_out), max_fall_out};
}

/// Σ_k (R_k − R_{k−1}) P_k over the distinct scores (scikit-learn's average_precision_score).
template <class S, class P>
double average_precision_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  // Weights scaled by one power of two (the largest into [0.5, 1)): precision mixes the classes, so one scale for
  // both; the scaled sums neither overflow nor lose subnormal weights' bits in the products.
  PowerOfTwoScale scale;
  if constexpr (RankedSamples<S, P>::weighted) {
    double largest = 0.0;
    for (std::size_t i = 0; i < ranked.payload.size(); ++i) largest = std::max(largest, ranked.payload[i]);
    scale = scale_to_unit(largest);
  }
  double tp = 0.0;
  double fp = 0.0;
  double sum = 0.0;
  for_each_group(ranked, direction, [&](auto, auto cp, auto cn) {
    const double p = scale(static_cast<double>(cp));
    tp += p;
    fp += scale(static_cast<double>(cn));
    if (p > 0.0) sum += p * (tp / (tp + fp));
  });
  return sum / tp;
}

}  // namespace detail

/// AUC of `scores` against `labels`: the probability that a random positive scores better than a random
/// negative, ties counting ½. O(n) time (radix sort + one walk), O(n) extra memory.
/// Throws cairn::invalid_input for empty input, size mismatch, non-finite scores, invalid labels, one class.
template <ScoreSequence S, LabelInput L>
double auc(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::auc", scores, labels);
  return detail::auc_from_ranked(ranked, options.direction);
}

/// Weighted AUC: Σᵢⱼ wᵢ wⱼ ψ(sᵢ, sⱼ) / (Σ w⁺ Σ w⁻) over positive i and negative j (ψ = 1, ½, 0).
template <ScoreSequence S, LabelInput L, WeightSequence W>
double auc(const S& scores, const L& labels, const W& weights, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::auc", scores, labels, weights);
  return detail::auc_from_ranked(ranked, options.direction);
}

/// Trapezoid area under a computed curve (equal to the Mann–Whitney AUC up to rounding). O(vertices).
inline double auc(const RocCurve& curve) {
  double area = 0.0;
  for (std::size_t k = 1; k < curve.size(); ++k) {
    area += (curve.fall_out[k] - curve.fall_out[k - 1]) * (curve.recall[k] + curve.recall[k - 1]) * 0.5;
  }
  return area;
}

/// Partial AUC over fall-out ∈ [0, options.max_fall_out], the last segment interpolated linearly; both the
/// raw area and the McClish-standardised value (as scikit-learn's roc_auc_score(max_fpr=...)). O(n).
/// Throws also when max_fall_out is not in (0, 1].
template <ScoreSequence S, LabelInput L>
PartialAuc partial_auc(const S& scores, const L& labels, const PartialAucOptions& options) {
  detail::check_max_fall_out("cairn::partial_auc", options.max_fall_out);
  const auto ranked = detail::rank_input("cairn::partial_auc", scores, labels);
  return detail::partial_auc_from_ranked(ranked, options.direction, options.max_fall_out);
}

/// Weighted partial AUC.
template <ScoreSequence S, LabelInput L, WeightSequence W>
PartialAuc partial_auc(const S& scores, const L& labels, const W& weights, const PartialAucOptions& options) {
  detail::check_max_fall_out("cairn::partial_auc", options.max_fall_out);
  const auto ranked = detail::rank_input("cairn::partial_auc", scores, labels, weights);
  return detail::partial_auc_from_ranked(ranked, options.direction, options.max_fall_out);
}

/// Partial AUC of a computed curve over fall-out ∈ [0, options.max_fall_out] (options.direction is not used:
/// the curve has its own). O(vertices). Throws cairn::invalid_input unless max_fall_out is in (0, 1].
inline PartialAuc partial_auc(const RocCurve& curve, const PartialAucOptions& options) {
  const double max_fall_out = options.max_fall_out;
  detail::check_max_fall_out("cairn::partial_auc", max_fall_out);
  detail::PartialArea accumulator{max_fall_out};
  for (std::size_t k = 1; k < curve.size(); ++k) accumulator.add(curve.fall_out[k], curve.recall[k]);
  return PartialAuc{accumulator.area, detail::mcclish(accumulator.area, max_fall_out), max_fall_out};
}

/// Average precision Σ_k (R_k − R_{k−1}) P_k, one step per distinct score (no interpolation; equals
/// scikit-learn's average_precision_score). O(n); same checks as auc.
template <ScoreSequence S, LabelInput L>
double average_precision(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::average_precision", scores, labels);
  return detail::average_precision_from_ranked(ranked, options.direction);
}

/// Weighted average precision.
template <ScoreSequence S, LabelInput L, WeightSequence W>
double average_precision(const S& scores, const L& labels, const W& weights, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::average_precision", scores, labels, weights);
  return detail::average_precision_from_ranked(ranked, options.direction);
}

/// Average precision of a computed precision–recall curve. O(vertices).
inline double average_precision(const PrecisionRecallCurve& curve) {
  double sum = 0.0;
  for (std::size_t k = 1; k < curve.size(); ++k) sum += (curve.recall[k] - curve.recall[k - 1]) * curve.precision[k];
  return sum;
}

}  // namespace cairn
