// The pruning engine behind cairn::prune (the rules of Mundhenk et al. 2004, §2.2, eq. 1.3): a density tree laid
// out once in depth-first preorder, then any number of pruning runs, each O(n) per pass in sequential sweeps.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/cluster/density_tree.hpp"
#include "cairn/cluster/detail/stability_cut.hpp"
#include "cairn/core/error.hpp"

namespace cairn::detail {

/// One pass's rule: cut i → parent(i) iff l > hard_length or (l − μ_l > soft_length·σ_l and
/// s(i) ≥ max(min_members, μ_D + soft_size·σ_D)).
struct PassRule {
  double soft_length;  // C
  double soft_size;    // K
  double hard_length;  // L
};

/// A final cluster with the statistics of the last pass's component that contains it.
struct PrunedCluster {
  std::size_t root = 0;
  std::size_t size = 0;
  double length_mean = 0, length_sd = 0, soft_length = 0, hard_length = 0, size_threshold = 0;
};

/// Prepares a tree once (prepare), then prunes it with any rules (run).
///
/// Layout: the nodes in depth-first preorder from the root (children in density order). A parent comes before
/// its children, so one forward sweep visits parents first and one backward sweep children first; a node's
/// parent is on the current root path, so the scattered accesses stay in cache. Each component of a pass is a
/// few contiguous runs of the layout, so its statistics are sums over contiguous arrays. Per pass: components
/// and runs (forward), subtree sizes inside the components (backward), sums for the means and squared
/// deviations (run by run), cuts with running sizes (backward). Labels: roots ranked by density through a rank-indexed
/// table. All O(n). Results do not depend on the layout (a node's decision depends only on its own subtree) except
/// through the summation order of the statistics, which is fixed by the tree.
class TreePruner {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  /// Lays out `tree`. With `check`, validates it first: sizes, order a permutation, order[0] the only root,
  /// every parent earlier in order, edge lengths finite and ≥ 0; messages name `function`. Throws
  /// cairn::invalid_input for an invalid tree or one with 2³² nodes or more. O(n) time and memory.
  void prepare(const DensityTree& tree, bool check, std::string_view function) {
    const std::size_t n = tree.parent.size();
    if (check) {
      if (n == 0) throw_invalid(function, "tree", "is empty (no nodes)");
      require_same_size(function, "tree.edge_length", tree.edge_length.size(), "tree.parent", n);
      require_same_size(function, "tree.order", tree.order.size(), "tree.parent", n);
    }
    if (n >= none) throw_invalid(function, "tree.size()", n, "must be below 2^32 - 1");
    n_ = n;
    // rank of every node, from the order (tree.rank is not trusted: hand-built trees may omit it).
    rank_.assign(n, none);
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t i = tree.order[r];
      if (check) {
        if (i >= n) throw_invalid(function, "tree.order[" + std::to_string(r) + "]", i, "is not a node index");
        if (rank_[i] != none)
          throw_invalid(function, "tree.order[" + std::to_string(r) + "]", i, "appears twice in tree.order");
      }
      rank_[i] = static_cast<std::uint32_t>(r);
    }
    if (n == 0) return;
    const std::size_t root = tree.order[0];
    if (check) {
      if (tree.parent[root] != DensityTree::no_parent) {
        throw_invalid(function, "tree.parent[" + std::to_string(root) + "]", tree.parent[root],
                      "the densest node (tree.order[0]) must have no parent");
      }
      for (std::size_t r = 1; r < n; ++r) {
        const std::size_t i = tree.order[r];
        const std::size_t p = tree.parent[i];
        if (p == DensityTree::no_parent) {
          throw_invalid(function, "tree.parent[" + std::to_string(i) + "]",
                        "no_parent: only tree.order[0] may be a root");
        }
        if (p >= n) throw_invalid(function, "tree.parent[" + std::to_string(i) + "]", p, "is not a node index");
        if (rank_[p] >= r) {
          throw_invalid(function, "tree.parent[" + std::to_string(i) + "]", p,
                        "must come before the node in tree.order (be denser)");
        }
        const double l = tree.edge_length[i];
        if (!std::isfinite(l) || l < 0.0) {
          throw_invalid(function, "tree.edge_length[" + std::to_string(i) + "]", l, "must be finite and >= 0");
        }
      }
    }
    // The depth-first preorder with children visited in density order, without children lists: subtree sizes
    // children first (reverse density order), then positions parents first — a node's children, in density
    // order, take consecutive stretches right after it, each as long as the child's subtree.
    std::vector<std::uint32_t> scratch(3 * n);  // one allocation for the three
    std::uint32_t* subtree = scratch.data();
    std::uint32_t* position = subtree + n;
    std::uint32_t* next = position + n;
    std::fill_n(subtree, n, 1u);
    for (std::size_t r = n; r-- > 1;) {
      const std::size_t i = tree.order[r];
      subtree[tree.parent[i]] += subtree[i];
    }
    position[root] = 0;
    next[root] = 1;
    for (std::size_t r = 1; r < n; ++r) {
      const std::size_t i = tree.order[r];
      const std::size_t p = tree.parent[i];
      position[i] = next[p];
      next[p] += subtree[i];
      next[i] = position[i] + 1;
    }
    runs_.reserve(n + 1);  // run() appends to these: no reallocations while it does
    scratch_.reserve(n);
    node_.resize(n);
    parent_.resize(n);
    length_.resize(n);
    node_rank_.resize(n);
    subtree_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t q = position[i];
      node_[q] = static_cast<std::uint32_t>(i);
      subtree_[q] = subtree[i];
      node_rank_[q] = rank_[i];
      parent_[q] = i == root ? 0 : position[tree.parent[i]];
      length_[q] = i == root ? 0.0 : tree.edge_length[i];
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return n_; }

