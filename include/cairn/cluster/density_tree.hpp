// The density tree of Mundhenk et al. 2004 (§2.2): every point links to its nearest denser point.
// O(d·n²) time, O(n) memory beyond the input (never an n×n matrix).
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

#include "cairn/cluster/density.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

struct DensityTreeOptions {
  Threads threads{};  // threads for the O(n²) passes; results are identical for any count
};

/// The tree: densities, the total order, parents, edge lengths and subtree sizes, as plain vectors.
/// Node i's parent is denser than i; the root (the densest point) has parent `no_parent` and edge length 0.
struct DensityTree {
  static constexpr std::size_t no_parent = std::numeric_limits<std::size_t>::max();

  std::vector<double> density;          // ρ_i
  std::vector<std::size_t> order;       // indices, densest first (ρ descending, then index ascending)
  std::vector<std::size_t> rank;        // rank[order[r]] = r
  std::vector<std::size_t> parent;      // nearest denser point (ties → lower index); no_parent for the root
  std::vector<double> edge_length;      // δ(x_i, x_parent(i)); 0 for the root
  std::vector<std::size_t> subtree_size;  // nodes in i's subtree, i included

  DensityTree() = default;

  /// Builds the tree of `points` under `metric` with the density `policy`.
  /// Throws cairn::invalid_input for an empty set, inconsistent dimensions or non-finite coordinates.
  template <PointSet S, class Metric = Euclidean, DensityPolicy Density = InverseSum>
    requires MetricFor<Metric, point_set_point_t<S>>
  explicit DensityTree(const S& points, Metric metric = {}, Density policy = {}, DensityTreeOptions options = {});

  [[nodiscard]] std::size_t size() const noexcept { return parent.size(); }
  [[nodiscard]] std::size_t root() const noexcept { return order.empty() ? no_parent : order.front(); }
  /// True when j is denser than i in the tree's total order.
  [[nodiscard]] bool denser(std::size_t j, std::size_t i) const noexcept { return rank[j] < rank[i]; }
};

namespace detail {

/// ρ_j > ρ_i, or equal densities and j < i.
inline bool denser_than(const std::vector<double>& density, std::size_t j, std::size_t i) noexcept {
  return density[j] > density[i] || (density[j] == density[i] && j < i);
}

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
  std::sort(tree.order.begin(), tree.order.end(),
            [&](std::size_t a, std::size_t b) { return denser_than(tree.density, a, b); });
  tree.rank.resize(n);
  for (std::size_t r = 0; r < n; ++r) tree.rank[tree.order[r]] = r;
}

/// The generic path: any point type, any metric. Each pass parallel over blocks of rows; each row's sum
/// runs over j in index order, so results do not depend on the thread count.
template <class View, class Metric, class Density>
void build_density_tree_generic(DensityTree& tree, const View& view, const Metric& metric, const Density& policy,
                                int threads) {
  const std::size_t n = view.size();
  constexpr std::size_t block = 64;
  const std::size_t blocks = block_count(n, block);
  tree.density.assign(n, 0.0);
  parallel_for(
      blocks,
      [&](std::size_t b) {
        const std::size_t end = std::min(n, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i) {
          double sum = 0.0;
          for (std::size_t j = 0; j < n; ++j) {
            if (j != i) sum += static_cast<double>(policy.contribution(static_cast<double>(metric(view.point(i), view.point(j)))));
          }
          tree.density[i] = static_cast<double>(policy.finish(sum));
        }
      },
      threads);
  sort_by_density(tree);
  tree.parent.assign(n, DensityTree::no_parent);
  tree.edge_length.assign(n, 0.0);
  parallel_for(
      blocks,
      [&](std::size_t b) {
        const std::size_t end = std::min(n, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i) {
          const std::size_t r = tree.rank[i];
          if (r == 0) continue;
          double best = std::numeric_limits<double>::infinity();
          std::size_t best_j = DensityTree::no_parent;
          for (std::size_t q = 0; q < r; ++q) {
            const std::size_t j = tree.order[q];
            const double dist = static_cast<double>(metric(view.point(i), view.point(j)));
            if (dist < best || (dist == best && j < best_j)) {
              best = dist;
              best_j = j;
            }
          }
          tree.parent[i] = best_j;
          tree.edge_length[i] = best;
        }
      },
      threads);
  finish_density_tree(tree);
}

}  // namespace detail

template <PointSet S, class Metric, DensityPolicy Density>
  requires MetricFor<Metric, point_set_point_t<S>>
DensityTree::DensityTree(const S& points, Metric metric, Density policy, DensityTreeOptions options) {
  const auto& view = cairn::points(points);
  detail::validate_points("cairn::DensityTree", "points", view);
  detail::build_density_tree_generic(*this, view, metric, policy, options.threads.count);
}

}  // namespace cairn
