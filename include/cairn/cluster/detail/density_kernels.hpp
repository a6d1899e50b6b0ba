// The two O(n²) passes of the density tree (Mundhenk et al. 2004, §2.2) as blocked tile loops shared by the
// generic path (any metric) and the fast path (packed float/double coordinates, Euclidean): densities with each
// pair evaluated once in a summation order fixed by n alone, and nearest denser neighbours over a triangle.
// The summation order and the tie rules are the determinism contract documented in docs/density_tree.md.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <type_traits>
#include <vector>

#include "cairn/cluster/density.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/core/parallel.hpp"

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

/// Points packed in panels of 16 (panel p holds coordinate k of points 16p … 16p+15 at [p·16·d + 16k + l]),
/// in the order given by `index` (or 0 … n−1), padded with zeros. Distances by direct differences,
/// Σ_k (y_k − x_k)² accumulated in T in coordinate order (multiply-add fused where the target has FMA),
/// then a correctly rounded square root unless Squared.
template <class T, bool Squared>
class PackedEuclidean {
  using V = simd::Vec<T>;
  using vector_type = typename V::type;
  static constexpr std::size_t width = V::width;
  static constexpr std::size_t vectors = density_lanes / width;    // registers per 16 columns
  static constexpr std::size_t budget = simd::register_count / 2;  // accumulators kept in registers

 public:
  using value_type = T;
  static constexpr std::size_t rows = std::clamp<std::size_t>(budget / vectors, 1, density_lanes);
  static constexpr bool symmetric = true;  // δ(a, b) and δ(b, a) round the same: (y − x)² = (x − y)²
  static_assert(density_lanes % width == 0 && density_lanes % rows == 0);

  PackedEuclidean(std::size_t n, std::size_t d)
      : n_(n), d_(d), data_(block_count(n, density_lanes) * density_lanes * d) {}

  /// Whether the target has the 16 × 16 register transpose that pack_rows uses (AVX-512, float).
  static constexpr bool register_transpose = requires(vector_type * r) { V::transpose16(r); };

  /// Packs view's points, slot s holding point index[s] (or s when index is null). O(n·d).
  template <class View>
  void pack(const View& view, const std::size_t* index) {
    if constexpr (register_transpose && requires { requires View::strided; }) {
      if (view.coordinate_stride() == 1) {  // rows of contiguous coordinates: 16 × 16 transposes in registers
        pack_rows(view.data(), view.point_stride(), index);
        return;
      }
    }
    const std::size_t panels = block_count(n_, density_lanes);
    for (std::size_t p = 0; p < panels; ++p) {
      T* panel = data_.data() + p * density_lanes * d_;
      for (std::size_t l = 0; l < density_lanes; ++l) {
        const std::size_t s = p * density_lanes + l;
        if (s >= n_) {
          for (std::size_t k = 0; k < d_; ++k) panel[k * density_lanes + l] = T(0);
          continue;
        }
        const std::size_t i = index == nullptr ? s : index[s];
        for (std::size_t k = 0; k < d_; ++k) panel[k * density_lanes + l] = static_cast<T>(view.coordinate(i, k));
      }
    }
  }

  /// pack() for points whose coordinates are contiguous (point i at data + i·point_stride): each panel is 16 rows
  /// of up to 16 coordinates loaded into registers and transposed (AVX-512 float). The same panels as the
  /// scalar loop.
  void pack_rows(const T* data, std::ptrdiff_t point_stride,
                 const std::size_t* index) noexcept requires register_transpose {
    const std::size_t panels = block_count(n_, density_lanes);
    for (std::size_t p = 0; p < panels; ++p) {
      T* panel = data_.data() + p * density_lanes * d_;
      const T* row[density_lanes];
      for (std::size_t l = 0; l < density_lanes; ++l) {
        const std::size_t s = p * density_lanes + l;
        row[l] = s < n_ ? data + static_cast<std::ptrdiff_t>(index == nullptr ? s : index[s]) * point_stride : nullptr;
      }
      for (std::size_t k0 = 0; k0 < d_; k0 += density_lanes) {
        const std::size_t count = std::min(density_lanes, d_ - k0);
        vector_type r[density_lanes];
        for (std::size_t l = 0; l < density_lanes; ++l) r[l] = row[l] ? V::load_first(row[l] + k0, count) : V::zero();
        V::transpose16(r);
        for (std::size_t k = 0; k < count; ++k) V::store(panel + (k0 + k) * density_lanes, r[k]);
      }
    }
  }

  void block(std::size_t row0, std::size_t panel, T* out) const noexcept {
    compute(row0, panel, [&](std::size_t r, std::size_t v, vector_type distance) {
      V::store(out + r * density_lanes + v * width, distance);
    });
  }

