// The density-MST clusterer object of Mundhenk et al. 2004 (§2.2): builds the density tree of a training set once
// (fit), prunes it into clusters (again with new parameters: re_prune) and places new points (predict). A class
// template on its metric and its density policy, which it holds as objects (no virtual calls): user metrics and
// user density kernels (cairn::DensityPolicy) work through it as through DensityTree.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <ranges>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/cluster/density.hpp"
#include "cairn/cluster/density_mst.hpp"
#include "cairn/cluster/density_tree.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/point.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// A new point placed against a fitted clustering: linked to its nearest denser training point, as the density
/// tree links its own points (see DensityMstClusterer::predict).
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

/// A query given as a contiguous range of numbers (std::span<const double>, a C array, ...) rather than a Point.
template <class Q>
concept coordinate_range = !Point<Q> && std::ranges::contiguous_range<const Q> && std::ranges::sized_range<const Q> &&
                           arithmetic<std::remove_cv_t<std::ranges::range_value_t<const Q>>>;

/// What DensityMstClusterer::predict takes when it keeps coordinates: any Point, or a coordinate_range.
template <class Q>
concept coordinate_query = Point<Q> || coordinate_range<Q>;

template <coordinate_query Q>
std::size_t query_dimension(const Q& q) {
  if constexpr (Point<Q>) {
    return cairn::dimension(q);
  } else {
    return static_cast<std::size_t>(std::ranges::size(q));
  }
}

template <coordinate_query Q>
auto query_coordinate(const Q& q, std::size_t k) {
  if constexpr (Point<Q>) {
    return cairn::coordinate(q, k);
  } else {
    return std::ranges::data(q)[k];
  }
}

/// Checks a query's dimension against the fitted one and its coordinates for finiteness; messages name `function`
/// and the argument `point`.
template <coordinate_query Q>
void validate_query(std::string_view function, const Q& q, std::size_t fitted_dimension) {
  const std::size_t d = query_dimension(q);
  if (d != fitted_dimension) {
    throw_invalid_input(function, "point dimension", d,
                        "must equal the training dimension " + std::to_string(fitted_dimension));
  }
  for (std::size_t k = 0; k < d; ++k) {
    const auto v = query_coordinate(q, k);
    if constexpr (std::is_floating_point_v<decltype(v)>) {
      if (!std::isfinite(v)) throw_invalid_input(function, "point[" + std::to_string(k) + "]", v, "must be finite");
    }
  }
}

/// What predict takes: coordinates when the clusterer keeps coordinates (Item = void), otherwise anything the
/// metric measures against an Item.
template <class Metric, class Item, class Q>
concept clusterer_query = (std::is_void_v<Item> && coordinate_query<Q>) ||
                          (!std::is_void_v<Item> && std::invocable<const Metric&, const Q&, const Item&> &&
                           std::convertible_to<std::invoke_result_t<const Metric&, const Q&, const Item&>, double>);

/// The density kind a built-in policy stands for; other policies name none.
template <class D>
inline constexpr bool named_density = std::same_as<D, InverseSum> || std::same_as<D, SumInverse>;
template <class D>
inline constexpr DensityKind named_density_kind =
    std::same_as<D, SumInverse> ? DensityKind::sum_inverse : DensityKind::inverse_sum;

/// The training points a coordinate clusterer keeps for predict: n × d doubles, row-major.
struct CoordinateTable {
  std::vector<double> values;
  std::size_t size = 0;
  std::size_t dimension = 0;
  [[nodiscard]] PointRef<double> row(std::size_t i) const noexcept {
    return {values.data() + i * dimension, 1, dimension};
  }
  [[nodiscard]] StridedPoints<double> view() const noexcept {
    return {values.data(), size, dimension, static_cast<std::ptrdiff_t>(dimension), 1};
  }
};

}  // namespace detail

