// The standard normal distribution: cumulative distribution Φ and quantile Φ⁻¹, accurate in both tails.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "cairn/core/error.hpp"

namespace cairn {

/// Standard normal CDF Φ(x) = P(Z ≤ x), through erfc so that the lower tail keeps its relative accuracy
/// (Φ(−30) ≈ 4.9e−198, not 0). Φ(±∞) = 1 or 0; NaN gives NaN. O(1), thread-safe.
inline double normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

/// Standard normal quantile Φ⁻¹(p): Abramowitz & Stegun 26.2.23 as a start, then Newton steps on the smaller
/// tail (relative error ~1e−15 over (1e−300, 1 − 1e−16)). Φ⁻¹(0) = −∞, Φ⁻¹(1) = +∞. O(1), thread-safe.
/// Throws cairn::invalid_input when p is not in [0, 1] (NaN included).
inline double normal_quantile(double p) {
  if (!(p >= 0.0 && p <= 1.0)) detail::throw_invalid("cairn::normal_quantile", "p", p, "must be in [0, 1]");
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  const double q = p < 0.5 ? p : 1.0 - p;
  const double t = std::sqrt(-2.0 * std::log(q));
  double x = -(t - (2.515517 + t * (0.802853 + t * 0.010328)) / (1.0 + t * (1.432788 + t * (0.189269 + t * 0.001308))));
  for (int step = 0; step < 4; ++step) {
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    x -= (normal_cdf(x) - q) / density;
  }
  return p < 0.5 ? x : -x;
}

}  // namespace cairn