  /// The parent pass's update — update_nearest for each of the `rows` rows against the panel — without a trip
  /// through memory: best / best_index hold the rows' 16 lane-wise bests, row r at [r·16]. With Partial, row r
  /// takes only its first valid[r] columns (0 … 16). The rule is update_nearest's, written out again on purpose:
  /// one helper shared by both measured 1–2 % slower end to end on the scene (scripts/ab/run.sh, 10–25 of 200
  /// paired trials faster); keep the two in step.
  static constexpr bool fused_nearest = V::width > 1;
  template <bool Partial, class Index>
  void nearest(std::size_t row0, std::size_t panel, const Index* candidate, T* best, Index* best_index,
               const std::size_t* valid = nullptr) const noexcept requires(sizeof(Index) == sizeof(T)) {
    compute(row0, panel, [&](std::size_t r, std::size_t v, vector_type d) {
      const std::size_t first = v * width;
      const std::size_t count = Partial ? std::min(valid[r], density_lanes) : density_lanes;
      if (Partial && first >= count) return;
      T* b_at = best + r * density_lanes + first;
      Index* i_at = best_index + r * density_lanes + first;
      const vector_type b = V::load(b_at);
      if (V::any(V::equal(d, b))) {  // an exact tie somewhere: the scalar rule
        alignas(64) T lane[width];
        V::store(lane, d);
        for (std::size_t l = 0; l < width && first + l < count; ++l) {
          const Index c = candidate[first + l];
          if (lane[l] < b_at[l] || (lane[l] == b_at[l] && c < i_at[l])) {
            b_at[l] = lane[l];
            i_at[l] = c;
          }
        }
        return;
      }
      auto take = V::less(d, b);
      if constexpr (Partial) {
        if (first + width > count) take = V::both(take, V::lanes_below(count - first));
      }
      V::store(b_at, V::select(take, d, b));
      V::store_bits(i_at, V::select(take, V::load_bits(candidate + first), V::load_bits(i_at)));
    });
  }

 private:
  /// δ for `rows` rows from row0 against the panel's 16 columns, handed to sink(r, v, register of `width` lanes).
  template <class Sink>
  void compute(std::size_t row0, std::size_t panel, Sink&& sink) const noexcept {
    compute_rows<rows, !Squared>(row0, panel, sink);
  }

  /// Σ_k (y_k − x_k)² (then its square root when Root) for Rows rows from row0 (inside one 16-aligned group)
  /// against the 16·Panels columns of panels panel … panel + Panels − 1, handed to sink(r, c, register) with
  /// c = q·(16 / width) + v for panel panel + q, register v. Rows·Panels·16/width independent accumulators: at
  /// least 8 keep both FMA pipes busy (their latency is 4 cycles).
  template <std::size_t Rows, bool Root, std::size_t Panels = 1, class Sink>
  void compute_rows(std::size_t row0, std::size_t panel, Sink&& sink) const noexcept {
    constexpr std::size_t C = Panels * vectors;
    const std::size_t panel_size = density_lanes * d_;
    const T* x = data_.data() + (row0 / density_lanes) * panel_size + row0 % density_lanes;
    const T* y = data_.data() + panel * panel_size;
    vector_type acc[Rows][C];
#pragma GCC unroll 16
    for (std::size_t r = 0; r < Rows; ++r) {
#pragma GCC unroll 16
      for (std::size_t c = 0; c < C; ++c) acc[r][c] = V::zero();
    }
    for (std::size_t k = 0; k < d_; ++k) {
      vector_type yk[C];
#pragma GCC unroll 16
      for (std::size_t c = 0; c < C; ++c) {
        yk[c] = V::load(y + (c / vectors) * panel_size + k * density_lanes + (c % vectors) * width);
      }
      const T* xk = x + k * density_lanes;
#pragma GCC unroll 16
      for (std::size_t r = 0; r < Rows; ++r) {
        const vector_type xr = V::set1(xk[r]);
#pragma GCC unroll 16
        for (std::size_t c = 0; c < C; ++c) {
          const vector_type t = V::sub(yk[c], xr);
          acc[r][c] = V::mul_add(t, t, acc[r][c]);
        }
      }
    }
#pragma GCC unroll 16
    for (std::size_t r = 0; r < Rows; ++r) {
#pragma GCC unroll 16
      for (std::size_t c = 0; c < C; ++c) sink(r, c, Root ? V::sqrt(acc[r][c]) : acc[r][c]);
    }
  }

 public:
  // ---- the squared-key parent scan (AVX-512: 32 registers, mask registers) ----
  //
  // Each (row, lane) keeps, over the candidates seen, the least squared distance `least`, the least index
  // among the candidates at exactly that value, and the least squared distance strictly above it (`above`), in
  // registers across a whole run of panels. No square root per pair: nearest_denser_scan takes one per row
  // at the end, and rescans the row exactly when `above` has the same rounded root as the least (see there).
  using lane_index = lane_index_t<T>;
  // Float only (only AVX-512's Vec<float> has the operations), and (see uses_register_kernels) up to 64
  // coordinates: in the grid of docs/density_tree.md versions of these kernels for double lost to the blocked ones
  // at d ≥ 14 for large n and at d ≥ 42 for any n (fewer rows per step stream the columns more often), and in
  // float at d = 128 (−7 … −14 %).
  static constexpr bool scan_nearest = requires(vector_type a) { V::min_bits(a, a); };
  static_assert(!scan_nearest || vectors == 1);
  static constexpr std::size_t register_kernel_dimensions = 64;
  /// Whether the two register kernels (scan, accumulate) are used for this data; the blocked ones otherwise.
  [[nodiscard]] bool uses_register_kernels() const noexcept { return scan_nearest && d_ <= register_kernel_dimensions; }
  /// Rows per scan step: 3 state registers per row (least, index, above) plus the sums must fit.
  static constexpr std::size_t scan_rows = 4;

