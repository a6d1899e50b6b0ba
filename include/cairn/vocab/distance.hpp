// The altitude-aware feature distance d(X_i, X_j) = ‖desc_i − desc_j‖ · f(|θ_i − θ_j|) with the penalty
// f(x) = 1 + a·exp(b·exp(c·x)), and the distance between tracked sets D(set_i, set_j) = mean over set_i of the least
// d to set_j (Rituerto, Andreasson, Murillo, Lilienthal & Guerrero 2016, eqs. 2–4), with its symmetrisations.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

#include "cairn/core/limits.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point.hpp"
#include "cairn/vocab/altitude.hpp"
#include "cairn/vocab/detail/set_distance_kernel.hpp"
#include "cairn/vocab/features.hpp"

namespace cairn {

/// d(X_1, X_2) = metric(descriptor_1, descriptor_2) · penalty(wrapped_angle_difference(θ_1, θ_2)) (eq. 2 of
/// Rituerto et al. 2016, where the metric is Euclidean). The descriptors are any cairn points the metric measures
/// (cairn::Hamming for bit-packed binary descriptors). O(d). Throws cairn::invalid_input for a non-finite θ, or what
/// the metric throws (descriptors of different dimensions).
template <class A, class B, class Metric = Euclidean>
double feature_distance(const A& descriptor_1, double theta_1, const B& descriptor_2, double theta_2,
                        const AltitudePenalty& penalty = {}, Metric metric = {}) {
  constexpr std::string_view function = "cairn::feature_distance";
  detail::require_finite(function, "theta_1", theta_1);
  detail::require_finite(function, "theta_2", theta_2);
  const double d = static_cast<double>(metric(descriptor_1, descriptor_2));
  return d * penalty(wrapped_angle_difference(theta_1, theta_2));
}

/// How the asymmetric set distance D(i, j) becomes a symmetric one for clustering.
enum class Symmetrisation {
  none,  ///< keep D(i, j) as it is (the matrix is not symmetric)
  max,   ///< max(D(i, j), D(j, i)): two sets are close only when each is close to the other
  mean,  ///< (D(i, j) + D(j, i)) / 2
  min,   ///< min(D(i, j), D(j, i)): a set is close to any set that contains something like it
};

/// "none", "max", "mean", "min".
constexpr std::string_view symmetrisation_name(Symmetrisation s) noexcept {
  switch (s) {
    case Symmetrisation::none:
      return "none";
    case Symmetrisation::max:
      return "max";
    case Symmetrisation::mean:
      return "mean";
    case Symmetrisation::min:
      return "min";
  }
  return "unknown";
}

/// The Symmetrisation named `name`; throws cairn::invalid_input for any other.
inline Symmetrisation parse_symmetrisation(std::string_view name) {
  for (const Symmetrisation s :
       {Symmetrisation::none, Symmetrisation::max, Symmetrisation::mean, Symmetrisation::min}) {
    if (name == symmetrisation_name(s)) return s;
  }
  detail::throw_invalid("cairn::parse_symmetrisation", "name", std::string(name),
                        "must be one of none, max, mean, min");
}

/// Options of cairn::set_distance_matrix.
struct SetDistanceOptions {
  AltitudePenalty penalty{};                            ///< f; penalty.enabled = false for descriptor distances alone
  Symmetrisation symmetrisation = Symmetrisation::max;  ///< none returns D(i, j) itself
  Threads threads{};                                    ///< the result is identical for any count
};

namespace detail {
inline void check_penalty(std::string_view function, const AltitudePenalty& penalty) {
  require_finite(function, "penalty.a", penalty.a);
  require_finite(function, "penalty.b", penalty.b);
  require_finite(function, "penalty.c", penalty.c);
  if (penalty.enabled && !(penalty(0.0) >= 0.0 && penalty(std::numbers::pi) >= 0.0)) {
    throw_invalid(function, "penalty.a", penalty.a, "makes f negative: f(x) = 1 + a·exp(b·exp(c·x)) must be >= 0");
  }
}
}  // namespace detail

/// D(set_i, set_j) = (1 / |set_i|) Σ_{X_k ∈ set_i} min_{X_l ∈ set_j} d(X_k, X_l) (eq. 4 of Rituerto et al. 2016):
/// asymmetric, 0 for i = j. The mean is summed in double in feature order. O(|set_i|·|set_j|·d).
/// Thread-safe. Throws cairn::invalid_input for a set index out of range or a bad penalty.
template <DescriptorScalar T, class Metric = default_descriptor_metric<T>>
double set_distance(const FeatureStore<T>& store, std::size_t set_i, std::size_t set_j,
                    const AltitudePenalty& penalty = {}, Metric metric = {}) {
  constexpr std::string_view function = "cairn::set_distance";
  if (set_i >= store.set_count()) {
    detail::throw_invalid(function, "set_i", set_i,
                          "must be < the number of sets " + std::to_string(store.set_count()));
  }
  if (set_j >= store.set_count()) {
    detail::throw_invalid(function, "set_j", set_j,
                          "must be < the number of sets " + std::to_string(store.set_count()));
  }
  detail::check_penalty(function, penalty);
  return detail::set_distance_direct(store, set_i, set_j, penalty, metric);
}

/// The symmetrised copy of a square matrix of asymmetric distances (none: an unchanged copy). O(m²).
/// Throws cairn::invalid_input for a non-square matrix.
template <class Derived>
Eigen::MatrixXd symmetrise(const Eigen::MatrixBase<Derived>& distances, Symmetrisation symmetrisation) {
  if (distances.rows() != distances.cols()) {
    detail::throw_invalid("cairn::symmetrise", "distances.cols()", distances.cols(),
                          "must equal distances.rows() = " + std::to_string(distances.rows()));
  }
  Eigen::MatrixXd out = distances.template cast<double>();
  if (symmetrisation == Symmetrisation::none) return out;
  const Eigen::Index m = out.rows();
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      const double a = out(i, j), b = out(j, i);
      double v = 0.0;
      switch (symmetrisation) {
        case Symmetrisation::max:
          v = std::max(a, b);
          break;
        case Symmetrisation::min:
          v = std::min(a, b);
          break;
        default:
          v = (a + b) / 2.0;
          break;
      }
      out(i, j) = v;
      out(j, i) = v;
    }
  }
  return out;
}

