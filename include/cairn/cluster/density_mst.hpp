// Pruning the density tree into clusters, after Mundhenk et al. 2004 (§2.2, eq. 1.3): soft rules (edge length
// against the component's mean and standard deviation; cluster size against the spread of subtree sizes) and hard
// rules (maximum edge length, minimum members), in passes with per-component statistics — or, as an option, the
// tree's edges cut where the excess-of-mass stability of Campello et al. 2013 (HDBSCAN) selects clusters. The
// parameters, their validation, the results (DensityMstClustering), cairn::prune and cairn::summarize. The clusterer
// object that builds the tree, prunes it and places new points is in density_mst_clusterer.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/cluster/density.hpp"
#include "cairn/cluster/density_tree.hpp"
#include "cairn/cluster/detail/prune.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/point.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// The two density policies a parameter set can name (user kernels are given as policy objects to DensityTree or
/// DensityMstClusterer).
enum class DensityKind {
  inverse_sum,  // ρ_i = 1 / Σ_j δ(x_i, x_j), the paper's eq. 1.1
  sum_inverse,  // ρ_i = Σ_j 1 / δ(x_i, x_j), the authors' released code
};

/// "inverse_sum" or "sum_inverse".
[[nodiscard]] inline const char* to_string(DensityKind kind) noexcept {
  return kind == DensityKind::sum_inverse ? SumInverse::name : InverseSum::name;
}

/// Parses "inverse_sum" / "sum_inverse"; throws cairn::invalid_input naming `function` otherwise.
[[nodiscard]] inline DensityKind parse_density_kind(std::string_view name,
                                                    std::string_view function = "cairn::parse_density_kind") {
  if (name == InverseSum::name) return DensityKind::inverse_sum;
  if (name == SumInverse::name) return DensityKind::sum_inverse;
  detail::throw_invalid(function, "density", std::string(name), "must be inverse_sum or sum_inverse");
}

/// How prune() chooses the edges it cuts.
enum class DensityMstSelection {
  rules,      // the paper's rules (Mundhenk et al. 2004, §2.2, eq. 1.3) in passes: C1, K1, L1, C2, K2, L2, min_members
  stability,  // the excess-of-mass selection of Campello et al. 2013 over the tree's edge lengths (log scale),
              // clusters of at least min_members points; C, K, L and passes are not used
};

/// "rules" or "stability".
[[nodiscard]] inline const char* to_string(DensityMstSelection selection) noexcept {
  return selection == DensityMstSelection::stability ? "stability" : "rules";
}

/// Parses "rules" / "stability"; throws cairn::invalid_input naming `function` otherwise.
[[nodiscard]] inline DensityMstSelection parse_density_mst_selection(
    std::string_view name, std::string_view function = "cairn::parse_density_mst_selection") {
  if (name == "rules") return DensityMstSelection::rules;
  if (name == "stability") return DensityMstSelection::stability;
  detail::throw_invalid(function, "selection", std::string(name), "must be rules or stability");
}

/// The seven trainable parameters of the paper (§2.2–2.3), the number of passes and the density policy, and the
/// selection that uses them.
/// Pass 1 uses (C1, K1, L1), pass 2 and any later pass (C2, K2, L2); min_members applies to every pass.
/// An edge i → parent(i) of component c is cut iff
///   l_i > L   or   ( l_i − μ_l > C·σ_l   and   s(i) ≥ max(min_members, μ_D + K·σ_D) ),
/// where μ_l, σ_l are the mean and population s.d. of c's edge lengths, μ_D, σ_D those of the subtree sizes
/// inside c, and s(i) the size of the cluster the cut would make (see prune()).
/// The rules' values are the paper's family with values from a grid search on synthetic scenes of 300 features in
/// 14 dimensions with 1–8 objects (scripts/make_scene_data.py; docs/density_mst.md): paper() selects them.
/// The defaults are paper()'s. stability_selection() — selection = stability, min_members = 15, density =
/// sum_inverse — was chosen on a generated family of Gaussian mixtures (bench/peers/hdbscan_family.py) and measured
/// against HDBSCAN (docs/density_mst.md, "Defaults"); with it the rule members (C, K, L, passes) are not used. It is
/// not the default yet: parameters written member by member ({.C1 = 3}) must keep meaning the rules.
/// Valid: C, K finite (any sign); L ≥ 0 or +∞ (+∞ disables the hard cut); min_members finite and ≥ 0;
/// passes ≥ 1; selection and density one of their enumerators.
struct DensityMstParameters {
  static constexpr double no_limit = std::numeric_limits<double>::infinity();