  /// Scans panels [p_begin, p_end) for the scan_rows rows from slot0 (a multiple of scan_rows; row slot0 + r has
  /// rank slot0 + r and takes only columns below it; rows from row_end on take none). State of row r, lane l at
  /// [r·16 + l] of least / least_index / above: loaded, updated, stored back. Only the panel holding slot0 can
  /// have columns that are not denser than a row.
  void scan(std::size_t slot0, std::size_t row_end, std::size_t p_begin, std::size_t p_end,
            const lane_index* column_index, T* least, lane_index* least_index,
            T* above) const noexcept requires scan_nearest {
    constexpr std::size_t R = scan_rows;
    const bool fresh = p_begin == 0;  // no state yet: start from +∞ and no index instead of loading
    const vector_type infinity = V::set1(std::numeric_limits<T>::infinity());
    vector_type none = V::zero();
    if (fresh) {
      alignas(64) lane_index all_none[density_lanes];
      std::fill_n(all_none, density_lanes, std::numeric_limits<lane_index>::max());
      none = V::load_bits(all_none);
    }
    vector_type b[R][vectors], a[R][vectors], id[R][vectors];
#pragma GCC unroll 16
    for (std::size_t r = 0; r < R; ++r) {
#pragma GCC unroll 16
      for (std::size_t v = 0; v < vectors; ++v) {
        b[r][v] = fresh ? infinity : V::load(least + r * density_lanes + v * width);
        a[r][v] = fresh ? infinity : V::load(above + r * density_lanes + v * width);
        id[r][v] = fresh ? none : V::load_bits(least_index + r * density_lanes + v * width);
      }
    }
    // Panels p … p + Panels − 1 at once, for enough independent sums (the lane state does not depend on the order
    // in which the candidates arrive). Measured at n = 4096, d = 128, float: 1 panel (4 sums, FMA-latency bound)
    // +32 % against the previous kernel, 2 panels +12 %, 3 panels +5 %.
    auto step = [&]<bool Edge, std::size_t Panels>(std::size_t p) {
      vector_type candidate[Panels * vectors];
#pragma GCC unroll 16
      for (std::size_t c = 0; c < Panels * vectors; ++c) {
        candidate[c] = V::load_bits(column_index + p * density_lanes + c * width);
      }
      compute_rows<R, false, Panels>(slot0, p, [&](std::size_t r, std::size_t c, vector_type s) {
        const std::size_t v = c % vectors;
        auto valid = V::all();
        if constexpr (Edge) {
          const std::size_t first = p * density_lanes + c * width;  // rank of the register's first column
          const std::size_t rank = slot0 + r;
          const std::size_t count = rank >= row_end || rank <= first ? 0 : std::min(width, rank - first);
          if (count == 0) return;
          if (count < width) valid = V::lanes_below(count);
        }
        const auto lt = V::both(V::less(s, b[r][v]), valid);
        const auto gt = V::both(V::less(b[r][v], s), valid);
        const auto eq = V::both(V::equal(s, b[r][v]), valid);
        a[r][v] = V::select(lt, b[r][v], V::select(gt, V::min(a[r][v], s), a[r][v]));
        id[r][v] = V::select(lt, candidate[c], V::select(eq, V::min_bits(id[r][v], candidate[c]), id[r][v]));
        b[r][v] = V::select(lt, s, b[r][v]);
      });
    };
    const std::size_t edge_panel = slot0 / density_lanes;
    const std::size_t full_end = std::min(p_end, edge_panel);
    std::size_t p = p_begin;
    for (; p + 3 <= full_end; p += 3) step.template operator()<false, 3>(p);  // 12 sums beside the 12 state registers
    for (; p + 2 <= full_end; p += 2) step.template operator()<false, 2>(p);
    if (p < full_end) step.template operator()<false, 1>(p);
    if (p_begin <= edge_panel && edge_panel < p_end) step.template operator()<true, 1>(edge_panel);
#pragma GCC unroll 16
    for (std::size_t r = 0; r < R; ++r) {
#pragma GCC unroll 16
      for (std::size_t v = 0; v < vectors; ++v) {
        V::store(least + r * density_lanes + v * width, b[r][v]);
        V::store(above + r * density_lanes + v * width, a[r][v]);
        V::store_bits(least_index + r * density_lanes + v * width, id[r][v]);
      }
    }
  }

  /// The end of a row's scan (16 lanes of least / least_index / above): δ* = the least rounded distance, j = the
  /// least index at it over the lanes; returns false when the row must be rescanned (a lane's `above` rounds
  /// to δ* as well).
  static bool finish_scan(const T* least, const lane_index* least_index, const T* above, T& distance,
                          lane_index& index) noexcept requires scan_nearest {
    vector_type root[vectors];
    vector_type smallest = V::zero();
#pragma GCC unroll 16
    for (std::size_t v = 0; v < vectors; ++v) {
      const vector_type x = V::load(least + v * width);
      root[v] = Squared ? x : V::sqrt(x);
      smallest = v == 0 ? root[v] : V::min(smallest, root[v]);
    }
    const T d = V::reduce_min(smallest);
    const vector_type dv = V::set1(d);
    lane_index j = std::numeric_limits<lane_index>::max();
    bool open = false;
#pragma GCC unroll 16
    for (std::size_t v = 0; v < vectors; ++v) {
      j = std::min(
          j, static_cast<lane_index>(V::reduce_min_bits(V::equal(root[v], dv), V::load_bits(least_index + v * width))));
      const vector_type x = V::load(above + v * width);
      open |= V::any(V::equal(Squared ? x : V::sqrt(x), dv));
    }
    distance = d;
    index = j;
    return !open;
  }
  [[nodiscard]] std::size_t dimension() const noexcept { return d_; }

  // ---- the density pass's off-diagonal micro-blocks with the row lanes in registers (AVX-512) ----
  static constexpr bool accumulate_fused = scan_nearest;
  /// Rows per step: their 16 row lanes (two registers of doubles each) stay in registers across the panels.
  static constexpr std::size_t accumulate_rows = 8;

