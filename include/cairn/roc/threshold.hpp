// Thresholds (Bonin-Font, Ortiz & Oliver 2010, eqs. 17–18): the confusion counts, recall, fall-out and precision
// at any β, the β that minimises the cost FP(β) + δ·FN(β) (the paper uses δ = 0.5) and the β maximising Youden's
// J = recall − fall-out.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <type_traits>

#include "cairn/core/error.hpp"
#include "cairn/core/values.hpp"
#include "cairn/roc/curve.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/ranking.hpp"

namespace cairn {

/// Confusion counts at one threshold (sums of weights when weighted).
struct Confusion {
  double true_positives = 0.0;
  double false_positives = 0.0;
  double true_negatives = 0.0;
  double false_negatives = 0.0;

  /// Adds another set of counts cell by cell (e.g. per-zone counts into a total).
  Confusion& operator+=(const Confusion& other) noexcept {
    true_positives += other.true_positives;
    false_positives += other.false_positives;
    true_negatives += other.true_negatives;
    false_negatives += other.false_negatives;
    return *this;
  }

  [[nodiscard]] double positives() const noexcept { return true_positives + false_negatives; }
  [[nodiscard]] double negatives() const noexcept { return false_positives + true_negatives; }
  /// TP / (TP + FN); NaN when there are no positives.
  [[nodiscard]] double recall() const noexcept {
    return positives() > 0.0 ? true_positives / positives() : std::numeric_limits<double>::quiet_NaN();
  }
  /// FP / (FP + TN); NaN when there are no negatives.
  [[nodiscard]] double fall_out() const noexcept {
    return negatives() > 0.0 ? false_positives / negatives() : std::numeric_limits<double>::quiet_NaN();
  }
  /// TP / (TP + FP); 1 when nothing is classified positive (no false discovery).
  [[nodiscard]] double precision() const noexcept {
    const double predicted = true_positives + false_positives;
    return predicted > 0.0 ? true_positives / predicted : 1.0;
  }
};

/// Options of best_threshold.
struct ThresholdOptions {
  double delta = 0.5;  ///< weight δ of a false negative against a false positive, finite and ≥ 0 (the paper: 0.5)
  ScoreDirection direction = ScoreDirection::higher_is_positive;  ///< not used for a computed curve
};

/// A chosen threshold β (positive when s > β; s < β for lower_is_positive) and what it gives.
/// Ties: of several β with the same objective, the one classifying the fewest samples positive is chosen
/// (the largest β for higher_is_positive): the most conservative, fewest false positives. β is always a score
/// of the data (the largest score still classified negative), or −∞ (+∞) when all samples are positive.
struct ThresholdChoice {
  double threshold = 0.0;
  double objective = 0.0;  // FP + δ·FN for best_threshold (minimised); recall − fall-out for youden_threshold
  Confusion confusion;
  double recall = 0.0;
  double fall_out = 0.0;
  double precision = 1.0;
};

namespace detail {

inline void check_delta(std::string_view function, double delta) {
  if (!(std::isfinite(delta) && delta >= 0.0))
    throw_invalid(function, "options.delta", delta, "must be finite and >= 0");
}

inline ThresholdChoice make_choice(double threshold, double objective, double tp, double fp, double positives,
                                   double negatives) {
  ThresholdChoice choice;
  choice.threshold = threshold;
  choice.objective = objective;
  choice.confusion = Confusion{tp, fp, negatives - fp, positives - tp};
  choice.recall = choice.confusion.recall();
  choice.fall_out = choice.confusion.fall_out();
  choice.precision = choice.confusion.precision();
  return choice;
}

/// Scans the vertices best first; `better(a, b)` says objective a strictly beats b; the first best wins.
/// objective(tp, fp, positives, negatives).
template <class S, class P, class Objective, class Better>
ThresholdChoice choose_threshold(const RankedSamples<S, P>& ranked, ScoreDirection direction, Objective objective,
                                 Better better) {
  const ClassTotals totals = class_totals(ranked, direction);
  double tp = 0.0;
  double fp = 0.0;
  bool have = false;
  double best_value = 0.0;
  double best_threshold = 0.0;
  double best_tp = 0.0;
  double best_fp = 0.0;
  auto consider = [&](double threshold) {
    const double value = objective(tp, fp, totals.positives, totals.negatives);
    if (!have || better(value, best_value)) {
      have = true;
      best_value = value;
      best_threshold = threshold;
      best_tp = tp;
      best_fp = fp;
    }
  };
  for_each_group(ranked, direction, [&](auto key, auto cp, auto cn) {
    consider(static_cast<double>(key_score<S>(key)));  // the vertex before this group: β = this group's score
    tp += static_cast<double>(cp);
    fp += static_cast<double>(cn);
  });
  consider(end_threshold(direction));
  return make_choice(best_threshold, best_value, best_tp, best_fp, totals.positives, totals.negatives);
}

template <class Objective, class Better>
ThresholdChoice choose_threshold(const RocCurve& curve, Objective objective, Better better) {
  std::size_t best = 0;
  double best_value = 0.0;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const double value = objective(curve.true_positives[k], curve.false_positives[k], curve.positives, curve.negatives);
    if (k == 0 || better(value, best_value)) {
      best = k;
      best_value = value;
    }
  }
  return make_choice(curve.thresholds[best], best_value, curve.true_positives[best], curve.false_positives[best],
                     curve.positives, curve.negatives);
}

inline auto cost_objective(double delta) {
  return [delta](double tp, double fp, double positives, double) { return fp + delta * (positives - tp); };
}
inline auto youden_objective() {
  return [](double tp, double fp, double positives, double negatives) { return tp / positives - fp / negatives; };
}
inline bool lower_is_better(double a, double b) { return a < b; }
inline bool higher_is_better(double a, double b) { return a > b; }

/// Counts every sample (the default of confusion_from's `counted`).
struct AllSamples {
  constexpr bool operator()(std::size_t) const noexcept { return true; }
};

/// Confusion counts at β of the samples i with counted(i) (weights summed when given). O(n), no checks.
template <class S, class T, class W, class Counted = AllSamples>
Confusion confusion_from(std::span<const S> scores, const LabelView<T>& labels, std::span<const W> weights, double beta,
                         ScoreDirection direction, Counted counted = {}) {
  constexpr bool with_weights = !std::is_same_v<W, NoWeights>;
  Confusion c;
  const bool higher = direction == ScoreDirection::higher_is_positive;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (!counted(i)) continue;
    double w = 1.0;
    if constexpr (with_weights) w = static_cast<double>(weights[i]);
    const auto s = static_cast<double>(scores[i]);
    const bool predicted = higher ? s > beta : s < beta;
    if (labels.is_positive(i)) {
      (predicted ? c.true_positives : c.false_negatives) += w;
    } else {
      (predicted ? c.false_positives : c.true_negatives) += w;
    }
  }
  return c;
}

