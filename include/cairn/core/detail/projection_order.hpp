// A sweep order for exact range queries: points sorted by their projection on a direction of large spread (a few
// power iterations towards the leading principal direction), with a certified reach beyond which two points cannot
// be within the query radius, the rounding of the projections and of the distance kernel included.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace cairn::detail {

/// Points in sweep order: slot s holds point index[s], whose projection key[s] is nondecreasing in s.
struct ProjectionOrder {
  std::vector<std::size_t> index;
  std::vector<double> key;
  /// For slots a < b: key[b] > key[a] + reach implies that the squared distance of the two points, summed in the
  /// kernel's scalar type, is above the squared limit the order was made for (so the pair, and every pair with a
  /// later b, is not a neighbour pair). +∞ when no such bound holds (then nothing is skipped).
  double reach = std::numeric_limits<double>::infinity();
};

/// The sweep order of view's n points for pairs with squared distance ≤ squared_limit as computed by a kernel that
/// sums (y_k − x_k)² in a type of unit roundoff `kernel_epsilon` / 2 (numeric_limits<T>::epsilon()). The direction
/// starts at the coordinate axis of largest variance and takes `iterations` power-iteration steps with the centred
/// points (deterministic; any direction gives a valid bound, a good one a short sweep). The reach:
/// |⟨x_a − x_b, v⟩| ≤ ‖x_a − x_b‖·‖v‖ in exact arithmetic; a pair the kernel accepts has
/// ‖x_a − x_b‖ ≤ √limit·(1 + (d + 3)·u_T) (its computed sum is at least (1 − (d + 3)·u_T) times the exact one), and
/// each computed key is within (d + 2)·u·Σ_k |x_k − m_k|·|v_k| of its exact value; both margins are doubled, and the
/// rounding of key[a] + reach is covered too. O(n·d·(2·iterations + 3) + n log n) time, O(n·(d + 2)) memory.
/// Requires finite coordinates (checked by the callers).
template <class View>
ProjectionOrder projection_order(const View& view, double squared_limit, double kernel_epsilon, int iterations = 4) {
  const std::size_t n = view.size();
  const std::size_t d = view.dimension();
  constexpr double eps = std::numeric_limits<double>::epsilon();
  ProjectionOrder order;
  order.index.resize(n);
  std::iota(order.index.begin(), order.index.end(), std::size_t{0});
  order.key.assign(n, 0.0);
  if (n < 2 || d == 0) return order;
  // Centred coordinates in double, row by row.
  std::vector<double> mean(d, 0.0);
  std::vector<double> x(n * d);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < d; ++k) {
      x[i * d + k] = static_cast<double>(view.coordinate(i, k));
      mean[k] += x[i * d + k];
    }
  }
  for (std::size_t k = 0; k < d; ++k) mean[k] /= static_cast<double>(n);
  std::vector<double> variance(d, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < d; ++k) {
      x[i * d + k] -= mean[k];
      variance[k] += x[i * d + k] * x[i * d + k];
    }
  }
  std::vector<double> v(d, 0.0);
  v[static_cast<std::size_t>(std::max_element(variance.begin(), variance.end()) - variance.begin())] = 1.0;
  std::vector<double> w(d);
  for (int step = 0; step < iterations; ++step) {
    std::fill(w.begin(), w.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double* xi = x.data() + i * d;
      double t = 0.0;
      for (std::size_t k = 0; k < d; ++k) t += xi[k] * v[k];
      for (std::size_t k = 0; k < d; ++k) w[k] += t * xi[k];
    }
    double norm = 0.0;
    for (std::size_t k = 0; k < d; ++k) norm += w[k] * w[k];
    norm = std::sqrt(norm);
    if (!(norm > 0.0) || !std::isfinite(norm)) break;  // all points equal (or overflow): keep the direction
    for (std::size_t k = 0; k < d; ++k) v[k] = w[k] / norm;
  }
  double v_norm = 0.0;
  for (std::size_t k = 0; k < d; ++k) v_norm += v[k] * v[k];
  v_norm = std::sqrt(v_norm) * (1.0 + (static_cast<double>(d) + 4.0) * eps);
  double spread = 0.0;   // max_i Σ_k |x_ik − m_k|·|v_k|
  double largest = 0.0;  // max_i |key_i|
  std::vector<double> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double* xi = x.data() + i * d;
    double t = 0.0;
    double a = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      t += xi[k] * v[k];
      a += std::abs(xi[k]) * std::abs(v[k]);
    }
    key[i] = t;
    spread = std::max(spread, a);
    largest = std::max(largest, std::abs(t));
  }
  std::stable_sort(order.index.begin(), order.index.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  for (std::size_t s = 0; s < n; ++s) order.key[s] = key[order.index[s]];
  const double dd = static_cast<double>(d);
  const double kernel_margin = 2.0 * (dd + 3.0) * kernel_epsilon;  // ≥ 2·(d + 3)·u_T·2
  const double key_margin = 2.0 * (dd + 4.0) * eps;                // ≥ 2·(d + 2)·u·2, the centring included
  if (!(kernel_margin < 0.25) || !(key_margin < 0.25) || !std::isfinite(spread)) return order;
  double reach = std::sqrt(squared_limit) * (1.0 + 2.0 * kernel_margin) * v_norm + 2.0 * key_margin * spread * 1.5;
  reach += 8.0 * eps * (largest + reach);  // the rounding of key[a] + reach and of the sums above
  if (std::isfinite(reach)) order.reach = reach;
  return order;
}

}  // namespace cairn::detail