  /// For the 16 rows from row0 (all below n) against tile panels [p_begin, p_end) (global panel = panel0 + p; the
  /// last one's columns from last_columns on are padding and count nothing), in ascending p: row_lanes[r·16 + l] += c
  /// and column_lanes[p·256 + r·16 + l] += c with c = contribution(double(δ)) — the same additions in the same order as
  /// add_contributions after block(), with neither the distances nor the row lanes going through memory. `contribution`
  /// maps a register of doubles.
  template <class Contribution, class D = simd::Vec<double>>  // D a parameter: only instantiated on AVX-512
  void accumulate(std::size_t row0, std::size_t panel0, std::size_t p_begin, std::size_t p_end,
                  std::size_t last_columns, double* row_lanes, double* column_lanes,
                  const Contribution& contribution) const noexcept requires accumulate_fused {
    constexpr std::size_t R = accumulate_rows;
    constexpr std::size_t L = density_lanes;
    constexpr std::size_t W = D::width;
    constexpr std::size_t DV = L / W;  // registers of doubles per 16 lanes
    // The last panel's columns from last_columns on are padding: their contributions become +0.0, which leaves
    // every accumulator's bits as they are (as in add_contributions_masked).
    typename D::mask keep[DV];
    for (std::size_t v = 0; v < DV; ++v) {
      const std::size_t first = v * W;
      keep[v] = last_columns >= first + W ? D::all()
                : last_columns > first    ? D::lanes_below(last_columns - first)
                                          : typename D::mask{};
    }
    for (std::size_t h = 0; h < L; h += R) {
      typename D::type lanes[R][DV];
#pragma GCC unroll 16
      for (std::size_t r = 0; r < R; ++r) {
#pragma GCC unroll 16
        for (std::size_t v = 0; v < DV; ++v) lanes[r][v] = D::load(row_lanes + (h + r) * L + v * W);
      }
      auto step = [&]<bool Edge>(std::size_t p) {
        double* columns = column_lanes + p * L * L + h * L;
        const auto add = [&](std::size_t r, std::size_t v, typename D::type c) {
          if constexpr (Edge) c = D::select(keep[v], c, D::zero());
          lanes[r][v] = D::add(lanes[r][v], c);
          D::store(columns + r * L + v * W, D::add(D::load(columns + r * L + v * W), c));
        };
        compute_rows<R, !Squared>(row0 + h, panel0 + p, [&](std::size_t r, std::size_t, vector_type distance) {
          typename D::type low, high;  // the 16 floats as two registers of doubles
          V::widen(distance, low, high);
          add(r, 0, contribution(low));
          add(r, 1, contribution(high));
        });
      };
      const std::size_t full_end = last_columns < L ? p_end - 1 : p_end;
      for (std::size_t p = p_begin; p < full_end; ++p) step.template operator()<false>(p);
      if (full_end < p_end) step.template operator()<true>(full_end);
#pragma GCC unroll 16
      for (std::size_t r = 0; r < R; ++r) {
#pragma GCC unroll 16
        for (std::size_t v = 0; v < DV; ++v) D::store(row_lanes + (h + r) * L + v * W, lanes[r][v]);
      }
    }
  }

 private:
  std::size_t n_;
  std::size_t d_;
  std::vector<T> data_;
};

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

// ---- the density pass -------------------------------------------------------------------------------

/// row[e] += c and column[e] += c for c = contribution(double(distance[e])), e < Count (vectorisable: no aliasing).
template <std::size_t Count, class Value, class Policy>
inline void add_contributions(const Value* __restrict distance, double* __restrict row, double* __restrict column,
                              const Policy& policy) {
  for (std::size_t e = 0; e < Count; ++e) {
    const double c = static_cast<double>(policy.contribution(static_cast<double>(distance[e])));
    row[e] += c;
    column[e] += c;
  }
}

/// add_contributions for a micro-block at the data's edge, or the diagonal micro-block of a group (rows only):
/// entry (r, l) counts iff r < rows_used, l < columns_used and, when Diagonal, r ≠ l; rows from rows_used on are
/// not touched. The policy sees only real pairs' distances (an entry that does not count is given distance[0]'s),
/// and an entry that does not count adds +0.0, which keeps its accumulator's bits: an accumulator starts at +0.0
/// and a sum of doubles that starts at +0.0 is never −0.0 under round-to-nearest, so x + (+0.0) = x.
/// Branch-free, so it vectorises like add_contributions.
template <std::size_t Rows, bool Diagonal, class Value, class Policy>
inline void add_contributions_masked(const Value* __restrict distance, std::size_t rows_used, std::size_t columns_used,
                                     double* __restrict row, double* __restrict column, const Policy& policy) {
  constexpr std::size_t L = density_lanes;
  // The selects are done on the bits: GCC will not if-convert a select between doubles that may trap (signalling
  // NaNs, under its default -ftrapping-math), and this loop is hot for small inputs.
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  const std::uint64_t safe = bits(static_cast<double>(distance[0]));
  for (std::size_t r = 0; r < rows_used; ++r) {
    double* __restrict row_r = row + r * L;
    const Value* __restrict dist = distance + r * L;
    for (std::size_t l = 0; l < L; ++l) {
      const bool use = (l < columns_used) & (!Diagonal | (l != r));
      const std::uint64_t keep = use ? ~std::uint64_t{0} : std::uint64_t{0};
      const double value = std::bit_cast<double>((bits(static_cast<double>(dist[l])) & keep) | (safe & ~keep));
      const double add = std::bit_cast<double>(bits(static_cast<double>(policy.contribution(value))) & keep);
      row_r[l] += add;
      if constexpr (!Diagonal) column[r * L + l] += add;
    }
  }
}