/// The clusterer: builds the density tree once (fit), prunes it (again with new parameters: re_prune) and places
/// new points (predict).
///
/// Template parameters (all defaulted; with class template argument deduction the constructor's arguments choose
/// them, so `cairn::DensityMstClusterer clusterer(parameters);` is the Euclidean, inverse-sum clusterer):
/// - Metric: the distance, a function object as in DensityTree; cairn::Euclidean (default) and
///   cairn::SquaredEuclidean take the fast kernels. Called on const objects, also from concurrent predict calls.
/// - Density: a cairn::DensityPolicy object: InverseSum (default, the paper's eq. 1.1, as DensityMstParameters{}),
///   SumInverse (the authors' released code, as DensityMstParameters::stability_selection()), GaussianKernel or a
///   user kernel.
///   For InverseSum and SumInverse, parameters.density must name the same policy (checked: parameters trained for
///   one density are not silently used with another); for other policies parameters.density is not used.
/// - Item: what the clusterer keeps of the training points for predict, which is what it accepts as a query.
///   void (default): coordinates. fit takes any CoordinatePointSet (Eigen matrices, ranges of points), builds the
///   tree from it (so float input takes the float kernels), and keeps the coordinates as n × d doubles; predict
///   takes any point of the fitted dimension (Eigen vector, std::array, std::vector, std::span, a user point type
///   adapted through cairn::point_traits) and measures it, as cairn::PointRef<double>, against the kept rows — so
///   the metric must accept PointRef<double> as well as the training set's point type.
///   A type T: user point types with a user distance. fit takes a point set whose points convert to T, keeps a copy
///   as std::vector<T> and builds the tree from that copy; predict takes any q with metric(q, T) defined.
///
/// Ownership: fit copies what predict needs (the coordinates or the items) and the tree is a value, so the
/// clusterer never refers to the caller's points after fit returns: fit on a temporary is safe.
/// Not thread-safe for concurrent fit/re_prune; concurrent predict calls on a fitted clusterer are safe.
template <class Metric = Euclidean, DensityPolicy Density = InverseSum, class Item = void>
class DensityMstClusterer {
 public:
  using metric_type = Metric;
  using density_type = Density;
  using item_type = Item;
  using Prediction = DensityMstPrediction;

  /// A clusterer with `parameters`, `metric` and the density policy `density`. O(1).
  /// Throws cairn::invalid_input for invalid parameters (see cairn::validate), or when Density is InverseSum or
  /// SumInverse and parameters.density names the other one.
  explicit DensityMstClusterer(DensityMstParameters parameters = {}, Metric metric = {}, Density density = {})
      : parameters_(parameters), metric_(std::move(metric)), density_(std::move(density)) {
    check_parameters("cairn::DensityMstClusterer", parameters_);
  }

  /// Builds the tree of `points` with the metric and the density policy, prunes it with parameters() and (for
  /// points with coordinates) fills the centroids. A previous fit is replaced; when this throws, the clusterer is
  /// unchanged. Time O(d·n²) for the tree; memory O(n·d) for the copy kept for predict (n·d doubles, or n items).
  /// With Item = void, `points` is any point set with coordinates that the metric measures (and the metric also
  /// measures PointRef<double>, predict's view of the kept rows); with an Item type, a point set whose points
  /// convert to Item, with a metric on Items. Other arguments fail to compile with one static_assert naming the
  /// missing requirement.
  /// Thread safety as DensityTree; options.threads does not change the result.
  /// Throws cairn::invalid_input for an empty set, points of different dimensions or non-finite coordinates
  /// (naming "cairn::DensityMstClusterer::fit" and "points"), and what DensityTree throws.
  template <class S>
  const DensityMstClustering& fit(const S& points, DensityTreeOptions options = {}) {
    if constexpr (check_fit_arguments<S>()) {
      const auto& view = cairn::points(points);
      detail::validate_points("cairn::DensityMstClusterer::fit", "points", view);
      if constexpr (detail::squares_coordinates<Metric>) {
        detail::require_squarable_coordinates("cairn::DensityMstClusterer::fit", "points", view);
      }
      if constexpr (std::is_void_v<Item>) {
        detail::CoordinateTable table;
        table.size = view.size();
        table.dimension = static_cast<std::size_t>(view.dimension());
        table.values.resize(table.size * table.dimension);
        for (std::size_t i = 0; i < table.size; ++i) {
          for (std::size_t k = 0; k < table.dimension; ++k) {
            table.values[i * table.dimension + k] = static_cast<double>(view.coordinate(i, k));
          }
        }
        DensityTree tree(points, metric_, density_, options);
        commit(std::move(tree), std::move(table));
      } else {
        // Keeps a copy as std::vector<Item> and builds the tree from the copy.
        std::vector<Item> items;
        items.reserve(view.size());
        for (std::size_t i = 0; i < view.size(); ++i) items.emplace_back(view.point(i));
        DensityTree tree(items, metric_, density_, options);
        commit(std::move(tree), std::move(items));
      }
    }
    return clustering_;
  }

