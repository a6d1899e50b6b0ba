// Inner loops of the Bernoulli networks: the logistic function over a layer in a form the compiler vectorises
// (through core/math/exp.hpp's branch-free exp, within a few ulp of std::exp), and a dispatch
// that gives the short per-unit loops (fan-ins of 0…8) a compile-time trip count.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "cairn/core/math/exp.hpp"

namespace cairn::detail {

/// e^x for x in [−708, 0] (the result is then a normal number in (0, 1]); x is not checked. Branch-free.
[[nodiscard]] inline double exp_nonpositive(double x) noexcept { return exp_polynomial(x); }

/// The logistic function 1 / (1 + e^−s) of a Bernoulli semilinear unit, for finite s: with q = e^−|s|,
/// 1 / (1 + q) for s >= 0 and q / (1 + q) for s < 0, so nothing overflows; |s| is capped at 708 (p is then
/// 1 − 3·10⁻³⁰⁸ or 3·10⁻³⁰⁸, as good as exact). Comparisons and the sign test are made on the bit patterns, as
/// integers, so that a loop over it vectorises even under GCC's default -ftrapping-math. Within a few ulp of
/// 1 / (1 + std::exp(−s)).
[[nodiscard]] inline double logistic(double s) noexcept {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(s);
  constexpr std::uint64_t cap = std::bit_cast<std::uint64_t>(708.0);
  const std::uint64_t magnitude =
      std::min<std::uint64_t>(bits & 0x7fffffffffffffffULL, cap);  // |s| as bits, ordered as integers
  const double q = exp_nonpositive(-std::bit_cast<double>(magnitude));
  const double inverse = 1.0 / (1.0 + q);
  const std::uint64_t negative = 0 - (bits >> 63);  // all ones for s < 0 (and −0)
  const std::uint64_t numerator =
      (std::bit_cast<std::uint64_t>(q) & negative) | (std::bit_cast<std::uint64_t>(1.0) & ~negative);
  return std::bit_cast<double>(numerator) * inverse;
}

/// values[i] = logistic(values[i]) for a layer's net inputs (vectorised by the compiler).
inline void logistic_in_place(double* values, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) values[i] = logistic(values[i]);
}

/// Calls body(n, z) with z(j) = source(j) for j < n and z(n) = 1 (the bias's input): a unit's inputs as doubles.
/// For a compile-time n they are copied to a local array first, so that the loops in body see values that no
/// store can change (a 0/1 byte would otherwise be re-read after every store, as a byte may alias anything) and
/// the bias joins the row's vector operation.
template <class Size, class Source, class Body>
void with_unit_inputs(Size n, Source&& source, Body&& body) {
  if constexpr (std::is_same_v<Size, std::size_t>) {
    body(n, [&source, n](std::size_t j) { return j < n ? static_cast<double>(source(j)) : 1.0; });
  } else {
    double z[Size::value + 1];
    for (std::size_t j = 0; j < Size::value; ++j) z[j] = static_cast<double>(source(j));
    z[Size::value] = 1.0;
    body(n, [&z](std::size_t j) { return z[j]; });
  }
}

/// Calls f(std::integral_constant<std::size_t, n>) for n in [0, 8] and f(n) otherwise, so that a loop
/// `for (j = 0; j < size; ++j)` inside f is unrolled for the small fan-ins these networks have.
template <class F>
void with_fixed_size(std::size_t n, F&& f) {
  switch (n) {
    case 0:
      f(std::integral_constant<std::size_t, 0>{});
      return;
    case 1:
      f(std::integral_constant<std::size_t, 1>{});
      return;
    case 2:
      f(std::integral_constant<std::size_t, 2>{});
      return;
    case 3:
      f(std::integral_constant<std::size_t, 3>{});
      return;
    case 4:
      f(std::integral_constant<std::size_t, 4>{});
      return;
    case 5:
      f(std::integral_constant<std::size_t, 5>{});
      return;
    case 6:
      f(std::integral_constant<std::size_t, 6>{});
      return;
    case 7:
      f(std::integral_constant<std::size_t, 7>{});
      return;
    case 8:
      f(std::integral_constant<std::size_t, 8>{});
      return;
    default:
      f(n);
      return;
  }
}

}  // namespace cairn::detail
