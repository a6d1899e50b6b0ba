// k-means clustering: Lloyd's algorithm (Lloyd 1982) and Hamerly's bound-based acceleration (Hamerly 2010), seeded
// by greedy k-means++ (Arthur & Vassilvitskii 2007) or by given centres, with restarts, sample weights and the
// iteration and stopping rules of scikit-learn's KMeans. See docs/kmeans.md.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/cluster/detail/kmeans_engine.hpp"
#include "cairn/cluster/detail/kmeans_space.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/core/random.hpp"

namespace cairn {

/// How the assignment step finds each point's nearest centre.
enum class KMeansAlgorithm {
  lloyd,    ///< every point against every centre, every iteration: O(n·k·d) per iteration
  hamerly,  ///< Hamerly (2010): one upper and one lower bound per point skip most distance computations; the same
            ///< labels as lloyd (bounds are kept with a relative safety margin). Needs the triangle inequality:
            ///< used for cairn::Euclidean only, any other metric runs lloyd
  elkan,    ///< Elkan (2003): one upper and k lower bounds per point (n·k doubles) and the centre-to-centre
            ///< distances skip distance computations centre by centre; the same labels as lloyd (same margin).
            ///< cairn::Euclidean only, any other metric runs lloyd. Faster than hamerly for many centres
};

/// Options of cairn::kmeans. The defaults are scikit-learn's KMeans defaults, except restarts (scikit-learn 1.2: 10).
struct KMeansOptions {
  std::size_t max_iterations = 300;  ///< at most this many iterations per run (≥ 1)
  /// Stop when Σ_c ‖c_new − c_old‖² ≤ tolerance × (mean over features of the data's variance), as scikit-learn's
  /// `tol`; 0 stops only when no label changes (or at max_iterations). ≥ 0.
  double tolerance = 1e-4;
  std::size_t restarts = 1;  ///< k-means++ runs, each from its own seeded stream; the least inertia wins (≥ 1)
  KMeansAlgorithm algorithm = KMeansAlgorithm::hamerly;
  std::uint64_t seed = 0;             ///< seed of the k-means++ draws (restart r uses Rng::stream(seed, r))
  std::span<const double> weights{};  ///< sample weights, n values ≥ 0 with a positive sum; empty = all 1
  Threads threads{};                  ///< threads over points; results are identical for any count
};

/// The outcome of cairn::kmeans.
struct KMeansResult {
  std::vector<cluster_label> labels;  ///< cluster of each point, 0 … k−1 (nearest final centre, ties to the lower)
  KMeansCentres centres;              ///< k × d, one centre per row
  double inertia = 0.0;               ///< Σ_i w_i · δ(x_i, centre of x_i)² (squared Euclidean distances by default)
  std::size_t iterations = 0;         ///< iterations of the winning run
  bool converged = false;             ///< the winning run stopped by the label or tolerance rule, not the limit
  std::size_t restart = 0;            ///< which restart won (0 with given centres)
  KMeansAlgorithm algorithm = KMeansAlgorithm::lloyd;  ///< the algorithm that ran
};

namespace detail {

template <class S, class Metric>
concept kmeans_fast_path = StridedPointSet<S> && std::same_as<Metric, Euclidean> &&
    (std::same_as<point_set_scalar_t<S>, float> || std::same_as<point_set_scalar_t<S>, double>);

inline void check_kmeans_options(std::string_view function, const KMeansOptions& options, std::size_t n) {
  if (options.max_iterations == 0) {
    throw_invalid(function, "options.max_iterations", options.max_iterations, "must be at least 1");
  }
  if (!(std::isfinite(options.tolerance) && options.tolerance >= 0.0)) {
    throw_invalid(function, "options.tolerance", options.tolerance, "must be finite and >= 0");
  }
  if (options.restarts == 0) throw_invalid(function, "options.restarts", options.restarts, "must be at least 1");
  if (options.threads.count < 0) throw_invalid(function, "options.threads", options.threads.count, "must be >= 0");
  if (!options.weights.empty()) {
    require_same_size(function, "options.weights", options.weights.size(), "points", n);
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = options.weights[i];
      if (!(std::isfinite(w) && w >= 0.0)) {
        throw_invalid(function, "options.weights[" + std::to_string(i) + "]", w, "must be finite and >= 0");
      }
      total += w;
    }
    if (!(total > 0.0)) throw_invalid(function, "options.weights", "must not all be 0");
  }
}

inline void check_cluster_count(std::string_view function, std::string_view argument, std::size_t k, std::size_t n) {
  if (k == 0) throw_invalid(function, argument, k, "must be at least 1");
  if (k > n) throw_invalid(function, argument, k, "must not exceed points.size() = " + std::to_string(n));
}

/// scikit-learn's _tolerance: tolerance × the mean over features of the (population) variance of the data.
template <class Space>
double absolute_tolerance(const Space& space, double tolerance) {
  if (tolerance == 0.0) return 0.0;
  const std::size_t n = space.size();
  const std::size_t d = space.dimension();
  double mean_variance = 0.0;
  for (std::size_t j = 0; j < d; ++j) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += space.coordinate(i, j);
    mean /= static_cast<double>(n);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = space.coordinate(i, j) - mean;
      sum += t * t;
    }
    mean_variance += sum / static_cast<double>(n);
  }
  return tolerance * mean_variance / static_cast<double>(d);
}

