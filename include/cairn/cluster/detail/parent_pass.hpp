// The parent pass of the density tree (Mundhenk et al. 2004, §2.2): each point's nearest denser neighbour over
// the triangle of denser candidates, ties to the lower index, the same for any thread count. One copy per
// instruction set (cairn::detail::<isa>::nearest_denser, see foreach_kernel_isa.hpp); with CAIRN_KERNEL_NS
// defined this file is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CLUSTER_DETAIL_PARENT_PASS_HPP)
#define CAIRN_CLUSTER_DETAIL_PARENT_PASS_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "cairn/core/detail/distance_panels.hpp"
#include "cairn/core/detail/packed_euclidean.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/core/parallel.hpp"

#define CAIRN_KERNEL_BODY "cairn/cluster/detail/parent_pass.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

/// f(slot_begin, slot_end) for each row block of 128 of `rows` rows on `threads` threads, the last (largest in
/// the parent pass's triangle) first. The blocks are independent.
template <class F>
void for_each_row_block(std::size_t rows, int threads, const F& f) {
  const std::size_t blocks = block_count(rows, density_block);
  parallel_for(
      blocks,
      [&](std::size_t b) CAIRN_KERNEL_LAMBDA {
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
  auto scalar = [&](std::size_t l) CAIRN_KERNEL_LAMBDA {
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
  for_each_row_block(rows, threads, [&](const std::size_t slot_begin, const std::size_t slot_end) CAIRN_KERNEL_LAMBDA {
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
  for_each_row_block(n, threads, [&](const std::size_t slot_begin, const std::size_t slot_end) CAIRN_KERNEL_LAMBDA {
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
  const auto rank_of = [](std::size_t slot) CAIRN_KERNEL_LAMBDA { return slot; };
  const auto block = [&](std::size_t slot0, std::size_t panel, value_type* out)
                         CAIRN_KERNEL_LAMBDA { source.block(slot0, panel, out); };
  if constexpr (requires { requires Source::scan_nearest; }) {
    if (source.uses_register_kernels()) {
      nearest_denser_scan(source, n, index, threads, parent, edge);
      return;
    }
  }
  if constexpr (requires { requires Source::fused_nearest; }) {
    const auto fused =
        [&]<bool Partial>(std::size_t slot0, std::size_t panel, const lane_index_t<value_type>* candidate,
                          value_type* best, lane_index_t<value_type>* best_index, const std::size_t* valid)
            CAIRN_KERNEL_LAMBDA { source.template nearest<Partial>(slot0, panel, candidate, best, best_index, valid); };
    nearest_denser_rows<Source::rows, value_type>(n, rank_of, block, n, index, threads, parent, edge, fused);
  } else {
    nearest_denser_rows<Source::rows, value_type>(n, rank_of, block, n, index, threads, parent, edge);
  }
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