  double C1 = 1.5;            // pass 1 soft length: cut when l − μ_l > C1·σ_l (eq. 1.3)
  double K1 = 1.0;            // pass 1 soft size: the new cluster needs s ≥ μ_D + K1·σ_D members
  double L1 = no_limit;       // pass 1 hard length: an edge longer than L1 is always cut
  double C2 = 4.0;            // pass 2+ soft length, with each pass-1 cluster's own statistics
  double K2 = 0.5;            // pass 2+ soft size
  double L2 = no_limit;       // pass 2+ hard length
  double min_members = 10.0;  // rules: a soft cut needs s ≥ min_members ("clusters must have a minimum number");
                              // stability: the smallest cluster (HDBSCAN's min_cluster_size)
  int passes = 2;             // the paper: "a second pass seemed very helpful but a third pass was extraneous"
  DensityKind density = DensityKind::inverse_sum;  // the tree's density: make_density_tree, training; checked
                                                   // against the policy of a DensityMstClusterer
  DensityMstSelection selection = DensityMstSelection::rules;  // how prune() cuts (see DensityMstSelection)

  /// The rules of Mundhenk et al. 2004 with the values this library ships as its defaults (C1 = 1.5, K1 = 1, C2 = 4,
  /// K2 = 0.5, min_members = 10, 2 passes, L1 = L2 = +∞, the paper's density eq. 1.1), by name: results and tests
  /// pinned to that behaviour use paper(), whatever the defaults become. O(1).
  static constexpr DensityMstParameters paper() {
    DensityMstParameters p;
    p.C1 = 1.5;
    p.K1 = 1.0;
    p.L1 = no_limit;
    p.C2 = 4.0;
    p.K2 = 0.5;
    p.L2 = no_limit;
    p.min_members = 10.0;
    p.passes = 2;
    p.density = DensityKind::inverse_sum;
    p.selection = DensityMstSelection::rules;
    return p;
  }

  /// The excess-of-mass stability selection (Campello, Moulavi & Sander 2013) over the sum-inverse density tree,
  /// clusters of at least 15 points: scale-free, and closer to HDBSCAN on the comparison of docs/density_mst.md
  /// ("Defaults"). O(1).
  static constexpr DensityMstParameters stability_selection() {
    DensityMstParameters p;
    p.min_members = 15.0;
    p.density = DensityKind::sum_inverse;
    p.selection = DensityMstSelection::stability;
    return p;
  }
};

/// Checks a parameter set against the ranges above and throws cairn::invalid_input naming `function`, the member
/// and its value ("cairn::validate: parameters.C1 = nan: must be finite") for the first invalid member. prune,
/// DensityMstClusterer and training call it on their input; call it on parameters read from a file or a command
/// line to report them in the same words. O(1); thread-safe.
inline void validate(const DensityMstParameters& parameters, std::string_view function = "cairn::validate") {
  const auto finite = [&](const char* name, double v) {
    if (!std::isfinite(v)) throw_invalid_input(function, std::string("parameters.") + name, v, "must be finite");
  };
  const auto length = [&](const char* name, double v) {
    if (std::isnan(v) || v < 0.0) {
      throw_invalid_input(function, std::string("parameters.") + name, v, "must be >= 0 (+inf disables the hard cut)");
    }
  };
  const DensityMstParameters& p = parameters;
  finite("C1", p.C1);
  finite("K1", p.K1);
  length("L1", p.L1);
  finite("C2", p.C2);
  finite("K2", p.K2);
  length("L2", p.L2);
  if (!std::isfinite(p.min_members) || p.min_members < 0.0) {
    throw_invalid_input(function, "parameters.min_members", p.min_members, "must be finite and >= 0");
  }
  if (p.passes < 1) throw_invalid_input(function, "parameters.passes", p.passes, "must be >= 1");
  if (p.density != DensityKind::inverse_sum && p.density != DensityKind::sum_inverse) {
    throw_invalid_input(function, "parameters.density", static_cast<int>(p.density), "is not a DensityKind");
  }
  if (p.selection != DensityMstSelection::rules && p.selection != DensityMstSelection::stability) {
    throw_invalid_input(function, "parameters.selection", static_cast<int>(p.selection),
                        "is not a DensityMstSelection");
  }
}

