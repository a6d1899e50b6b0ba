// Within- and between-cluster scatter of labelled points and the Calinski–Harabasz index
// CH = [tr(B)/(K−1)] / [tr(W)/(n−K)] (Calinski & Harabasz 1974), the criterion by which the local learner of
// Peng & Bhanu chooses its number of k-means regions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/measure/contingency.hpp"

namespace cairn {

/// The traces of the scatter matrices of a labelled point set, and what they were computed from.
struct ClusterScatter {
  double within = 0.0;   // tr(W) = Σ_i ‖x_i − c_{label(i)}‖²
  double between = 0.0;  // tr(B) = Σ_k n_k ‖c_k − c‖² (c = the mean of all points)
  std::size_t points = 0;
  std::size_t clusters = 0;                  // K = distinct labels
  std::vector<std::int64_t> labels;          // the distinct labels, ascending
  std::vector<std::size_t> sizes;            // n_k, in the order of `labels`
  std::vector<std::vector<double>> centres;  // c_k (d doubles each), in the order of `labels`
};

/// Within- and between-cluster scatter of `points` grouped by `labels` (every distinct value one cluster; leave
/// noise points out beforehand if they should not count). Coordinates are accumulated in double, centroid first,
/// so tr(W) + tr(B) equals the total scatter Σ_i ‖x_i − c‖² up to rounding. O(n·d + n log n) time, O(K·d) memory.
/// Throws cairn::invalid_input for no points, sizes that disagree, or a non-finite coordinate.
template <CoordinatePointSet S, Labelling L>
ClusterScatter cluster_scatter(const S& points, const L& labels) {
  constexpr std::string_view function = "cairn::cluster_scatter";
  const auto& view = cairn::points(points);
  detail::validate_points(function, "points", view);
  detail::require_squarable_coordinates(function, "points", view);
  const auto label_values = values_view(labels);
  detail::require_same_size(function, "labels", label_values.size(), "points", view.size());
  const std::size_t n = view.size();
  const std::size_t d = view.dimension();
  auto [distinct, code] = detail::encode_labels(detail::labels_as_int64(label_values));

  ClusterScatter s;
  s.points = n;
  s.clusters = distinct.size();
  s.sizes.assign(s.clusters, 0);
  s.centres.assign(s.clusters, std::vector<double>(d, 0.0));
  std::vector<double> mean(d, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    ++s.sizes[code[i]];
    for (std::size_t k = 0; k < d; ++k) {
      const auto x = static_cast<double>(view.coordinate(i, k));
      s.centres[code[i]][k] += x;
      mean[k] += x;
    }
  }
  for (std::size_t c = 0; c < s.clusters; ++c) {
    for (double& v : s.centres[c]) v /= static_cast<double>(s.sizes[c]);
  }
  for (double& v : mean) v /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& centre = s.centres[code[i]];
    for (std::size_t k = 0; k < d; ++k) {
      const double e = static_cast<double>(view.coordinate(i, k)) - centre[k];
      s.within += e * e;
    }
  }
  for (std::size_t c = 0; c < s.clusters; ++c) {
    double squared = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      const double e = s.centres[c][k] - mean[k];
      squared += e * e;
    }
    s.between += static_cast<double>(s.sizes[c]) * squared;
  }
  s.labels = std::move(distinct);
  return s;
}

/// Calinski–Harabasz index of a scatter: [tr(B)/(K−1)] / [tr(W)/(n−K)]; 1 when tr(W) = 0 (every cluster a single
/// repeated point), the convention of scikit-learn's calinski_harabasz_score. Throws cairn::invalid_input unless
/// 2 ≤ K ≤ n − 1 (the index is undefined for one cluster or for n singletons).
inline double calinski_harabasz(const ClusterScatter& scatter) {
  constexpr std::string_view function = "cairn::calinski_harabasz";
  if (scatter.clusters < 2 || scatter.clusters + 1 > scatter.points) {
    detail::throw_invalid(
        function, "clusters", scatter.clusters,
        "must be in [2, points - 1] = [2, " + std::to_string(scatter.points > 0 ? scatter.points - 1 : 0) + "]");
  }
  if (scatter.within == 0.0) return 1.0;
  const auto k = static_cast<double>(scatter.clusters);
  const auto n = static_cast<double>(scatter.points);
  return (scatter.between / (k - 1.0)) / (scatter.within / (n - k));
}

/// Calinski–Harabasz index of `points` grouped by `labels`. O(n·d + n log n). Throws as cluster_scatter and
/// calinski_harabasz.
template <CoordinatePointSet S, Labelling L>
double calinski_harabasz(const S& points, const L& labels) {
  return calinski_harabasz(cluster_scatter(points, labels));
}

}  // namespace cairn
