// Sample quantiles by linear interpolation between order statistics: Hyndman & Fan 1996 type 7, the default of
// R's quantile() and numpy.quantile(method="linear").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <ranges>
#include <string>
#include <type_traits>
#include <vector>

#include "cairn/core/error.hpp"

namespace cairn {

namespace detail {

template <class T>
concept quantile_value = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

inline void require_probability(const char* function, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw_invalid(function, "p", p, "must be in [0, 1]");
}

template <class R>
void require_quantile_data(const char* function, const R& data) {
  if (std::ranges::empty(data)) throw_invalid(function, "data", "must not be empty");
  std::size_t i = 0;
  for (const auto& value : data) {
    if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(value)>>) {
      if (std::isnan(value)) throw_invalid(function, "data[" + std::to_string(i) + "]", value, "must not be NaN");
    }
    ++i;
  }
}

// Type 7 on sorted values: h = (n − 1)·p, x[⌊h⌋] + (h − ⌊h⌋)·(x[⌊h⌋ + 1] − x[⌊h⌋]); x[⌊h⌋] itself when h is whole
// (so that p = 0 and p = 1 give the minimum and the maximum exactly, infinite ones included).
template <class It>
double type7(It sorted, std::size_t n, double p) {
  const double h = static_cast<double>(n - 1) * p;
  const double lower = std::floor(h);
  const auto lo = static_cast<std::size_t>(lower);
  const double a = static_cast<double>(sorted[static_cast<std::iter_difference_t<It>>(lo)]);
  const double fraction = h - lower;
  if (fraction == 0.0 || lo + 1 >= n) return a;
  const double b = static_cast<double>(sorted[static_cast<std::iter_difference_t<It>>(lo + 1)]);
  return a + fraction * (b - a);
}

}  // namespace detail

/// The p-quantile of values already sorted in ascending order (Hyndman & Fan 1996, type 7, as R's default and
/// numpy's "linear"): with h = (n − 1)·p, x₍⌊h⌋₎ + (h − ⌊h⌋)·(x₍⌊h⌋+1₎ − x₍⌊h⌋₎) in 0-based order statistics.
/// p = 0 gives the minimum, p = 1 the maximum, p = 1/2 the median. ±∞ values are allowed (interpolating between
/// −∞ and +∞ gives NaN, as in R and numpy).
/// O(n): the input is checked (no NaN, ascending) on every call; the interpolation itself is O(1).
/// Thread-safe (reads the range only). Throws cairn::invalid_input for an empty range, a NaN value, values out of
/// ascending order (naming the first index out of order), or p outside [0, 1] (NaN included).
template <std::ranges::random_access_range R>
requires detail::quantile_value<std::ranges::range_value_t<R>>
double quantile_sorted(const R& sorted, double p) {
  constexpr const char* function = "cairn::quantile_sorted";
  detail::require_probability(function, p);
  detail::require_quantile_data(function, sorted);
  const auto first = std::ranges::begin(sorted);
  const auto n = static_cast<std::size_t>(std::ranges::distance(sorted));
  const auto unsorted = std::ranges::is_sorted_until(sorted);
  if (unsorted != std::ranges::end(sorted)) {
    const auto i = static_cast<std::size_t>(std::ranges::distance(first, unsorted));
    detail::throw_invalid(function, "sorted[" + std::to_string(i) + "]", *unsorted,
                          "is less than the value before it: the data must be in ascending order");
  }
  return detail::type7(first, n, p);
}

/// The p-quantile (type 7, as quantile_sorted) of values in any order. The values are copied (as double) and
/// partially sorted; the input is not modified.
/// O(n) time on average (std::nth_element), O(n) memory. Thread-safe (reads the range only).
/// Throws cairn::invalid_input for an empty range, a NaN value (naming its index), or p outside [0, 1].
template <std::ranges::forward_range R>
requires detail::quantile_value<std::ranges::range_value_t<R>>
double quantile(const R& data, double p) {
  constexpr const char* function = "cairn::quantile";
  detail::require_probability(function, p);
  detail::require_quantile_data(function, data);
  std::vector<double> values;
  if constexpr (std::ranges::sized_range<R>) values.reserve(static_cast<std::size_t>(std::ranges::size(data)));
  for (const auto& value : data) values.push_back(static_cast<double>(value));
  const std::size_t n = values.size();
  const double h = static_cast<double>(n - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const auto lo_it = values.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(values.begin(), lo_it, values.end());
  if (lo + 1 < n) {  // the next order statistic is the smallest value above position lo
    const auto next = std::min_element(lo_it + 1, values.end());
    std::iter_swap(lo_it + 1, next);
  }
  return detail::type7(values.begin(), n, p);
}

/// The quantiles at several probabilities, sorting one copy of the data once: result[j] = quantile(data, ps[j]).
/// O(n log n + m) time for m probabilities, O(n) memory. Thread-safe. Throws cairn::invalid_input as quantile does,
/// naming ps[j] for a bad probability.
template <std::ranges::forward_range R, std::ranges::forward_range P>
requires detail::quantile_value<std::ranges::range_value_t<R>> && std::convertible_to < std::ranges::range_value_t<P>,
double > std::vector<double> quantiles(const R& data, const P& ps) {
  constexpr const char* function = "cairn::quantiles";
  std::size_t j = 0;
  for (const auto& p : ps) {
    const auto value = static_cast<double>(p);
    if (!(value >= 0.0 && value <= 1.0)) {
      detail::throw_invalid(function, "ps[" + std::to_string(j) + "]", value, "must be in [0, 1]");
    }
    ++j;
  }
  detail::require_quantile_data(function, data);
  std::vector<double> values;
  for (const auto& value : data) values.push_back(static_cast<double>(value));
  std::sort(values.begin(), values.end());
  std::vector<double> result;
  for (const auto& p : ps) result.push_back(detail::type7(values.begin(), values.size(), static_cast<double>(p)));
  return result;
}

}  // namespace cairn