/// The contribution of a density policy on a register of doubles, bit for bit the scalar one, for the policies
/// that have it (the others take the scalar loop of add_contributions).
template <class Policy>
struct vector_contribution {
  static constexpr bool available = false;
};
#if defined(__AVX512F__) && !defined(CAIRN_DETAIL_DENSITY_SCALAR)
template <>
struct vector_contribution<InverseSum> {
  static constexpr bool available = true;
  static __m512d apply(__m512d distance) noexcept { return distance; }
};
template <>
struct vector_contribution<SumInverse> {
  static constexpr bool available = true;
  static __m512d apply(__m512d distance) noexcept {  // δ > 0 ? 1 / δ : 0, as SumInverse::contribution
    using D = simd::Vec<double>;
    const auto positive = D::less(D::zero(), distance);
    return D::select(positive, D::div(D::set1(1.0), D::select(positive, distance, D::set1(1.0))), D::zero());
  }
};
#endif

/// sum[i] = Σ_{j≠i} policy.contribution(δ(i, j)) in the canonical order. With blocks of 128 points:
///   sum[i] = (…((0 + P(i,0)) + P(i,1)) … + P(i,last))     (every block, ascending),
///   P(i,J) = lane_tree(lane), lane[l] = sequential double sum, over j ∈ J with j ≡ l (mod 16), j ≠ i, in
///            ascending j, of contribution(double(δ(min(i,j), max(i,j)))).
/// The order does not depend on i's own block, so exact duplicates (whose lanes hold the same terms) get bit-equal
/// sums wherever they are. Each unordered pair is evaluated once. Work unit I is the tile row (I, J ≥ I): it
/// computes P(i, J) for the rows of block I and P(j, I) for every later column j, into buffers. Units are claimed
/// in ascending order and retired strictly in that order (adding the buffered P(j, I) to the later rows' sums,
/// then P(i, I), P(i, I+1), … to the rows of I), so the sums do not depend on the scheduling. No barrier: a unit
/// waits only when it runs `window` units ahead of the oldest unfinished one.
/// O(n²) evaluations; memory O(n) + 2·window·n doubles + per-thread scratch (~35 KB of stack).
template <class Source, class Policy>
std::vector<double> canonical_density_sums(const Source& source, std::size_t n, const Policy& policy, int threads) {
  constexpr std::size_t L = density_lanes;
  constexpr std::size_t B = density_block;
  constexpr std::size_t R = Source::rows;
  using value_type = typename Source::value_type;
  std::vector<double> sum(n, 0.0);  // P(i, 0) + … + P(i, J) once units 0 … J have retired
  const std::size_t units = block_count(n, B);
  // Units in flight at most: enough that a thread delayed on one unit does not stall the others at once.
  const std::size_t window = std::min<std::size_t>(units, threads <= 1 ? 1 : 2 * static_cast<std::size_t>(threads) + 1);
  std::vector<std::vector<double>> later(window);  // unit I's P(j, I) for j ≥ (I + 1)·B, at [j − (I + 1)·B]
  std::vector<std::vector<double>> own(window);    // unit I's P(i, J) for its rows i, at [(J − I)·B + i − I·B]

  // Tile (I, J ≥ I): writes P(i, J) to rows_out[i − i_begin] for the rows of I; for J > I, P(j, I) to
  // columns_out[j − j_begin].
  auto tile = [&](std::size_t I, std::size_t J, double* rows_out, double* columns_out) {
    const bool diagonal = I == J;
    const std::size_t i_begin = I * B;
    const std::size_t j_begin = J * B;
    const std::size_t groups = block_count(std::min(n, i_begin + B) - i_begin, L);
    const std::size_t panels = block_count(std::min(n, j_begin + B) - j_begin, L);
    alignas(64) double row_lanes[L * L];            // lanes of the 16 rows of the current group
    alignas(64) double column_lanes[B / L][L * L];  // [panel][row lane][column]: lanes of the tile's columns
    alignas(64) value_type distance[L * L];
    for (std::size_t p = 0; p < panels; ++p) std::fill_n(column_lanes[p], L * L, 0.0);

    for (std::size_t g = 0; g < groups; ++g) {
      const std::size_t row0 = i_begin + g * L;
      if (diagonal) {
        // Rows of group g already have their terms from earlier groups, in column_lanes[g] (transposed).
        for (std::size_t r = 0; r < L; ++r)
          for (std::size_t l = 0; l < L; ++l) row_lanes[l * L + r] = column_lanes[g][r * L + l];
        // The group against itself: each lane gets its one term; δ(min, max) from the upper triangle, the
        // self-pairs and the padding masked out (given the self distance, so the policy sees a real distance).
        for (std::size_t r0 = 0; r0 < L; r0 += R) source.block(row0 + r0, row0 / L, distance + r0 * L);
        if constexpr (!Source::symmetric) {
          for (std::size_t r = 1; r < L; ++r)
            for (std::size_t l = 0; l < r; ++l) distance[r * L + l] = distance[l * L + r];
        }
        const std::size_t used = std::min(L, n - row0);
        add_contributions_masked<L, true>(distance, used, used, row_lanes, nullptr, policy);
      } else {
        std::fill_n(row_lanes, L * L, 0.0);
      }
      std::size_t p_first = diagonal ? g + 1 : 0;
      if constexpr (requires { requires Source::accumulate_fused; } && vector_contribution<Policy>::available) {
        if (source.uses_register_kernels()) {
          // A group whose 16 rows are real points: the fused kernel (the last panel may be partial).
          if (row0 + L <= n && p_first < panels) {
            const std::size_t last_columns = std::min(L, n - (j_begin + (panels - 1) * L));
            source.accumulate(row0, j_begin / L, p_first, panels, last_columns, row_lanes, column_lanes[0],
                              [](auto x) { return vector_contribution<Policy>::apply(x); });
            p_first = panels;
          }
        }
      }
      for (std::size_t p = p_first; p < panels; ++p) {
        const std::size_t column0 = j_begin + p * L;
        const bool edge = row0 + L > n || column0 + L > n;
        double* columns = column_lanes[p];
        for (std::size_t r0 = 0; r0 < L; r0 += R) {
          source.block(row0 + r0, column0 / L, distance);
          if (!edge) {
            add_contributions<R * L>(distance, row_lanes + r0 * L, columns + r0 * L, policy);
          } else {
            if (row0 + r0 >= n) break;  // only padding rows from here
            add_contributions_masked<R, false>(distance, std::min(R, n - row0 - r0), std::min(L, n - column0),
                                               row_lanes + r0 * L, columns + r0 * L, policy);
          }
        }
      }
      // P(i, J) = lane_tree of each row.
      for (std::size_t r = 0; r < L && row0 + r < n; ++r) rows_out[g * L + r] = lane_tree(row_lanes + r * L);
    }
    if (!diagonal) {
      for (std::size_t p = 0; p < panels; ++p) {
        lane_tree_columns(column_lanes[p]);
        for (std::size_t l = 0; l < L && j_begin + p * L + l < n; ++l) columns_out[p * L + l] = column_lanes[p][l];
      }
    }
  };

  std::mutex mutex;
  std::condition_variable retired_changed;
  std::size_t retired = 0;  // units 0 … retired−1 are folded into sum
  std::vector<unsigned char> done(units, 0);
  bool failed = false;
  std::atomic<std::size_t> next{0};

  auto retire = [&](std::size_t U) {  // called in ascending U, under the mutex
    const std::size_t first_later = (U + 1) * B;
    const double* buffer = later[U % window].data();
    for (std::size_t j = first_later; j < n; ++j) sum[j] += buffer[j - first_later];
    const double* mine = own[U % window].data();
    const std::size_t rows = std::min(n, first_later) - U * B;
    for (std::size_t J = U; J < units; ++J, mine += B) {
      for (std::size_t r = 0; r < rows; ++r) sum[U * B + r] += mine[r];
    }
  };

  parallel_for(
      units,
      [&](std::size_t) {
        const std::size_t I = next.fetch_add(1);  // claimed in ascending order, whatever order parallel_for runs
        {
          std::unique_lock lock(mutex);
          retired_changed.wait(lock, [&] { return failed || I < retired + window; });
          if (failed) return;
        }
        try {
          std::vector<double>& buffer = later[I % window];
          buffer.resize(n - std::min(n, (I + 1) * B));
          std::vector<double>& rows = own[I % window];
          rows.resize((units - I) * B);
          for (std::size_t J = I; J < units; ++J) {
            tile(I, J, rows.data() + (J - I) * B, J > I ? buffer.data() + (J - I - 1) * B : nullptr);
          }
        } catch (...) {
          {
            std::lock_guard lock(mutex);
            failed = true;
          }
          retired_changed.notify_all();
          throw;
        }
        {
          std::lock_guard lock(mutex);
          done[I] = 1;
          while (retired < units && done[retired]) retire(retired++);
        }
        retired_changed.notify_all();
      },
      threads);
  return sum;
}