/// Calls body(space) with the fast space when it applies (contiguous rows, float/double, Euclidean), else the
/// generic one.
template <class S, class Metric, class Body>
decltype(auto) with_kmeans_space(const S& points, const Metric& metric, Body&& body) {
  const auto& view = cairn::points(points);
  if constexpr (kmeans_fast_path<S, Metric>) {
    if (view.coordinate_stride() == 1) {
      using T = point_set_scalar_t<S>;
      EuclideanKMeansSpace<T> space(view.data(), view.point_stride(), view.size(), view.dimension(),
                                    active_kernel_isa());
      return body(space);
    }
  }
  MetricKMeansSpace<std::remove_cvref_t<decltype(view)>, Metric> space(view, metric);
  return body(space);
}

template <class Metric>
constexpr KMeansBounds kmeans_bounds(KMeansAlgorithm algorithm) {
  if constexpr (!std::same_as<Metric, Euclidean>) return KMeansBounds::none;
  return algorithm == KMeansAlgorithm::hamerly ? KMeansBounds::hamerly
         : algorithm == KMeansAlgorithm::elkan ? KMeansBounds::elkan
                                               : KMeansBounds::none;
}

constexpr KMeansAlgorithm kmeans_algorithm_of(KMeansBounds bounds) {
  return bounds == KMeansBounds::hamerly ? KMeansAlgorithm::hamerly
         : bounds == KMeansBounds::elkan ? KMeansAlgorithm::elkan
                                         : KMeansAlgorithm::lloyd;
}

template <class Matrix>
KMeansCentres checked_centres(std::string_view function, const Eigen::MatrixBase<Matrix>& initial, std::size_t n,
                              std::size_t d) {
  const auto rows = static_cast<std::size_t>(initial.rows());
  const auto cols = static_cast<std::size_t>(initial.cols());
  check_cluster_count(function, "initial_centres.rows()", rows, n);
  if (cols != d) {
    throw_invalid(function, "initial_centres.cols()", cols, "must equal the points' dimension " + std::to_string(d));
  }
  KMeansCentres centres = initial.template cast<double>();
  for (std::size_t c = 0; c < rows; ++c) {
    for (std::size_t j = 0; j < cols; ++j) {
      const double v = centres(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(j));
      if (!std::isfinite(v)) {
        throw_invalid(function, "initial_centres(" + std::to_string(c) + ", " + std::to_string(j) + ")", v,
                      "must be finite");
      }
    }
  }
  return centres;
}

}  // namespace detail

/// k-means of `points` into k clusters, seeded by greedy k-means++ (options.restarts runs, the least inertia wins).
/// The metric measures a point against a centre (a cairn::PointRef<double> holding the centre's coordinates), so it
/// must be callable on (const P&, const PointRef<double>&): cairn's metrics and any metric templated on cairn points
/// are. Centres are always weighted means; with a metric other than Euclidean this is Lloyd-style k-means with the
/// metric used for assignment (and inertia Σ w·δ²), which need not decrease the inertia at every step.
/// Fast path: float or double coordinates in contiguous rows (Eigen row-major matrices, maps, packed point ranges)
/// under cairn::Euclidean — the assignment step by the SIMD kernel chosen for this CPU. Everything else: one metric
/// call per point–centre pair.
/// Complexity: O(iterations·n·k·d) for lloyd (hamerly and elkan: far fewer distance evaluations on clustered data,
/// plus O(k²·d) per iteration; elkan also O(n·k) bound updates per iteration), k-means++ O(n·k·(2 + ln k)·d);
/// memory O(n + k·d) (hamerly O(n) more, elkan O(n·k + k²) more).
/// Deterministic: the same seed gives the same result for any thread count.
/// Thread safety: reads its inputs only; any number of calls may run at once.
/// Throws cairn::invalid_input for no points, non-finite coordinates or dimensions that differ, k = 0 or k > n,
/// options out of range (max_iterations = 0, tolerance < 0 or not finite, restarts = 0), weights of the wrong size,
/// negative or non-finite, or all zero.
template <class S, class Metric = Euclidean>
KMeansResult kmeans(const S& points, std::size_t k, const KMeansOptions& options = {}, Metric metric = {}) {
  constexpr std::string_view function = "cairn::kmeans";
  if constexpr (detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    detail::validate_points(function, "points", view);
    if constexpr (detail::squares_coordinates<Metric>) detail::require_squarable_coordinates(function, "points", view);
    const std::size_t n = view.size();
    detail::check_cluster_count(function, "k", k, n);
    detail::check_kmeans_options(function, options, n);
    const double* weights = options.weights.empty() ? nullptr : options.weights.data();
    const int threads = options.threads.count;
    const detail::KMeansBounds bounds = detail::kmeans_bounds<Metric>(options.algorithm);
    return detail::with_kmeans_space(points, metric, [&](auto& space) {
      const double tolerance = detail::absolute_tolerance(space, options.tolerance);
      KMeansResult best;
      for (std::size_t r = 0; r < options.restarts; ++r) {
        Rng rng = Rng::stream(options.seed, r);
        KMeansCentres start = detail::kmeans_plus_plus(space, k, weights, rng, threads);
        detail::KMeansRun run = detail::run_kmeans_iterations(space, std::move(start), weights, options.max_iterations,
                                                              tolerance, bounds, threads);
        if (r == 0 || run.inertia < best.inertia) {
          best.labels = std::move(run.labels);
          best.centres = std::move(run.centres);
          best.inertia = run.inertia;
          best.iterations = run.iterations;
          best.converged = run.converged;
          best.restart = r;
        }
      }
      best.algorithm = detail::kmeans_algorithm_of(bounds);
      return best;
    });
  }
}

