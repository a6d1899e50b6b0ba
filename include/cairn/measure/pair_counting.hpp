// Pair-counting indices of two labellings: pair counts, the Rand index and the adjusted Rand index
// (Hubert & Arabie 1985).
#pragma once

#include <cstddef>
#include <cstdint>

#include "cairn/core/detail/int128.hpp"
#include "cairn/measure/contingency.hpp"

namespace cairn {

/// The four kinds of unordered item pairs of two labellings (truth, predicted).
struct PairCounts {
  std::uint64_t same_same = 0;            // same truth label, same predicted label (true positive pairs)
  std::uint64_t same_different = 0;       // same truth label, different predicted labels (false negatives)
  std::uint64_t different_same = 0;       // different truth labels, same predicted label (false positives)
  std::uint64_t different_different = 0;  // different in both (true negatives)
  [[nodiscard]] std::uint64_t total() const noexcept {
    return same_same + same_different + different_same + different_different;
  }
};

namespace detail {

/// m(m − 1)/2, halving the even factor first: exact for every m ≤ 2^32 (the most pair_counts accepts).
constexpr std::uint64_t pairs_of(std::size_t m) noexcept {
  const auto a = static_cast<std::uint64_t>(m);
  const std::uint64_t b = a == 0 ? 0 : a - 1;
  return a % 2 == 0 ? (a / 2) * b : a * (b / 2);
}

/// The most items pair_counts takes: 2^32, so that every pair count (at most 2^63) and the adjusted Rand index's
/// 128-bit products (at most 2^126) are exact.
inline constexpr std::uint64_t max_pair_counting_items = std::uint64_t{1} << 32;

}  // namespace detail

/// Unordered pair counts of a contingency table (exact integers). O(cells + rows + columns).
/// Throws cairn::invalid_input for a table of more than 2^32 items (their pair counts would overflow 64 bits).
inline PairCounts pair_counts(const ContingencyTable& table) {
  if (table.total > detail::max_pair_counting_items) {
    detail::throw_invalid("cairn::pair_counts", "table.total", table.total,
                          "must be at most 4294967296 (2^32): the pair counts of more items overflow 64 bits");
  }
  std::uint64_t same_both = 0;
  for (const auto& cell : table.cells) same_both += detail::pairs_of(cell.count);
  std::uint64_t same_truth = 0;
  for (const auto s : table.row_sums) same_truth += detail::pairs_of(s);
  std::uint64_t same_predicted = 0;
  for (const auto s : table.column_sums) same_predicted += detail::pairs_of(s);
  PairCounts counts;
  counts.same_same = same_both;
  counts.same_different = same_truth - same_both;
  counts.different_same = same_predicted - same_both;
  counts.different_different = detail::pairs_of(table.total) - same_truth - same_predicted + same_both;
  return counts;
}

/// Unordered pair counts of two labellings. O(n log n). Throws as contingency_table.
template <Labelling A, Labelling B>
PairCounts pair_counts(const A& truth, const B& predicted) {
  return pair_counts(contingency_table(truth, predicted));
}

/// Rand index: the fraction of item pairs on which the labellings agree; 1 when there are no pairs (n = 1).
inline double rand_index(const PairCounts& counts) {
  const std::uint64_t total = counts.total();
  if (total == 0) return 1.0;
  return static_cast<double>(counts.same_same + counts.different_different) / static_cast<double>(total);
}

/// Adjusted Rand index (Hubert & Arabie 1985) from pair counts:
///   ARI = 2 (TP·TN − FN·FP) / ((TP + FN)(FN + TN) + (TP + FP)(FP + TN)),
/// and 1 when FN = FP = 0 (identical partitions, including the degenerate all-one-cluster and all-singleton
/// cases) — the same formula and convention as scikit-learn's adjusted_rand_score. In [−0.5, 1]; ≈ 0 for
/// independent labellings. Computed with exact 128-bit integers, rounded once.
inline double adjusted_rand_index(const PairCounts& counts) {
  if (counts.same_different == 0 && counts.different_same == 0) return 1.0;
  using wide = detail::int128;
  const auto tp = static_cast<wide>(counts.same_same);
  const auto fn = static_cast<wide>(counts.same_different);
  const auto fp = static_cast<wide>(counts.different_same);
  const auto tn = static_cast<wide>(counts.different_different);
  const wide numerator = 2 * (tp * tn - fn * fp);
  const wide denominator = (tp + fn) * (fn + tn) + (tp + fp) * (fp + tn);
  return static_cast<double>(static_cast<long double>(numerator) / static_cast<long double>(denominator));
}

/// Adjusted Rand index of two labellings of the same items (label values are arbitrary integers; only the
/// partition matters). Time O(n log n), memory O(n). Throws cairn::invalid_input for different sizes or
/// empty labellings.
template <Labelling A, Labelling B>
double adjusted_rand_index(const A& truth, const B& predicted) {
  return adjusted_rand_index(pair_counts(truth, predicted));
}

}  // namespace cairn