// ---- the parent pass --------------------------------------------------------------------------------

/// f(slot_begin, slot_end) for each row block of 128 of `rows` rows on `threads` threads, the last (largest in
/// the parent pass's triangle) first. The blocks are independent.
template <class F>
void for_each_row_block(std::size_t rows, int threads, const F& f) {
  const std::size_t blocks = block_count(rows, density_block);
  parallel_for(
      blocks,
      [&](std::size_t b) {
        const std::size_t begin = (blocks - 1 - b) * density_block;
        f(begin, std::min(rows, begin + density_block));
      },
      threads);
}

/// Lane-wise best[l], index[l] = min of (best[l], index[l]) and (distance[l], candidate[l]) in the order
/// (distance, index), for the lanes l < valid of 16 (the others are left alone). SIMD where the target has it;
/// exact ties take the scalar rule. Partial: valid may be below 16 (the lanes from valid on are masked off).
template <bool Partial, class T, class Index>
inline void update_nearest(const T* distance, const Index* candidate, T* best, Index* index,
                           std::size_t valid = density_lanes) noexcept {
  using V = simd::Vec<T>;
  auto scalar = [&](std::size_t l) {
    if (l < valid && (distance[l] < best[l] || (distance[l] == best[l] && candidate[l] < index[l]))) {
      best[l] = distance[l];
      index[l] = candidate[l];
    }
  };
  if constexpr (V::width > 1 && sizeof(Index) == sizeof(T)) {
    for (std::size_t v = 0; v < density_lanes; v += V::width) {
      if (Partial && v >= valid) break;
      const auto d = V::load(distance + v);
      const auto b = V::load(best + v);
      if (V::any(V::equal(d, b))) {
        for (std::size_t l = v; l < v + V::width; ++l) scalar(l);
        continue;
      }
      auto take = V::less(d, b);
      if constexpr (Partial) {
        if (v + V::width > valid) take = V::both(take, V::lanes_below(valid - v));
      }
      V::store(best + v, V::select(take, d, b));
      V::store_bits(index + v, V::select(take, V::load_bits(candidate + v), V::load_bits(index + v)));
    }
  } else {
    for (std::size_t l = 0; l < density_lanes; ++l) scalar(l);
  }
}

