// Classes of tracked key-point sets (Rituerto, Andreasson, Murillo, Lilienthal & Guerrero 2016, §3.2): DBSCAN or
// agglomerative clustering with a distance threshold on the symmetrised set-distance matrix; the sets left out of
// every cluster (DBSCAN's noise, agglomerative singletons) form one "non-paired" class.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "cairn/cluster/agglomerative.hpp"
#include "cairn/cluster/dbscan.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/vocab/distance.hpp"

namespace cairn {

/// Which clusterer groups the sets into classes.
enum class SetClustering {
  dbscan,         ///< DBSCAN with ε and minPts
  agglomerative,  ///< a dendrogram cut at the distance threshold th_S
};

/// "dbscan", "agglomerative".
constexpr std::string_view set_clustering_name(SetClustering c) noexcept {
  return c == SetClustering::dbscan ? "dbscan" : c == SetClustering::agglomerative ? "agglomerative" : "unknown";
}

/// The SetClustering named `name`; throws cairn::invalid_input for any other.
inline SetClustering parse_set_clustering(std::string_view name) {
  if (name == "dbscan") return SetClustering::dbscan;
  if (name == "agglomerative") return SetClustering::agglomerative;
  detail::throw_invalid("cairn::parse_set_clustering", "name", std::string(name), "must be dbscan or agglomerative");
}

/// Options of cairn::classify_sets. The paper's figures use ε and th_S between 0.05 and 0.5 on distances of
/// normalised SURF descriptors (Rituerto et al. 2016, Fig. 5).
struct SetClassOptions {
  SetClustering clustering = SetClustering::dbscan;
  double epsilon = 0.1;                 ///< DBSCAN's ε (≥ 0): sets within ε are neighbours
  std::size_t min_points = 2;           ///< DBSCAN's minPts (≥ 1), the set itself included
  double threshold = 0.1;               ///< th_S (≥ 0): agglomerative merges at heights ≤ th_S are kept
  Linkage linkage = Linkage::complete;  ///< agglomerative linkage: complete = every pair in a class within th_S
  /// How an asymmetric matrix is made symmetric first (idempotent on a symmetric one: max, mean and min of a value
  /// with itself are the value); none requires a symmetric matrix.
  Symmetrisation symmetrisation = Symmetrisation::max;
  Threads threads{};
};

/// Which class each set belongs to. Classes 0 … class_count − 1; the clusters come first in the clusterer's order,
/// then (when some set is in no cluster) the non-paired class.
struct SetClasses {
  std::vector<std::size_t> class_of_set;  ///< one entry per set
  std::size_t class_count = 0;
  std::size_t non_paired_class = no_class;  ///< the class of the non-paired sets, or no_class when there are none
  std::vector<std::size_t> sets_per_class;  ///< class_count entries
  SetClassOptions options{};                ///< the options that made the classes (recorded in vocabularies)

  /// The value of non_paired_class when every set is in a cluster.
  static constexpr std::size_t no_class = std::numeric_limits<std::size_t>::max();
};

namespace detail {
/// Labels 0 … k − 1 or noise_label → SetClasses (noise → one class after the clusters).
inline SetClasses classes_from_labels(const std::vector<cluster_label>& labels, std::size_t clusters) {
  SetClasses out;
  out.class_of_set.resize(labels.size());
  bool noise = false;
  for (const cluster_label l : labels) noise |= is_noise(l);
  out.class_count = clusters + (noise ? 1 : 0);
  if (noise) out.non_paired_class = clusters;
  out.sets_per_class.assign(out.class_count, 0);
  for (std::size_t s = 0; s < labels.size(); ++s) {
    const std::size_t c = is_noise(labels[s]) ? clusters : labels[s];
    out.class_of_set[s] = c;
    ++out.sets_per_class[c];
  }
  return out;
}
}  // namespace detail

/// Classes of m tracked sets from their m × m set distances (set_distance_matrix), symmetrised first by
/// options.symmetrisation (a matrix already symmetrised the same way is unchanged by it).
/// - DBSCAN (dbscan_precomputed): clusters numbered in the order of their least core set; noise sets form the
///   non-paired class.
/// - Agglomerative (agglomerative_precomputed with options.linkage, then cut_at_height(th_S): merges at heights
///   ≤ th_S are kept); clusters of one set are the unpaired ones and form the non-paired class, the others keep
///   cut_at_height's order.
/// Complexity: O(m²) for DBSCAN, O(m²) memory and O(m²)–O(m³) time for the linkage. Thread safety: reentrant.
/// Throws cairn::invalid_input for an empty, non-square, non-finite, negative or asymmetric matrix, a non-zero
/// diagonal, ε or th_S negative or not finite, min_points = 0, or a negative thread count.
template <class Derived>
SetClasses classify_sets(const Eigen::MatrixBase<Derived>& set_distances, const SetClassOptions& options = {}) {
  constexpr std::string_view function = "cairn::classify_sets";
  if (set_distances.rows() == 0) detail::throw_invalid(function, "set_distances", "must not be empty");
  const auto sym = static_cast<int>(options.symmetrisation);
  if (sym < 0 || sym > 3) {
    detail::throw_invalid(function, "options.symmetrisation", sym, "must be none, max, mean or min");
  }
  const Eigen::MatrixXd distances = symmetrise(set_distances, options.symmetrisation);
  if (options.clustering == SetClustering::dbscan) {
    if (!std::isfinite(options.epsilon) || options.epsilon < 0.0) {
      detail::throw_invalid(function, "options.epsilon", options.epsilon, "must be finite and >= 0");
    }
    if (options.min_points == 0)
      detail::throw_invalid(function, "options.min_points", options.min_points, "must be >= 1");
    DbscanOptions dbscan_options;
    dbscan_options.epsilon = options.epsilon;
    dbscan_options.min_points = options.min_points;
    dbscan_options.threads = options.threads;
    const DbscanResult result = dbscan_precomputed(distances, dbscan_options);
    SetClasses classes = detail::classes_from_labels(result.labels, result.clusters);
    classes.options = options;
    return classes;
  }
  if (options.clustering != SetClustering::agglomerative) {
    detail::throw_invalid(function, "options.clustering", static_cast<int>(options.clustering),
                          "must be dbscan or agglomerative");
  }
  if (!std::isfinite(options.threshold) || options.threshold < 0.0) {
    detail::throw_invalid(function, "options.threshold", options.threshold, "must be finite and >= 0");
  }
  AgglomerativeOptions linkage_options;
  linkage_options.linkage = options.linkage;
  linkage_options.threads = options.threads;
  const Dendrogram dendrogram = agglomerative_precomputed(distances, linkage_options);
  const std::vector<cluster_label> flat = cut_at_height(dendrogram, options.threshold);
  std::size_t k = 0;
  for (const cluster_label l : flat) k = std::max(k, l + 1);
  std::vector<std::size_t> size(k, 0);
  for (const cluster_label l : flat) ++size[l];
  std::vector<cluster_label> renumber(k, noise_label);
  std::size_t clusters = 0;
  for (std::size_t c = 0; c < k; ++c) {
    if (size[c] >= 2) renumber[c] = clusters++;
  }
  std::vector<cluster_label> labels(flat.size());
  for (std::size_t s = 0; s < flat.size(); ++s) labels[s] = renumber[flat[s]];
  SetClasses classes = detail::classes_from_labels(labels, clusters);
  classes.options = options;
  return classes;
}

}  // namespace cairn
