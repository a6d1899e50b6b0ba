// Agglomerative (hierarchical) clustering with single, complete, average and Ward linkage: the full dendrogram
// in SciPy's linkage-matrix layout, and flat clusters by a distance threshold or a cluster count. Single linkage by
// Prim's minimum spanning tree (O(n) memory), the others by the nearest-neighbour chain (Murtagh 1983; Müllner 2011,
// "Modern hierarchical, agglomerative clustering algorithms"). See docs/agglomerative.md.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/cluster/detail/linkage.hpp"
#include "cairn/cluster/detail/precomputed_distances.hpp"
#include "cairn/core/detail/condensed_matrix.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/range_query.hpp"
#include "cairn/core/detail/square_matrix.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// How the distance between two clusters follows from the distances between their points.
enum class Linkage {
  single,    ///< least distance between members
  complete,  ///< greatest distance between members
  average,   ///< mean distance between members (UPGMA)
  ward,      ///< Ward's minimum-variance rule (the Lance–Williams form; meaningful for Euclidean distances)
};

/// "single", "complete", "average", "ward".
constexpr std::string_view linkage_name(Linkage linkage) noexcept {
  switch (linkage) {
    case Linkage::single:
      return "single";
    case Linkage::complete:
      return "complete";
    case Linkage::average:
      return "average";
    case Linkage::ward:
      return "ward";
  }
  return "unknown";
}

/// The Linkage named `name` (as linkage_name spells it); throws cairn::invalid_input for any other.
inline Linkage parse_linkage(std::string_view name) {
  for (const Linkage l : {Linkage::single, Linkage::complete, Linkage::average, Linkage::ward}) {
    if (name == linkage_name(l)) return l;
  }
  detail::throw_invalid("cairn::parse_linkage", "name", std::string(name),
                        "must be one of single, complete, average, ward");
}

struct AgglomerativeOptions {
  Linkage linkage = Linkage::single;  ///< SciPy's default method
  Threads threads{};                  ///< threads for the pairwise distances; the result is identical for any count
  /// Complete, average and Ward: up to this many points the nearest-neighbour chain works on the full n × n
  /// matrix (8·n² bytes, 200 MB at n = 5000: rows and columns both contiguous, several times faster); above it,
  /// on the condensed n(n−1)/2 entries (half the memory). 0: always condensed. The result is the same either way.
  std::size_t full_matrix_points = 16384;
};

/// A dendrogram of n points in SciPy's linkage-matrix layout: merge r joins clusters a and b (a < b; ids below n
/// are points, id n + s is the cluster formed by merge s) at `height`, forming a cluster of `size` points.
/// Merges are in ascending height (ties in the order the algorithm found them).
struct Dendrogram {
  struct Merge {
    std::size_t a = 0;
    std::size_t b = 0;
    double height = 0.0;
    std::size_t size = 0;
  };
  std::size_t points = 0;     ///< n
  std::vector<Merge> merges;  ///< n − 1 merges

  /// The (n − 1) × 4 matrix SciPy's linkage returns: a, b, height, size as doubles.
  [[nodiscard]] Eigen::MatrixX4d linkage_matrix() const {
    Eigen::MatrixX4d z(static_cast<Eigen::Index>(merges.size()), 4);
    for (std::size_t r = 0; r < merges.size(); ++r) {
      const auto row = static_cast<Eigen::Index>(r);
      z(row, 0) = static_cast<double>(merges[r].a);
      z(row, 1) = static_cast<double>(merges[r].b);
      z(row, 2) = merges[r].height;
      z(row, 3) = static_cast<double>(merges[r].size);
    }
    return z;
  }
};