  /// Prunes the prepared tree: pass 1 with `first`, passes 2.. with `later`. A pass ≥ 2 that cuts nothing ends
  /// the loop (the next would repeat it). Parameters are assumed valid. O(n) per pass.
  void run(const PassRule& first, const PassRule& later, double min_members, int passes) {
    const std::size_t n = n_;
    cut_.assign(n, 0);
    component_.resize(n);
    work_.resize(n);
    clusters_.clear();
    passes_run_ = 0;
    if (n == 0) return;
    const std::uint32_t* parent = parent_.data();
    const double* length = length_.data();
    std::int32_t* cut = cut_.data();
    std::uint32_t* component = component_.data();
    std::uint32_t* size = work_.data();  // subtree sizes inside the components, then running sizes
    int pass = 1;
    for (; pass <= passes; ++pass) {
      const PassRule& rule = pass == 1 ? first : later;
      const double C = rule.soft_length, K = rule.soft_size, L = rule.hard_length;
      std::uint32_t m = 1;
      if (pass == 1) {  // no cuts yet: one component, whose subtree sizes prepare() has computed
        std::fill(component, component + n, 0u);
        runs_.assign({0u, static_cast<std::uint32_t>(n)});
        std::copy(subtree_.begin(), subtree_.end(), size);
      } else {
        m = label_components(cut, component);
        // Subtree sizes inside the components, children first.
        std::fill(size, size + n, 1u);
        for (std::size_t q = n; q-- > 1;) {
          if (cut[q] == 0) size[parent[q]] += size[q];
        }
      }
      compute_statistics(m, C, K, min_members);
      const Statistics* stats = stats_.data();
      // The cuts, children first, with running sizes s(i) = 1 + Σ s(children not cut).
      std::fill(size, size + n, 1u);
      bool any_cut = false;
      for (std::size_t q = n; q-- > 1;) {
        if (cut[q] != 0) continue;  // the root of a component of an earlier pass
        const Statistics& s = stats[component[q]];
        const double l = length[q];
        if (l > L || (l - s.length_mean > s.length_limit && static_cast<double>(size[q]) >= s.size_threshold)) {
          cut[q] = pass;
          any_cut = true;
        } else {
          size[parent[q]] += size[q];
        }
      }
      passes_run_ = pass;
      last_rule_ = rule;
      if (!any_cut && pass >= 2) break;
    }
    finish(false, 0.0);
  }

  /// Prunes the prepared tree with the stability selection (stability_cut.hpp) and clusters of at least
  /// `min_size` nodes. The clusters' statistics are those of their own components (as after a last pass), with
  /// soft_length = +∞ (no soft rule) and hard_length = the length of the edge that separated the cluster (+∞ for
  /// the cluster of the tree's root). O(n log n).
  void run_stability(double min_size) {
    const std::size_t n = n_;
    component_.resize(n);
    work_.resize(n);
    clusters_.clear();
    passes_run_ = 0;
    if (n == 0) {
      cut_.clear();
      return;
    }
    stability_cut(n, parent_.data(), length_.data(), node_rank_.data(), min_size, cut_);
    const std::uint32_t m = label_components(cut_.data(), component_.data());
    std::uint32_t* size = work_.data();
    std::fill(size, size + n, 1u);
    for (std::size_t q = n; q-- > 1;) {
      if (cut_[q] == 0) size[parent_[q]] += size[q];
    }
    compute_statistics(m, std::numeric_limits<double>::infinity(), 0.0, min_size);
    passes_run_ = 1;
    last_rule_ = {std::numeric_limits<double>::infinity(), 0.0, std::numeric_limits<double>::infinity()};
    finish(true, min_size);
  }

