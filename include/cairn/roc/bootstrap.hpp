// Stratified bootstrap confidence interval of the AUC (as pROC's ci.auc(method = "bootstrap", stratified = TRUE)):
// each replicate resamples the positives and the negatives separately, with replacement, from its own seeded
// stream, so the result is identical for any number of threads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/core/values.hpp"
#include "cairn/roc/area.hpp"
#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/ranking.hpp"
#include "cairn/roc/uncertainty.hpp"

namespace cairn {

/// Options of bootstrap_auc_ci.
struct BootstrapOptions {
  double level = 0.95;            ///< coverage of the percentile interval, in (0, 1)
  std::size_t replicates = 2000;  ///< number of resamples, ≥ 2 (pROC's default boot.n)
  std::uint64_t seed = 0;         ///< replicate r draws from cairn::Rng::stream(seed, r)
  ScoreDirection direction = ScoreDirection::higher_is_positive;
  Threads threads{};  ///< replicates run in parallel (0: all cores); the result does not depend on the count
};

namespace detail {

/// R's quantile type 7 of sorted values.
inline double quantile_type7(std::span<const double> sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

template <class S, class P>
ConfidenceInterval bootstrap_from_ranked(const RankedSamples<S, P>& ranked, const BootstrapOptions& options) {
  const std::size_t m = ranked.positives();
  const std::size_t n = ranked.negatives();
  // Groups best first, as runs of positions in walk order (position u = the u-th positive met by the walk),
  // and the weights in that order.
  std::vector<std::uint32_t> group_pos;
  std::vector<std::uint32_t> group_neg;
  std::vector<double> pos_weight;
  std::vector<double> neg_weight;
  constexpr bool weighted = RankedSamples<S, P>::weighted;
  if constexpr (weighted) {
    pos_weight.reserve(m);
    neg_weight.reserve(n);
  }
  // Weights scaled per class (as auc does): a replicate's products neither overflow nor underflow.
  const ClassWeightScales scales = class_weight_scales(ranked);
  const auto* e = ranked.elements.data();
  for_each_group_range(ranked, options.direction, [&](std::size_t, std::size_t first, std::size_t last) {
    std::uint32_t cp = 0;
    for (std::size_t i = first; i < last; ++i) {
      const bool positive = (e[i] & 1) != 0;
      cp += positive ? 1 : 0;
      if constexpr (weighted) {
        if (positive) {
          pos_weight.push_back(scales.positive(ranked.payload[i]));
        } else {
          neg_weight.push_back(scales.negative(ranked.payload[i]));
        }
      }
    }
    group_pos.push_back(cp);
    group_neg.push_back(static_cast<std::uint32_t>(last - first) - cp);
  });

  ConfidenceInterval result;
  result.level = options.level;
  result.method = CiMethod::bootstrap;
  result.estimate = auc_from_ranked(ranked, options.direction);
  result.replicate_auc.assign(options.replicates, 0.0);
  constexpr std::size_t replicates_per_block = 8;
  const std::size_t blocks = block_count(options.replicates, replicates_per_block);
  parallel_for(
      blocks,
      [&](std::size_t block) {
        std::vector<std::uint32_t> pos_draws(m, 0);
        std::vector<std::uint32_t> neg_draws(n, 0);
        const std::size_t first = block * replicates_per_block;
        const std::size_t last = std::min(first + replicates_per_block, options.replicates);
        for (std::size_t r = first; r < last; ++r) {
          Rng rng = Rng::stream(options.seed, r);
          for (std::size_t k = 0; k < m; ++k) ++pos_draws[uniform_index(rng, m)];
          for (std::size_t k = 0; k < n; ++k) ++neg_draws[uniform_index(rng, n)];
          std::size_t p = 0;
          std::size_t q = 0;
          if constexpr (!weighted) {
            std::uint64_t above = 0;
            std::uint64_t twice_u = 0;
            for (std::size_t g = 0; g < group_pos.size(); ++g) {
              std::uint64_t cp = 0;
              std::uint64_t cn = 0;
              for (const std::size_t end = p + group_pos[g]; p < end; ++p) cp += std::exchange(pos_draws[p], 0u);
              for (const std::size_t end = q + group_neg[g]; q < end; ++q) cn += std::exchange(neg_draws[q], 0u);
              twice_u += cn * (2 * above + cp);
              above += cp;
            }
            result.replicate_auc[r] =
                static_cast<double>(twice_u) / (2.0 * static_cast<double>(m) * static_cast<double>(n));
          } else {
            double above = 0.0;
            double negatives = 0.0;
            double u = 0.0;
            for (std::size_t g = 0; g < group_pos.size(); ++g) {
              double cp = 0.0;
              double cn = 0.0;
              for (const std::size_t end = p + group_pos[g]; p < end; ++p) {
                cp += static_cast<double>(std::exchange(pos_draws[p], 0u)) * pos_weight[p];
              }
              for (const std::size_t end = q + group_neg[g]; q < end; ++q) {
                cn += static_cast<double>(std::exchange(neg_draws[q], 0u)) * neg_weight[q];
              }
              u += cn * (above + 0.5 * cp);
              above += cp;
              negatives += cn;
            }
            // Zero-weight samples were dropped by the ranking, so both sums are > 0.
            result.replicate_auc[r] = u / (above * negatives);
          }
        }
      },
      options.threads.count);

  std::vector<double> sorted = result.replicate_auc;
  std::sort(sorted.begin(), sorted.end());
  result.lower = quantile_type7(sorted, 0.5 - 0.5 * options.level);
  result.upper = quantile_type7(sorted, 0.5 + 0.5 * options.level);
  double mean = 0.0;
  for (const double a : result.replicate_auc) mean += a;
  mean /= static_cast<double>(options.replicates);
  double squares = 0.0;
  for (const double a : result.replicate_auc) squares += (a - mean) * (a - mean);
  result.standard_error = std::sqrt(squares / (static_cast<double>(options.replicates) - 1.0));
  return result;
}

inline void check_bootstrap_options(std::string_view function, const BootstrapOptions& options) {
  if (options.replicates < 2) throw_invalid(function, "options.replicates", options.replicates, "must be >= 2");
  // The replicates' AUCs and their sorted copy: 16 bytes a replicate (SIZE_MAX replicates overflow: an error).
  require_memory_of(function, "bootstrap replicates", {options.replicates, 2 * sizeof(double)});
  check_level(function, options.level);
  if (options.threads.count < 0) {
    throw_invalid(function, "options.threads.count", options.threads.count, "must be >= 0");
  }
}

}  // namespace detail

/// Stratified bootstrap percentile CI of the AUC: `options.replicates` resamples, each drawing m positives
/// and n negatives with replacement (positives first, from cairn::Rng::stream(seed, r)). O(R·(m + n + G))
/// time for R replicates and G distinct scores, after one O(n) radix sort; O(n) memory per running block.
/// Identical results for any thread count. Returns the percentile interval (quantiles of type 7, as R's
/// quantile()) with method CiMethod::bootstrap, the replicates' standard deviation as `standard_error` and every
/// replicate's AUC in `replicate_auc`. Throws cairn::invalid_input as auc does, for fewer than 2 replicates,
/// a level outside (0, 1) or a negative thread count.
template <ScoreSequence S, LabelInput L>
ConfidenceInterval bootstrap_auc_ci(const S& scores, const L& labels, const BootstrapOptions& options = {}) {
  detail::check_bootstrap_options("cairn::bootstrap_auc_ci", options);
  const auto ranked = detail::rank_input("cairn::bootstrap_auc_ci", scores, labels);
  return detail::bootstrap_from_ranked(ranked, options);
}

/// Weighted stratified bootstrap: samples are drawn uniformly within their class and count with their weight.
template <ScoreSequence S, LabelInput L, WeightSequence W>
ConfidenceInterval bootstrap_auc_ci(const S& scores, const L& labels, const W& weights,
                                    const BootstrapOptions& options = {}) {
  detail::check_bootstrap_options("cairn::bootstrap_auc_ci", options);
  const auto ranked = detail::rank_input("cairn::bootstrap_auc_ci", scores, labels, weights);
  return detail::bootstrap_from_ranked(ranked, options);
}

}  // namespace cairn
