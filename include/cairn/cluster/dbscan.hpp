// DBSCAN (Ester, Kriegel, Sander and Xu 1996, "A density-based algorithm for discovering clusters in large
// spatial databases with noise", KDD-96): core points, border points and noise from exact ε-neighbourhoods,
// labelled as scikit-learn 1.2's DBSCAN labels them. See docs/dbscan.md.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/cluster/detail/dbscan_grid.hpp"
#include "cairn/cluster/detail/dbscan_labels.hpp"
#include "cairn/cluster/detail/precomputed_distances.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/neighbour_runs.hpp"
#include "cairn/core/detail/range_query.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// DBSCAN's parameters. Defaults are scikit-learn's (eps = 0.5, min_samples = 5).
struct DbscanOptions {
  double epsilon = 0.5;        ///< ε: the neighbourhood radius, δ(x, y) ≤ ε (≥ 0, finite)
  std::size_t min_points = 5;  ///< a core point has at least this many points within ε, itself included (≥ 1)
  Threads threads{};           ///< threads for the neighbourhood search; the result is identical for any count
};

/// The result of DBSCAN: one label per point and the counts.
struct DbscanResult {
  std::vector<cluster_label> labels;    ///< 0 … clusters − 1, or cairn::noise_label
  std::vector<std::uint8_t> core;       ///< 1 for a core point
  std::vector<std::size_t> neighbours;  ///< |N_ε(i)|, the point itself included
  std::size_t clusters = 0;             ///< number of clusters
  std::size_t noise = 0;                ///< points labelled noise
  std::size_t core_points = 0;          ///< points with core[i] = 1
};

/// ε-neighbourhoods in compressed rows: the neighbours of point i (itself included, ascending) are
/// index[offset[i]] … index[offset[i + 1] − 1].
struct EpsilonNeighbourhoods {
  std::vector<std::size_t> offset;  ///< n + 1 entries
  std::vector<std::size_t> index;
  [[nodiscard]] std::size_t size() const noexcept { return offset.empty() ? 0 : offset.size() - 1; }
  [[nodiscard]] std::span<const std::size_t> of(std::size_t i) const noexcept {
    return {index.data() + offset[i], offset[i + 1] - offset[i]};
  }
};

namespace detail {

template <class T>
concept dbscan_fast_scalar = std::same_as<T, float> || std::same_as<T, double>;
template <class M>
concept dbscan_fast_metric = std::same_as<M, Euclidean> || std::same_as<M, SquaredEuclidean>;

}  // namespace detail

/// True when dbscan(points, options, metric) takes the fast path: float or double coordinates in strided storage
/// (Eigen matrices, maps and blocks, contiguous ranges of packed points) under cairn::Euclidean or
/// cairn::SquaredEuclidean (ε then bounds the squared distance).
template <class S, class Metric>
concept DbscanFastPath =
    StridedPointSet<S> && detail::dbscan_fast_metric<Metric> && detail::dbscan_fast_scalar<point_set_scalar_t<S>>;

