// The density-MST clusterer of Mundhenk et al. 2004 (§2.2): prune the density tree into clusters with soft
// rules (edge length against the component's mean and standard deviation; cluster size against the spread of
// subtree sizes) and hard rules (maximum edge length, minimum members), in passes with per-component statistics.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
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

/// The two density policies a parameter set can name (user kernels go through DensityTree directly).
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

/// The seven trainable parameters of the paper (§2.2–2.3), the number of passes and the density policy.
/// Pass 1 uses (C1, K1, L1), pass 2 and any later pass (C2, K2, L2); min_members applies to every pass.
/// An edge i → parent(i) of component c is cut iff
///   l_i > L   or   ( l_i − μ_l > C·σ_l   and   s(i) ≥ max(min_members, μ_D + K·σ_D) ),
/// where μ_l, σ_l are the mean and population s.d. of c's edge lengths, μ_D, σ_D those of the subtree sizes
/// inside c, and s(i) the size of the cluster the cut would make (see prune()).
/// The paper reports no values; the defaults were chosen by a grid search on synthetic scenes of 300 features in
/// 14 dimensions with 1–8 objects (scripts/make_scene_data.py; docs/density_mst.md): train for your data.
/// Valid: C, K finite (any sign); L ≥ 0 or +∞ (+∞ disables the hard cut); min_members finite and ≥ 0;
/// passes ≥ 1.
struct DensityMstParameters {
  static constexpr double no_limit = std::numeric_limits<double>::infinity();

  double C1 = 1.5;            // pass 1 soft length: cut when l − μ_l > C1·σ_l (eq. 1.3)
  double K1 = 1.0;            // pass 1 soft size: the new cluster needs s ≥ μ_D + K1·σ_D members
  double L1 = no_limit;       // pass 1 hard length: an edge longer than L1 is always cut
  double C2 = 4.0;            // pass 2+ soft length, with each pass-1 cluster's own statistics
  double K2 = 0.5;            // pass 2+ soft size
  double L2 = no_limit;       // pass 2+ hard length
  double min_members = 10.0;  // hard size: a soft cut needs s ≥ min_members ("clusters must have a minimum number")
  int passes = 2;             // the paper: "a second pass seemed very helpful but a third pass was extraneous"
  DensityKind density = DensityKind::inverse_sum;  // used by DensityMstClusterer::fit / make_density_tree
};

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

/// A new point placed against a fitted clustering (DESIGN §3.1 item 8).
struct DensityMstPrediction {
  std::size_t label = 0;     // the parent's label
  std::size_t parent = 0;    // nearest training point denser than the query (see DensityMstClusterer::predict)
  double density = 0.0;      // the query's density against the training points
  double edge_length = 0.0;  // δ(query, parent)
  bool densest = false;      // no training point is denser: parent is then the nearest training point
  bool long_edge = false;    // the edge breaks a length rule of the parent's cluster: l > L or l − μ_l > C·σ_l
  bool new_cluster =
      false;  // the last pass would cut the edge: l > L, or the soft length rule with s = 1 ≥ size_threshold
};

