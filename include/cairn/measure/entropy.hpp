// Normalized entropy (−Σ fᵢ log₂ fᵢ) / log₂ n of a distribution over n categories (Rituerto et al. 2016, eq. 11),
// of counts and of each row of a contingency table of true against predicted labels.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/values.hpp"
#include "cairn/measure/contingency.hpp"

namespace cairn {

/// Normalized entropy (−Σ fᵢ log₂ fᵢ) / log₂ n of counts (or frequencies) over n = counts.size() categories,
/// fᵢ = countᵢ / Σ count, 0 log 0 = 0: 0 when all mass is in one category, 1 when uniform; 0 when n = 1.
/// O(n). Throws cairn::invalid_input for no categories, a negative or non-finite count, or all counts 0.
template <ValueSequence V>
double normalized_entropy(const V& counts) {
  constexpr std::string_view function = "cairn::normalized_entropy";
  const auto c = values_view(counts);
  detail::require_non_empty(function, "counts", c.size());
  double total = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto value = static_cast<double>(c[i]);
    if (!std::isfinite(value) || value < 0.0) {
      detail::throw_invalid(function, "counts[" + std::to_string(i) + "]", c[i], "must be finite and >= 0");
    }
    total += value;
  }
  if (!(total > 0.0)) detail::throw_invalid(function, "counts", "all counts are 0: no distribution");
  if (c.size() == 1) return 0.0;
  double entropy = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double f = static_cast<double>(c[i]) / total;
    if (f > 0.0) entropy -= f * std::log2(f);
  }
  return entropy / std::log2(static_cast<double>(c.size()));
}

/// As row_normalized_entropy(table), over `categories` ≥ table.columns() categories: the columns that occur plus
/// categories − columns() empty ones (Rituerto et al. 2016 divide by log₂ of the vocabulary's number of classes or
/// words, some of which may receive none of the items). All zeros when categories ≤ 1. O(cells + rows).
/// Throws cairn::invalid_input when categories < table.columns().
inline std::vector<double> row_normalized_entropy(const ContingencyTable& table, std::size_t categories) {
  if (categories < table.columns()) {
    detail::throw_invalid("cairn::row_normalized_entropy", "categories", categories,
                          "must be >= table.columns() = " + std::to_string(table.columns()));
  }
  std::vector<double> entropy(table.rows(), 0.0);
  const std::size_t n = categories;
  if (n <= 1) return entropy;
  for (const ContingencyCell& cell : table.cells) {
    const double f = static_cast<double>(cell.count) / static_cast<double>(table.row_sums[cell.row]);
    entropy[cell.row] -= f * std::log2(f);
  }
  const double scale = std::log2(static_cast<double>(n));
  for (double& h : entropy) h /= scale;
  return entropy;
}

/// Normalized entropy of every row of `table` over its columns (Rituerto et al. 2016: how one object's features spread
/// over the n classes or words, n = table.columns()). Rows are the labels that occur, so none is empty. O(cells +
/// rows).
inline std::vector<double> row_normalized_entropy(const ContingencyTable& table) {
  return row_normalized_entropy(table, table.columns());
}

}  // namespace cairn