  /// Prunes the same tree with new parameters: O(n) (plus O(n·d) for the centroids). The density cannot change
  /// (it is the clusterer's policy). Throws cairn::invalid_input before fit, for invalid parameters, or for a
  /// parameters.density that differs from the policy (as the constructor).
  const DensityMstClustering& re_prune(const DensityMstParameters& parameters) {
    constexpr const char* function = "cairn::DensityMstClusterer::re_prune";
    check_parameters(function, parameters);
    if (!fitted_) throw_invalid_input(function, "this", "fit() has not been called");
    parameters_ = parameters;
    prune_current();
    return clustering_;
  }

  /// Places a new point as the tree would: its density ρ(x) against all n training points with the policy and
  /// the metric (metric(x, training point)); parent = the nearest training point j denser than x, where "denser"
  /// is the tree's order with x as index n (ρ_j ≥ ρ(x)); equal distances → lower index. A query that coincides
  /// with a training point (distance 0) gets the lowest-index such point as parent and its density — what the
  /// tree gives it in exact arithmetic — so a training point is always predicted into its own cluster. When no
  /// training point is denser, parent = the nearest training point and `densest` is set. label = parent's label;
  /// new_cluster = the last pass that applied to the parent's cluster would cut the edge (with s = 1).
  /// `point`: with Item = void, any Point or contiguous range of numbers, of the fitted dimension, with finite
  /// coordinates; with an Item type, anything the metric measures against an Item (dimension and finiteness are
  /// checked when both are Points). Other types do not compile.
  /// O(n·d) time, O(n) memory. Safe to call concurrently on a fitted clusterer.
  /// Throws cairn::invalid_input before fit ("this"), for a wrong dimension ("point dimension") or a non-finite
  /// coordinate ("point[k]"); rethrows what the metric or the policy throws.
  template <class Q>
  requires detail::clusterer_query<Metric, Item, Q>
  [[nodiscard]] Prediction predict(const Q& point) const {
    constexpr const char* function = "cairn::DensityMstClusterer::predict";
    if (!fitted_) throw_invalid_input(function, "this", "fit() has not been called");
    std::vector<double> distance(tree_.size());
    if constexpr (std::is_void_v<Item>) {
      const std::size_t d = training_.dimension;
      detail::validate_query(function, point, d);
      std::vector<double> query(d);
      for (std::size_t k = 0; k < d; ++k) query[k] = static_cast<double>(detail::query_coordinate(point, k));
      const PointRef<double> x{query.data(), 1, d};
      for (std::size_t j = 0; j < distance.size(); ++j) {
        distance[j] = static_cast<double>(metric_(x, training_.row(j)));
      }
    } else {
      if constexpr (Point<Item> && detail::coordinate_query<Q>) {
        detail::validate_query(function, point, cairn::dimension(training_.front()));
      }
      for (std::size_t j = 0; j < distance.size(); ++j) distance[j] = static_cast<double>(metric_(point, training_[j]));
    }
    return place(distance);
  }