namespace detail {

inline void check_agglomerative_options(std::string_view function, const AgglomerativeOptions& options) {
  if (options.threads.count < 0)
    throw_invalid(function, "options.threads.count", options.threads.count, "must be >= 0");
  const auto l = static_cast<int>(options.linkage);
  if (l < 0 || l > 3) throw_invalid(function, "options.linkage", l, "must be single, complete, average or ward");
}

/// Checks the linkage's matrix against the memory limit before it is allocated: n × n doubles up to
/// options.full_matrix_points points, n(n − 1)/2 above; none for single linkage (O(n)). Sizes that overflow
/// std::size_t are an error too (cairn/core/limits.hpp).
inline void require_linkage_memory(std::string_view function, std::size_t n, const AgglomerativeOptions& options) {
  if (options.linkage == Linkage::single || n < 2) return;
  if (n <= options.full_matrix_points) {
    require_memory_of(function, "distance matrix", {n, n, sizeof(double)});
  } else if (n % 2 == 0) {
    require_memory_of(function, "condensed distance matrix", {n / 2, n - 1, sizeof(double)});
  } else {
    require_memory_of(function, "condensed distance matrix", {n, (n - 1) / 2, sizeof(double)});
  }
}

inline LinkageUpdate linkage_update(Linkage linkage) noexcept {
  return linkage == Linkage::complete  ? LinkageUpdate::complete
         : linkage == Linkage::average ? LinkageUpdate::average
                                       : LinkageUpdate::ward;
}

inline Dendrogram dendrogram_from(const RawMerges& raw, std::size_t n) {
  Dendrogram result;
  result.points = n;
  if (n >= 2) result.merges = relabel_merges<Dendrogram::Merge>(raw, n);
  return result;
}

template <class Distance>
void check_distance(std::string_view function, std::size_t i, std::size_t j, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw_invalid(function, "metric(points[" + std::to_string(i) + "], points[" + std::to_string(j) + "])", value,
                  "a distance must be finite and >= 0");
  }
}

}  // namespace detail

/// True when agglomerative(points, options, metric) takes the fast path: float or double coordinates in strided
/// storage under cairn::Euclidean (distances then computed in double by the SIMD kernels).
template <class S, class Metric>
concept AgglomerativeFastPath = StridedPointSet<S> && std::same_as<Metric, Euclidean> &&
    (std::same_as<point_set_scalar_t<S>, float> || std::same_as<point_set_scalar_t<S>, double>);

/// The dendrogram of `points` under `metric` with options.linkage.
/// - points: any cairn::PointSet (n ≥ 1; one point gives no merges). Not copied, except for the fast path's
///   packed copy (n·d doubles).
/// - metric: a symmetric distance, called as metric(x_i, x_j); finite and ≥ 0. Ward's update assumes Euclidean
///   distances (as SciPy's). cairn::Euclidean on float/double coordinates takes the SIMD kernels (run-time
///   instruction-set choice); coordinates are converted to double first, as SciPy does.
/// Result: the same merges, heights, ids and order as scipy.cluster.hierarchy.linkage(points, method) for data
/// without tied distances (SciPy 1.10: Prim for single, the nearest-neighbour chain for the others, then a
/// stable sort by height); with ties the merge order follows the same rules as SciPy's code (least index, the
/// previous chain element first) — see docs/agglomerative.md.
/// Time O(d·n²) for the distances plus O(n²) for the chain. Memory: single linkage O(n·d) (Prim on the kernel,
/// one thread; a user metric O(n)); complete, average and Ward keep the full n × n matrix (200 MB at n = 5000) up
/// to options.full_matrix_points points, the condensed n(n−1)/2 doubles above.
/// Thread safety: reentrant; the metric is called concurrently from several threads for the condensed matrix.
/// Throws cairn::invalid_input for an empty set, inconsistent dimensions, non-finite coordinates, a negative
/// thread count, or a negative or non-finite distance from the metric.
template <class S, class Metric = Euclidean>
Dendrogram agglomerative(const S& points, AgglomerativeOptions options = {}, Metric metric = {}) {
  if constexpr (detail::check_point_set<S, Metric>()) {
    constexpr std::string_view function = "cairn::agglomerative";
    detail::check_agglomerative_options(function, options);
    const auto& view = cairn::points(points);
    detail::validate_points(function, "points", view);
    if constexpr (detail::squares_coordinates<Metric>) detail::require_squarable_coordinates(function, "points", view);
    const int threads = resolve_threads(options.threads.count);
    const std::size_t n = view.size();
    if (n < 2) return detail::dendrogram_from({}, n);
    detail::require_linkage_memory(function, n, options);
    const auto distance = [&](std::size_t i, std::size_t j) {
      const double v = static_cast<double>(metric(view.point(i), view.point(j)));
      detail::check_distance<Metric>(function, i, j, v);
      return v;
    };
    const detail::kernel_isa isa = detail::active_kernel_isa();
    if (options.linkage == Linkage::single) {
      if constexpr (AgglomerativeFastPath<S, Metric>) {
        detail::RawMerges raw;
        detail::run_prim_sequence(isa, view, raw.a, raw.b, raw.height);
        return detail::dendrogram_from(raw, n);
      } else {
        return detail::dendrogram_from(detail::prim_generic(n, distance), n);
      }
    }
    const detail::LinkageUpdate rule = detail::linkage_update(options.linkage);
    if (n <= options.full_matrix_points) {
      detail::SquareMatrix square;
      if constexpr (AgglomerativeFastPath<S, Metric>) {
        square = detail::run_square_euclidean(isa, view, threads);
      } else {
        square = detail::square_from(n, distance, threads);
      }
      return detail::dendrogram_from(detail::nn_chain_square(square, rule, isa), n);
    }
    detail::CondensedMatrix condensed;
    if constexpr (AgglomerativeFastPath<S, Metric>) {
      condensed = detail::run_condensed_euclidean(isa, view, threads);
    } else {
      condensed = detail::CondensedMatrix(n);
      constexpr std::size_t rows = 16;
      parallel_for(
          block_count(n, rows),
          [&](std::size_t b) {
            for (std::size_t i = b * rows; i < std::min(n, (b + 1) * rows); ++i) {
              for (std::size_t j = i + 1; j < n; ++j) condensed[detail::condensed_index(n, i, j)] = distance(i, j);
            }
          },
          threads);
    }
    return detail::dendrogram_from(detail::nn_chain(condensed, n, rule, isa), n);
  } else {
    return {};
  }
}

