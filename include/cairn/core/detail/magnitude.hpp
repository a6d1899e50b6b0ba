// Internal: the entry check that squared distances cannot overflow. Algorithms that square coordinate differences
// (Euclidean distances, centroids' sums of squares, scatter matrices) reject coordinates whose squares would reach
// infinity in the working type, instead of returning inf edges, zero densities or NaN inertia.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/point.hpp"

namespace cairn::detail {

/// Metrics whose value is computed from squared coordinate differences or products (so from coordinates squared).
template <class Metric>
inline constexpr bool squares_coordinates =
    std::same_as<Metric, Euclidean> || std::same_as<Metric, SquaredEuclidean> || std::same_as<Metric, Cosine>;

/// The largest coordinate magnitude M for which any sum of up to `n` squared Euclidean distances between points
/// of `d` coordinates in [−M, M] stays finite in T: n · d · (2M)² ≤ max(T), so M = √(max(T) / (4 n d)).
/// (1.3e154 / √(4 n d) for double, 1.8e19 / √(4 n d) for float.)
template <std::floating_point T>
T max_squarable_magnitude(std::size_t n, std::size_t d) noexcept {
  const double count =
      4.0 * static_cast<double>(std::max<std::size_t>(n, 1)) * static_cast<double>(std::max<std::size_t>(d, 1));
  if constexpr (sizeof(T) >= sizeof(double)) {
    return static_cast<T>(std::sqrt(std::numeric_limits<double>::max() / count));
  } else {
    return static_cast<T>(std::sqrt(static_cast<double>(std::numeric_limits<T>::max()) / count));
  }
}

/// Throws cairn::invalid_input when a coordinate of the (already validated, finite) point set is so large that
/// squared distances — summed over the d coordinates and over up to n points — would overflow the coordinates' type:
/// "cairn::DensityTree: points[1][0] = 1e+200: magnitude must be at most 4.74e+153 for 2 points of 2 coordinates
/// (squared distances would overflow double); scale the coordinates down". Integer coordinates are not checked
/// (their squares are taken in double, far from overflow). O(n·d), one branch-free pass unless it throws.
template <class View>
void require_squarable_coordinates(std::string_view function, std::string_view argument, const View& view) {
  if constexpr (Point<typename View::point_type>) {
    using T = std::remove_cvref_t<decltype(view.coordinate(0, 0))>;
    if constexpr (std::floating_point<T>) {
      const std::size_t n = view.size();
      const std::size_t d = view.dimension();
      const T bound = max_squarable_magnitude<T>(n, d);
      T largest = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < d; ++k)
          largest = std::max(largest, static_cast<T>(std::fabs(view.coordinate(i, k))));
      if (largest <= bound) return;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < d; ++k) {
          const T v = view.coordinate(i, k);
          if (!(std::fabs(v) > bound)) continue;
          char limit[32];
          std::snprintf(limit, sizeof limit, "%.3g", static_cast<double>(bound));
          throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "][" + std::to_string(k) + "]", v,
                        "magnitude must be at most " + std::string(limit) + " for " + std::to_string(n) + " point" +
                            (n == 1 ? "" : "s") + " of " + std::to_string(d) + " coordinate" + (d == 1 ? "" : "s") +
                            " (squared distances would overflow " + (sizeof(T) == 4 ? "float" : "double") +
                            "); scale the coordinates down");
        }
      }
    }
  }
}

}  // namespace cairn::detail
