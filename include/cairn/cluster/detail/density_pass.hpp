// The density pass of the density tree (Mundhenk et al. 2004, §2.2) as blocked tile loops shared by the generic
// path (any metric) and the fast path (packed float/double coordinates, Euclidean): densities with each pair
// evaluated once in a summation order fixed by n alone, the determinism contract documented in
// docs/density_tree.md. One copy per instruction set (cairn::detail::<isa>::canonical_density_sums, see
// foreach_kernel_isa.hpp); with CAIRN_KERNEL_NS defined this file is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CLUSTER_DETAIL_DENSITY_PASS_HPP)
#define CAIRN_CLUSTER_DETAIL_DENSITY_PASS_HPP

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cairn/cluster/density.hpp"
#include "cairn/core/detail/distance_panels.hpp"
#include "cairn/core/detail/packed_euclidean.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/core/parallel.hpp"

#define CAIRN_KERNEL_BODY "cairn/cluster/detail/density_pass.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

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
  const auto bits = [](double x) CAIRN_KERNEL_LAMBDA { return std::bit_cast<std::uint64_t>(x); };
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
/// Whether this copy's Vec<double> has the operations of the vector contributions (AVX-512).
template <class D>
inline constexpr bool has_division = requires(typename D::type a) {
  D::div(a, a);
};
inline constexpr bool has_vector_contributions = has_division<simd::Vec<double> >;
template <>
struct vector_contribution<InverseSum> {
  static constexpr bool available = has_vector_contributions;
  template <class D = simd::Vec<double> >
  static typename D::type apply(typename D::type distance) noexcept {
    return distance;
  }
};
template <>
struct vector_contribution<SumInverse> {
  static constexpr bool available = has_vector_contributions;
  template <class D = simd::Vec<double> >
  static typename D::type apply(typename D::type distance) noexcept {  // δ > 0 ? 1 / δ : 0, as SumInverse's
    const auto positive = D::less(D::zero(), distance);
    return D::select(positive, D::div(D::set1(1.0), D::select(positive, distance, D::set1(1.0))), D::zero());
  }
};

/// sum[i] = Σ_{j≠i} policy.contribution(δ(i, j)) in the canonical order. With blocks of 128 points:
///   sum[i] = (…((0 + P(i,0)) + P(i,1)) … + P(i,last))     (every block, ascending),
///   P(i,J) = lane_tree(lane), lane[l] = sequential double sum, over j ∈ J with j ≡ l (mod 16), j ≠ i, in
///            ascending j, of contribution(double(δ(min(i,j), max(i,j)))).
/// The order does not depend on i's own block, so exact duplicates (whose lanes hold the same terms) get bit-equal
/// sums wherever they are. Each unordered pair is evaluated once. Work unit I is the tile row (I, J ≥ I): it
/// computes P(i, J) for the rows of block I and P(j, I) for every later column j, into buffers. Units are claimed
/// in ascending order and retired strictly in that order (adding the buffered P(j, I) to the later rows' sums,
/// then P(i, I), P(i, I+1), … to the rows of I), so the sums do not depend on the scheduling: core's
/// ordered_parallel_for, whose unit waits only when it runs `window` units ahead of the oldest unfinished one.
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
  const std::size_t window = std::max<std::size_t>(
      1, std::min<std::size_t>(units, threads <= 1 ? 1 : 2 * static_cast<std::size_t>(threads) + 1));
  std::vector<std::vector<double> > later(window);  // unit I's P(j, I) for j ≥ (I + 1)·B, at [j − (I + 1)·B]
  std::vector<std::vector<double> > own(window);    // unit I's P(i, J) for its rows i, at [(J − I)·B + i − I·B]

  // Tile (I, J ≥ I): writes P(i, J) to rows_out[i − i_begin] for the rows of I; for J > I, P(j, I) to
  // columns_out[j − j_begin].
  auto tile = [&](std::size_t I, std::size_t J, double* rows_out, double* columns_out) CAIRN_KERNEL_LAMBDA {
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
                              [](auto x) CAIRN_KERNEL_LAMBDA { return vector_contribution<Policy>::apply(x); });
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

  ordered_parallel_for(
      units, window,
      [&](std::size_t I, std::size_t slot) CAIRN_KERNEL_LAMBDA {  // tile row (I, J ≥ I) into slot I % window
        std::vector<double>& buffer = later[slot];
        buffer.resize(n - std::min(n, (I + 1) * B));
        std::vector<double>& rows = own[slot];
        rows.resize((units - I) * B);
        for (std::size_t J = I; J < units; ++J) {
          tile(I, J, rows.data() + (J - I) * B, J > I ? buffer.data() + (J - I - 1) * B : nullptr);
        }
      },
      [&](std::size_t I) CAIRN_KERNEL_LAMBDA {  // ascending I: unit I's buffered partials into the sums
        const std::size_t first_later = (I + 1) * B;
        const double* buffer = later[I % window].data();
        for (std::size_t j = first_later; j < n; ++j) sum[j] += buffer[j - first_later];
        const double* mine = own[I % window].data();
        const std::size_t rows = std::min(n, first_later) - I * B;
        for (std::size_t J = I; J < units; ++J, mine += B) {
          for (std::size_t r = 0; r < rows; ++r) sum[I * B + r] += mine[r];
        }
      },
      threads);
  return sum;
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
