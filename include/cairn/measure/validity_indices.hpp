// Internal validity indices of a labelled point set: the exact silhouette (Rousseeuw 1987, "Silhouettes: a
// graphical aid to the interpretation and validation of cluster analysis") in O(n²) on the blocked SIMD kernel, and
// the Davies–Bouldin index (Davies & Bouldin 1979). The Calinski–Harabasz index is in measure/scatter.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/nearest_centre.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/measure/contingency.hpp"

namespace cairn {

namespace detail {

/// Distinct labels → codes 0 … K−1, checking 2 ≤ K ≤ n − 1 (the indices are undefined otherwise).
template <class L>
std::pair<std::size_t, std::vector<std::size_t>> validity_codes(std::string_view function, const L& labels,
                                                                std::size_t n) {
  const auto values = values_view(labels);
  require_same_size(function, "labels", values.size(), "points", n);
  auto [distinct, code] = encode_labels(labels_as_int64(values));
  const std::size_t k = distinct.size();
  if (k < 2 || k + 1 > n) {
    throw_invalid(function, "labels (distinct values)", k,
                  "must be in [2, points - 1] = [2, " + std::to_string(n > 0 ? n - 1 : 0) + "]");
  }
  return {k, std::move(code)};
}

template <class S, class Metric>
concept silhouette_fast_path = StridedPointSet<S> && std::same_as<Metric, Euclidean> &&
    (std::same_as<point_set_scalar_t<S>, float> || std::same_as<point_set_scalar_t<S>, double>);

/// s(i) from the per-cluster distance sums of point i (its own included in own_sum, without the zero self term).
inline double silhouette_value(const double* sums, const std::vector<std::size_t>& sizes, std::size_t own) {
  if (sizes[own] < 2) return 0.0;  // a singleton's silhouette is 0 (Rousseeuw 1987)
  const double a = sums[own] / static_cast<double>(sizes[own] - 1);
  double b = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (c != own) b = std::min(b, sums[c] / static_cast<double>(sizes[c]));
  }
  const double m = std::max(a, b);
  return m > 0.0 ? (b - a) / m : 0.0;
}

}  // namespace detail

/// The silhouette of every point: s(i) = (b(i) − a(i)) / max(a(i), b(i)), a(i) the mean distance from i to the other
/// points of its cluster, b(i) the least mean distance from i to the points of another cluster; 0 for a point alone
/// in its cluster, and 0 when a(i) = b(i) = 0 (scikit-learn's silhouette_samples). Exact: every pair measured.
/// Fast path (float/double coordinates in contiguous rows, cairn::Euclidean): squared distances by the blocked SIMD
/// kernel chosen for this CPU, square roots in double; otherwise one metric call per ordered pair. Each point's sums
/// run over the others in index order, so the values are the same for any thread count.
/// O(n²·d) time, O(n·K) memory. Thread safety: reads only.
/// Throws cairn::invalid_input for no points, non-finite coordinates, labels of another size, or a number of
/// distinct labels K outside [2, n − 1].
template <class S, Labelling L, class Metric = Euclidean>
std::vector<double> silhouette_samples(const S& points, const L& labels, Metric metric = {}, Threads threads = {}) {
  constexpr std::string_view function = "cairn::silhouette_samples";
  if constexpr (detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    detail::validate_points(function, "points", view);
    if constexpr (detail::squares_coordinates<Metric>) detail::require_squarable_coordinates(function, "points", view);
    if (threads.count < 0) detail::throw_invalid(function, "threads.count", threads.count, "must be >= 0");
    const std::size_t n = view.size();
    auto codes = detail::validity_codes(function, labels, n);  // (no structured binding: lambdas capture these)
    const std::size_t k = codes.first;
    const std::vector<std::size_t> code = std::move(codes.second);
    std::vector<std::size_t> sizes(k, 0);
    for (const std::size_t c : code) ++sizes[c];
    std::vector<double> s(n);
    constexpr std::size_t rows_per_block = 64;
    const std::size_t blocks = block_count(n, rows_per_block);
    bool done = false;
    if constexpr (detail::silhouette_fast_path<S, Metric>) {
      if (view.coordinate_stride() == 1) {
        using T = point_set_scalar_t<S>;
        const std::size_t d = view.dimension();
        const T* data = view.data();
        const std::ptrdiff_t stride = view.point_stride();
        auto row = [&](std::size_t i) { return data + static_cast<std::ptrdiff_t>(i) * stride; };
        const std::vector<T> packed =
            detail::pack_centres<T>(n, d, [&](std::size_t c, std::size_t j) { return row(c)[j]; });
        const std::size_t panels = block_count(n, detail::centre_lanes);
        const detail::kernel_isa isa = detail::active_kernel_isa();
        constexpr std::size_t panels_per_step = 64;
        parallel_for(
            blocks,
            [&](std::size_t b) {
              const std::size_t i0 = b * rows_per_block;
              const std::size_t m = std::min(n, i0 + rows_per_block) - i0;
              const T* rows[rows_per_block];
              for (std::size_t r = 0; r < m; ++r) rows[r] = row(i0 + r);
              std::vector<double> sums(m * k, 0.0);
              const std::size_t width = panels_per_step * detail::centre_lanes;
              std::vector<T> out(m * width);
              for (std::size_t p0 = 0; p0 < panels; p0 += panels_per_step) {
                const std::size_t p1 = std::min(panels, p0 + panels_per_step);
                detail::squared_distances_to_centres<T>(isa, rows, m, d, packed.data(), p0, p1, out.data(), width);
                const std::size_t j0 = p0 * detail::centre_lanes;
                const std::size_t j1 = std::min(n, p1 * detail::centre_lanes);
                for (std::size_t r = 0; r < m; ++r) {
                  double* sum = sums.data() + r * k;
                  const T* dist = out.data() + r * width;
                  for (std::size_t j = j0; j < j1; ++j) {
                    if (j != i0 + r) sum[code[j]] += std::sqrt(static_cast<double>(dist[j - j0]));
                  }
                }
              }
              for (std::size_t r = 0; r < m; ++r)
                s[i0 + r] = detail::silhouette_value(sums.data() + r * k, sizes, code[i0 + r]);
            },
            threads.count);
        done = true;
      }
    }
    if (!done) {
      parallel_for(
          blocks,
          [&](std::size_t b) {
            const std::size_t i0 = b * rows_per_block;
            const std::size_t i1 = std::min(n, i0 + rows_per_block);
            std::vector<double> sums(k);
            for (std::size_t i = i0; i < i1; ++i) {
              std::fill(sums.begin(), sums.end(), 0.0);
              for (std::size_t j = 0; j < n; ++j) {
                if (j != i) sums[code[j]] += static_cast<double>(metric(view.point(i), view.point(j)));
              }
              s[i] = detail::silhouette_value(sums.data(), sizes, code[i]);
            }
          },
          threads.count);
    }
    return s;
  }
}