/// The dendrogram from a precomputed n × n distance matrix (SciPy: linkage(squareform(distances), method)).
/// The matrix must be square, finite, non-negative, exactly symmetric, with a zero diagonal (any Eigen dense
/// expression). Time O(n²); memory n² doubles up to options.full_matrix_points points, n(n−1)/2 above (single
/// linkage: O(n) beyond the matrix).
/// Throws cairn::invalid_input for an empty, non-square, non-finite, negative or asymmetric matrix, or a
/// non-zero diagonal entry.
template <class Derived>
Dendrogram agglomerative_precomputed(const Eigen::MatrixBase<Derived>& distances, AgglomerativeOptions options = {}) {
  constexpr std::string_view function = "cairn::agglomerative_precomputed";
  detail::check_agglomerative_options(function, options);
  const auto& m = distances.derived();
  detail::check_square_distances(function, m);
  const auto n = static_cast<std::size_t>(m.rows());
  if (n < 2) return detail::dendrogram_from({}, n);
  detail::require_linkage_memory(function, n, options);
  if (options.linkage == Linkage::single) {
    return detail::dendrogram_from(detail::prim_generic(n,
                                                        [&](std::size_t i, std::size_t j) {
                                                          return static_cast<double>(m(static_cast<Eigen::Index>(i),
                                                                                       static_cast<Eigen::Index>(j)));
                                                        }),
                                   n);
  }
  if (n <= options.full_matrix_points) {
    auto square = detail::square_from(
        n,
        [&](std::size_t i, std::size_t j) {
          return static_cast<double>(m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        },
        1);
    return detail::dendrogram_from(
        detail::nn_chain_square(square, detail::linkage_update(options.linkage), detail::active_kernel_isa()), n);
  }
  detail::CondensedMatrix condensed(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      condensed[detail::condensed_index(n, i, j)] =
          static_cast<double>(m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    }
  }
  return detail::dendrogram_from(
      detail::nn_chain(condensed, n, detail::linkage_update(options.linkage), detail::active_kernel_isa()), n);
}

/// The dendrogram from a condensed distance vector (SciPy's pdist layout, length n(n−1)/2, n ≥ 2), as
/// agglomerative_precomputed; the vector is copied (the chain overwrites its copy). Throws cairn::invalid_input for
/// a length that is not n(n−1)/2 or a non-finite or negative entry.
inline Dendrogram agglomerative_condensed(std::span<const double> condensed, AgglomerativeOptions options = {}) {
  constexpr std::string_view function = "cairn::agglomerative_condensed";
  detail::check_agglomerative_options(function, options);
  const std::size_t n = detail::check_condensed_distances(function, condensed);
  detail::require_linkage_memory(function, n, options);
  if (options.linkage == Linkage::single) {
    return detail::dendrogram_from(detail::prim_generic(n,
                                                        [&](std::size_t i, std::size_t j) {
                                                          return i < j ? condensed[detail::condensed_index(n, i, j)]
                                                                       : condensed[detail::condensed_index(n, j, i)];
                                                        }),
                                   n);
  }
  if (n <= options.full_matrix_points) {
    auto square = detail::square_from(
        n, [&](std::size_t i, std::size_t j) { return condensed[detail::condensed_index(n, i, j)]; }, 1);
    return detail::dendrogram_from(
        detail::nn_chain_square(square, detail::linkage_update(options.linkage), detail::active_kernel_isa()), n);
  }
  detail::CondensedMatrix copy(n);
  std::copy(condensed.begin(), condensed.end(), copy.data());
  return detail::dendrogram_from(
      detail::nn_chain(copy, n, detail::linkage_update(options.linkage), detail::active_kernel_isa()), n);
}

namespace detail {

/// SciPy's cluster_monocrit with the subtree maxima of the heights, step for step: a depth-first walk from the
/// root that descends into a node's non-point children, smaller id first; the first node on a path that `keep`
/// accepts (given its row and its subtree's greatest height) opens a cluster, numbered when the walk enters it;
/// a node's point children are labelled when the walk leaves the node (with the open cluster's number, or each a
/// new number when none is open).
template <class Keep>
std::vector<cluster_label> flat_clusters(const Dendrogram& dendrogram, const Keep& keep) {
  const std::size_t n = dendrogram.points;
  std::vector<cluster_label> labels(n, 0);
  if (n < 2) return labels;
  const auto& z = dendrogram.merges;
  std::vector<double> highest(n - 1);
  for (std::size_t r = 0; r < n - 1; ++r) {
    double h = z[r].height;
    if (z[r].a >= n) h = std::max(h, highest[z[r].a - n]);
    if (z[r].b >= n) h = std::max(h, highest[z[r].b - n]);
    highest[r] = h;
  }
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<unsigned char> visited(2 * n - 1, 0);
  std::vector<std::size_t> stack{2 * n - 2};
  std::size_t count = 0;  // clusters numbered so far
  std::size_t leader = none;
  while (!stack.empty()) {
    const std::size_t r = stack.back() - n;
    const std::size_t a = z[r].a, b = z[r].b;
    if (leader == none && keep(r, highest[r])) {
      leader = r;
      ++count;
    }
    if (a >= n && visited[a] == 0) {
      visited[a] = 1;
      stack.push_back(a);
      continue;
    }
    if (b >= n && visited[b] == 0) {
      visited[b] = 1;
      stack.push_back(b);
      continue;
    }
    if (a < n) {
      if (leader == none) ++count;
      labels[a] = count - 1;
    }
    if (b < n) {
      if (leader == none) ++count;
      labels[b] = count - 1;
    }
    if (leader == r) leader = none;
    stack.pop_back();
  }
  return labels;
}

inline void check_dendrogram(std::string_view function, const Dendrogram& dendrogram) {
  if (dendrogram.points == 0) throw_invalid(function, "dendrogram.points", dendrogram.points, "must be >= 1");
  if (dendrogram.merges.size() + 1 != dendrogram.points) {
    throw_invalid(function, "dendrogram.merges.size()", dendrogram.merges.size(),
                  "must equal dendrogram.points - 1 = " + std::to_string(dendrogram.points - 1));
  }
}

}  // namespace detail

/// Flat clusters: every merge whose subtree's greatest height is ≤ threshold is kept (SciPy's
/// fcluster(Z, threshold, criterion="distance"), whose labels are these plus 1). Labels 0 … k − 1 in SciPy's order:
/// a depth-first walk from the root into the smaller child id first, a kept subtree numbered when the walk enters
/// it, a singleton when the walk leaves its parent (docs/agglomerative.md has an example).
/// O(n). Throws cairn::invalid_input for a NaN threshold or a malformed dendrogram.
inline std::vector<cluster_label> cut_at_height(const Dendrogram& dendrogram, double threshold) {
  detail::check_dendrogram("cairn::cut_at_height", dendrogram);
  if (std::isnan(threshold)) detail::throw_invalid("cairn::cut_at_height", "threshold", threshold, "must not be NaN");
  return detail::flat_clusters(dendrogram, [&](std::size_t, double highest) { return highest <= threshold; });
}

/// Exactly `clusters` flat clusters: the first n − clusters merges are kept, the last clusters − 1 undone (with
/// tied heights at the cut, the merge order decides). Labels in the order of cut_at_height. SciPy's
/// fcluster(Z, clusters, criterion="maxclust") agrees (plus 1) when the heights at the cut differ and clusters ≤ n − 2
/// (it never returns more than n − 2 clusters, and with ties returns fewer). O(n).
/// Throws cairn::invalid_input for clusters = 0 or > n, or a malformed dendrogram.
inline std::vector<cluster_label> cut_into_clusters(const Dendrogram& dendrogram, std::size_t clusters) {
  detail::check_dendrogram("cairn::cut_into_clusters", dendrogram);
  const std::size_t n = dendrogram.points;
  if (clusters == 0 || clusters > n) {
    detail::throw_invalid("cairn::cut_into_clusters", "clusters", clusters,
                          "must be in 1 ... " + std::to_string(n) + " (the number of points)");
  }
  const std::size_t kept = n - clusters;
  return detail::flat_clusters(dendrogram, [&](std::size_t r, double) { return r < kept; });
}

}  // namespace cairn