/// The m × m matrix of set distances for the store's m tracked sets: entry (i, j) = D(set_i, set_j) for
/// Symmetrisation::none, else max / mean / min of D(i, j) and D(j, i) (exactly symmetric, zero diagonal: ready for
/// dbscan_precomputed and agglomerative_precomputed).
/// Fast path: float or double descriptors under cairn::Euclidean — the squared descriptor distances of a block of
/// sets against another come from the SIMD kernel chosen at run time for this CPU (core/detail/nearest_centre.hpp),
/// then one pass takes the square root, applies f per pair and keeps the least value per feature in both directions.
/// f is applied to every pair in one vectorised pass per row (docs/vocab.md, "Computing the distances"). Any other
/// metric or scalar (binary descriptors under Hamming): one metric call per pair of features. Complexity O(n²·d) for n
/// features (each unordered pair of features once on the fast path), O(m²) memory. Deterministic: identical for any
/// thread count. Thread safety: reentrant; the metric is called concurrently. Throws cairn::invalid_input for an empty
/// store, a bad penalty, a negative thread count, or an unknown symmetrisation.
template <DescriptorScalar T, class Metric = default_descriptor_metric<T>>
Eigen::MatrixXd set_distance_matrix(const FeatureStore<T>& store, const SetDistanceOptions& options = {},
                                    Metric metric = {}) {
  constexpr std::string_view function = "cairn::set_distance_matrix";
  if (store.set_count() == 0) detail::throw_invalid(function, "store", "has no tracked sets");
  detail::check_penalty(function, options.penalty);
  if (options.threads.count < 0) {
    detail::throw_invalid(function, "options.threads.count", options.threads.count, "must be >= 0");
  }
  const int threads = resolve_threads(options.threads.count);
  const auto s = static_cast<int>(options.symmetrisation);
  if (s < 0 || s > 3) detail::throw_invalid(function, "options.symmetrisation", s, "must be none, max, mean or min");
  // The m × m matrix and its symmetrised copy.
  detail::require_memory_of(function, "set distance matrix",
                            {store.set_count(), store.set_count(), 2 * sizeof(double)});
  Eigen::MatrixXd distances;
  if constexpr (std::is_floating_point_v<T> && std::is_same_v<Metric, Euclidean>) {
    distances = detail::set_distances_euclidean(store, options.penalty, threads);
  } else {
    distances = detail::set_distances_generic(store, options.penalty, metric, threads);
  }
  return symmetrise(distances, options.symmetrisation);
}

}  // namespace cairn