  [[nodiscard]] const DensityTree& tree() const noexcept { return tree_; }
  [[nodiscard]] const DensityMstClustering& clustering() const noexcept { return clustering_; }
  [[nodiscard]] const DensityMstParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] const Metric& metric() const noexcept { return metric_; }
  [[nodiscard]] const Density& density_policy() const noexcept { return density_; }
  [[nodiscard]] bool fitted() const noexcept { return fitted_; }

 private:
  using Training = std::conditional_t<std::is_void_v<Item>, detail::CoordinateTable, std::vector<Item>>;

  /// fit's compile-time check: true, or exactly one static_assert naming what the arguments lack.
  template <class S>
  static constexpr bool check_fit_arguments() {
    if constexpr (std::is_void_v<Item>) {
      if constexpr (!detail::check_point_set<S, Metric>()) {
        return false;
      } else if constexpr (!CoordinatePointSet<S>) {
        static_assert(detail::always_false<S, Metric>,
                      "cairn::DensityMstClusterer::fit: this clusterer keeps coordinates for predict (Item = void), "
                      "so its points must be cairn points with coordinates. For a type that has only a distance, "
                      "name it as the clusterer's Item: cairn::DensityMstClusterer<Metric, Density, T>");
        return false;
      } else if constexpr (!MetricFor<Metric, PointRef<double>>) {
        static_assert(detail::always_false<S, Metric>,
                      "cairn::DensityMstClusterer::fit: the metric must also measure cairn::PointRef<double> "
                      "(predict measures queries against the kept training rows in that form)");
        return false;
      } else {
        return true;
      }
    } else if constexpr (!PointSet<S>) {
      return detail::check_point_set<S, Metric>();  // its "not a cairn point set" message
    } else if constexpr (!std::constructible_from<Item, const point_set_point_t<S>&>) {
      static_assert(detail::always_false<S, Metric>,
                    "cairn::DensityMstClusterer::fit: the points do not convert to the clusterer's Item type (Item "
                    "must be constructible from const P& for the set's point type P)");
      return false;
    } else if constexpr (!MetricFor<Metric, Item>) {
      static_assert(detail::always_false<S, Metric>,
                    "cairn::DensityMstClusterer::fit: the metric cannot measure two Items; it must be callable as "
                    "double(const Item&, const Item&)");
      return false;
    } else {
      return true;
    }
  }

  void check_parameters(std::string_view function, const DensityMstParameters& parameters) const {
    validate(parameters, function);
    if constexpr (detail::named_density<Density>) {
      constexpr DensityKind kind = detail::named_density_kind<Density>;
      if (parameters.density != kind) {
        throw_invalid_input(function, "parameters.density", std::string(to_string(parameters.density)),
                            std::string("differs from the clusterer's density policy ") + to_string(kind) +
                                ": give the clusterer the policy the parameters name (cairn::visit_density)");
      }
    }
  }

  void commit(DensityTree&& tree, Training&& training) {
    pruner_.prepare(tree, false);  // before anything changes: it throws only for trees of 2^32 nodes or more
    tree_ = std::move(tree);
    training_ = std::move(training);
    fitted_ = true;
    prune_current();
  }

  void prune_current() {
    pruner_.run(parameters_, clustering_);
    if constexpr (std::is_void_v<Item>) {
      detail::fill_centroids(clustering_, training_.view());
    } else if constexpr (Point<Item>) {
      detail::fill_centroids(clustering_, cairn::points(training_));
    }
  }

  [[nodiscard]] double density_of(const std::vector<double>& distance) const {
    double sum = 0.0;
    for (const double v : distance) sum += static_cast<double>(density_.contribution(v));
    return static_cast<double>(density_.finish(sum));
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
      out.density = density_of(distance);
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
  Metric metric_;
  Density density_;
  DensityTree tree_;
  DensityMstClustering clustering_;
  detail::DensityMstPruner pruner_;
  Training training_;
  bool fitted_ = false;
};

}  // namespace cairn