  /// After run(): passes run, clusters by label (densest root first), and per-node labels and cut passes.
  [[nodiscard]] int passes_run() const noexcept { return passes_run_; }
  [[nodiscard]] const std::vector<PrunedCluster>& clusters() const noexcept { return clusters_; }
  /// Writes the label and the cut pass of every node (arrays indexed by node). O(n).
  void write(std::size_t* labels, int* cut_pass) const {
    const std::uint32_t* label = work_.data();
    for (std::size_t q = 0; q < n_; ++q) {
      const std::uint32_t v = node_[q];
      labels[v] = label[q];
      cut_pass[v] = cut_[q];
    }
  }

 private:
  // stats_ for the m components of component_ (sizes inside the components in work_), with the rule's C and K.
  void compute_statistics(std::uint32_t m, double C, double K, double min_members) {
    const double* length = length_.data();
    const std::int32_t* cut = cut_.data();
    const std::uint32_t* component = component_.data();
    const std::uint32_t* size = work_.data();
    stats_.assign(m, Statistics{});
    Statistics* stats = stats_.data();
    // Means, then squared deviations (two sweeps: no cancellation), run by run: a run is a stretch of the
    // layout inside one component, and only its first node can be the component's root.
    const std::size_t runs = runs_.size() - 1;
    for (std::size_t j = 0; j < runs; ++j) {
      const std::size_t a = runs_[j], b = runs_[j + 1];
      const std::size_t skip = (a == 0 || cut[a] != 0) ? 1 : 0;  // the root has no edge in its component
      Statistics& st = stats[component[a]];
      st.nodes += static_cast<double>(b - a);
      st.edges += static_cast<double>(b - a - skip);
      st.size_sum += static_cast<double>(sum_sizes(size + a, b - a));
      st.length_sum += sum_lengths(length + a + skip, b - a - skip);
    }
    for (std::uint32_t c = 0; c < m; ++c) {
      Statistics& st = stats[c];
      st.size_mean = st.size_sum / st.nodes;
      st.length_mean = st.edges > 0.0 ? st.length_sum / st.edges : 0.0;
    }
    for (std::size_t j = 0; j < runs; ++j) {
      const std::size_t a = runs_[j], b = runs_[j + 1];
      const std::size_t skip = (a == 0 || cut[a] != 0) ? 1 : 0;
      Statistics& st = stats[component[a]];
      st.size_square += size_square_deviations(size + a, b - a, st.size_mean);
      st.length_square += length_square_deviations(length + a + skip, b - a - skip, st.length_mean);
    }
    for (std::uint32_t c = 0; c < m; ++c) {
      Statistics& s = stats[c];
      s.size_sd = std::sqrt(s.size_square / s.nodes);
      s.length_sd = s.edges > 0.0 ? std::sqrt(s.length_square / s.edges) : 0.0;
      s.length_limit = C * s.length_sd;
      s.size_threshold = std::max(min_members, s.size_mean + K * s.size_sd);
    }
  }