namespace detail {

inline void check_dbscan_options(std::string_view function, const DbscanOptions& options) {
  if (!(options.epsilon >= 0.0) || !std::isfinite(options.epsilon)) {
    throw_invalid(function, "options.epsilon", options.epsilon, "must be finite and >= 0");
  }
  if (options.min_points == 0) throw_invalid(function, "options.min_points", options.min_points, "must be >= 1");
  if (options.threads.count < 0)
    throw_invalid(function, "options.threads.count", options.threads.count, "must be >= 0");
}

/// The generic path's pairs: metric(x_i, x_j) ≤ ε for i < j, rows in blocks of 64 in parallel, one run per row.
/// Throws for a NaN or negative distance.
template <class View, class Metric>
NeighbourRuns metric_range_pairs(const View& view, const Metric& metric, double epsilon, int threads) {
  const std::size_t n = view.size();
  constexpr std::size_t rows = 64;
  NeighbourRuns runs(block_count(n, rows));
  parallel_for(
      runs.size(),
      [&](std::size_t b) {
        RunWriter out(runs[b]);
        for (std::size_t i = b * rows; i < std::min(n, (b + 1) * rows); ++i) {
          out.begin(i);
          for (std::size_t j = i + 1; j < n; ++j) {
            const double dij = static_cast<double>(metric(view.point(i), view.point(j)));
            if (!(dij >= 0.0)) {
              throw_invalid("cairn::dbscan",
                            "metric(points[" + std::to_string(i) + "], points[" + std::to_string(j) + "])", dij,
                            "a distance must be >= 0 and not NaN");
            }
            if (dij <= epsilon) out.add(j);
          }
          out.end();
        }
      },
      threads);
  return runs;
}

/// Dimensions up to which the fast path uses the grid (dbscan_grid.hpp) instead of the blocked kernel: measured
/// in docs/dbscan.md ("Grid or kernel").
inline constexpr std::size_t dbscan_grid_dimensions = 3;

/// Throws unless n fits the 32-bit indices of the neighbour runs.
inline void check_index_range(std::string_view function, std::size_t n) {
  if (n >= std::numeric_limits<std::uint32_t>::max()) {
    throw_invalid(function, "points.size()", n, "must be below 2^32 - 1");
  }
}

/// The ε-neighbour pairs of a point set (neighbour runs), by the fastest exact route.
template <class S, class Metric>
NeighbourRuns epsilon_pairs(const S& points, const Metric& metric, double epsilon, int threads,
                            std::string_view function) {
  const auto& view = cairn::points(points);
  validate_points(function, "points", view);
  if constexpr (squares_coordinates<Metric>) require_squarable_coordinates(function, "points", view);
  check_index_range(function, view.size());
  if constexpr (DbscanFastPath<S, Metric>) {
    using T = point_set_scalar_t<S>;
    const T limit = floor_to<T>(epsilon);
    const T squared = std::same_as<Metric, SquaredEuclidean> ? limit : squared_limit(limit);
    if (view.dimension() <= dbscan_grid_dimensions) return grid_range_pairs<T>(view, squared, threads);
    return run_range_pairs<T>(active_kernel_isa(), view, squared, threads);
  } else {
    return metric_range_pairs(view, metric, epsilon, threads);
  }
}

/// Sorted compressed rows from the pairs, each point its own neighbour.
inline EpsilonNeighbourhoods neighbourhoods_from_pairs(std::size_t n, const NeighbourRuns& runs) {
  EpsilonNeighbourhoods result;
  result.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) result.offset[i + 1] = 1;
  for_each_run(runs, [&](std::size_t i, const std::uint32_t* js, std::size_t count) {
    result.offset[i + 1] += count;
    for (std::size_t k = 0; k < count; ++k) ++result.offset[js[k] + 1];
  });
  for (std::size_t i = 0; i < n; ++i) result.offset[i + 1] += result.offset[i];
  result.index.resize(result.offset[n]);
  std::vector<std::size_t> fill(result.offset.begin(), result.offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) result.index[fill[i]++] = i;
  for_each_run(runs, [&](std::size_t i, const std::uint32_t* js, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      result.index[fill[i]++] = js[k];
      result.index[fill[js[k]]++] = i;
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(result.index.begin() + static_cast<std::ptrdiff_t>(result.offset[i]),
              result.index.begin() + static_cast<std::ptrdiff_t>(result.offset[i + 1]));
  }
  return result;
}

}  // namespace detail

/// DBSCAN of `points` under `metric`.
/// - points: any cairn::PointSet (n ≥ 1; rows of an Eigen matrix are points). Not copied, except that the fast
///   path packs the coordinates once (n·d scalars).
/// - options.epsilon: ε ≥ 0; j is a neighbour of i when metric(x_i, x_j) ≤ ε (for float coordinates on the fast
///   path the float distance is compared with ε exactly). options.min_points ≥ 1: i is a core point when it has at
///   least min_points neighbours, itself included (scikit-learn's min_samples).
/// - metric: a symmetric distance, evaluated once per unordered pair as metric(x_i, x_j), i < j, concurrently from
///   several threads (it must be safe to call on const objects in parallel); a point is always its own neighbour.
///   cairn::Euclidean (and SquaredEuclidean, ε then bounding the squared distance) on float/double coordinates
///   take the fast path: a grid for d ≤ 3, the blocked SIMD kernel (run-time instruction-set choice) above.
/// Labels: clusters are the connected components of core points under "within ε", numbered in the order of
/// their least core index; a border point (not core, a core point within ε) takes the lowest-numbered cluster
/// among its core neighbours' clusters; everything else is noise (cairn::noise_label). This is exactly what
/// scikit-learn 1.2.1's DBSCAN returns (its depth-first expansion reaches a shared border point first from the
/// cluster numbered first); noise_label stands for scikit-learn's −1.
/// Time O(d·n²/2) (the generic path; the kernel at most that, O(d·m + n log n) for the m pairs its projection sweep
/// reaches; the grid O(n·m) for m points in the 3^d cells around a
/// point). Memory O(n + pairs) for the neighbour pairs (two indices each), never an n × n matrix.
/// Thread safety: reentrant. The result is identical for any thread count.
/// Throws cairn::invalid_input for an empty set, inconsistent dimensions, non-finite coordinates, ε < 0 or not
/// finite, min_points = 0, a negative thread count, or a NaN or negative distance from the metric.
template <class S, class Metric = Euclidean>
DbscanResult dbscan(const S& points, DbscanOptions options = {}, Metric metric = {}) {
  if constexpr (detail::check_point_set<S, Metric>()) {
    detail::check_dbscan_options("cairn::dbscan", options);
    const int threads = resolve_threads(options.threads.count);
    const auto pairs = detail::epsilon_pairs(points, metric, options.epsilon, threads, "cairn::dbscan");
    return detail::dbscan_from_pairs<DbscanResult>(cairn::points(points).size(), pairs, options.min_points);
  } else {
    return {};
  }
}

