// Per-object segmentation outcomes of a clustering against the true objects (Mundhenk et al. 2004, §3.1:
// exact / split in two / merged / split in three or more).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/measure/contingency.hpp"

namespace cairn {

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
