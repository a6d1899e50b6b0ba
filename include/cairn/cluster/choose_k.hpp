// Choosing the number of k-means clusters: k-means for every K in a range, scored by the Calinski–Harabasz index
// (Calinski & Harabasz 1974), the silhouette (Rousseeuw 1987) and the Davies–Bouldin index (Davies & Bouldin 1979);
// the chosen K is the one with the highest Calinski–Harabasz index, the rule of Peng & Bhanu's local learner.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/cluster/kmeans.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/measure/scatter.hpp"
#include "cairn/measure/validity_indices.hpp"

namespace cairn {

/// Options of cairn::choose_k.
struct ChooseKOptions {
  std::size_t k_min = 2;   ///< smallest K tried (≥ 2: the indices are undefined for one cluster)
  std::size_t k_max = 10;  ///< largest K tried (≥ k_min, ≤ n − 1)
  /// The k-means run for each K (k-means++ with these restarts and this seed, the same seed for every K). Sample
  /// weights are not supported (the indices are unweighted): options.kmeans.weights must be empty.
  KMeansOptions kmeans{};
  bool silhouette = true;  ///< compute the silhouette (O(n²·d) per K; NaN when false)
};

/// The scores of one K.
struct KScore {
  std::size_t k = 0;
  std::size_t clusters = 0;        ///< distinct labels k-means produced (fewer than k only with duplicate points)
  double inertia = 0.0;            ///< k-means inertia Σ ‖x − c‖²
  double calinski_harabasz = 0.0;  ///< higher is better; NaN when fewer than 2 or more than n − 1 clusters
  double silhouette = 0.0;         ///< higher is better, in [−1, 1]; NaN as above or when not computed
  double davies_bouldin = 0.0;     ///< lower is better; NaN as above
};

/// The outcome of cairn::choose_k.
struct ChooseKResult {
  std::vector<KScore> scores;  ///< one per K, k_min … k_max
  std::size_t chosen_k = 0;    ///< the K of the highest Calinski–Harabasz index (ties to the smaller K)
  KMeansResult clustering;     ///< the k-means clustering of the chosen K
};

/// k-means (cairn::kmeans, Euclidean) for K = k_min … k_max, each clustering scored by the Calinski–Harabasz index
/// CH = [tr(B)/(K−1)] / [tr(W)/(n−K)], the mean silhouette and the Davies–Bouldin index; chosen_k maximises CH.
/// Deterministic for a given seed, for any thread count. Complexity: the k-means runs, plus O(n²·d) per K for the
/// silhouette (when enabled) and O(n·d) for the others. Thread safety: reads its inputs only.
/// Throws cairn::invalid_input for bad points (as kmeans), k_min < 2, k_max < k_min, k_max > n − 1, non-empty
/// weights, or k-means options out of range.
template <CoordinatePointSet S>
ChooseKResult choose_k(const S& points, const ChooseKOptions& options = {}) {
  constexpr std::string_view function = "cairn::choose_k";
  const auto& view = cairn::points(points);
  detail::validate_points(function, "points", view);
  detail::require_squarable_coordinates(function, "points", view);
  const std::size_t n = view.size();
  if (options.k_min < 2) detail::throw_invalid(function, "options.k_min", options.k_min, "must be at least 2");
  if (options.k_max < options.k_min) {
    detail::throw_invalid(function, "options.k_max", options.k_max,
                          "must be at least options.k_min = " + std::to_string(options.k_min));
  }
  if (options.k_max + 1 > n) {
    detail::throw_invalid(function, "options.k_max", options.k_max,
                          "must be at most points.size() - 1 = " + std::to_string(n - 1));
  }
  if (!options.kmeans.weights.empty()) {
    detail::throw_invalid(function, "options.kmeans.weights", "must be empty: the indices are unweighted");
  }
  ChooseKResult result;
  double best = -std::numeric_limits<double>::infinity();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = options.k_min; k <= options.k_max; ++k) {
    KMeansResult clustering = kmeans(points, k, options.kmeans);
    KScore score;
    score.k = k;
    score.inertia = clustering.inertia;
    std::vector<char> used(k, 0);
    for (const cluster_label label : clustering.labels) used[label] = 1;
    for (const char u : used) score.clusters += static_cast<std::size_t>(u);
    if (score.clusters >= 2 && score.clusters + 1 <= n) {
      score.calinski_harabasz = calinski_harabasz(points, clustering.labels);
      score.davies_bouldin = davies_bouldin(points, clustering.labels);
      score.silhouette =
          options.silhouette ? silhouette(points, clustering.labels, Euclidean{}, options.kmeans.threads) : nan;
    } else {
      score.calinski_harabasz = score.silhouette = score.davies_bouldin = nan;
    }
    if (score.calinski_harabasz > best) {
      best = score.calinski_harabasz;
      result.chosen_k = k;
      result.clustering = std::move(clustering);
    }
    result.scores.push_back(score);
  }
  if (result.chosen_k == 0) {  // no K gave two clusters (all points equal): the smallest K
    result.chosen_k = options.k_min;
    result.clustering = kmeans(points, options.k_min, options.kmeans);
  }
  return result;
}

}  // namespace cairn
