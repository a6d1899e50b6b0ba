// The density tree of Mundhenk et al. 2004 (§2.2): every point links to its nearest denser point.
// O(d·n²) time, O(n) memory beyond the input (never an n×n matrix); a blocked SIMD fast path for packed
// float/double coordinates under Euclidean distance, its kernels compiled for several instruction sets and the
// widest this CPU runs chosen at run time. See docs/density_tree.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/cluster/density.hpp"
#include "cairn/cluster/detail/density_pass.hpp"
#include "cairn/cluster/detail/density_tree_passes.hpp"
#include "cairn/cluster/detail/parent_pass.hpp"
#include "cairn/core/detail/distance_panels.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

struct DensityTreeOptions {
  Threads threads{};  // threads for the O(n²) passes; results are identical for any count
};

namespace detail {
template <class T>
concept density_fast_scalar = std::same_as<T, float> || std::same_as<T, double>;
template <class M>
concept density_fast_metric = std::same_as<M, Euclidean> || std::same_as<M, SquaredEuclidean>;
}  // namespace detail

/// True when DensityTree(points, metric) takes the fast path: float or double coordinates in strided storage
/// (Eigen matrices, maps, blocks and expressions, contiguous ranges of packed points) under cairn::Euclidean or
/// cairn::SquaredEuclidean. Any other combination takes the generic path, with the same summation order.
template <class S, class Metric>
concept DensityTreeFastPath =
    StridedPointSet<S> && detail::density_fast_metric<Metric> && detail::density_fast_scalar<point_set_scalar_t<S>>;

/// The tree: densities, the total order, parents, edge lengths and subtree sizes, as plain vectors.
/// Node i's parent is denser than i; the root (the densest point) has parent `no_parent` and edge length 0.
struct DensityTree {
  static constexpr std::size_t no_parent = std::numeric_limits<std::size_t>::max();

  std::vector<double> density;            // ρ_i
  std::vector<std::size_t> order;         // indices, densest first (ρ descending, then index ascending)
  std::vector<std::size_t> rank;          // rank[order[r]] = r
  std::vector<std::size_t> parent;        // nearest denser point (ties → lower index); no_parent for the root
  std::vector<double> edge_length;        // δ(x_i, x_parent(i)); 0 for the root
  std::vector<std::size_t> subtree_size;  // nodes in i's subtree, i included

  DensityTree() = default;

  /// Builds the tree of `points` under `metric` with the density `policy`.
  /// - points: any cairn::PointSet (n ≥ 1; rows of an Eigen matrix are points). Not copied, except that the
  ///   fast path packs the coordinates once (n·d scalars).
  /// - metric: a symmetric distance; the density pass evaluates it once per unordered pair {i, j} as
  ///   metric(x_min(i,j), x_max(i,j)), the parent pass as metric(x_child, x_candidate). Called concurrently from
  ///   several threads, so it must be safe to call on const objects in parallel (so must the policy).
  /// - policy: InverseSum (the paper's eq. 1.1), SumInverse, GaussianKernel or any DensityPolicy.
  /// - options.threads: threads for the two O(n²) passes (0 = all); the result is bit-identical for any count.
  /// Time O(d·n²): n(n−1)/2 distances for the densities, n(n−1)/2 for the parents. Memory O(n) beyond the input:
  /// n doubles, at most 2(2t + 1)·n doubles of tile-row buffers for t threads, n·d scalars on the fast path, and
  /// ~35 KB of stack per thread. Never an n × n matrix.
  /// Throws cairn::invalid_input for an empty set, inconsistent dimensions, non-finite coordinates, a negative
  /// thread count, or a policy that returns NaN; rethrows what the metric or the policy throws.
  template <class S, class Metric = Euclidean, DensityPolicy Density = InverseSum>
  explicit DensityTree(const S& points, Metric metric = {}, Density policy = {}, DensityTreeOptions options = {});

  [[nodiscard]] std::size_t size() const noexcept { return parent.size(); }
  [[nodiscard]] std::size_t root() const noexcept { return order.empty() ? no_parent : order.front(); }
  /// True when j is denser than i in the tree's total order.
  [[nodiscard]] bool denser(std::size_t j, std::size_t i) const noexcept { return rank[j] < rank[i]; }
};

namespace detail {

/// Fills order, rank and subtree_size once density and parent are known.
inline void finish_density_tree(DensityTree& tree) {
  const std::size_t n = tree.density.size();
  for (std::size_t r = 0; r < n; ++r) tree.rank[tree.order[r]] = r;
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) {
    const std::size_t i = tree.order[r];
    tree.subtree_size[tree.parent[i]] += tree.subtree_size[i];
  }
}

inline void sort_by_density(DensityTree& tree) {
  const std::size_t n = tree.density.size();
  tree.order.resize(n);
  std::iota(tree.order.begin(), tree.order.end(), std::size_t{0});
  // Densest first: ρ descending, then index ascending.
  const double* rho = tree.density.data();
  std::sort(tree.order.begin(), tree.order.end(),
            [rho](std::size_t a, std::size_t b) { return rho[a] > rho[b] || (rho[a] == rho[b] && a < b); });
  tree.rank.resize(n);
  for (std::size_t r = 0; r < n; ++r) tree.rank[tree.order[r]] = r;
}

