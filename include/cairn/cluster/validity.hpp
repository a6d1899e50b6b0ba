// External cluster-validity indices built on the contingency table of two labellings: pair counts, the Rand
// index, the adjusted Rand index (Hubert & Arabie 1985), and the per-object segmentation outcomes used to
// reproduce the evaluation of Mundhenk et al. 2004 (§3.1: exact / split in two / merged / split in three or more).
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/values.hpp"

namespace cairn {

/// A labelling: a contiguous range or Eigen vector of integers (any integral type, negative values allowed).
template <class V>
concept Labelling = ValueSequence<V> && std::integral<value_type_of_t<V>> && !std::same_as<value_type_of_t<V>, bool>;

/// One non-zero cell of a contingency table: `count` items have row label `row` and column label `column`
/// (both indices into ContingencyTable::row_labels / column_labels).
struct ContingencyCell {
  std::size_t row = 0;
  std::size_t column = 0;
  std::size_t count = 0;
};

/// The contingency table of two labellings of the same items, stored sparsely (memory O(n) whatever the
/// number of labels). Rows are the first labelling's distinct values, columns the second's, both ascending.
struct ContingencyTable {
  std::vector<std::int64_t> row_labels;     // distinct values of the first labelling, ascending
  std::vector<std::int64_t> column_labels;  // distinct values of the second labelling, ascending
  std::vector<ContingencyCell> cells;       // the non-zero cells, sorted by (row, column)
  std::vector<std::size_t> row_sums;        // items per row label
  std::vector<std::size_t> column_sums;     // items per column label
  std::size_t total = 0;                    // items

  [[nodiscard]] std::size_t rows() const noexcept { return row_labels.size(); }
  [[nodiscard]] std::size_t columns() const noexcept { return column_labels.size(); }
  /// Items with row index r and column index c (0 when the cell is empty). O(log cells).
  [[nodiscard]] std::size_t count(std::size_t r, std::size_t c) const noexcept {
    const auto it =
        std::lower_bound(cells.begin(), cells.end(), std::pair{r, c}, [](const ContingencyCell& cell, const auto& key) {
          return cell.row < key.first || (cell.row == key.first && cell.column < key.second);
        });
    return it != cells.end() && it->row == r && it->column == c ? it->count : 0;
  }
};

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

template <class T>
std::vector<std::int64_t> labels_as_int64(const ValuesView<T>& values) {
  std::vector<std::int64_t> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = static_cast<std::int64_t>(values[i]);
  return out;
}

/// Distinct values ascending, and each item's index among them.
inline std::pair<std::vector<std::int64_t>, std::vector<std::size_t>> encode_labels(
    const std::vector<std::int64_t>& labels) {
  std::vector<std::int64_t> distinct = labels;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<std::size_t> code(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    code[i] =
        static_cast<std::size_t>(std::lower_bound(distinct.begin(), distinct.end(), labels[i]) - distinct.begin());
  }
  return {std::move(distinct), std::move(code)};
}

constexpr std::uint64_t pairs_of(std::size_t m) noexcept {
  return static_cast<std::uint64_t>(m) * static_cast<std::uint64_t>(m == 0 ? 0 : m - 1) / 2;
}

}  // namespace detail

/// The contingency table of `truth` (rows) against `predicted` (columns).
/// Time O(n log n), memory O(n). Throws cairn::invalid_input when the sizes differ or the labellings are empty.
template <Labelling A, Labelling B>
ContingencyTable contingency_table(const A& truth, const B& predicted) {
  constexpr std::string_view function = "cairn::contingency_table";
  const auto a = values_view(truth);
  const auto b = values_view(predicted);
  detail::require_non_empty(function, "truth", a.size());
  detail::require_same_size(function, "predicted", b.size(), "truth", a.size());
  auto [row_labels, row_code] = detail::encode_labels(detail::labels_as_int64(a));
  auto [column_labels, column_code] = detail::encode_labels(detail::labels_as_int64(b));
  ContingencyTable table;
  table.total = a.size();
  table.row_sums.assign(row_labels.size(), 0);
  table.column_sums.assign(column_labels.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> pairs(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    pairs[i] = {row_code[i], column_code[i]};
    ++table.row_sums[row_code[i]];
    ++table.column_sums[column_code[i]];
  }
  std::sort(pairs.begin(), pairs.end());
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t j = i;
    while (j < pairs.size() && pairs[j] == pairs[i]) ++j;
    table.cells.push_back({pairs[i].first, pairs[i].second, j - i});
    i = j;
  }
  table.row_labels = std::move(row_labels);
  table.column_labels = std::move(column_labels);
  return table;
}