/// For row slots 0 … rows−1 whose ranks rank_of(slot) ascend, and the points in density order as columns
/// (column q = the point of rank q, index[q] its original index): for each row, the argmin over ranks
/// q < rank_of(slot) of (δ(row, q), index[q]) lexicographically — the nearest denser point, ties to the lower
/// original index — written to parent[index[rank]] and edge[index[rank]]. block(slot0, panel, out) gives the
/// distances of `R` row slots against a column panel. The minimum of a total order does not depend on the
/// visiting order, so the result is the same for any thread count. Row blocks are independent (largest first).
/// Blocks on the triangle's edge (the diagonal panel, the last partial group) mask the columns that are not
/// denser in registers.
/// fused.operator()<Partial>(slot0, panel, column_index, best, best_index, valid), when fused is not nullptr,
/// does block + update in one step (see PackedEuclidean::nearest).
template <std::size_t R, class Value, class Block, class RankOf, class Fused = std::nullptr_t>
void nearest_denser_rows(std::size_t rows, const RankOf& rank_of, const Block& block, std::size_t n,
                         const std::size_t* index, int threads, std::vector<std::size_t>& parent,
                         std::vector<double>& edge, const Fused& fused = nullptr) {
  static constexpr std::size_t L = density_lanes;
  static constexpr std::size_t B = density_block;
  using lane_index = lane_index_t<Value>;
  static constexpr lane_index none = std::numeric_limits<lane_index>::max();
  static constexpr Value infinity = std::numeric_limits<Value>::infinity();
  for_each_row_block(rows, threads, [&](const std::size_t slot_begin, const std::size_t slot_end) {
    const std::size_t groups = block_count(slot_end - slot_begin, L);
    alignas(64) Value best[B * L];
    alignas(64) lane_index best_index[B * L];
    alignas(64) Value distance[L * L];
    alignas(64) lane_index column_index[L];
    std::fill_n(best, groups * L * L, infinity);  // the rows of the block's groups
    std::fill_n(best_index, groups * L * L, none);
    const std::size_t panels = block_count(rank_of(slot_end - 1), L);  // columns of rank < the highest row rank
    for (std::size_t p = 0; p < panels; ++p) {
      const std::size_t column0 = p * L;
      for (std::size_t l = 0; l < L; ++l) {
        column_index[l] = column0 + l < n ? static_cast<lane_index>(index[column0 + l]) : none;
      }
      for (std::size_t g = 0; g < groups; ++g) {
        const std::size_t slot0 = slot_begin + g * L;
        const std::size_t last = std::min(slot_end, slot0 + L) - 1;
        if (column0 >= rank_of(last)) continue;  // no row of the group has a candidate in this panel
        const bool edge_block = slot0 + L > slot_end || column0 + L > rank_of(slot0);
        if constexpr (!std::is_same_v<Fused, std::nullptr_t>) {
          for (std::size_t r0 = 0; r0 < L; r0 += R) {
            Value* row_best = best + (slot0 + r0 - slot_begin) * L;
            lane_index* row_best_index = best_index + (slot0 + r0 - slot_begin) * L;
            if (!edge_block) {
              fused.template operator()<false>(slot0 + r0, p, column_index, row_best, row_best_index, nullptr);
            } else {
              std::size_t valid[R];  // columns denser than each row (none for the rows past the block)
              for (std::size_t r = 0; r < R; ++r) {
                const std::size_t slot = slot0 + r0 + r;
                const std::size_t rank = slot < slot_end ? rank_of(slot) : 0;
                valid[r] = rank > column0 ? std::min(L, rank - column0) : 0;
              }
              fused.template operator()<true>(slot0 + r0, p, column_index, row_best, row_best_index, valid);
            }
          }
          continue;
        }
        for (std::size_t r0 = 0; r0 < L; r0 += R) {
          block(slot0 + r0, p, distance);
          for (std::size_t r = 0; r < R; ++r) {
            const std::size_t slot = slot0 + r0 + r;
            if (slot >= slot_end) break;
            Value* lane_best = best + (slot - slot_begin) * L;
            lane_index* lane_best_index = best_index + (slot - slot_begin) * L;
            const Value* dist = distance + r * L;
            if (!edge_block) {
              update_nearest<false>(dist, column_index, lane_best, lane_best_index);
            } else {
              const std::size_t rank = rank_of(slot);  // only the columns denser than this row
              if (rank > column0) {
                update_nearest<true>(dist, column_index, lane_best, lane_best_index, std::min(L, rank - column0));
              }
            }
          }
        }
      }
    }
    for (std::size_t slot = slot_begin; slot < slot_end; ++slot) {
      const std::size_t rank = rank_of(slot);
      if (rank == 0) continue;
      const Value* lane_best = best + (slot - slot_begin) * L;
      const lane_index* lane_best_index = best_index + (slot - slot_begin) * L;
      Value d = lane_best[0];
      lane_index j = lane_best_index[0];
      for (std::size_t l = 1; l < L; ++l) {
        if (lane_best[l] < d || (lane_best[l] == d && lane_best_index[l] < j)) {
          d = lane_best[l];
          j = lane_best_index[l];
        }
      }
      parent[index[rank]] = static_cast<std::size_t>(j);
      edge[index[rank]] = static_cast<double>(d);
    }
  });
}

