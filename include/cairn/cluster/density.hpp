// Density policies for the density tree (Mundhenk et al. 2004, eq. 1.1 and the authors' released code).
// A policy turns the distances from one point to all others into that point's density:
//   density_i = finish( Σ_{j≠i} contribution(δ(x_i, x_j)) ).
#pragma once

#include <cmath>
#include <concepts>
#include <limits>

namespace cairn {

/// What DensityTree and DensityMstClusterer ask of a density policy; user kernels implement the same two members:
/// contribution(distance) for each other point, finish(sum) on their sum. Both are called on const objects and
/// concurrently from several threads, and must not return NaN (the tree rejects a NaN density).
template <class D>
concept DensityPolicy = std::copy_constructible<D> && requires(const D& d, double x) {
  { d.contribution(x) } -> std::convertible_to<double>;
  { d.finish(x) } -> std::convertible_to<double>;
};

/// The paper's eq. 1.1: ρ_i = 1 / Σ_{j≠i} δ(x_i, x_j); +∞ when the sum is 0 (every other point coincides).
struct InverseSum {
  static constexpr const char* name = "inverse_sum";
  static constexpr double contribution(double distance) noexcept { return distance; }
  // Written like SumInverse::contribution (a quiet comparison, a division by a safe value), so that the loop
  // turning sums into densities vectorises.
  static double finish(double sum) noexcept {
    const bool positive = std::isgreater(sum, 0.0);
    const double inverse = 1.0 / (positive ? sum : 1.0);
    return positive ? inverse : std::numeric_limits<double>::infinity();
  }
};

/// The authors' released code: ρ_i = Σ_{j≠i, δ>0} 1/δ(x_i, x_j) (coincident points contribute nothing).
struct SumInverse {
  static constexpr const char* name = "sum_inverse";
  // Quiet comparisons and a division by a safe value, then a select: nothing here can raise an FP exception, so
  // GCC if-converts and vectorises the density pass's loop over it (with `distance > 0.0 ? 1.0 / distance : 0.0`
  // it keeps a scalar division per pair; docs/density_tree.md has the measurement).
  static double contribution(double distance) noexcept {
    const bool positive = std::isgreater(distance, 0.0);
    const double inverse = 1.0 / (positive ? distance : 1.0);
    return positive ? inverse : 0.0;
  }
  static constexpr double finish(double sum) noexcept { return sum; }
};

/// A Gaussian kernel density as in density-peaks clustering: ρ_i = Σ_{j≠i} exp(−(δ/h)²).
struct GaussianKernel {
  static constexpr const char* name = "gaussian";
  double bandwidth = 1.0;
  [[nodiscard]] double contribution(double distance) const noexcept {
    const double u = distance / bandwidth;
    return std::exp(-u * u);
  }
  static constexpr double finish(double sum) noexcept { return sum; }
};

}  // namespace cairn
