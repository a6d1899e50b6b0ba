// Packed distance panels shared by the O(n²) kernels (the density tree's two passes today; k-means assignment,
// range queries and Hamming scans can use the same sources): the lane layout, the lane sums, and the distance
// sources' interface. The SIMD source, PackedEuclidean, is compiled once per instruction set
// (packed_euclidean.hpp); MetricDistances, for any metric, once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace cairn::detail {

/// Lanes of the canonical sum: a row's contributions from one block are summed in 16 interleaved lanes.
inline constexpr std::size_t density_lanes = 16;
/// Points per block (a multiple of density_lanes). Part of the summation order, so fixed, not tuned per machine.
inline constexpr std::size_t density_block = 128;

static_assert(density_block % density_lanes == 0);

/// Sum of 16 lane values by halving folds: v[l] += v[l + w] for w = 8, 4, 2, 1; returns the fold's v[0].
inline double lane_tree(const double* v) noexcept {
  double a[8];
  for (std::size_t l = 0; l < 8; ++l) a[l] = v[l] + v[l + 8];
  for (std::size_t l = 0; l < 4; ++l) a[l] += a[l + 4];
  a[0] += a[2];
  a[1] += a[3];
  return a[0] + a[1];
}

/// lane_tree of each column of a 16×16 block (lanes are rows): the same folds, done row against row.
/// Overwrites the block; the 16 results are its first row.
inline void lane_tree_columns(double* block) noexcept {
  for (std::size_t w = density_lanes / 2; w > 0; w /= 2) {
    for (std::size_t r = 0; r < w; ++r) {
      double* __restrict to = block + r * density_lanes;
      const double* __restrict from = block + (r + w) * density_lanes;
      for (std::size_t l = 0; l < density_lanes; ++l) to[l] += from[l];
    }
  }
}

/// The index type kept next to a distance of type T in SIMD lanes (the same width, so one mask blends both).
template <class T>
using lane_index_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

// ---- distance sources -------------------------------------------------------------------------------
//
// A distance source gives δ(row, column) for a micro-block of `rows` consecutive rows (row0 a multiple of
// `rows`, the block inside one 16-aligned group) and the 16 columns of one panel (columns 16·panel … +15):
//   using value_type = float | double;
//   static constexpr std::size_t rows;            // divides 16
//   static constexpr bool symmetric;              // block(i, j) and block(j, i) give the same bits
//   void block(std::size_t row0, std::size_t panel, value_type* out) const;   // out[r * 16 + l]
// Entries whose row or column is ≥ n are unspecified (the passes never read them as distances).

/// Any point view and metric: δ(row, column) = metric(point(index[row]), point(index[column])) in double.
template <class View, class Metric>
class MetricDistances {
 public:
  using value_type = double;
  static constexpr std::size_t rows = density_lanes;
  static constexpr bool symmetric = false;  // a user metric need not be: use δ(min, max) for both

  MetricDistances(const View& view, const Metric& metric, const std::size_t* index, std::size_t n) noexcept
      : view_(&view), metric_(&metric), index_(index), n_(n) {}

  void block(std::size_t row0, std::size_t panel, double* out) const {
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t i = row0 + r;
      for (std::size_t l = 0; l < density_lanes; ++l) {
        const std::size_t j = panel * density_lanes + l;
        out[r * density_lanes + l] =
            (i < n_ && j < n_) ? static_cast<double>((*metric_)(view_->point(map(i)), view_->point(map(j)))) : 0.0;
      }
    }
  }

 private:
  [[nodiscard]] std::size_t map(std::size_t s) const noexcept { return index_ == nullptr ? s : index_[s]; }
  const View* view_;
  const Metric* metric_;
  const std::size_t* index_;
  std::size_t n_;
};

}  // namespace cairn::detail
