// The set-distance matrix's two paths: the blocked one (squared descriptor distances of a block of sets against
// another from the SIMD kernel of core/detail/nearest_centre.hpp, then a fused pass that applies the altitude penalty
// and keeps the least value per feature in both directions) and the direct one (one metric call per pair).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/nearest_centre.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/vocab/altitude.hpp"
#include "cairn/vocab/detail/penalised_rows.hpp"
#include "cairn/vocab/features.hpp"

namespace cairn::detail {

/// D(set_i, set_j) by the definition: one metric call per pair, the mean summed in feature order.
template <class T, class Metric>
double set_distance_direct(const FeatureStore<T>& store, std::size_t set_i, std::size_t set_j,
                           const AltitudePenalty& penalty, const Metric& metric) {
  if (set_i == set_j) return 0.0;
  const auto offsets = store.offsets();
  double sum = 0.0;
  for (std::size_t k = offsets[set_i]; k < offsets[set_i + 1]; ++k) {
    const auto a = store.descriptor(k);
    const double theta_k = reduce_angle(store.theta(k));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t l = offsets[set_j]; l < offsets[set_j + 1]; ++l) {
      const double d = static_cast<double>(metric(a, store.descriptor(l)));
      const double v = d * penalty(angle_gap(theta_k, reduce_angle(store.theta(l))));
      best = std::min(best, v);
    }
    sum += best;
  }
  return sum / static_cast<double>(offsets[set_i + 1] - offsets[set_i]);
}

/// Every D(i, j) by set_distance_direct, rows in parallel.
template <class T, class Metric>
Eigen::MatrixXd set_distances_generic(const FeatureStore<T>& store, const AltitudePenalty& penalty,
                                      const Metric& metric, int threads) {
  const std::size_t m = store.set_count();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  parallel_for(
      m,
      [&](std::size_t i) {
        for (std::size_t j = 0; j < m; ++j) {
          out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              set_distance_direct(store, i, j, penalty, metric);
        }
      },
      threads);
  return out;
}

/// Features per chunk of consecutive sets (a chunk ends at the first set boundary at or past this many features),
/// and rows per block of the squared-distance buffer.
inline constexpr std::size_t set_chunk_features = 512;
inline constexpr std::size_t set_row_block = 64;

