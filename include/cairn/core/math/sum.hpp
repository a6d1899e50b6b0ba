// Sums of a range of numbers whose result does not depend on how the work is split: a fixed-order pairwise sum,
// and a compensated (Neumaier) sum that is accurate even when the terms cancel.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <iterator>
#include <ranges>
#include <type_traits>

namespace cairn {

/// The type a sum of values of type T is accumulated and returned in: T itself for floating point, double for
/// integers (so that a sum of ints neither overflows silently nor rounds differently from a sum of doubles).
template <class T>
using sum_t = std::conditional_t<std::is_floating_point_v<T>, T, double>;

namespace detail {
template <class T>
concept summable = std::is_arithmetic_v<T> && !std::same_as<T, bool>;

template <class It, class S>
S pairwise_sum_block(It first, std::size_t n) {
  constexpr std::size_t leaf = 8;  // terms summed left to right at the bottom of the recursion
  if (n <= leaf) {
    S sum = 0;
    for (std::size_t i = 0; i < n; ++i, ++first) sum += static_cast<S>(*first);
    return sum;
  }
  const std::size_t half = n / 2;
  const S left = pairwise_sum_block<It, S>(first, half);
  return left + pairwise_sum_block<It, S>(std::next(first, static_cast<std::iter_difference_t<It>>(half)), n - half);
}
}  // namespace detail

/// Pairwise (cascade) sum: the range is halved recursively down to blocks of 8 summed left to right, and the
/// halves' sums are added. The order of additions depends on the length only, so the result is reproducible
/// (bit-identical for the same values in the same order, on any thread count or machine with IEEE arithmetic).
/// Error bound |ŝ − s| ≤ (⌈log₂(n/8)⌉ + 8)·ε·Σ|x_i| (Higham 2002, "Accuracy and Stability of Numerical Algorithms",
/// §4.2), against n·ε·Σ|x_i| for the left-to-right sum; ε = 2⁻⁵³ for double.
/// Arithmetic values only; 0 for an empty range; NaN and ±∞ propagate as in ordinary addition.
/// O(n) time, O(log n) stack. Thread-safe (reads the range only). Throws nothing.
template <std::ranges::random_access_range R>
requires detail::summable<std::ranges::range_value_t<R>> sum_t<std::ranges::range_value_t<R>> pairwise_sum(
    const R& values) {
  using S = sum_t<std::ranges::range_value_t<R>>;
  return detail::pairwise_sum_block<std::ranges::iterator_t<const R>, S>(
      std::ranges::begin(values), static_cast<std::size_t>(std::ranges::distance(values)));
}

/// Compensated sum (Neumaier 1974, "Rundungsfehleranalyse einiger Verfahren zur Summation endlicher Summen", the
/// improved Kahan–Babuška algorithm): a running sum plus a running correction that recovers the low-order bits
/// each addition loses, in the order of the range. Error bound |ŝ − s| ≤ ε·|s| + O(n·ε²)·Σ|x_i|, so the result is
/// correctly rounded up to a small multiple of ε unless n·ε·Σ|x_i| ≥ |s|/ε — it stays accurate when terms of very
/// different magnitudes cancel (Σ = 1e100 + 1 − 1e100 gives 1, not 0), where the plain and pairwise sums do not.
/// Arithmetic values only; 0 for an empty range; a NaN or ±∞ term gives the plain sum's NaN or ±∞ (the correction
/// is dropped once the running sum is not finite).
/// O(n) time (about four times the additions of the plain sum), O(1) memory. Thread-safe. Throws nothing.
template <std::ranges::input_range R>
requires detail::summable<std::ranges::range_value_t<R>> sum_t<std::ranges::range_value_t<R>> compensated_sum(
    R&& values) {
  using S = sum_t<std::ranges::range_value_t<R>>;
  S sum = 0;
  S correction = 0;
  for (auto&& value : values) {
    const S x = static_cast<S>(value);
    const S t = sum + x;
    if (std::fabs(sum) >= std::fabs(x)) {
      correction += (sum - t) + x;
    } else {
      correction += (x - t) + sum;
    }
    sum = t;
  }
  return std::isfinite(sum) ? sum + correction : sum;
}

}  // namespace cairn