/// The parent pass on squared keys (PackedEuclidean with scan_nearest; the same result as nearest_denser_rows).
/// The rule is argmin over denser q of (δ(row, q), index[q]) with δ the rounded root of the squared distance s.
/// The root is monotone, so each (row, lane) keeps only: the least s (`least`), the least index among the
/// candidates at exactly that s, and the least s strictly above it (`above`) — all independent of the visiting
/// order. At the end of a row: δ* = min over lanes of root(least); the answer is the least index over the lanes
/// with root(least) = δ*, unless some lane has root(above) = δ* too (two different squared distances with the
/// same rounded root, one of which is not its lane's least): then the row is rescanned with the exact rule on
/// rounded distances. Rows are scanned scan_rows at a time with their state in registers across a chunk of
/// panels sized to stay in L2; row blocks of 128 are independent (largest first).
template <class T, bool Squared>
void nearest_denser_scan(const PackedEuclidean<T, Squared>& source, std::size_t n, const std::size_t* index,
                         int threads, std::vector<std::size_t>& parent, std::vector<double>& edge) {
  using Source = PackedEuclidean<T, Squared>;
  using lane_index = typename Source::lane_index;
  static constexpr std::size_t L = density_lanes;
  static constexpr std::size_t B = density_block;
  static constexpr std::size_t R = Source::scan_rows;
  static constexpr lane_index none = std::numeric_limits<lane_index>::max();
  static constexpr T infinity = std::numeric_limits<T>::infinity();
  std::vector<lane_index> column_index(block_count(n, L) * L, none);
  for (std::size_t q = 0; q < n; ++q) column_index[q] = static_cast<lane_index>(index[q]);
  // Panels per chunk: their packed columns (16·d scalars each) take at most 256 KiB.
  const std::size_t chunk = std::max<std::size_t>(1, (std::size_t{256} << 10) / (L * source.dimension() * sizeof(T)));
  for_each_row_block(n, threads, [&](const std::size_t slot_begin, const std::size_t slot_end) {
    const std::size_t steps = block_count(slot_end - slot_begin, R);
    alignas(64) T least[B * L];
    alignas(64) T above[B * L];
    alignas(64) lane_index least_index[B * L];
    // The first chunk starts each row's state in registers; a row that no chunk scans (rank 0) is skipped below.
    const std::size_t panels = block_count(slot_end - 1, L);  // columns of rank < the highest row rank
    for (std::size_t c0 = 0; c0 < panels; c0 += chunk) {
      const std::size_t c1 = std::min(panels, c0 + chunk);
      for (std::size_t m = 0; m < steps; ++m) {
        const std::size_t slot0 = slot_begin + m * R;
        const std::size_t last = std::min(slot_end, slot0 + R) - 1;  // the step's highest real row
        const std::size_t p_end = std::min(c1, block_count(last, L));
        if (c0 >= p_end) continue;
        const std::size_t at = m * R * L;
        source.scan(slot0, slot_end, c0, p_end, column_index.data(), least + at, least_index + at, above + at);
      }
    }
    for (std::size_t slot = std::max<std::size_t>(slot_begin, 1); slot < slot_end; ++slot) {
      const std::size_t at = (slot - slot_begin) * L;
      T d;
      lane_index j;
      const bool open = !Source::finish_scan(least + at, least_index + at, above + at, d, j);
      if (open) {  // rare: the exact rule over the row's rounded distances
        alignas(64) T distance[L * L];
        const std::size_t row0 = slot / Source::rows * Source::rows;
        d = infinity;
        j = none;
        for (std::size_t p = 0; p * L < slot; ++p) {
          source.block(row0, p, distance);
          for (std::size_t l = 0; l < L && p * L + l < slot; ++l) {
            const T x = distance[(slot - row0) * L + l];
            const lane_index c = column_index[p * L + l];
            if (x < d || (x == d && c < j)) {
              d = x;
              j = c;
            }
          }
        }
      }
      parent[index[slot]] = static_cast<std::size_t>(j);
      edge[index[slot]] = static_cast<double>(d);
    }
  });
}

/// nearest_denser_rows for every point, the source in density order serving as rows and columns.
/// O(n²/2) evaluations.
template <class Source>
void nearest_denser(const Source& source, std::size_t n, const std::size_t* index, int threads,
                    std::vector<std::size_t>& parent, std::vector<double>& edge) {
  using value_type = typename Source::value_type;
  const auto rank_of = [](std::size_t slot) { return slot; };
  const auto block = [&](std::size_t slot0, std::size_t panel, value_type* out) { source.block(slot0, panel, out); };
  if constexpr (requires { requires Source::scan_nearest; }) {
    if (source.uses_register_kernels()) {
      nearest_denser_scan(source, n, index, threads, parent, edge);
      return;
    }
  }
  if constexpr (requires { requires Source::fused_nearest; }) {
    const auto fused = [&]<bool Partial>(std::size_t slot0, std::size_t panel,
                                         const lane_index_t<value_type>* candidate, value_type* best,
                                         lane_index_t<value_type>* best_index, const std::size_t* valid) {
      source.template nearest<Partial>(slot0, panel, candidate, best, best_index, valid);
    };
    nearest_denser_rows<Source::rows, value_type>(n, rank_of, block, n, index, threads, parent, edge, fused);
  } else {
    nearest_denser_rows<Source::rows, value_type>(n, rank_of, block, n, index, threads, parent, edge);
  }
}

}  // namespace cairn::detail
