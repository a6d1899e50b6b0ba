// Range queries and one-to-many scans on packed panels (packed_euclidean.hpp's layout), compiled once per
// instruction set (foreach_kernel_isa.hpp): the ε-neighbour pairs of DBSCAN, the condensed distance matrix of the
// agglomerative linkages, and Prim's minimum-spanning-tree steps for single linkage. With CAIRN_KERNEL_NS defined
// this file is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CORE_DETAIL_RANGE_QUERY_HPP)
#define CAIRN_CORE_DETAIL_RANGE_QUERY_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "cairn/core/detail/condensed_matrix.hpp"
#include "cairn/core/detail/distance_panels.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/neighbour_runs.hpp"
#include "cairn/core/detail/packed_euclidean.hpp"
#include "cairn/core/detail/projection_order.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/core/detail/square_matrix.hpp"
#include "cairn/core/parallel.hpp"

namespace cairn::detail {

/// The largest T value s with sqrt(s) ≤ limit (sqrt correctly rounded, so monotone): comparing a squared sum
/// with it gives exactly the answer of comparing its rounded square root with limit. limit ≥ 0 and finite.
template <class T>
T squared_limit(T limit) noexcept {
  T s = limit * limit;
  while (s > T(0) && std::sqrt(s) > limit) s = std::nextafter(s, T(0));
  for (;;) {
    const T up = std::nextafter(s, std::numeric_limits<T>::infinity());
    if (!(std::sqrt(up) <= limit) || up == std::numeric_limits<T>::infinity()) break;
    s = up;
  }
  return s;
}

/// The largest T value not above the double `value` (value ≥ 0 finite): for T = float, float(x) ≤ value ⟺
/// x ≤ floor_to<float>(value) for every float x.
template <class T>
T floor_to(double value) noexcept {
  T t = static_cast<T>(value);
  if (static_cast<double>(t) > value) t = std::nextafter(t, -std::numeric_limits<T>::infinity());
  return t;
}

}  // namespace cairn::detail

#define CAIRN_KERNEL_BODY "cairn/core/detail/range_query.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

namespace cairn::detail {

/// range_pairs in the copy `isa` names.
template <class T, class View>
NeighbourRuns run_range_pairs(kernel_isa isa, const View& view, T squared_limit, int threads) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, range_pairs<T>(view, squared_limit, threads))
}

/// condensed_euclidean in the copy `isa` names.
template <class View>
CondensedMatrix run_condensed_euclidean(kernel_isa isa, const View& view, int threads) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, condensed_euclidean(view, threads))
}

/// square_euclidean in the copy `isa` names.
template <class View>
SquareMatrix run_square_euclidean(kernel_isa isa, const View& view, int threads) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, square_euclidean(view, threads))
}

/// prim_sequence in the copy `isa` names.
template <class View>
void run_prim_sequence(kernel_isa isa, const View& view, std::vector<std::size_t>& from, std::vector<std::size_t>& to,
                       std::vector<double>& height) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, prim_sequence(view, from, to, height))
}

/// sqrt_in_place in the copy `isa` names.
inline void run_sqrt_in_place(kernel_isa isa, double* values, std::size_t count) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, sqrt_in_place(values, count))
}

/// first_minimum_penalised in the copy `isa` names.
inline std::size_t run_first_minimum_penalised(kernel_isa isa, const double* values, const double* penalty,
                                               std::size_t count, double& least) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, first_minimum_penalised(values, penalty, count, least))
}

/// first_minimum in the copy `isa` names.
inline std::size_t run_first_minimum(kernel_isa isa, const double* values, std::size_t count, double& least) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, first_minimum(values, count, least))
}

}  // namespace cairn::detail

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