/// k-means of `points` from the given initial centres (k × d, one per row; options.restarts and options.seed are
/// not used: the run is deterministic). Otherwise as kmeans(points, k, …); also throws cairn::invalid_input when
/// initial_centres has no rows, more rows than points, a number of columns other than the points' dimension, or a
/// non-finite value.
template <class S, class Matrix, class Metric = Euclidean>
KMeansResult kmeans(const S& points, const Eigen::MatrixBase<Matrix>& initial_centres,
                    const KMeansOptions& options = {}, Metric metric = {}) {
  constexpr std::string_view function = "cairn::kmeans";
  if constexpr (detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    detail::validate_points(function, "points", view);
    if constexpr (detail::squares_coordinates<Metric>) detail::require_squarable_coordinates(function, "points", view);
    const std::size_t n = view.size();
    KMeansCentres start = detail::checked_centres(function, initial_centres, n, view.dimension());
    detail::check_kmeans_options(function, options, n);
    const double* weights = options.weights.empty() ? nullptr : options.weights.data();
    const detail::KMeansBounds bounds = detail::kmeans_bounds<Metric>(options.algorithm);
    return detail::with_kmeans_space(points, metric, [&](auto& space) {
      const double tolerance = detail::absolute_tolerance(space, options.tolerance);
      detail::KMeansRun run = detail::run_kmeans_iterations(space, std::move(start), weights, options.max_iterations,
                                                            tolerance, bounds, options.threads.count);
      KMeansResult result;
      result.labels = std::move(run.labels);
      result.centres = std::move(run.centres);
      result.inertia = run.inertia;
      result.iterations = run.iterations;
      result.converged = run.converged;
      result.algorithm = detail::kmeans_algorithm_of(bounds);
      return result;
    });
  }
}

/// The nearest of `centres` (k × d, one per row) for each of `points` (ties to the lower centre index), by the same
/// kernels as kmeans: assigning a clustering's own points to its centres reproduces its labels. O(n·k·d).
/// Thread safety: reads only. Throws cairn::invalid_input for no points, non-finite values, no centres, or centres
/// whose number of columns is not the points' dimension.
template <class S, class Matrix, class Metric = Euclidean>
std::vector<cluster_label> kmeans_predict(const S& points, const Eigen::MatrixBase<Matrix>& centres, Metric metric = {},
                                          Threads threads = {}) {
  constexpr std::string_view function = "cairn::kmeans_predict";
  if constexpr (detail::check_point_set<S, Metric>()) {
    const auto& view = cairn::points(points);
    detail::validate_points(function, "points", view);
    if constexpr (detail::squares_coordinates<Metric>) detail::require_squarable_coordinates(function, "points", view);
    const std::size_t n = view.size();
    const std::size_t d = view.dimension();
    if (centres.rows() == 0) detail::throw_invalid(function, "centres", "must have at least one row");
    if (static_cast<std::size_t>(centres.cols()) != d) {
      detail::throw_invalid(function, "centres.cols()", static_cast<std::size_t>(centres.cols()),
                            "must equal the points' dimension " + std::to_string(d));
    }
    KMeansCentres c = centres.template cast<double>();
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      if (!std::isfinite(c.data()[i])) {
        detail::throw_invalid(function, "centres", c.data()[i], "must be finite");
      }
    }
    return detail::with_kmeans_space(points, metric, [&](auto& space) {
      space.load_centres(c);
      std::vector<cluster_label> labels(n);
      const std::size_t block = detail::kmeans_block_size(n, static_cast<std::size_t>(c.rows()), d);
      parallel_for(
          block_count(n, block),
          [&](std::size_t b) {
            const std::size_t i0 = b * block;
            space.nearest(nullptr, i0, std::min(n, i0 + block) - i0, labels.data() + i0, nullptr, nullptr);
          },
          threads.count);
      return labels;
    });
  }
}

/// kmeans_predict against a clustering's centres.
template <class S, class Metric = Euclidean>
std::vector<cluster_label> kmeans_predict(const S& points, const KMeansResult& clustering, Metric metric = {},
                                          Threads threads = {}) {
  return kmeans_predict(points, clustering.centres, std::move(metric), threads);
}

}  // namespace cairn