/// Unordered pair counts of a contingency table (exact integers). O(cells + rows + columns).
inline PairCounts pair_counts(const ContingencyTable& table) {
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
  __extension__ typedef __int128 wide;  // GCC/Clang extension; __extension__ keeps -Wpedantic quiet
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

// ---- segmentation outcomes (Mundhenk et al. 2004, §3.1) ---------------------------------------------

/// What happened to one true object in a clustering.
enum class SegmentationOutcome { exact, split_in_two, merged, split_in_three_or_more };

/// Counts of SegmentationOutcome over objects.
struct SegmentationCounts {
  std::size_t exact = 0;
  std::size_t split_in_two = 0;
  std::size_t merged = 0;
  std::size_t split_in_three_or_more = 0;
  [[nodiscard]] std::size_t total() const noexcept { return exact + split_in_two + merged + split_in_three_or_more; }
  SegmentationCounts& operator+=(const SegmentationCounts& other) noexcept {
    exact += other.exact;
    split_in_two += other.split_in_two;
    merged += other.merged;
    split_in_three_or_more += other.split_in_three_or_more;
    return *this;
  }
};

struct SegmentationOptions {
  /// A cluster is a *part* of an object when it holds at least this share of the object's items; in (0, 1].
  double part_share = 0.2;
};

/// The outcome for every true object (row of the table, ascending truth label):
/// - cluster c is a *part* of object o when n(o, c) ≥ part_share · n(o);
/// - o is **merged** when one of its parts is also a part of another object (merged takes precedence);
/// - otherwise, with p parts: p = 1 → **exact**, p = 2 → **split in two**, p ≥ 3 → **split in three or more**;
///   p = 0 (o scattered over more than 1/part_share clusters, none holding part_share) → split in three or more.
/// O(cells + rows + columns). Throws cairn::invalid_input when part_share is not in (0, 1].
inline std::vector<SegmentationOutcome> segmentation_outcomes(const ContingencyTable& table,
                                                              const SegmentationOptions& options = {}) {
  constexpr std::string_view function = "cairn::segmentation_outcomes";
  detail::require(options.part_share > 0.0 && options.part_share <= 1.0, function, "options.part_share",
                  options.part_share, "must be in (0, 1]");
  const auto is_part = [&](const ContingencyCell& cell) {
    return static_cast<double>(cell.count) >= options.part_share * static_cast<double>(table.row_sums[cell.row]);
  };
  std::vector<std::size_t> objects_per_cluster(table.columns(), 0);  // objects of which the cluster is a part
  std::vector<std::size_t> parts(table.rows(), 0);
  for (const auto& cell : table.cells) {
    if (is_part(cell)) {
      ++objects_per_cluster[cell.column];
      ++parts[cell.row];
    }
  }
  std::vector<bool> merged(table.rows(), false);
  for (const auto& cell : table.cells) {
    if (is_part(cell) && objects_per_cluster[cell.column] > 1) merged[cell.row] = true;
  }
  std::vector<SegmentationOutcome> outcome(table.rows());
  for (std::size_t o = 0; o < table.rows(); ++o) {
    if (merged[o]) {
      outcome[o] = SegmentationOutcome::merged;
    } else if (parts[o] == 1) {
      outcome[o] = SegmentationOutcome::exact;
    } else if (parts[o] == 2) {
      outcome[o] = SegmentationOutcome::split_in_two;
    } else {
      outcome[o] = SegmentationOutcome::split_in_three_or_more;
    }
  }
  return outcome;
}

/// Counts of segmentation_outcomes for the objects of `truth` clustered as `predicted`.
/// Time O(n log n). Throws as contingency_table and segmentation_outcomes.
template <Labelling A, Labelling B>
SegmentationCounts count_segmentation_outcomes(const A& truth, const B& predicted,
                                               const SegmentationOptions& options = {}) {
  SegmentationCounts counts;
  for (const auto outcome : segmentation_outcomes(contingency_table(truth, predicted), options)) {
    switch (outcome) {
      case SegmentationOutcome::exact:
        ++counts.exact;
        break;
      case SegmentationOutcome::split_in_two:
        ++counts.split_in_two;
        break;
      case SegmentationOutcome::merged:
        ++counts.merged;
        break;
      case SegmentationOutcome::split_in_three_or_more:
        ++counts.split_in_three_or_more;
        break;
    }
  }
  return counts;
}

}  // namespace cairn