/// Every pair {i, j}, i ≠ j, of view's points whose squared Euclidean distance (summed in T as PackedEuclidean
/// does) is ≤ squared_limit, as neighbour runs (neighbour_runs.hpp). The points are swept in the order of their
/// projection on a direction of large spread (projection_order.hpp): row group g (slots 16g … 16g+15 of that
/// order) is compared with the panels from 16g on only as far as the projections can be within the limit, so
/// the pairs skipped are exactly pairs beyond it (the bound includes every rounding). One block per row group,
/// one run [i, count, j …] per row with at least one pair (original indices, j in sweep order). Row groups run
/// in parallel; the result does not depend on the thread count. O(d·m + n·d + n log n) time for the m pairs the
/// sweep reaches (at most n²/2), O(n·d + pairs) memory (4 bytes a pair). Requires n < 2^32.
template <class T, class View>
NeighbourRuns range_pairs(const View& view, T squared_limit, int threads) {
  using V = simd::Vec<T>;
  using Packed = PackedEuclidean<T, true>;
  constexpr std::size_t L = density_lanes;
  constexpr std::size_t W = V::width;
  const std::size_t n = view.size();
  const ProjectionOrder order = projection_order(view, static_cast<double>(squared_limit),
                                                 static_cast<double>(std::numeric_limits<T>::epsilon()));
  Packed packed(n, view.dimension());
  packed.pack(view, order.index.data());
  std::vector<std::uint32_t> original(n);
  for (std::size_t s = 0; s < n; ++s) original[s] = static_cast<std::uint32_t>(order.index[s]);
  const std::size_t groups = block_count(n, L);
  NeighbourRuns runs(groups);
  const T above = std::nextafter(squared_limit, std::numeric_limits<T>::infinity());  // s ≤ limit ⟺ s < above
  parallel_for(
      groups,
      [&](std::size_t g) {
        alignas(64) T block[L * L];
        const std::size_t row0 = g * L;
        const std::size_t rows = std::min(L, n - row0);
        // The panels whose first key is within reach of the group's last key (keys ascend along the slots).
        const double bound = order.key[row0 + rows - 1] + order.reach;
        const auto last =
            static_cast<std::size_t>(std::upper_bound(order.key.begin(), order.key.end(), bound) - order.key.begin());
        const std::size_t panels = std::max(g + 1, block_count(last, L));
        // Per row: the columns found so far (written branch-free, then counted), reused across panels.
        std::vector<std::uint32_t> found[L];
        std::size_t count[L] = {};
        for (std::size_t p = g; p < panels; ++p) {
          for (std::size_t r0 = 0; r0 < L; r0 += Packed::rows) packed.block(row0 + r0, p, block + r0 * L);
          const std::size_t columns = std::min(L, n - p * L);
          for (std::size_t r = 0; r < rows; ++r) {
            const std::size_t i = row0 + r;
            const T* d = block + r * L;
            for (std::size_t v = 0; v < L; v += W) {
              if constexpr (W > 1) {
                if (!V::any(V::less(V::load(d + v), V::set1(above)))) continue;
              }
              std::vector<std::uint32_t>& out = found[r];
              if (out.size() < count[r] + W) out.resize(std::max<std::size_t>(2 * out.size(), count[r] + W + 64));
              std::uint32_t* to = out.data() + count[r];
              std::size_t k = 0;
              for (std::size_t l = v; l < v + W; ++l) {
                const std::size_t j = p * L + l;
                to[k] = original[std::min(j, n - 1)];
                k += static_cast<std::size_t>((d[l] <= squared_limit) & (j > i) & (l < columns));
              }
              count[r] += k;
            }
          }
        }
        std::size_t total = 0;
        for (std::size_t r = 0; r < rows; ++r) total += count[r] > 0 ? count[r] + 2 : 0;
        std::vector<std::uint32_t>& out = runs[g];
        out.reserve(total);
        for (std::size_t r = 0; r < rows; ++r) {
          if (count[r] == 0) continue;
          out.push_back(original[row0 + r]);
          out.push_back(static_cast<std::uint32_t>(count[r]));
          out.insert(out.end(), found[r].begin(), found[r].begin() + static_cast<std::ptrdiff_t>(count[r]));
        }
      },
      threads);
  return runs;
}

