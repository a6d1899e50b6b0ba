// The altitude penalty f(x) = 1 + a·exp(b·exp(c·x)) of Rituerto, Andreasson, Murillo, Lilienthal & Guerrero (2016,
// eq. 3) and angle differences wrapped to [0, π]: the geometric half of the vocabulary's feature distance.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cairn {

namespace detail {
inline constexpr double two_pi = 2.0 * std::numbers::pi;
/// θ reduced to [0, 2π) (unchanged when already there).
inline double reduce_angle(double theta) noexcept {
  if (theta >= 0.0 && theta < two_pi) return theta;
  double r = theta - two_pi * std::floor(theta / two_pi);
  if (!(r >= 0.0) || r >= two_pi) r = 0.0;  // rounding at the ends of the period
  return std::isnan(theta) ? theta : r;
}
/// e^y for y in [−708, 709] (clamped there), within 2 ulp of the exact value: y = n·ln 2 + r with |r| ≤ ln 2 / 2,
/// e^r by its Taylor polynomial of degree 13 (truncation below 10⁻¹⁷ relative), times 2^n assembled in the exponent
/// bits. Branch-free straight-line code, so loops over it vectorise; the same bits on every machine unless the
/// compiler fuses multiply-adds (GCC's GNU mode at -O2 does; Clang's default fusing is switched off here). The
/// penalty uses it on every path. Always inlined, so that the kernels' loops over it vectorise.
#if defined(__GNUC__) || defined(__clang__)
#define CAIRN_DETAIL_VOCAB_INLINE [[gnu::always_inline]] inline
#else
#define CAIRN_DETAIL_VOCAB_INLINE inline
#endif
CAIRN_DETAIL_VOCAB_INLINE double exp_polynomial(double y) noexcept {
#if defined(__clang__)
#pragma clang fp contract(off)  // Clang fuses a·b + c by default; every copy must round the same
#endif
  constexpr double log2e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // the upper bits of ln 2: n·ln2_hi is exact for |n| < 2^20
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer, which lands in the low mantissa bits
  y = y < -708.0 ? -708.0 : y;
  y = y > 709.0 ? 709.0 : y;
  const double t = y * log2e + shifter;
  const double n = t - shifter;
  const double r = (y - n * ln2_hi) - n * ln2_lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // 2^n: the bits of t are those of the shifter plus n; move n + 1023 into the exponent field
  const std::uint64_t exponent =
      (std::bit_cast<std::uint64_t>(t) + (std::uint64_t{1023} - std::bit_cast<std::uint64_t>(shifter))) << 52;
  return p * std::bit_cast<double>(exponent);
}

/// The wrapped difference of two angles already in [0, 2π).
CAIRN_DETAIL_VOCAB_INLINE double angle_gap(double reduced_1, double reduced_2) noexcept {
  const double x = std::fabs(reduced_1 - reduced_2);
  return x > std::numbers::pi ? two_pi - x : x;
}
}  // namespace detail

/// The altitude penalty f(x) = 1 + a·exp(b·exp(c·x)) of an angle difference x ∈ [0, π] (a Gompertz curve). With the
/// defaults (the paper's a = 4, b = −7.5, c = −10) f rises monotonically from f(0) = 1 + 4·e^−7.5 ≈ 1.0022 to 5 as
/// x grows (f(0.5) ≈ 4.80, f(π) = 5 − 7·10⁻¹³): features seen from altitudes more than about 0.3 rad apart count
/// as up to five times further apart. enabled = false makes f ≡ 1 (descriptor distance alone).
struct AltitudePenalty {
  double a = 4.0;
  double b = -7.5;
  double c = -10.0;
  bool enabled = true;

  /// f(x); x is an angle difference in [0, π] (any finite x is evaluated as written). O(1), thread-safe.
  [[nodiscard]] double operator()(double x) const noexcept {
    return enabled ? 1.0 + a * detail::exp_polynomial(b * detail::exp_polynomial(c * x)) : 1.0;
  }
};

/// |θ_1 − θ_2| wrapped to [0, π]: each angle is first reduced to [0, 2π), then the shorter way round is taken.
/// For angles already in [0, 2π) (altitude angles are in [0, π/2]) the first step changes nothing, so the result is
/// min(|θ_1 − θ_2|, 2π − |θ_1 − θ_2|). O(1), thread-safe; NaN in, NaN out.
[[nodiscard]] inline double wrapped_angle_difference(double theta_1, double theta_2) noexcept {
  return detail::angle_gap(detail::reduce_angle(theta_1), detail::reduce_angle(theta_2));
}

}  // namespace cairn