/// The blocked path. Chunks of whole consecutive sets; a task takes a pair of chunks (I ≤ J) and computes, for every
/// pair of sets i ∈ I, j ∈ J (i < j when I = J), both D(i, j) and D(j, i) from one pass over the pair's squared
/// distances. Each entry is written by one task, from values that depend on the pair only: the result does not
/// depend on the thread count.
template <class T>
Eigen::MatrixXd set_distances_euclidean(const FeatureStore<T>& store, const AltitudePenalty& penalty, int threads) {
  const std::size_t m = store.set_count();
  const std::size_t n = store.size();
  const std::size_t d = store.dimension();
  const auto offsets = store.offsets();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  if (m < 2) return out;

  const kernel_isa isa = active_kernel_isa();
  const std::vector<T> packed =
      pack_centres<T>(n, d, [&](std::size_t f, std::size_t k) { return store.descriptor_data(f)[k]; });
  std::vector<double> angle(n);
  for (std::size_t f = 0; f < n; ++f) angle[f] = reduce_angle(store.theta(f));

  // chunks: sets [chunk[q], chunk[q + 1])
  std::vector<std::size_t> chunk{0};
  for (std::size_t s = 0; s < m;) {
    const std::size_t begin = offsets[s];
    while (s < m && offsets[s + 1] - begin < set_chunk_features) ++s;
    if (s < m) ++s;  // the set that reaches the size closes the chunk
    chunk.push_back(s);
  }
  const std::size_t chunks = chunk.size() - 1;
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t a = 0; a < chunks; ++a)
    for (std::size_t b = a; b < chunks; ++b) tasks.emplace_back(a, b);

  parallel_for(
      tasks.size(),
      [&](std::size_t t) {
        const auto [ci, cj] = tasks[t];
        const std::size_t si0 = chunk[ci], si1 = chunk[ci + 1];
        const std::size_t sj0 = chunk[cj], sj1 = chunk[cj + 1];
        const std::size_t fi0 = offsets[si0], fi1 = offsets[si1];
        const std::size_t fj0 = offsets[sj0], fj1 = offsets[sj1];
        const std::size_t p0 = fj0 / centre_lanes, p1 = block_count(fj1, centre_lanes);
        const std::size_t stride = (p1 - p0) * centre_lanes;
        const std::size_t column0 = p0 * centre_lanes;  // feature of the buffer's column 0
        std::vector<T> squared(set_row_block * stride);
        std::vector<const T*> rows(set_row_block);
        std::vector<double> column_best(fj1 - fj0, std::numeric_limits<double>::infinity());
        std::vector<double> row_sum(sj1 - sj0, 0.0);
        std::vector<double> values(fj1 - fj0);
        std::size_t set_i = si0;
        for (std::size_t r0 = fi0; r0 < fi1; r0 += set_row_block) {
          const std::size_t r1 = std::min(fi1, r0 + set_row_block);
          for (std::size_t r = r0; r < r1; ++r) rows[r - r0] = store.descriptor_data(r);
          squared_distances_to_centres<T>(isa, rows.data(), r1 - r0, d, packed.data(), p0, p1, squared.data(), stride);
          while (set_i < si1 && offsets[set_i] < r1) {
            const std::size_t a0 = std::max(r0, offsets[set_i]), a1 = std::min(r1, offsets[set_i + 1]);
            const std::size_t first_j = ci == cj ? set_i + 1 : sj0;
            for (std::size_t r = a0; r < a1; ++r) {
              // d² of row r against every column of the sets first_j … sj1 − 1, then the least per set and per column
              const std::size_t cf = offsets[first_j];
              if (cf < fj1) {
                penalised_squared_row<T>(isa, squared.data() + (r - r0) * stride + (cf - column0), angle.data() + cf,
                                         fj1 - cf, angle[r], penalty, values.data());
              }
              for (std::size_t j = first_j; j < sj1; ++j) {
                const std::size_t c0 = offsets[j], c1 = offsets[j + 1];
                const double* v = values.data() + (c0 - cf);
                double* best_c = column_best.data() + (c0 - fj0);
                double best_r = std::numeric_limits<double>::infinity();
                for (std::size_t c = 0; c < c1 - c0; ++c) {
                  best_r = std::min(best_r, v[c]);
                  best_c[c] = std::min(best_c[c], v[c]);
                }
                row_sum[j - sj0] += std::sqrt(best_r);  // summed row by row, in feature order (as the definition)
              }
            }
            if (offsets[set_i + 1] > r1) break;  // the set goes on in the next row block
            // set_i is complete: its row sums are D(i, j) · |set_i|, the column bests give D(j, i)
            const auto ni = static_cast<double>(offsets[set_i + 1] - offsets[set_i]);
            for (std::size_t j = first_j; j < sj1; ++j) {
              const std::size_t c0 = offsets[j], c1 = offsets[j + 1];
              double column_sum = 0.0;
              for (std::size_t c = c0; c < c1; ++c) {
                column_sum += std::sqrt(column_best[c - fj0]);
                column_best[c - fj0] = std::numeric_limits<double>::infinity();
              }
              out(static_cast<Eigen::Index>(set_i), static_cast<Eigen::Index>(j)) = row_sum[j - sj0] / ni;
              out(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(set_i)) =
                  column_sum / static_cast<double>(c1 - c0);
              row_sum[j - sj0] = 0.0;
            }
            ++set_i;
          }
        }
      },
      threads);
  return out;
}

}  // namespace cairn::detail
