// ROC curve (recall against fall-out, eq. 17 of Bonin-Font, Ortiz & Oliver 2010) and precision–recall curve, from
// scores and binary labels with optional sample weights: one vertex per distinct score, ties as diagonal segments,
// thresholds kept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "cairn/core/detail/int128.hpp"
#include "cairn/core/values.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/ranking.hpp"

namespace cairn {

/// Options of roc_curve.
struct RocCurveOptions {
  bool drop_collinear = false;  ///< drop vertices lying exactly on the segment between their neighbours
  ScoreDirection direction = ScoreDirection::higher_is_positive;
};

/// ROC curve from (0, 0) to (1, 1). Vertex k classifies positive every sample with s > thresholds[k]
/// (s < thresholds[k] for lower_is_positive): thresholds[0] is the best score (nothing positive yet),
/// thresholds[k] the score of the (k+1)-th best distinct score, and the last one −∞ (+∞): all positive.
/// Counts are sums of weights when weights were given.
struct RocCurve {
  std::vector<double> fall_out;         // FP(β) / negatives, non-decreasing
  std::vector<double> recall;           // TP(β) / positives, non-decreasing
  std::vector<double> thresholds;       // β of each vertex
  std::vector<double> false_positives;  // FP(β)
  std::vector<double> true_positives;   // TP(β)
  double positives = 0.0;               // total positive count (or weight)
  double negatives = 0.0;               // total negative count (or weight)
  ScoreDirection direction = ScoreDirection::higher_is_positive;

  [[nodiscard]] std::size_t size() const noexcept { return thresholds.size(); }
};

/// Precision–recall curve, in the same vertex order and with the same thresholds as RocCurve (recall
/// non-decreasing). The first vertex classifies nothing positive: recall 0 and, by convention, precision 1.
/// Precision is TP / (TP + FP), and 1 wherever TP + FP = 0.
struct PrecisionRecallCurve {
  std::vector<double> recall;
  std::vector<double> precision;
  std::vector<double> thresholds;
  double positives = 0.0;
  double negatives = 0.0;
  ScoreDirection direction = ScoreDirection::higher_is_positive;