  // Labels and clusters from cut_ and the statistics of the last components (stats_ by component_). With
  // `stability`, a cluster's hard length is the length of its root's cut edge (+∞ for the tree's root) and its
  // size threshold `min_size`.
  void finish(bool stability, double min_size) {
    const std::size_t n = n_;
    const std::uint32_t* parent = parent_.data();
    const std::int32_t* cut = cut_.data();
    const std::uint32_t* component = component_.data();
    // Final clusters: component ids in preorder of their roots, renumbered by the roots' density ranks.
    std::uint32_t* final_component = work_.data();
    std::uint32_t k = 0;
    std::vector<std::uint32_t>& root_position = scratch_;
    root_position.clear();
    for (std::size_t q = 0; q < n; ++q) {
      if (q == 0 || cut[q] != 0) {
        final_component[q] = k++;
        root_position.push_back(static_cast<std::uint32_t>(q));
      } else {
        final_component[q] = final_component[parent[q]];
      }
    }
    // label of a final component: the rank of its root among the roots (table indexed by density rank).
    rank_table_.assign(n, none);
    for (std::uint32_t c = 0; c < k; ++c) rank_table_[node_rank_[root_position[c]]] = c;
    label_of_.resize(k);
    clusters_.resize(k);
    std::uint32_t label = 0;
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint32_t c = rank_table_[r];
      if (c == none) continue;
      label_of_[c] = label;
      const std::uint32_t q = root_position[c];
      const Statistics& s = stats_[component[q]];  // the last pass's component containing this cluster
      PrunedCluster& out = clusters_[label];
      out.root = node_[q];
      out.size = 0;
      out.length_mean = s.length_mean;
      out.length_sd = s.length_sd;
      out.soft_length = last_rule_.soft_length;
      out.hard_length =
          stability ? (q == 0 ? std::numeric_limits<double>::infinity() : length_[q]) : last_rule_.hard_length;
      out.size_threshold = stability ? min_size : s.size_threshold;
      ++label;
    }
    for (std::size_t q = 0; q < n; ++q) {
      final_component[q] = label_of_[final_component[q]];
      ++clusters_[final_component[q]].size;
    }
  }

  struct Statistics {
    double nodes = 0, edges = 0, size_sum = 0, length_sum = 0, size_square = 0, length_square = 0;
    double size_mean = 0, length_mean = 0, size_sd = 0, length_sd = 0, length_limit = 0, size_threshold = 0;
  };
  // Sums with four independent accumulators (the order is fixed, so results are reproducible).
  static std::uint64_t sum_sizes(const std::uint32_t* x, std::size_t count) noexcept {
    std::uint64_t s = 0;
    for (std::size_t i = 0; i < count; ++i) s += x[i];
    return s;
  }
  static double sum_lengths(const double* x, std::size_t count) noexcept {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
      s0 += x[i];
      s1 += x[i + 1];
      s2 += x[i + 2];
      s3 += x[i + 3];
    }
    for (; i < count; ++i) s0 += x[i];
    return (s0 + s1) + (s2 + s3);
  }
  static double size_square_deviations(const std::uint32_t* x, std::size_t count, double mean) noexcept {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
      const double d0 = static_cast<double>(x[i]) - mean, d1 = static_cast<double>(x[i + 1]) - mean;
      const double d2 = static_cast<double>(x[i + 2]) - mean, d3 = static_cast<double>(x[i + 3]) - mean;
      s0 += d0 * d0;
      s1 += d1 * d1;
      s2 += d2 * d2;
      s3 += d3 * d3;
    }
    for (; i < count; ++i) {
      const double d = static_cast<double>(x[i]) - mean;
      s0 += d * d;
    }
    return (s0 + s1) + (s2 + s3);
  }
  static double length_square_deviations(const double* x, std::size_t count, double mean) noexcept {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
      const double d0 = x[i] - mean, d1 = x[i + 1] - mean, d2 = x[i + 2] - mean, d3 = x[i + 3] - mean;
      s0 += d0 * d0;
      s1 += d1 * d1;
      s2 += d2 * d2;
      s3 += d3 * d3;
    }
    for (; i < count; ++i) {
      const double d = x[i] - mean;
      s0 += d * d;
    }
    return (s0 + s1) + (s2 + s3);
  }

  // component[q] for the current cuts, numbered in preorder of the roots, and the runs (stretches of the layout
  // in one component: runs_[j] .. runs_[j + 1]); returns the number of components.
  std::uint32_t label_components(const std::int32_t* cut, std::uint32_t* component) {
    std::uint32_t m = 0;
    runs_.clear();
    std::uint32_t previous = none;
    for (std::size_t q = 0; q < n_; ++q) {
      const std::uint32_t c = (q == 0 || cut[q] != 0) ? m++ : component[parent_[q]];
      component[q] = c;
      if (c != previous) runs_.push_back(static_cast<std::uint32_t>(q));
      previous = c;
    }
    runs_.push_back(static_cast<std::uint32_t>(n_));
    return m;
  }

  std::size_t n_ = 0;
  std::vector<std::uint32_t> rank_;       // by node
  std::vector<std::uint32_t> node_;       // by position: node index
  std::vector<std::uint32_t> node_rank_;  // by position: density rank
  std::vector<std::uint32_t> parent_;     // by position: parent's position
  std::vector<double> length_;            // by position: edge length to the parent
  std::vector<std::uint32_t> subtree_;    // by position: subtree size in the whole tree
  std::vector<std::int32_t> cut_;
  std::vector<std::uint32_t> component_;
  std::vector<std::uint32_t> work_;
  std::vector<std::uint32_t> scratch_;
  std::vector<std::uint32_t> runs_;
  std::vector<std::uint32_t> rank_table_;
  std::vector<std::uint32_t> label_of_;
  std::vector<Statistics> stats_;
  std::vector<PrunedCluster> clusters_;
  PassRule last_rule_{};
  int passes_run_ = 0;
};

}  // namespace cairn::detail