/// The condensed Euclidean distance matrix of view's points in double (SciPy's pdist layout: entry (i, j), i < j,
/// at n·i − i(i+1)/2 + j − i − 1), by PackedEuclidean<double> blocks; row groups in parallel (each entry written
/// once, so the result does not depend on the thread count). O(d·n²/2) time; n(n−1)/2 doubles.
template <class View>
CondensedMatrix condensed_euclidean(const View& view, int threads) {
  using Packed = PackedEuclidean<double, false>;
  constexpr std::size_t L = density_lanes;
  const std::size_t n = view.size();
  CondensedMatrix condensed(n);
  Packed packed(n, view.dimension());
  packed.pack(view, nullptr);
  const std::size_t groups = block_count(n, L);
  parallel_for(
      groups,
      [&](std::size_t g) {
        alignas(64) double block[L * L];
        const std::size_t row0 = g * L;
        const std::size_t rows = std::min(L, n - row0);
        for (std::size_t p = g; p < groups; ++p) {
          for (std::size_t r0 = 0; r0 < L; r0 += Packed::rows) packed.block(row0 + r0, p, block + r0 * L);
          const std::size_t columns = std::min(L, n - p * L);
          for (std::size_t r = 0; r < rows; ++r) {
            const std::size_t i = row0 + r;
            const std::size_t first = p == g ? r + 1 : 0;  // j > i
            if (first >= columns) continue;
            const std::size_t base = n * i - i * (i + 1) / 2 - i - 1 + p * L;  // + l: entry (i, 16p + l), modulo 2^64
            for (std::size_t l = first; l < columns; ++l) condensed[base + l] = block[r * L + l];
          }
        }
      },
      threads);
  return condensed;
}

/// The full symmetric Euclidean distance matrix of view's points in double, the same values as
/// condensed_euclidean's: row group g against every panel, so each task writes whole rows of its own (contiguous,
/// no shared cache lines) at twice the arithmetic; the kernel rounds δ(a, b) and δ(b, a) the same
/// (PackedEuclidean::symmetric), so the matrix is exactly symmetric. +∞ on the diagonal (what the
/// nearest-neighbour chain wants). O(d·n²) time; n × stride doubles.
template <class View>
SquareMatrix square_euclidean(const View& view, int threads) {
  using Packed = PackedEuclidean<double, false>;
  static_assert(Packed::symmetric);
  constexpr std::size_t L = density_lanes;
  const std::size_t n = view.size();
  SquareMatrix square(n);
  Packed packed(n, view.dimension());
  packed.pack(view, nullptr);
  const std::size_t groups = block_count(n, L);
  parallel_for(
      groups,
      [&](std::size_t g) {
        alignas(64) double block[L * L];
        const std::size_t row0 = g * L;
        const std::size_t rows = std::min(L, n - row0);
        for (std::size_t p = 0; p < groups; ++p) {
          for (std::size_t r0 = 0; r0 < L; r0 += Packed::rows) packed.block(row0 + r0, p, block + r0 * L);
          const std::size_t columns = std::min(L, n - p * L);
          for (std::size_t r = 0; r < rows; ++r) {
            double* row = square.row(row0 + r) + p * L;
            for (std::size_t l = 0; l < columns; ++l) row[l] = block[r * L + l];
          }
        }
        for (std::size_t r = 0; r < rows; ++r) square(row0 + r, row0 + r) = std::numeric_limits<double>::infinity();
      },
      threads);
  return square;
}