/// Calls `f` with the policy object `kind` names — f(InverseSum{}) or f(SumInverse{}) — and returns its result
/// (both calls must return the same type). The bridge from a run-time DensityKind (parameters read from a file,
/// training results) to the compile-time policy of DensityTree and DensityMstClusterer:
///   cairn::visit_density(p.density, [&](auto density) {
///     cairn::DensityMstClusterer clusterer(p, cairn::Euclidean{}, density);
///     ...
///   });
/// Throws cairn::invalid_input for a value that is not a DensityKind; rethrows what `f` throws.
template <class F>
decltype(auto) visit_density(DensityKind kind, F&& f) {
  static_assert(std::is_same_v<std::invoke_result_t<F&, InverseSum>, std::invoke_result_t<F&, SumInverse>>,
                "cairn::visit_density: f must return the same type for InverseSum and SumInverse");
  switch (kind) {
    case DensityKind::inverse_sum:
      return f(InverseSum{});
    case DensityKind::sum_inverse:
      return f(SumInverse{});
  }
  throw_invalid_input("cairn::visit_density", "kind", static_cast<int>(kind), "is not a DensityKind");
}

/// One cluster: its size, its root (the densest member) and, when the points have coordinates, its centroid.
/// The remaining fields are the statistics of the last pass that applied to the cluster (the component of that
/// pass which contains it); predict() uses them to decide whether a new point would start a new cluster.
struct ClusterSummary {
  std::size_t size = 0;
  std::size_t root = 0;
  std::vector<double> centroid;  // empty when the points have no coordinates (or before summarize())
  int last_pass = 0;             // the pass whose statistics follow (1-based)
  double length_mean = 0.0;      // μ_l of that pass's component
  double length_sd = 0.0;        // σ_l (population)
  double soft_length = 0.0;      // C of that pass
  double hard_length = DensityMstParameters::no_limit;  // L of that pass
  double size_threshold = 0.0;                          // max(min_members, μ_D + K·σ_D) of that pass's component
};

/// The result of pruning a density tree.
struct DensityMstClustering {
  std::vector<std::size_t> labels;  // per node, 0..k−1; label order = densest root first
  std::size_t cluster_count = 0;    // k
  std::vector<std::size_t> roots;   // roots[label]
  std::vector<int> cut_pass;        // per node: the pass (1-based) that cut its edge to its parent; 0 if none
  std::vector<ClusterSummary>
      clusters;        // clusters[label]: sizes, roots, last-pass statistics; centroids by summarize()
  int passes_run = 0;  // passes actually run (a pass ≥ 2 that cuts nothing ends the loop early)
};

namespace detail {

/// validate(p, function), in the argument order of the other detail checks.
inline void validate_density_mst_parameters(std::string_view function, const DensityMstParameters& p) {
  validate(p, function);
}

/// Prunes one tree many times (training and DensityMstClusterer::re_prune do): prepare() lays the tree out once
/// (detail::TreePruner), run() prunes it with any parameters in O(n) per pass, reusing every buffer.
/// Not thread-safe; one pruner per thread.
class DensityMstPruner {
 public:
  /// Lays out `tree`; with `check`, validates it (messages name `function`). O(n).
  void prepare(const DensityTree& tree, bool check = true, std::string_view function = "cairn::prune") {
    engine_.prepare(tree, check, function);
  }
  /// prepare(tree, false) then run(p, out). Prefer prepare() once and run(p, out) per evaluation.
  void run(const DensityTree& tree, const DensityMstParameters& p, DensityMstClustering& out) {
    prepare(tree, false);
    run(p, out);
  }
  /// Prunes the prepared tree with `p` (assumed valid: see cairn::validate). O(n) per pass with the rules,
  /// O(n log n) with the stability selection. Centroids are left empty.
  void run(const DensityMstParameters& p, DensityMstClustering& out) {
    if (p.selection == DensityMstSelection::stability) {
      engine_.run_stability(p.min_members);
    } else {
      engine_.run({p.C1, p.K1, p.L1}, {p.C2, p.K2, p.L2}, p.min_members, p.passes);
    }
    const std::size_t n = engine_.size();
    out.labels.resize(n);
    out.cut_pass.resize(n);
    engine_.write(out.labels.data(), out.cut_pass.data());
    const auto& clusters = engine_.clusters();
    out.cluster_count = clusters.size();
    out.passes_run = engine_.passes_run();
    out.roots.resize(clusters.size());
    out.clusters.resize(clusters.size());
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      const PrunedCluster& c = clusters[k];
      ClusterSummary& s = out.clusters[k];
      out.roots[k] = c.root;
      s.size = c.size;
      s.root = c.root;
      s.centroid.clear();
      s.last_pass = out.passes_run;
      s.length_mean = c.length_mean;
      s.length_sd = c.length_sd;
      s.soft_length = c.soft_length;
      s.hard_length = c.hard_length;
      s.size_threshold = c.size_threshold;
    }
  }