  [[nodiscard]] std::size_t size() const noexcept { return thresholds.size(); }
};

namespace detail {

template <class Count>
bool collinear(Count ax, Count ay, Count bx, Count by, Count cx, Count cy) {
  if constexpr (std::is_same_v<Count, double>) {
    return (bx - ax) * (cy - by) == (by - ay) * (cx - bx);
  } else {
    const auto cross = static_cast<int128>(bx - ax) * static_cast<int128>(cy - by) -
                       static_cast<int128>(by - ay) * static_cast<int128>(cx - bx);
    return cross == 0;
  }
}

/// Number of distinct scores (one cheap pass), to size the outputs before they are written.
template <class S, class P>
std::size_t group_count(const RankedSamples<S, P>& ranked) {
  const auto* e = ranked.elements.data();
  std::size_t groups = 0;
  for (std::size_t b = 0; b < ranked.buckets(); ++b) {
    const std::size_t first = ranked.bucket_start[b];
    const std::size_t last = ranked.bucket_start[b + 1];
    for (std::size_t i = first; i < last; ++i) groups += (i == first || (e[i] >> 1) != (e[i - 1] >> 1)) ? 1 : 0;
  }
  return groups;
}

template <class S, class P>
RocCurve roc_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction, bool drop_collinear) {
  using Count = std::conditional_t<RankedSamples<S, P>::weighted, double, std::uint64_t>;
  RocCurve curve;
  curve.direction = direction;
  const std::size_t vertices = drop_collinear ? 0 : group_count(ranked) + 1;
  reserve_huge(curve.thresholds, vertices);
  reserve_huge(curve.false_positives, vertices);
  reserve_huge(curve.true_positives, vertices);
  auto push = [&](double threshold, Count fp, Count tp) {
    curve.thresholds.push_back(threshold);
    curve.false_positives.push_back(static_cast<double>(fp));
    curve.true_positives.push_back(static_cast<double>(tp));
  };
  // A vertex is complete when the walk reaches the next group (whose score is its β). With drop_collinear it
  // waits as `candidate` until the following vertex shows whether it lies on the segment from the last kept
  // one; collinearity is decided on the exact running counts (integers when unweighted).
  struct Vertex {
    double threshold;
    Count fp;
    Count tp;
  };
  Vertex kept{};
  Vertex candidate{};
  bool have_kept = false;
  bool have_candidate = false;
  auto complete = [&](const Vertex& v) {
    if (!drop_collinear) {
      push(v.threshold, v.fp, v.tp);
    } else if (!have_kept) {
      push(v.threshold, v.fp, v.tp);
      kept = v;
      have_kept = true;
    } else {
      if (have_candidate && !collinear(kept.fp, kept.tp, candidate.fp, candidate.tp, v.fp, v.tp)) {
        push(candidate.threshold, candidate.fp, candidate.tp);
        kept = candidate;
      }
      candidate = v;
      have_candidate = true;
    }
  };
  Count fp_sum{};
  Count tp_sum{};
  for_each_group(ranked, direction, [&](auto key, Count cp, Count cn) {
    complete(Vertex{static_cast<double>(key_score<S>(key)), fp_sum, tp_sum});
    tp_sum += cp;
    fp_sum += cn;
  });
  complete(Vertex{end_threshold(direction), fp_sum, tp_sum});
  if (drop_collinear && have_candidate) push(candidate.threshold, candidate.fp, candidate.tp);
  curve.positives = static_cast<double>(tp_sum);
  curve.negatives = static_cast<double>(fp_sum);
  const std::size_t size = curve.thresholds.size();
  reserve_huge(curve.fall_out, size);
  reserve_huge(curve.recall, size);
  for (std::size_t k = 0; k < size; ++k) {
    curve.fall_out.push_back(curve.false_positives[k] / curve.negatives);
    curve.recall.push_back(curve.true_positives[k] / curve.positives);
  }
  return curve;
}

template <class S, class P>
PrecisionRecallCurve precision_recall_from_ranked(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  PrecisionRecallCurve curve;
  curve.direction = direction;
  const ClassTotals totals = class_totals(ranked, direction);
  curve.positives = totals.positives;
  curve.negatives = totals.negatives;
  const std::size_t vertices = group_count(ranked) + 1;
  reserve_huge(curve.recall, vertices);
  reserve_huge(curve.precision, vertices);
  reserve_huge(curve.thresholds, vertices);
  curve.recall.push_back(0.0);
  curve.precision.push_back(1.0);
  double tp = 0.0;
  double fp = 0.0;
  for_each_group(ranked, direction, [&](auto key, auto cp, auto cn) {
    curve.thresholds.push_back(static_cast<double>(key_score<S>(key)));
    tp += static_cast<double>(cp);
    fp += static_cast<double>(cn);
    curve.recall.push_back(tp / totals.positives);
    curve.precision.push_back(tp + fp > 0.0 ? tp / (tp + fp) : 1.0);
  });
  curve.thresholds.push_back(end_threshold(direction));
  return curve;
}

}  // namespace detail

/// ROC curve of `scores` against `labels`. O(n) for the radix sort and the walk; O(distinct scores) output.
/// Throws cairn::invalid_input when sizes differ, the input is empty, a score is not finite, a label is
/// invalid, or one class is missing. Thread-safe (no shared state).
template <ScoreSequence S, LabelInput L>
RocCurve roc_curve(const S& scores, const L& labels, const RocCurveOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::roc_curve", scores, labels);
  return detail::roc_from_ranked(ranked, options.direction, options.drop_collinear);
}

/// Weighted ROC curve: each sample counts with its weight (finite, ≥ 0; zero-weight samples are ignored).
template <ScoreSequence S, LabelInput L, WeightSequence W>
RocCurve roc_curve(const S& scores, const L& labels, const W& weights, const RocCurveOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::roc_curve", scores, labels, weights);
  return detail::roc_from_ranked(ranked, options.direction, options.drop_collinear);
}

/// Precision–recall curve of `scores` against `labels`. O(n); same checks as roc_curve.
template <ScoreSequence S, LabelInput L>
PrecisionRecallCurve precision_recall_curve(const S& scores, const L& labels, const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::precision_recall_curve", scores, labels);
  return detail::precision_recall_from_ranked(ranked, options.direction);
}

/// Weighted precision–recall curve.
template <ScoreSequence S, LabelInput L, WeightSequence W>
PrecisionRecallCurve precision_recall_curve(const S& scores, const L& labels, const W& weights,
                                            const RocOptions& options = {}) {
  const auto ranked = detail::rank_input("cairn::precision_recall_curve", scores, labels, weights);
  return detail::precision_recall_from_ranked(ranked, options.direction);
}

}  // namespace cairn