/// The silhouette coefficient: the mean of silhouette_samples (scikit-learn's silhouette_score), in [−1, 1], higher
/// for compact, well-separated clusters. Cost, thread safety and exceptions as silhouette_samples (named
/// "cairn::silhouette_samples" in messages).
template <class S, Labelling L, class Metric = Euclidean>
double silhouette(const S& points, const L& labels, Metric metric = {}, Threads threads = {}) {
  const std::vector<double> s = silhouette_samples(points, labels, std::move(metric), threads);
  double sum = 0.0;
  for (const double v : s) sum += v;
  return sum / static_cast<double>(s.size());
}

/// The Davies–Bouldin index (Davies & Bouldin 1979): DB = (1/K) Σ_i max_{j≠i} (S_i + S_j) / M_ij with S_i the mean
/// Euclidean distance of cluster i's points to its centroid and M_ij the distance between centroids i and j; lower is
/// better, 0 for perfectly compact clusters. As scikit-learn's davies_bouldin_score: a pair of coincident centroids
/// contributes 0, and the index is 0 when every S_i is 0 or every M_ij is 0 (scikit-learn tests these within an
/// absolute 1e-8; here they are tested exactly). Coordinates in double.
/// O(n·d + K²·d) time, O(K·d) memory. Thread safety: reads only.
/// Throws cairn::invalid_input for no points, non-finite coordinates, labels of another size, or a number of
/// distinct labels K outside [2, n − 1].
template <CoordinatePointSet S, Labelling L>
double davies_bouldin(const S& points, const L& labels) {
  constexpr std::string_view function = "cairn::davies_bouldin";
  const auto& view = cairn::points(points);
  detail::validate_points(function, "points", view);
  detail::require_squarable_coordinates(function, "points", view);
  const std::size_t n = view.size();
  const std::size_t d = view.dimension();
  auto [k, code] = detail::validity_codes(function, labels, n);
  std::vector<double> centroid(k * d, 0.0);
  std::vector<std::size_t> sizes(k, 0);
  for (std::size_t i = 0; i < n; ++i) {
    ++sizes[code[i]];
    for (std::size_t j = 0; j < d; ++j) centroid[code[i] * d + j] += static_cast<double>(view.coordinate(i, j));
  }
  for (std::size_t c = 0; c < k; ++c) {
    for (std::size_t j = 0; j < d; ++j) centroid[c * d + j] /= static_cast<double>(sizes[c]);
  }
  std::vector<double> scatter(k, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < d; ++j) {
      const double t = static_cast<double>(view.coordinate(i, j)) - centroid[code[i] * d + j];
      sum += t * t;
    }
    scatter[code[i]] += std::sqrt(sum);
  }
  bool all_compact = true;
  for (std::size_t c = 0; c < k; ++c) {
    scatter[c] /= static_cast<double>(sizes[c]);
    all_compact = all_compact && scatter[c] == 0.0;
  }
  std::vector<double> separation(k * k, 0.0);
  bool all_coincide = true;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b) {
      double sum = 0.0;
      for (std::size_t j = 0; j < d; ++j) {
        const double t = centroid[a * d + j] - centroid[b * d + j];
        sum += t * t;
      }
      separation[a * k + b] = separation[b * k + a] = std::sqrt(sum);
      all_coincide = all_coincide && sum == 0.0;
    }
  }
  if (all_compact || all_coincide) return 0.0;
  double total = 0.0;
  for (std::size_t a = 0; a < k; ++a) {
    double worst = 0.0;
    for (std::size_t b = 0; b < k; ++b) {
      if (b == a || separation[a * k + b] == 0.0) continue;
      worst = std::max(worst, (scatter[a] + scatter[b]) / separation[a * k + b]);
    }
    total += worst;
  }
  return total / static_cast<double>(k);
}

}  // namespace cairn