 private:
  TreePruner engine_;
};

}  // namespace detail

/// Prunes a density tree into clusters, as parameters.selection says.
/// stability (DensityMstParameters::stability_selection()): the tree's edges, cut from the longest down, make a
/// hierarchy of groups; groups of at least min_members nodes are clusters; the excess-of-mass selection of Campello,
/// Moulavi & Sander 2013 (§3.3) picks the clusters with the largest summed stability (each node's −log length level of
/// leaving the cluster minus the cluster's birth level), the whole tree included (then one cluster); the edges that
/// separate them are cut (cut_pass = 1; passes_run = 1). Every point gets a cluster: points that fall out of a cluster
/// below min_members stay with the component they hang from. Scale-free: scaling the data does not change the result.
/// rules: the rules of Mundhenk et al. 2004, §2.2 (eq. 1.3 and the size rules).
/// Pass 1 prunes the whole tree with (C1, K1, L1); pass k ≥ 2 prunes every component left by pass k−1 with its
/// own statistics and (C2, K2, L2). Within a pass the non-root nodes of a component are visited children first
/// with running sizes s(i) = 1 + Σ s(k) over i's children k that were not cut (any children-first order gives
/// the same cuts, since a decision depends only on the node's descendants). Labels follow the roots, densest first.
/// Needs only tree.parent, tree.order and tree.edge_length (not the points).
/// Complexity: rules O(n) time and memory per pass; stability O(n log n) time, O(n) memory.
/// Throws cairn::invalid_input for invalid parameters or a tree whose
/// vectors are inconsistent (sizes, order not a permutation, a parent after its child in order, bad lengths).
[[nodiscard]] inline DensityMstClustering prune(const DensityTree& tree, const DensityMstParameters& parameters) {
  validate(parameters, "cairn::prune");
  DensityMstClustering result;
  detail::DensityMstPruner pruner;
  pruner.prepare(tree, true, "cairn::prune");
  pruner.run(parameters, result);
  return result;
}

namespace detail {

/// clusters[label].centroid = the mean coordinates (as double) of the points of `view` with that label; the sizes
/// must be consistent (summarize checks them). Summed in index order. O(n·d).
template <class View>
void fill_centroids(DensityMstClustering& clustering, const View& view) {
  const std::size_t n = view.size();
  const std::size_t d = n == 0 ? 0 : static_cast<std::size_t>(view.dimension());
  for (auto& c : clustering.clusters) c.centroid.assign(d, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    auto& centroid = clustering.clusters[clustering.labels[i]].centroid;
    for (std::size_t k = 0; k < d; ++k) centroid[k] += static_cast<double>(view.coordinate(i, k));
  }
  for (auto& c : clustering.clusters) {
    for (auto& v : c.centroid) v /= static_cast<double>(c.size);
  }
}

}  // namespace detail

/// Fills clusters[label].centroid with the mean coordinates of each cluster's points (as double).
/// Complexity O(n·d). Throws cairn::invalid_input when points.size() differs from the clustering's size.
template <CoordinatePointSet S>
void summarize(DensityMstClustering& clustering, const S& points) {
  const auto& view = cairn::points(points);
  detail::require_same_size("cairn::summarize", "points", view.size(), "clustering.labels", clustering.labels.size());
  detail::fill_centroids(clustering, view);
}

/// Builds the density tree with the policy `kind` names (InverseSum or SumInverse). See DensityTree.
/// Points or a metric that do not fit fail with one static_assert naming the missing requirement.
template <class S, class Metric = Euclidean>
[[nodiscard]] DensityTree make_density_tree(const S& points, DensityKind kind, Metric metric = {},
                                            DensityTreeOptions options = {}) {
  if constexpr (detail::check_point_set<S, Metric>()) {
    if (kind != DensityKind::inverse_sum && kind != DensityKind::sum_inverse) {
      throw_invalid_input("cairn::make_density_tree", "kind", static_cast<int>(kind), "is not a DensityKind");
    }
    return visit_density(kind, [&](auto density) { return DensityTree(points, metric, density, options); });
  } else {
    return DensityTree{};
  }
}

}  // namespace cairn
