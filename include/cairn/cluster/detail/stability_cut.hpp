// The stability cut of a density tree (an option of cairn::prune, DensityMstSelection::stability): the excess-of-mass
// cluster selection of Campello, Moulavi & Sander 2013 (HDBSCAN, §3) applied to the hierarchy that cutting the tree's
// edges from the longest down produces, on a logarithmic length scale. Internal to cairn::detail::TreePruner.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace cairn::detail {

/// Marks the edges the stability selection cuts. The tree is given in any order in which parents come first:
/// node 0 is the root, parent[q] < q for q ≥ 1, length[q] the edge q → parent[q], rank[q] a tie-breaking key
/// (distinct; the density rank). cut[q] = 1 for the cut edges, 0 otherwise (cut[0] = 0).
///
/// 1. Single linkage over the tree's edges: edges in increasing (length, rank) order join their two ends' groups,
///    which gives a binary hierarchy (the dendrogram of the edges).
/// 2. Condensed from the top (Campello et al. 2013, §3.2): at an edge of length l, a group splits into two clusters
///    when both sides hold at least `min_size` nodes; a smaller side falls out of the group (its nodes leave it at
///    level λ = −log l); when both sides are smaller the group ends. The top group (the whole tree) is born at the
///    longest edge's level.
/// 3. Stability of a cluster C: Σ over its nodes of (λ at which the node leaves C − λ at which C was born). On a log
///    scale λ differences are length ratios, so the selection does not depend on the unit of the data. Lengths of 0
///    (duplicate points) count as half the smallest positive length.
/// 4. Excess of mass (§3.3): children first, C is selected when its stability is at least the summed value of its
///    children (a tie keeps the larger cluster), else C's value is that sum. The top group can be selected: then
///    nothing is cut (one cluster).
/// 5. Cuts: the edge at which each selected cluster, and each cluster above a selected one, split from its sibling.
///    Every node then belongs to the component of exactly one selected cluster; nodes that fell out stay with the
///    component they hang from in the tree.
/// O(n log n) time (the sort), O(n) memory.
inline void stability_cut(std::size_t n, const std::uint32_t* parent, const double* length, const std::uint32_t* rank,
                          double min_size, std::vector<std::int32_t>& cut) {
  cut.assign(n, 0);
  if (n < 2) return;
  std::vector<std::uint32_t> edges(n - 1);
  std::iota(edges.begin(), edges.end(), std::uint32_t{1});
  std::sort(edges.begin(), edges.end(), [&](std::uint32_t a, std::uint32_t b) {
    return length[a] < length[b] || (length[a] == length[b] && rank[a] < rank[b]);
  });
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t q = 1; q < n; ++q) {
    if (length[q] > 0.0) smallest = std::min(smallest, length[q]);
  }
  if (!std::isfinite(smallest)) return;  // every edge has length 0: one point, one cluster
  const double floor_length = 0.5 * smallest;
  const auto level = [floor_length](double l) { return -std::log(std::max(l, floor_length)); };

  // 1. The dendrogram: leaves 0..n−1, merge m = n + k for the k-th edge; left = the edge's child side.
  const std::size_t total = 2 * n - 1;
  std::vector<std::uint32_t> left(total), right(total), size(total, 1), edge(total), group(n), top(n);
  std::iota(group.begin(), group.end(), std::uint32_t{0});
  std::iota(top.begin(), top.end(), std::uint32_t{0});
  const auto find = [&group](std::uint32_t x) {
    while (group[x] != x) {
      group[x] = group[group[x]];
      x = group[x];
    }
    return x;
  };
  for (std::size_t k = 0; k < n - 1; ++k) {
    const std::uint32_t q = edges[k];
    const std::uint32_t a = find(q), b = find(parent[q]);
    const auto m = static_cast<std::uint32_t>(n + k);
    left[m] = top[a];
    right[m] = top[b];
    size[m] = size[top[a]] + size[top[b]];
    edge[m] = q;
    group[a] = b;
    top[b] = m;
  }

  // 2–3. Condensed clusters with their stabilities; cluster 0 is the top group, children get larger ids.
  struct Cluster {
    double birth = 0.0;
    double stability = 0.0;
    double value = 0.0;
    std::uint32_t split_edge = 0;  // the tree edge at which it split from its sibling (not for cluster 0)
    std::uint32_t first_child = 0, children = 0;
    bool selected = false;
  };
  std::vector<Cluster> clusters(1);
  const auto root_merge = static_cast<std::uint32_t>(total - 1);
  clusters[0].birth = level(length[edge[root_merge]]);
  struct Item {
    std::uint32_t node, cluster;
  };
  std::vector<Item> stack{{root_merge, 0}};
  const double top_level = level(0.0);
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    Cluster& c = clusters[item.cluster];
    if (item.node < n) {  // a single node kept as a cluster-sized side (min_size <= 1)
      c.stability += top_level - c.birth;
      continue;
    }
    const double lambda = level(length[edge[item.node]]);
    const std::uint32_t a = left[item.node], b = right[item.node];
    const bool big_a = static_cast<double>(size[a]) >= min_size, big_b = static_cast<double>(size[b]) >= min_size;
    if (big_a && big_b) {
      c.stability += (lambda - c.birth) * static_cast<double>(size[item.node]);
      const auto first = static_cast<std::uint32_t>(clusters.size());
      c.first_child = first;
      c.children = 2;
      const std::uint32_t split = edge[item.node];
      for (const std::uint32_t side : {a, b}) {
        Cluster child;
        child.birth = lambda;
        child.split_edge = split;
        stack.push_back({side, static_cast<std::uint32_t>(clusters.size())});
        clusters.push_back(child);  // may reallocate: `c` is not used after this loop
      }
    } else {
      for (const std::uint32_t side : {a, b}) {
        if (static_cast<double>(size[side]) >= min_size) {
          stack.push_back({side, item.cluster});
        } else {
          c.stability += (lambda - c.birth) * static_cast<double>(size[side]);
        }
      }
    }
  }

  // 4. Excess of mass, children (larger ids) first.
  for (std::size_t k = clusters.size(); k-- > 0;) {
    Cluster& c = clusters[k];
    double below = 0.0;
    for (std::uint32_t j = 0; j < c.children; ++j) below += clusters[c.first_child + j].value;
    if (c.children == 0 || c.stability >= below) {
      c.selected = true;
      c.value = c.stability;
    } else {
      c.value = below;
    }
  }

  // 5. Cuts, from the top down to the selected clusters.
  std::vector<std::uint32_t> queue{0};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Cluster& c = clusters[queue[i]];
    if (queue[i] != 0) cut[c.split_edge] = 1;
    if (c.selected) continue;
    for (std::uint32_t j = 0; j < c.children; ++j) queue.push_back(c.first_child + j);
  }
}

}  // namespace cairn::detail