namespace detail {

inline void validate_density_mst_parameters(std::string_view function, const DensityMstParameters& p) {
  const auto finite = [&](const char* name, double v) {
    if (!std::isfinite(v)) throw_invalid(function, std::string("parameters.") + name, v, "must be finite");
  };
  const auto length = [&](const char* name, double v) {
    if (std::isnan(v) || v < 0.0) {
      throw_invalid(function, std::string("parameters.") + name, v, "must be >= 0 (+inf disables the hard cut)");
    }
  };
  finite("C1", p.C1);
  finite("K1", p.K1);
  length("L1", p.L1);
  finite("C2", p.C2);
  finite("K2", p.K2);
  length("L2", p.L2);
  if (!std::isfinite(p.min_members) || p.min_members < 0.0) {
    throw_invalid(function, "parameters.min_members", p.min_members, "must be finite and >= 0");
  }
  if (p.passes < 1) throw_invalid(function, "parameters.passes", p.passes, "must be >= 1");
  if (p.density != DensityKind::inverse_sum && p.density != DensityKind::sum_inverse) {
    throw_invalid(function, "parameters.density", static_cast<int>(p.density), "is not a DensityKind");
  }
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
  /// Prunes the prepared tree with `p` (assumed valid: see validate_density_mst_parameters). O(n) per pass.
  /// Centroids are left empty.
  void run(const DensityMstParameters& p, DensityMstClustering& out) {
    engine_.run({p.C1, p.K1, p.L1}, {p.C2, p.K2, p.L2}, p.min_members, p.passes);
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

/// Prunes a density tree into clusters (DESIGN §3.1 items 4–6).
/// Pass 1 prunes the whole tree with (C1, K1, L1); pass k ≥ 2 prunes every component left by pass k−1 with its
/// own statistics and (C2, K2, L2). Within a pass the non-root nodes of a component are visited children first
/// with running sizes s(i) = 1 + Σ s(k) over i's children k that were not cut (any children-first order gives
/// the same cuts, since a decision depends only on the node's descendants). Labels follow the roots, densest first.
/// Needs only tree.parent, tree.order and tree.edge_length (not the points).
/// Complexity: O(n) time and memory per pass. Throws cairn::invalid_input for invalid parameters or a tree whose
/// vectors are inconsistent (sizes, order not a permutation, a parent after its child in order, bad lengths).
[[nodiscard]] inline DensityMstClustering prune(const DensityTree& tree, const DensityMstParameters& parameters) {
  detail::validate_density_mst_parameters("cairn::prune", parameters);
  DensityMstClustering result;
  detail::DensityMstPruner pruner;
  pruner.prepare(tree, true, "cairn::prune");
  pruner.run(parameters, result);
  return result;
}

/// Fills clusters[label].centroid with the mean coordinates of each cluster's points (as double).
/// Complexity O(n·d). Throws cairn::invalid_input when points.size() differs from the clustering's size.
template <CoordinatePointSet S>
void summarize(DensityMstClustering& clustering, const S& points) {
  const auto& view = cairn::points(points);
  detail::require_same_size("cairn::summarize", "points", view.size(), "clustering.labels", clustering.labels.size());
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

/// Builds the density tree with the policy `kind` names (InverseSum or SumInverse). See DensityTree.
template <PointSet S, class Metric = Euclidean>
requires MetricFor<Metric, point_set_point_t<S>>
[[nodiscard]] DensityTree make_density_tree(const S& points, DensityKind kind, Metric metric = {},
                                            DensityTreeOptions options = {}) {
  switch (kind) {
    case DensityKind::inverse_sum:
      return DensityTree(points, metric, InverseSum{}, options);
    case DensityKind::sum_inverse:
      return DensityTree(points, metric, SumInverse{}, options);
  }
  detail::throw_invalid("cairn::make_density_tree", "kind", static_cast<int>(kind), "is not a DensityKind");
}

namespace detail {

/// What predict needs from the training set, behind one virtual call per query: the distances from a query to
/// every training point, with the training metric. Matrices (points seen as PointRef rows) are copied in their
/// own scalar type and queried by coordinates; ranges of points are copied element by element and queried with
/// the element type, so the metric always sees the types it saw when the tree was built.
class DensityMstQueryModel {
 public:
  virtual ~DensityMstQueryModel() = default;
  [[nodiscard]] virtual std::size_t size() const noexcept = 0;
  /// True when queries are given by coordinates (any Point type); false when they must have item_type().
  [[nodiscard]] virtual bool query_by_coordinates() const noexcept = 0;
  /// True when the training points have coordinates (centroids can be computed).
  [[nodiscard]] virtual bool has_coordinates() const noexcept = 0;
  [[nodiscard]] virtual std::size_t dimension() const noexcept = 0;
  [[nodiscard]] virtual double coordinate(std::size_t i, std::size_t k) const noexcept = 0;
  [[nodiscard]] virtual const std::type_info& item_type() const noexcept = 0;
  virtual void distances_from_coordinates(const std::vector<double>& query, std::vector<double>& out) const = 0;
  virtual void distances_from_item(const void* item, std::vector<double>& out) const = 0;
};

template <class T, class Metric>
class CoordinateQueryModel final : public DensityMstQueryModel {
 public:
  template <class View>
  CoordinateQueryModel(const View& view, Metric metric)
      : n_(view.size()), d_(static_cast<std::size_t>(view.dimension())), metric_(std::move(metric)) {
    data_.resize(n_ * d_);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t k = 0; k < d_; ++k) data_[i * d_ + k] = static_cast<T>(view.coordinate(i, k));
  }
  [[nodiscard]] std::size_t size() const noexcept override { return n_; }
  [[nodiscard]] bool query_by_coordinates() const noexcept override { return true; }
  [[nodiscard]] bool has_coordinates() const noexcept override { return true; }
  [[nodiscard]] std::size_t dimension() const noexcept override { return d_; }
  [[nodiscard]] double coordinate(std::size_t i, std::size_t k) const noexcept override {
    return static_cast<double>(data_[i * d_ + k]);
  }
  [[nodiscard]] const std::type_info& item_type() const noexcept override { return typeid(PointRef<T>); }
  void distances_from_coordinates(const std::vector<double>& query, std::vector<double>& out) const override {
    std::vector<T> q(query.size());
    for (std::size_t k = 0; k < q.size(); ++k) q[k] = static_cast<T>(query[k]);
    const PointRef<T> x{q.data(), 1, d_};
    out.resize(n_);
    for (std::size_t j = 0; j < n_; ++j) {
      out[j] = static_cast<double>(metric_(x, PointRef<T>{data_.data() + j * d_, 1, d_}));
    }
  }
  void distances_from_item(const void*, std::vector<double>&) const override {}

 private:
  std::size_t n_, d_;
  Metric metric_;
  std::vector<T> data_;
};

template <class Item, class Metric>
class ItemQueryModel final : public DensityMstQueryModel {
 public:
  template <class View>
  ItemQueryModel(const View& view, Metric metric) : metric_(std::move(metric)) {
    items_.reserve(view.size());
    for (std::size_t i = 0; i < view.size(); ++i) items_.push_back(view.point(i));
  }
  [[nodiscard]] std::size_t size() const noexcept override { return items_.size(); }
  [[nodiscard]] bool query_by_coordinates() const noexcept override { return false; }
  [[nodiscard]] bool has_coordinates() const noexcept override { return Point<Item> && !items_.empty(); }
  [[nodiscard]] std::size_t dimension() const noexcept override {
    if constexpr (Point<Item>) {
      return items_.empty() ? 0 : cairn::dimension(items_.front());
    } else {
      return 0;
    }
  }
  [[nodiscard]] double coordinate(std::size_t i, std::size_t k) const noexcept override {
    if constexpr (Point<Item>) {
      return static_cast<double>(cairn::coordinate(items_[i], k));
    } else {
      (void)i;
      (void)k;
      return 0.0;
    }
  }
  [[nodiscard]] const std::type_info& item_type() const noexcept override { return typeid(Item); }
  void distances_from_coordinates(const std::vector<double>&, std::vector<double>&) const override {}
  void distances_from_item(const void* item, std::vector<double>& out) const override {
    const Item& x = *static_cast<const Item*>(item);
    out.resize(items_.size());
    for (std::size_t j = 0; j < items_.size(); ++j) out[j] = static_cast<double>(metric_(x, items_[j]));
  }

 private:
  Metric metric_;
  std::vector<Item> items_;
};

template <class T>
struct is_point_ref : std::false_type {};
template <class T>
struct is_point_ref<PointRef<T>> : std::true_type {};

}  // namespace detail

/// The clusterer: builds the density tree once (fit), prunes it (again with new parameters: re_prune) and places
/// new points (predict). Keeps a copy of the training points for predict (n·d scalars, or n items).
/// Not thread-safe for concurrent fit/re_prune; concurrent predict calls on a fitted clusterer are safe.
class DensityMstClusterer {
 public:
  using Prediction = DensityMstPrediction;

  /// Throws cairn::invalid_input for invalid parameters (see DensityMstParameters).
  explicit DensityMstClusterer(DensityMstParameters parameters = {}) : parameters_(parameters) {
    detail::validate_density_mst_parameters("cairn::DensityMstClusterer", parameters_);
  }

  /// Builds the tree of `points` under `metric` with parameters().density, prunes it and (for points with
  /// coordinates) fills the centroids. O(d·n²) time for the tree, O(n·d) memory for the copy kept for predict.
  /// Throws cairn::invalid_input for an empty set or non-finite coordinates.
  template <PointSet S, class Metric = Euclidean>
  requires MetricFor<Metric, point_set_point_t<S>>
  const DensityMstClustering& fit(const S& points, Metric metric = {}, DensityTreeOptions options = {}) {
    const auto& view = cairn::points(points);
    detail::validate_points("cairn::DensityMstClusterer::fit", "points", view);
    using View = std::remove_cvref_t<decltype(view)>;
    using P = typename View::point_type;
    if constexpr (detail::is_point_ref<std::remove_cvref_t<P>>::value) {
      model_ = std::make_shared<detail::CoordinateQueryModel<point_scalar_t<P>, Metric>>(view, metric);
    } else {
      static_assert(std::is_copy_constructible_v<std::remove_cvref_t<P>>,
                    "DensityMstClusterer::fit keeps a copy of the points for predict: the point type must be copyable");
      model_ = std::make_shared<detail::ItemQueryModel<std::remove_cvref_t<P>, Metric>>(view, metric);
    }
    tree_ = make_density_tree(points, parameters_.density, metric, options);
    fitted_density_ = parameters_.density;
    pruner_.prepare(tree_, false);
    prune_current();
    return clustering_;
  }

  /// Prunes the same tree with new parameters: O(n) (plus O(n·d) for the centroids). The density policy cannot
  /// change (that needs a new tree: call fit). Throws cairn::invalid_input before fit, for invalid parameters or
  /// a different density.
  const DensityMstClustering& re_prune(const DensityMstParameters& parameters) {
    constexpr const char* function = "cairn::DensityMstClusterer::re_prune";
    detail::validate_density_mst_parameters(function, parameters);
    if (!model_) detail::throw_invalid(function, "this", "fit() has not been called");
    if (parameters.density != fitted_density_) {
      detail::throw_invalid(function, "parameters.density", std::string(to_string(parameters.density)),
                            std::string("differs from the fitted tree's ") + to_string(fitted_density_) +
                                ": call fit() to build a new tree");
    }
    parameters_ = parameters;
    prune_current();
    return clustering_;
  }

  /// Places a new point (DESIGN §3.1 item 8): its density ρ(x) against all n training points with the fitted
  /// policy and metric; parent = the nearest training point j denser than x, where "denser" is the tree's
  /// order with x as index n (ρ_j ≥ ρ(x)); equal distances → lower index. A query that coincides with a
  /// training point (distance 0) gets the lowest-index such point as parent and its density — what the tree
  /// gives it in exact arithmetic — so a training point is always predicted into its own cluster. When no
  /// training point is denser, parent = the nearest training point and `densest` is set. label = parent's label;
  /// new_cluster = the last pass that applied to the parent's cluster would cut the edge (with s = 1).
  /// `point` must be a point of the fitted dimension (coordinate sets; any Point type) or, for other point
  /// types, of the fitted type. O(n·d). Throws cairn::invalid_input before fit, for a wrong dimension or type,
  /// or non-finite coordinates.
  template <class Q>
  [[nodiscard]] Prediction predict(const Q& point) const {
    constexpr const char* function = "cairn::DensityMstClusterer::predict";
    if (!model_) detail::throw_invalid(function, "this", "fit() has not been called");
    std::vector<double> distance;
    if (model_->query_by_coordinates()) {
      if constexpr (Point<Q>) {
        const std::size_t d = cairn::dimension(point);
        if (d != model_->dimension()) {
          detail::throw_invalid(function, "point dimension", d,
                                "must equal the training dimension " + std::to_string(model_->dimension()));
        }
        std::vector<double> query(d);
        for (std::size_t k = 0; k < d; ++k) {
          query[k] = static_cast<double>(cairn::coordinate(point, k));
          if (!std::isfinite(query[k])) {
            detail::throw_invalid(function, "point[" + std::to_string(k) + "]", query[k], "must be finite");
          }
        }
        model_->distances_from_coordinates(query, distance);
      } else {
        detail::throw_invalid(function, "point", "has no coordinates but the training points had");
      }
    } else {
      if (typeid(std::remove_cvref_t<Q>) != model_->item_type()) {
        detail::throw_invalid(function, "point", std::string(typeid(Q).name()),
                              std::string("must have the training point type ") + model_->item_type().name());
      }
      model_->distances_from_item(&point, distance);
    }
    return place(distance);
  }

  [[nodiscard]] const DensityTree& tree() const noexcept { return tree_; }
  [[nodiscard]] const DensityMstClustering& clustering() const noexcept { return clustering_; }
  [[nodiscard]] const DensityMstParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] bool fitted() const noexcept { return model_ != nullptr; }

 private:
  void prune_current() {
    pruner_.run(parameters_, clustering_);
    if (model_->has_coordinates()) {
      const std::size_t d = model_->dimension();
      for (auto& c : clustering_.clusters) c.centroid.assign(d, 0.0);
      for (std::size_t i = 0; i < tree_.size(); ++i) {
        auto& centroid = clustering_.clusters[clustering_.labels[i]].centroid;
        for (std::size_t k = 0; k < d; ++k) centroid[k] += model_->coordinate(i, k);
      }
      for (auto& c : clustering_.clusters)
        for (auto& v : c.centroid) v /= static_cast<double>(c.size);
    }
  }

  template <class Density>
  static double density_of(const std::vector<double>& distance, const Density& policy) {
    double sum = 0.0;
    for (const double v : distance) sum += static_cast<double>(policy.contribution(v));
    return static_cast<double>(policy.finish(sum));
  }

  [[nodiscard]] Prediction place(const std::vector<double>& distance) const {
    const std::size_t n = distance.size();
    Prediction out;
    std::size_t coincident = DensityTree::no_parent;
    for (std::size_t j = 0; j < n; ++j) {
      if (distance[j] == 0.0) {
        coincident = j;
        break;
      }
    }
    std::size_t best = DensityTree::no_parent;
    if (coincident != DensityTree::no_parent) {
      out.density = tree_.density[coincident];
      best = coincident;
    } else {
      out.density = fitted_density_ == DensityKind::sum_inverse ? density_of(distance, SumInverse{})
                                                                : density_of(distance, InverseSum{});
      // Denser = ρ_j > ρ(x), or equal and j < n (always): ρ_j ≥ ρ(x).
      double best_distance = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < n; ++j) {
        if (tree_.density[j] >= out.density && distance[j] < best_distance) {
          best_distance = distance[j];
          best = j;
        }
      }
      if (best == DensityTree::no_parent) {
        out.densest = true;
        for (std::size_t j = 0; j < n; ++j) {
          if (distance[j] < best_distance) {
            best_distance = distance[j];
            best = j;
          }
        }
      }
    }
    out.parent = best;
    out.edge_length = distance[best];
    out.label = clustering_.labels[best];
    const ClusterSummary& c = clustering_.clusters[out.label];
    const double l = out.edge_length;
    const bool hard = l > c.hard_length;
    const bool soft_length = l - c.length_mean > c.soft_length * c.length_sd;
    out.long_edge = hard || soft_length;
    out.new_cluster = hard || (soft_length && 1.0 >= c.size_threshold);
    return out;
  }

  DensityMstParameters parameters_;
  DensityKind fitted_density_ = DensityKind::inverse_sum;
  DensityTree tree_;
  DensityMstClustering clustering_;
  detail::DensityMstPruner pruner_;
  std::shared_ptr<const detail::DensityMstQueryModel> model_;
};

}  // namespace cairn
