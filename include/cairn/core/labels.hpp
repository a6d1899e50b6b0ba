// The one labelling convention of every cairn clusterer: a label is a cluster_label in 0 … k − 1 for k clusters,
// and points a clusterer leaves out of every cluster (DBSCAN-style outliers) carry noise_label.
#pragma once

#include <cstddef>
#include <limits>

namespace cairn {

/// A cluster label: an index 0 … k − 1 into a clustering's k clusters (so labels index per-cluster vectors
/// directly). The same type as the point indices, since there are never more clusters than points.
using cluster_label = std::size_t;

/// The label of a point that belongs to no cluster (an outlier, as DBSCAN's noise points). The largest
/// cluster_label: no clustering of n ≤ SIZE_MAX − 1 points (any n a std::vector can hold) has that many clusters,
/// so it never collides with a real label, and `label < k` is false for it for every k.
inline constexpr cluster_label noise_label = std::numeric_limits<cluster_label>::max();

/// True for the noise label. O(1), constexpr, thread-safe.
[[nodiscard]] constexpr bool is_noise(cluster_label label) noexcept { return label == noise_label; }

}  // namespace cairn
