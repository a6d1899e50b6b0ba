// The altitude penalty f(x) = 1 + a·exp(b·exp(c·x)) of Rituerto, Andreasson, Murillo, Lilienthal & Guerrero (2016,
// eq. 3) and angle differences wrapped to [0, π]: the geometric half of the vocabulary's feature distance.
#pragma once

#include <cmath>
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
/// The wrapped difference of two angles already in [0, 2π).
inline double angle_gap(double reduced_1, double reduced_2) noexcept {
  const double x = std::fabs(reduced_1 - reduced_2);
  return x > std::numbers::pi ? two_pi - x : x;
}
}  // namespace detail

/// The altitude penalty f(x) = 1 + a·exp(b·exp(c·x)) of an angle difference x ∈ [0, π] (a Gompertz curve). With the
/// defaults (the paper's a = 4, b = −7.5, c = −10) f rises monotonically from f(0) = 1 + 4·e^−7.5 ≈ 1.0022 to 5 as
/// x grows (f(0.5) ≈ 4.81, f(π) = 5 − 3·10⁻¹² ≈ 5): features seen from altitudes more than about 0.3 rad apart count
/// as up to five times further apart. enabled = false makes f ≡ 1 (descriptor distance alone).
struct AltitudePenalty {
  double a = 4.0;
  double b = -7.5;
  double c = -10.0;
  bool enabled = true;

  /// f(x); x is an angle difference in [0, π] (any finite x is evaluated as written). O(1), thread-safe.
  [[nodiscard]] double operator()(double x) const noexcept {
    return enabled ? 1.0 + a * std::exp(b * std::exp(c * x)) : 1.0;
  }
};

/// |θ_1 − θ_2| wrapped to [0, π]: each angle is first reduced to [0, 2π), then the shorter way round is taken.
/// For angles already in [0, 2π) (altitude angles are in [0, π/2]) the first step changes nothing, so the result is
/// min(|θ_1 − θ_2|, 2π − |θ_1 − θ_2|). O(1), thread-safe; NaN in, NaN out.
[[nodiscard]] inline double wrapped_angle_difference(double theta_1, double theta_2) noexcept {
  return detail::angle_gap(detail::reduce_angle(theta_1), detail::reduce_angle(theta_2));
}

}  // namespace cairn
