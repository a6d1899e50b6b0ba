// The altitude penalty f(x) = 1 + a·exp(b·exp(c·x)) of Rituerto, Andreasson, Murillo, Lilienthal & Guerrero (2016,
// eq. 3) and angle differences wrapped to [0, π]: the geometric half of the vocabulary's feature distance.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "cairn/core/math/exp.hpp"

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
#if defined(__GNUC__) || defined(__clang__)
#define CAIRN_DETAIL_VOCAB_INLINE [[gnu::always_inline]] inline
#else
#define CAIRN_DETAIL_VOCAB_INLINE inline
#endif
/// The wrapped difference of two angles already in [0, 2π). ByMasks: the wrap chosen by bit masks, for the AVX2 and
/// wider copies of the penalised distance pass (see choose_double); same value either way.
template <bool ByMasks = false>
CAIRN_DETAIL_VOCAB_INLINE double angle_gap(double reduced_1, double reduced_2) noexcept {
  const double x = std::fabs(reduced_1 - reduced_2);
  return choose_double<ByMasks>(x > std::numbers::pi, two_pi - x, x);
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
