// PackedEuclidean: points packed in panels of 16 lanes and their Euclidean distances by SIMD register kernels,
// one copy per instruction set (cairn::detail::<isa>::PackedEuclidean, see foreach_kernel_isa.hpp). Includes
// every copy; with CAIRN_KERNEL_NS defined (by foreach_kernel_isa.hpp) it is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CORE_DETAIL_PACKED_EUCLIDEAN_HPP)
#define CAIRN_CORE_DETAIL_PACKED_EUCLIDEAN_HPP

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "cairn/core/detail/distance_panels.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/core/parallel.hpp"

#define CAIRN_KERNEL_BODY "cairn/core/detail/packed_euclidean.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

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
    compute(row0, panel, [&](std::size_t r, std::size_t v, vector_type distance) CAIRN_KERNEL_LAMBDA {
      V::store(out + r * density_lanes + v * width, distance);
    });
  }

  /// The parent pass's update — update_nearest for each of the `rows` rows against the panel — without a trip
  /// through memory: best / best_index hold the rows' 16 lane-wise bests, row r at [r·16]. With Partial, row r
  /// takes only its first valid[r] columns (0 … 16). The rule is update_nearest's, written out again on purpose:
  /// one helper shared by both was measurably slower end to end on the scene (docs/density_tree.md); keep the two
  /// in step.
  static constexpr bool fused_nearest = V::width > 1;
  template <bool Partial, class Index>
  void nearest(std::size_t row0, std::size_t panel, const Index* candidate, T* best, Index* best_index,
               const std::size_t* valid = nullptr) const noexcept requires(sizeof(Index) == sizeof(T)) {
    compute(row0, panel, [&](std::size_t r, std::size_t v, vector_type d) CAIRN_KERNEL_LAMBDA {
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
    // in which the candidates arrive): one panel at a time is bound by the FMA latency (docs/density_tree.md has the
    // panel-count measurements).
    auto step = [&]<bool Edge, std::size_t Panels>(std::size_t p) CAIRN_KERNEL_LAMBDA {
      vector_type candidate[Panels * vectors];
#pragma GCC unroll 16
      for (std::size_t c = 0; c < Panels * vectors; ++c) {
        candidate[c] = V::load_bits(column_index + p * density_lanes + c * width);
      }
      compute_rows<R, false, Panels>(slot0, p, [&](std::size_t r, std::size_t c, vector_type s) CAIRN_KERNEL_LAMBDA {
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
  template <class Contribution, class D = simd::Vec<double> >  // D a parameter: only instantiated on AVX-512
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
      auto step = [&]<bool Edge>(std::size_t p) CAIRN_KERNEL_LAMBDA {
        double* columns = column_lanes + p * L * L + h * L;
        const auto add = [&](std::size_t r, std::size_t v, typename D::type c) CAIRN_KERNEL_LAMBDA {
          if constexpr (Edge) c = D::select(keep[v], c, D::zero());
          lanes[r][v] = D::add(lanes[r][v], c);
          D::store(columns + r * L + v * W, D::add(D::load(columns + r * L + v * W), c));
        };
        compute_rows<R, !Squared>(row0 + h, panel0 + p,
                                  [&](std::size_t r, std::size_t, vector_type distance) CAIRN_KERNEL_LAMBDA {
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

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
