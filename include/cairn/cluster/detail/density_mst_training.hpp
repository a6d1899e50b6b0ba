// Internals of the density-MST training (cairn/cluster/density_mst_training.hpp): the scene scorer that re-prunes
// prepared trees for one parameter set, the unit cube ↔ parameters map, and the glue that hands the scorer to
// cairn::nelder_mead.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "cairn/cluster/density_mst.hpp"
#include "cairn/cluster/density_tree.hpp"
#include "cairn/core/optimize/nelder_mead.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/measure/pair_counting.hpp"

namespace cairn::detail {

inline constexpr std::size_t density_mst_training_block_nodes = 32768;
inline constexpr std::size_t density_mst_training_dimension = 7;  // C1, K1, L1, C2, K2, L2, min_members

/// Totals of one parameter set over the scenes.
struct DensityMstSceneTotals {
  double mean_count_error = 0.0;                                         // mean |clusters found − expected|
  double mean_adjusted_rand = std::numeric_limits<double>::quiet_NaN();  // NaN unless computed
  std::size_t exact_count_scenes = 0;                                    // scenes where found = expected
};

/// Prunes every scene with one parameter set, in parallel over blocks of scenes, with per-scene buffers reused
/// across evaluations. Per-scene results are combined in scene order, so every total is independent of the
/// threads and of the block size. The trees, counts and labels are referenced, not copied, and assumed valid
/// (DensityMstTrainingScenes checks them once).
class DensityMstSceneScorer {
 public:
  /// Lays every tree out in its pruner once. O(Σ n_s). `labels` is empty or one labelling per tree.
  DensityMstSceneScorer(std::span<const DensityTree> trees, std::span<const std::size_t> expected_counts,
                        std::span<const std::vector<std::size_t>> labels, int threads,
                        std::size_t block_nodes = density_mst_training_block_nodes)
      : trees_(trees),
        expected_(expected_counts),
        labels_(labels),
        threads_(threads),
        pruners_(trees.size()),
        clusterings_(trees.size()),
        found_(trees.size()),
        ari_(trees.size()) {
    for (std::size_t s = 0; s < trees.size(); ++s) pruners_[s].prepare(trees[s], false);
    // Blocks of consecutive scenes with at least block_nodes nodes each: enough work per block to pay for the
    // thread hand-off.
    block_start_.push_back(0);
    std::size_t nodes = 0;
    for (std::size_t s = 0; s < trees.size(); ++s) {
      nodes += trees[s].size();
      if (nodes >= block_nodes || s + 1 == trees.size()) {
        block_start_.push_back(s + 1);
        nodes = 0;
      }
    }
  }

  /// Prunes every scene with `p` (assumed valid); computes the mean adjusted Rand index when `want_ari` and the
  /// scenes are labelled. The clusters found per scene are in found() afterwards.
  DensityMstSceneTotals evaluate(const DensityMstParameters& p, bool want_ari) {
    const std::size_t count = trees_.size();
    want_ari = want_ari && !labels_.empty();
    parallel_for(
        block_start_.size() - 1,
        [&](std::size_t b) {
          for (std::size_t s = block_start_[b]; s < block_start_[b + 1]; ++s) {
            pruners_[s].run(p, clusterings_[s]);
            found_[s] = clusterings_[s].cluster_count;
            if (want_ari) ari_[s] = adjusted_rand_index(labels_[s], clusterings_[s].labels);
          }
        },
        threads_);
    std::size_t absolute_error = 0;
    DensityMstSceneTotals totals;
    for (std::size_t s = 0; s < count; ++s) {
      const std::size_t e = expected_[s];
      absolute_error += found_[s] > e ? found_[s] - e : e - found_[s];
      totals.exact_count_scenes += found_[s] == e ? 1 : 0;
    }
    totals.mean_count_error = static_cast<double>(absolute_error) / static_cast<double>(count);
    if (want_ari) {
      double sum = 0.0;
      for (std::size_t s = 0; s < count; ++s) sum += ari_[s];
      totals.mean_adjusted_rand = sum / static_cast<double>(count);
    }
    return totals;
  }

  [[nodiscard]] const std::vector<std::size_t>& found() const noexcept { return found_; }

 private:
  std::span<const DensityTree> trees_;
  std::span<const std::size_t> expected_;
  std::span<const std::vector<std::size_t>> labels_;
  int threads_;
  std::vector<DensityMstPruner> pruners_;
  std::vector<DensityMstClustering> clusterings_;
  std::vector<std::size_t> found_;
  std::vector<double> ari_;
  std::vector<std::size_t> block_start_;  // scenes [block_start_[b], block_start_[b + 1]) form block b
};

/// The unit cube [0, 1]^7 ↔ parameters map of one training run. C and K are linear in their bounds; L is
/// searched as ℓ/L ∈ [0, inverse_length_max] (ℓ = length_scale), so that the point 0 is L = +∞ (no hard cut) and
/// large L are not crowded out; min_members is log-uniform in [m_min, m_max].
struct DensityMstParameterMap {
  double C_min, C_max, K_min, K_max, inverse_length_max, length_scale, m_min, m_max;
  int passes;
  DensityKind density;