/// Prim's algorithm from point 0 on the complete Euclidean graph of view's points (distances in double),
/// recorded as SciPy's mst_single_linkage records it: step k adds the outside point `to[k]` nearest to the tree
/// (least distance, then least index), at that distance `height[k]`, with `from[k]` the point added at step
/// k − 1 (point 0 at step 0); sorted by height and relabelled this is the single-linkage dendrogram (Müllner
/// 2011, "Modern hierarchical, agglomerative clustering algorithms", MST-linkage-core). The points outside the
/// tree are kept packed in the first slots (a point joining the tree swaps with the last outside one), so step
/// k scans n − k − 1 points. O(d·n²/2) time, O(n·d) memory, one thread.
template <class View, class T = double>  // T a parameter so that V's mask operations are looked up late
void prim_sequence(const View& view, std::vector<std::size_t>& from, std::vector<std::size_t>& to,
                   std::vector<double>& height) {
  using V = simd::Vec<T>;
  using vector_type = typename V::type;
  constexpr std::size_t L = density_lanes;
  constexpr std::size_t W = V::width;
  const std::size_t n = view.size();
  const std::size_t d = view.dimension();
  from.assign(n > 0 ? n - 1 : 0, 0);
  to.assign(from.size(), 0);
  height.assign(from.size(), 0.0);
  if (n < 2) return;
  // Outside points in slots 0 … m−1 (point index[s] at slot s), panel layout of packed_euclidean.hpp.
  const std::size_t panels = block_count(n, L);
  // Free slots hold +∞ coordinates: their distances are +∞ and they never win nor change `least`.
  constexpr double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> data(panels * L * d, infinity);
  std::vector<double> least(panels * L, std::numeric_limits<double>::infinity());  // squared distance to the tree
  std::vector<std::size_t> index(n);
  std::vector<double> query(d);
  const auto at = [&](std::size_t s, std::size_t k) -> double& { return data[(s / L) * L * d + k * L + s % L]; };
  // Slot s holds point s + 1 at first (point 0 starts the tree).
  for (std::size_t s = 0; s + 1 < n; ++s) {
    index[s] = s + 1;
    for (std::size_t k = 0; k < d; ++k) at(s, k) = static_cast<double>(view.coordinate(s + 1, k));
  }
  for (std::size_t k = 0; k < d; ++k) query[k] = static_cast<double>(view.coordinate(0, k));
  std::size_t m = n - 1;  // outside points
  std::size_t x = 0;
  for (std::size_t step = 0; step + 1 < n; ++step) {
    const std::size_t used = block_count(m, L);
    vector_type smallest = V::set1(std::numeric_limits<double>::infinity());
    for (std::size_t p = 0; p < used; ++p) {
      const double* panel = data.data() + p * L * d;
      vector_type acc[L / W];
#pragma GCC unroll 16
      for (std::size_t v = 0; v < L / W; ++v) acc[v] = V::zero();
      for (std::size_t k = 0; k < d; ++k) {
        const vector_type xk = V::set1(query[k]);
#pragma GCC unroll 16
        for (std::size_t v = 0; v < L / W; ++v) {
          const vector_type t = V::sub(V::load(panel + k * L + v * W), xk);
          acc[v] = V::mul_add(t, t, acc[v]);
        }
      }
      double* best = least.data() + p * L;
#pragma GCC unroll 16
      for (std::size_t v = 0; v < L / W; ++v) {
        const vector_type b = V::load(best + v * W);
        vector_type updated;
        if constexpr (W > 1) {
          updated = V::select(V::less(acc[v], b), acc[v], b);
          smallest = V::select(V::less(updated, smallest), updated, smallest);
        } else {
          updated = acc[v] < b ? acc[v] : b;
          smallest = updated < smallest ? updated : smallest;
        }
        V::store(best + v * W, updated);
      }
    }
    alignas(64) double lanes[W];
    V::store(lanes, smallest);
    double s_min = lanes[0];
    for (std::size_t l = 1; l < W; ++l) s_min = std::min(s_min, lanes[l]);
    std::size_t chosen = m;
    for (std::size_t s = 0; s < m; ++s) {
      if (least[s] == s_min && (chosen == m || index[s] < index[chosen])) chosen = s;
    }
    const std::size_t y = index[chosen];
    from[step] = x;
    to[step] = y;
    height[step] = std::sqrt(s_min);
    for (std::size_t k = 0; k < d; ++k) query[k] = at(chosen, k);
    // Swap the last outside point into the chosen slot; the freed slot gets +∞.
    const std::size_t last = m - 1;
    for (std::size_t k = 0; k < d; ++k) {
      at(chosen, k) = at(last, k);
      at(last, k) = infinity;
    }
    least[chosen] = least[last];
    least[last] = std::numeric_limits<double>::infinity();
    index[chosen] = index[last];
    --m;
    x = y;
  }
}