/// density = finish(sum), checked (a NaN would break the total order), then order and rank.
template <class Density>
void set_densities(DensityTree& tree, const std::vector<double>& sum, const Density& policy) {
  const std::size_t n = sum.size();
  tree.density.resize(n);
  bool any_nan = false;  // checked after the loop, so that it vectorises
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = static_cast<double>(policy.finish(sum[i]));
    any_nan |= rho != rho;
    tree.density[i] = rho;
  }
  if (any_nan) {
    const auto at = std::find_if(tree.density.begin(), tree.density.end(), [](double v) { return std::isnan(v); });
    throw_invalid("cairn::DensityTree", "policy: density[" + std::to_string(at - tree.density.begin()) + "]", *at,
                  "the density policy must not produce NaN");
  }
  sort_by_density(tree);
  tree.parent.assign(n, DensityTree::no_parent);
  tree.edge_length.assign(n, 0.0);
}

/// The generic path: any point type, any metric, through the same tile loops (and so the same summation order)
/// as the fast path. Each unordered pair is evaluated once in the density pass.
template <class View, class Metric, class Density>
void build_density_tree_generic(DensityTree& tree, const View& view, const Metric& metric, const Density& policy,
                                int threads) {
  const std::size_t n = view.size();
  // The copy of the tile loops compiled for the build's own target (no attribute) on any CPU: the metric and the
  // policy are the user's code, inlined there, and a copy for another target could contract their arithmetic into
  // fused multiply-adds differently from the user's own build.
#if defined(CAIRN_DETAIL_KERNEL_SSE2)
  namespace kernels = sse2;
#elif defined(CAIRN_DETAIL_KERNEL_NEON)
  namespace kernels = neon;
#else
  namespace kernels = scalar;
#endif
  const MetricDistances<View, Metric> distances(view, metric, nullptr, n);
  set_densities(tree, kernels::canonical_density_sums(distances, n, policy, threads), policy);
  const MetricDistances<View, Metric> ranked(view, metric, tree.order.data(), n);
  kernels::nearest_denser(ranked, n, tree.order.data(), threads, tree.parent, tree.edge_length);
  finish_density_tree(tree);
}

/// The fast path: fast_density_tree_passes (density_tree_passes.hpp) in the copy of the kernels selected for this
/// CPU (kernel_isa.hpp).
template <class T, bool Squared, class View, class Density>
void build_density_tree_fast(DensityTree& tree, const View& view, const Density& policy, int threads) {
  const std::size_t n = view.size();
  if constexpr (sizeof(T) == 4) {
    // Lane indices are 32-bit next to float distances; 2³² points would need 2⁶³ distance evaluations anyway.
    if (n >= std::numeric_limits<std::uint32_t>::max()) {
      throw_invalid("cairn::DensityTree", "points.size()", n, "must be below 2^32 - 1 for float coordinates");
    }
  }
  // Below n²·d = 2²⁴ (n = 1024, d = 16; a 300-point, 14-dim scene is 1.3·10⁶) a tree takes about a millisecond
  // or less on one core, less than a second thread gains on a loaded machine even with the thread pool (see
  // docs/performance.md, "Threads"): stay on the calling thread. The result does not depend on the thread count.
  if (static_cast<double>(n) * static_cast<double>(n) * static_cast<double>(view.dimension()) < 0x1p24) threads = 1;
  const auto densities = [&](const std::vector<double>& sum) {
    set_densities(tree, sum, policy);
    return tree.order.data();
  };
  run_fast_density_tree_passes<T, Squared>(active_kernel_isa(), view, policy, threads, densities, tree.parent,
                                           tree.edge_length);
  finish_density_tree(tree);
}

}  // namespace detail

// Constrained by detail::check_point_set rather than `requires`, so that points or a metric that do not fit give one
// error naming the missing requirement instead of "no matching constructor".
template <class S, class Metric, DensityPolicy Density>
DensityTree::DensityTree(const S& points, Metric metric, Density policy, DensityTreeOptions options) {
  if constexpr (detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    detail::validate_points("cairn::DensityTree", "points", view);
    if constexpr (detail::squares_coordinates<Metric>) {
      detail::require_squarable_coordinates("cairn::DensityTree", "points", view);
    }
    if (options.threads.count < 0) {
      detail::throw_invalid("cairn::DensityTree", "options.threads.count", options.threads.count, "must be >= 0");
    }
    // The tree's six n-vectors (density, order, rank, parent, edge length, subtree size).
    detail::require_memory_of("cairn::DensityTree", "density tree", {view.size(), 6 * sizeof(double)});
    const int threads = resolve_threads(options.threads.count);
    if constexpr (DensityTreeFastPath<S, Metric>) {
      detail::build_density_tree_fast<point_set_scalar_t<S>, std::same_as<Metric, SquaredEuclidean>>(*this, view,
                                                                                                     policy, threads);
    } else {
      detail::build_density_tree_generic(*this, view, metric, policy, threads);
    }
  }
}

}  // namespace cairn