  /// Fills the automatic bounds: length_scale = 0 → the mean edge length over the trees (1 without edges);
  /// m_max = 0 → half the median tree size, at least m_min. O(Σ n_s).
  void resolve_automatic(std::span<const DensityTree> trees) {
    if (length_scale == 0.0) {
      double sum = 0.0;
      std::size_t edges = 0;
      for (const auto& tree : trees) {
        for (std::size_t i = 0; i < tree.size(); ++i) {
          if (tree.parent[i] != DensityTree::no_parent) {
            sum += tree.edge_length[i];
            ++edges;
          }
        }
      }
      length_scale = edges > 0 && sum > 0.0 ? sum / static_cast<double>(edges) : 1.0;
    }
    if (m_max == 0.0) {
      std::vector<std::size_t> sizes(trees.size());
      for (std::size_t s = 0; s < trees.size(); ++s) sizes[s] = trees[s].size();
      std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
      m_max = std::max(m_min, 0.5 * static_cast<double>(sizes[sizes.size() / 2]));
    }
  }

  [[nodiscard]] double length(double z) const noexcept {
    const double v = z * inverse_length_max;
    return v <= 0.0 ? DensityMstParameters::no_limit : length_scale / v;
  }
  [[nodiscard]] double length_coordinate(double L) const noexcept {
    if (!(L < DensityMstParameters::no_limit)) return 0.0;
    return L <= 0.0 ? 1.0 : std::clamp(length_scale / L / inverse_length_max, 0.0, 1.0);
  }
  [[nodiscard]] double members(double z) const noexcept { return m_min * std::pow(m_max / m_min, z); }
  [[nodiscard]] double members_coordinate(double m) const noexcept {
    if (m_max <= m_min) return 0.0;
    return std::clamp(std::log(std::max(m, m_min) / m_min) / std::log(m_max / m_min), 0.0, 1.0);
  }
  static double linear(double lo, double hi, double z) noexcept { return lo + (hi - lo) * z; }
  static double linear_coordinate(double lo, double hi, double v) noexcept {
    return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  }

  /// z: 7 coordinates in [0, 1].
  [[nodiscard]] DensityMstParameters parameters(std::span<const double> z) const noexcept {
    DensityMstParameters p;
    p.C1 = linear(C_min, C_max, z[0]);
    p.K1 = linear(K_min, K_max, z[1]);
    p.L1 = length(z[2]);
    p.C2 = linear(C_min, C_max, z[3]);
    p.K2 = linear(K_min, K_max, z[4]);
    p.L2 = length(z[5]);
    p.min_members = members(z[6]);
    p.passes = passes;
    p.density = density;
    p.selection = DensityMstSelection::rules;  // training searches the paper's rules
    return p;
  }
  /// The coordinates of p, clamped into the cube (parameters outside the bounds map to the nearest face).
  [[nodiscard]] std::vector<double> coordinates(const DensityMstParameters& p) const {
    return {linear_coordinate(C_min, C_max, p.C1), linear_coordinate(K_min, K_max, p.K1), length_coordinate(p.L1),
            linear_coordinate(C_min, C_max, p.C2), linear_coordinate(K_min, K_max, p.K2), length_coordinate(p.L2),
            members_coordinate(p.min_members)};
  }
};

/// The training search: cairn::nelder_mead in the unit cube [0, 1]^7 with a Latin-hypercube design of
/// `design_points`, simplex sizes 0.25, 0.1, 0.04, runs ending at a simplex diameter of 1e-4 or 12·7 iterations
/// without progress, and 16 runs in a row answered from the cache ending the search. The objective is the mean
/// count error, or 1 − mean ARI when `adjusted_rand`.
struct DensityMstSearch {
  std::uint64_t seed = 0;
  std::size_t max_evaluations = 0;
  std::size_t design_points = 0;
  double target = 0.0;
  bool adjusted_rand = false;
  std::function<void(const NelderMeadProgress&)> progress{};

  NelderMeadResult run(DensityMstSceneScorer& scorer, const DensityMstParameterMap& map,
                       const DensityMstParameters& start) const {
    NelderMeadOptions options;
    options.seed = seed;
    options.max_evaluations = max_evaluations;
    options.lower.assign(density_mst_training_dimension, 0.0);
    options.upper.assign(density_mst_training_dimension, 1.0);
    options.initial_steps = {0.25, 0.1, 0.04};
    options.design_points = design_points;
    options.max_idle_restarts = 16;
    options.x_tolerance = 1e-4;
    options.stall_iterations = 12 * density_mst_training_dimension;
    options.adaptive = true;
    options.cache = true;
    options.target = target;
    options.progress = progress;
    const bool ari = adjusted_rand;
    const auto objective = [&scorer, &map, ari](std::span<const double> z) {
      const DensityMstSceneTotals totals = scorer.evaluate(map.parameters(z), ari);
      return ari ? 1.0 - totals.mean_adjusted_rand : totals.mean_count_error;
    };
    return nelder_mead(objective, map.coordinates(start), options);
  }
};

}  // namespace cairn::detail