template <class S, class T, class W>
Confusion checked_confusion(std::string_view function, std::span<const S> scores, const LabelView<T>& labels,
                            std::span<const W> weights, double beta, ScoreDirection direction) {
  if (std::isnan(beta)) throw_invalid(function, "beta", beta, "must not be NaN");
  check_sizes(function, "scores", scores, labels);
  if constexpr (!std::is_same_v<W, NoWeights>) {
    require_same_size(function, "weights", weights.size(), "scores", scores.size());
    check_weights(function, weights);
  }
  require_all_finite(function, "scores", scores, scores.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels.valid(i)) throw_bad_label(function, labels);
  }
  return confusion_from(scores, labels, weights, beta, direction);
}

}  // namespace detail

/// Confusion counts when samples with s > beta (s < beta for lower_is_positive) are classified positive.
/// O(n), no sorting; one class may be missing (its rates are then NaN). Throws cairn::invalid_input for empty
/// input, a size mismatch, non-finite scores, invalid labels or a NaN beta.
template <ScoreSequence S, LabelInput L>
Confusion confusion_at(const S& scores, const L& labels, double beta, const RocOptions& options = {}) {
  const auto s = values_view(scores);
  const auto l = detail::label_view(labels);
  return detail::checked_confusion("cairn::confusion_at", s.span(), l, std::span<const detail::NoWeights>{}, beta,
                                   options.direction);
}

/// Weighted confusion counts at beta.
template <ScoreSequence S, LabelInput L, WeightSequence W>
Confusion confusion_at(const S& scores, const L& labels, const W& weights, double beta,
                       const RocOptions& options = {}) {
  const auto s = values_view(scores);
  const auto l = detail::label_view(labels);
  const auto w = values_view(weights);
  return detail::checked_confusion("cairn::confusion_at", s.span(), l, w.span(), beta, options.direction);
}

/// The β minimising FP(β) + δ·FN(β) over every distinct cut of the scores (Bonin-Font et al. 2010, eq. 18), ties to the
/// fewest positives. O(n). Throws as auc does, and unless δ is finite and ≥ 0.
template <ScoreSequence S, LabelInput L>
ThresholdChoice best_threshold(const S& scores, const L& labels, const ThresholdOptions& options = {}) {
  detail::check_delta("cairn::best_threshold", options.delta);
  const auto ranked = detail::rank_input("cairn::best_threshold", scores, labels);
  return detail::choose_threshold(ranked, options.direction, detail::cost_objective(options.delta),
                                  detail::lower_is_better);
}

/// Weighted cost: Σ of false-positive weights + δ · Σ of false-negative weights.
template <ScoreSequence S, LabelInput L, WeightSequence W>
ThresholdChoice best_threshold(const S& scores, const L& labels, const W& weights,
                               const ThresholdOptions& options = {}) {
  detail::check_delta("cairn::best_threshold", options.delta);
  const auto ranked = detail::rank_input("cairn::best_threshold", scores, labels, weights);
  return detail::choose_threshold(ranked, options.direction, detail::cost_objective(options.delta),
                                  detail::lower_is_better);
}

/// Cost-optimal vertex of a computed curve (dropped collinear vertices never change the optimum);
/// options.direction is not used (the curve has its own). O(vertices). Throws unless δ is finite and ≥ 0.
inline ThresholdChoice best_threshold(const RocCurve& curve, const ThresholdOptions& options = {}) {
  detail::check_delta("cairn::best_threshold", options.delta);
  return detail::choose_threshold(curve, detail::cost_objective(options.delta), detail::lower_is_better);
}

/// The β maximising Youden's J = recall − fall-out, ties to the fewest positives. O(n).
template <ScoreSequence S, LabelInput L>
ThresholdChoice youden_threshold(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::youden_threshold", scores, labels);
  return detail::choose_threshold(ranked, options.direction, detail::youden_objective(), detail::higher_is_better);
}

/// Weighted Youden's J.
template <ScoreSequence S, LabelInput L, WeightSequence W>
ThresholdChoice youden_threshold(const S& scores, const L& labels, const W& weights, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::youden_threshold", scores, labels, weights);
  return detail::choose_threshold(ranked, options.direction, detail::youden_objective(), detail::higher_is_better);
}

/// Youden-optimal vertex of a computed curve. O(vertices).
inline ThresholdChoice youden_threshold(const RocCurve& curve) {
  return detail::choose_threshold(curve, detail::youden_objective(), detail::higher_is_better);
}

}  // namespace cairn
