// The contingency table of two labellings of the same items (sparse, any integer labels), on which the
// pair-counting indices, the entropy measures and the segmentation outcomes are built.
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

}  // namespace cairn