/// The ε-neighbourhoods DBSCAN uses (same rules, same paths as dbscan). O(n + pairs) memory. Throws as dbscan
/// (options.min_points is not used).
template <class S, class Metric = Euclidean>
EpsilonNeighbourhoods epsilon_neighbourhoods(const S& points, double epsilon, Metric metric = {},
                                             Threads threads = {}) {
  if constexpr (detail::check_point_set<S, Metric>()) {
    detail::check_dbscan_options("cairn::epsilon_neighbourhoods", DbscanOptions{epsilon, 1, threads});
    const auto pairs =
        detail::epsilon_pairs(points, metric, epsilon, resolve_threads(threads.count), "cairn::epsilon_neighbourhoods");
    return detail::neighbourhoods_from_pairs(cairn::points(points).size(), pairs);
  } else {
    return {};
  }
}

/// DBSCAN on a precomputed n × n distance matrix (scikit-learn's metric="precomputed"): j is a neighbour of i
/// when distances(i, j) ≤ ε. The matrix must be square, finite, non-negative, symmetric (exactly) with a zero
/// diagonal; any Eigen dense expression (float or double). Time O(n²), memory O(n + pairs) beyond the matrix.
/// Throws cairn::invalid_input for an empty, non-square, non-finite, negative or asymmetric matrix, a non-zero
/// diagonal entry, or bad options.
template <class Derived>
DbscanResult dbscan_precomputed(const Eigen::MatrixBase<Derived>& distances, DbscanOptions options = {}) {
  detail::check_dbscan_options("cairn::dbscan_precomputed", options);
  const auto& m = distances.derived();
  detail::check_square_distances("cairn::dbscan_precomputed", m);
  const auto n = static_cast<std::size_t>(m.rows());
  detail::check_index_range("cairn::dbscan_precomputed", n);
  detail::NeighbourRuns runs(1);
  detail::RunWriter out(runs[0]);
  for (Eigen::Index j = 0; j < m.cols(); ++j) {  // column j, rows i < j (column-major friendly)
    out.begin(static_cast<std::size_t>(j));
    for (Eigen::Index i = 0; i < j; ++i) {
      if (static_cast<double>(m(i, j)) <= options.epsilon) out.add(static_cast<std::size_t>(i));
    }
    out.end();
  }
  return detail::dbscan_from_pairs<DbscanResult>(n, runs, options.min_points);
}

/// DBSCAN on a condensed distance vector (SciPy's pdist layout: the n(n−1)/2 entries (i, j), i < j, row by row),
/// as dbscan_precomputed. The length must be n(n−1)/2 for some n ≥ 2 (one point has no pairs: use
/// dbscan_precomputed). Throws cairn::invalid_input for another length, a non-finite or negative entry, or bad
/// options.
inline DbscanResult dbscan_condensed(std::span<const double> condensed, DbscanOptions options = {}) {
  detail::check_dbscan_options("cairn::dbscan_condensed", options);
  const std::size_t n = detail::check_condensed_distances("cairn::dbscan_condensed", condensed);
  detail::check_index_range("cairn::dbscan_condensed", n);
  detail::NeighbourRuns runs(1);
  detail::RunWriter out(runs[0]);
  std::size_t e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out.begin(i);
    for (std::size_t j = i + 1; j < n; ++j, ++e) {
      if (condensed[e] <= options.epsilon) out.add(j);
    }
    out.end();
  }
  return detail::dbscan_from_pairs<DbscanResult>(n, runs, options.min_points);
}

}  // namespace cairn