/// The least of values[0 … count−1] (no NaN) in `least` and the first index holding it; count when count = 0
/// (least is then +∞). Exact (a minimum rounds nothing), so every copy returns the same.
template <class T = double>  // T a parameter so that V's mask operations are looked up late
std::size_t first_minimum(const T* values, std::size_t count, T& least) {
  using V = simd::Vec<T>;
  constexpr std::size_t W = V::width;
  T m = std::numeric_limits<T>::infinity();
  std::size_t s = 0;
  if constexpr (W > 1) {
    constexpr std::size_t U = 4;  // independent registers
    if (count >= U * W) {
      typename V::type acc[U];
      for (std::size_t u = 0; u < U; ++u) acc[u] = V::set1(m);
      for (; s + U * W <= count; s += U * W) {
        for (std::size_t u = 0; u < U; ++u) {
          const typename V::type v = V::load(values + s + u * W);
          acc[u] = V::select(V::less(v, acc[u]), v, acc[u]);
        }
      }
      alignas(64) T lanes[U * W];
      for (std::size_t u = 0; u < U; ++u) V::store(lanes + u * W, acc[u]);
      for (std::size_t l = 0; l < U * W; ++l) m = lanes[l] < m ? lanes[l] : m;
    }
  }
  for (std::size_t t = s; t < count; ++t) m = values[t] < m ? values[t] : m;
  least = m;
  for (std::size_t t = 0; t < count; ++t) {
    if (values[t] == m) return t;
  }
  return count;
}

/// values[t] ← √values[t] for t < count (correctly rounded in every copy, so the same values as std::sqrt).
template <class T = double>  // T a parameter so that V's operations are looked up late
void sqrt_in_place(T* values, std::size_t count) {
  using V = simd::Vec<T>;
  constexpr std::size_t W = V::width;
  std::size_t t = 0;
  if constexpr (W > 1) {
    for (; t + W <= count; t += W) V::store(values + t, V::sqrt(V::load(values + t)));
  }
  for (; t < count; ++t) values[t] = std::sqrt(values[t]);
}

/// first_minimum of values[t] + penalty[t] (penalty 0 or +∞: the sum is then exactly values[t] or +∞), no NaN:
/// the least in `least` and the first index holding it; count when count = 0. Exact, so every copy agrees.
template <class T = double>  // T a parameter so that V's mask operations are looked up late
std::size_t first_minimum_penalised(const T* values, const T* penalty, std::size_t count, T& least) {
  using V = simd::Vec<T>;
  constexpr std::size_t W = V::width;
  T m = std::numeric_limits<T>::infinity();
  std::size_t s = 0;
  if constexpr (W > 1) {
    constexpr std::size_t U = 4;  // independent registers
    if (count >= U * W) {
      typename V::type acc[U];
      for (std::size_t u = 0; u < U; ++u) acc[u] = V::set1(m);
      const typename V::type one = V::set1(T(1));
      for (; s + U * W <= count; s += U * W) {
        for (std::size_t u = 0; u < U; ++u) {
          // penalty·1 + value: the product is exact, so fused or not this is the exact sum value + penalty.
          const typename V::type v = V::mul_add(V::load(penalty + s + u * W), one, V::load(values + s + u * W));
          acc[u] = V::select(V::less(v, acc[u]), v, acc[u]);
        }
      }
      alignas(64) T lanes[U * W];
      for (std::size_t u = 0; u < U; ++u) V::store(lanes + u * W, acc[u]);
      for (std::size_t l = 0; l < U * W; ++l) m = lanes[l] < m ? lanes[l] : m;
    }
  }
  for (std::size_t t = s; t < count; ++t) {
    const T v = values[t] + penalty[t];
    m = v < m ? v : m;
  }
  least = m;
  for (std::size_t t = 0; t < count; ++t) {
    if (values[t] + penalty[t] == m) return t;
  }
  return count;
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
