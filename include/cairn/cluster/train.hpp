// Training the density-MST clusterer from object counts (Mundhenk et al. 2004, §2.3): find the seven parameters
// (C1, K1, L1, C2, K2, L2, min_members) minimising the mean |clusters found − objects expected| over scenes, or,
// when the scenes are labelled, 1 − mean adjusted Rand index. Trees are built once; each evaluation re-prunes them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cairn/cluster/density_mst.hpp"
#include "cairn/cluster/density_tree.hpp"
#include "cairn/measure/pair_counting.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/core/random.hpp"

namespace cairn {

/// What training minimises.
enum class TrainingObjective {
  object_count,   // mean over scenes of |clusters found − objects expected| (the paper's error)
  adjusted_rand,  // 1 − mean over scenes of the adjusted Rand index against the scene's labels
};

/// Scenes prepared for training: one density tree per scene (built once), the number of objects expected in
/// each, and optionally each scene's labelling (for the adjusted Rand objective and for reporting ARI).
struct TrainingScenes {
  std::vector<DensityTree> trees;
  std::vector<std::size_t> expected_counts;
  std::vector<std::vector<std::size_t>> labels;  // empty, or one labelling per scene (labels[s].size() = n_s)
  DensityKind density = DensityKind::inverse_sum;
  [[nodiscard]] std::size_t size() const noexcept { return trees.size(); }
  [[nodiscard]] bool labelled() const noexcept { return !labels.empty(); }
};

/// The search box. C and K are searched linearly; L as ℓ/L ∈ [0, inverse_length_max] (ℓ = length_scale), so
/// that L = +∞ (no hard cut) is the point 0 and large L are not crowded out; min_members log-uniformly.
struct TrainingBounds {
  double C_min = -1.0;
  double C_max = 8.0;
  double K_min = -1.0;
  double K_max = 6.0;
  double inverse_length_max = 1.0;  // smallest L searched = length_scale / inverse_length_max
  double length_scale = 0.0;        // ℓ; 0 = the mean edge length over the training trees
  double min_members_min = 1.0;
  double min_members_max = 0.0;  // 0 = half the median scene size (at least min_members_min)
};

/// Progress of a training run, passed to TrainingOptions::progress after every optimiser iteration.
struct TrainingProgress {
  std::size_t iteration = 0;    // Nelder–Mead iterations so far (0 = after the initial design)
  std::size_t evaluations = 0;  // objective evaluations so far (each re-prunes every scene)
  std::size_t restart = 0;      // the current Nelder–Mead run (0-based)
  double best_error = 0.0;      // best objective value so far
};

struct TrainingOptions {
  std::uint64_t seed = 0;  // the only source of randomness (initial design, simplices)
  TrainingObjective objective = TrainingObjective::object_count;
  std::size_t max_evaluations = 1500;             // objective evaluations (cached repeats are free)
  std::size_t initial_samples = 48;               // Latin-hypercube design points tried before the first simplex
  double target_error = 0.0;                      // stop as soon as the best error is at most this
  int passes = 2;                                 // pruning passes (not trained; the paper: 2)
  std::optional<DensityMstParameters> initial{};  // an extra start point (default: DensityMstParameters{})
  TrainingBounds bounds{};
  Threads threads{};  // scenes are pruned in parallel; results do not depend on it
  std::function<void(const TrainingProgress&)> progress{};
  /// Parallel grain: each block of the parallel-for over scenes holds consecutive scenes with at least this many
  /// points in total. One evaluation costs ≈ 12–25 ns per point, so the default block is ≈ 0.5 ms of work: the
  /// paper-sized problem (80 × 300 points) runs on one thread, larger ones in blocks big enough to pay for the
  /// fork–join of every evaluation. Only speed depends on it; results never do.
  std::size_t block_nodes = 32768;
};

/// A parameter set scored on a set of scenes.
struct TrainingScore {
  double mean_count_error = 0.0;                                         // mean |clusters found − expected|
  double mean_adjusted_rand = std::numeric_limits<double>::quiet_NaN();  // NaN when the scenes are unlabelled
  std::size_t exact_count_scenes = 0;                                    // scenes where found = expected
  std::vector<std::size_t> clusters_found;                               // per scene
};

/// The outcome of a training run.
struct TrainingResult {
  DensityMstParameters parameters;          // the best point found (density = the scenes' density, passes = options)
  double training_error = 0.0;              // the objective at `parameters` on the training scenes
  TrainingScore training;                   // count error (and ARI when labelled) on the training scenes
  std::optional<TrainingScore> validation;  // the same on the validation scenes, when given
  std::size_t evaluations = 0;
  std::size_t iterations = 0;
  std::size_t restarts = 0;  // Nelder–Mead runs started
};

namespace detail {

inline constexpr std::size_t default_training_block_nodes = 32768;
inline constexpr std::size_t training_dimension = 7;
using TrainingPoint = std::array<double, training_dimension>;  // the unit cube [0, 1]^7

/// The unit cube ↔ parameters map of one training run (bounds resolved against the scenes).
struct ParameterMap {
  double C_min, C_max, K_min, K_max, inverse_length_max, length_scale, m_min, m_max;
  int passes;
  DensityKind density;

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

  [[nodiscard]] DensityMstParameters parameters(const TrainingPoint& z) const noexcept {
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
    return p;
  }
  [[nodiscard]] TrainingPoint coordinates(const DensityMstParameters& p) const noexcept {
    return {linear_coordinate(C_min, C_max, p.C1), linear_coordinate(K_min, K_max, p.K1), length_coordinate(p.L1),
            linear_coordinate(C_min, C_max, p.C2), linear_coordinate(K_min, K_max, p.K2), length_coordinate(p.L2),
            members_coordinate(p.min_members)};
  }
};

inline void validate_training_scenes(std::string_view function, std::string_view argument,
                                     const TrainingScenes& scenes) {
  if (scenes.trees.empty()) throw_invalid(function, std::string(argument) + ".trees", "must not be empty (no scenes)");
  require_same_size(function, std::string(argument) + ".expected_counts", scenes.expected_counts.size(),
                    std::string(argument) + ".trees", scenes.trees.size());
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    if (scenes.expected_counts[s] == 0) {
      throw_invalid(function, std::string(argument) + ".expected_counts[" + std::to_string(s) + "]", 0,
                    "must be >= 1 (a clustering has at least one cluster)");
    }
  }
  if (scenes.labelled()) {
    require_same_size(function, std::string(argument) + ".labels", scenes.labels.size(),
                      std::string(argument) + ".trees", scenes.trees.size());
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      require_same_size(function, std::string(argument) + ".labels[" + std::to_string(s) + "]", scenes.labels[s].size(),
                        std::string(argument) + ".trees[" + std::to_string(s) + "]", scenes.trees[s].size());
    }
  }
}

inline ParameterMap resolve_bounds(std::string_view function, const TrainingScenes& scenes,
                                   const TrainingOptions& options) {
  const TrainingBounds& b = options.bounds;
  const auto finite_range = [&](const char* lo_name, double lo, const char* hi_name, double hi) {
    require_finite(function, std::string("options.bounds.") + lo_name, lo);
    require_finite(function, std::string("options.bounds.") + hi_name, hi);
    require(lo <= hi, function, std::string("options.bounds.") + hi_name, hi,
            std::string("must be >= options.bounds.") + lo_name + " = " + format_value(lo));
  };
  finite_range("C_min", b.C_min, "C_max", b.C_max);
  finite_range("K_min", b.K_min, "K_max", b.K_max);
  require(std::isfinite(b.inverse_length_max) && b.inverse_length_max > 0.0, function,
          "options.bounds.inverse_length_max", b.inverse_length_max, "must be finite and > 0");
  require(std::isfinite(b.length_scale) && b.length_scale >= 0.0, function, "options.bounds.length_scale",
          b.length_scale, "must be finite and >= 0 (0 = automatic)");
  require(std::isfinite(b.min_members_min) && b.min_members_min > 0.0, function, "options.bounds.min_members_min",
          b.min_members_min, "must be finite and > 0");
  require(std::isfinite(b.min_members_max) && b.min_members_max >= 0.0, function, "options.bounds.min_members_max",
          b.min_members_max, "must be finite and >= 0 (0 = automatic)");
  if (b.min_members_max != 0.0) {
    require(b.min_members_max >= b.min_members_min, function, "options.bounds.min_members_max", b.min_members_max,
            "must be >= options.bounds.min_members_min = " + format_value(b.min_members_min));
  }
  require(options.passes >= 1, function, "options.passes", options.passes, "must be >= 1");
  require(options.max_evaluations >= 1, function, "options.max_evaluations", options.max_evaluations, "must be >= 1");
  require(options.block_nodes >= 1, function, "options.block_nodes", options.block_nodes, "must be >= 1");
  require(std::isfinite(options.target_error), function, "options.target_error", options.target_error,
          "must be finite");

  ParameterMap map{};
  map.C_min = b.C_min;
  map.C_max = b.C_max;
  map.K_min = b.K_min;
  map.K_max = b.K_max;
  map.inverse_length_max = b.inverse_length_max;
  map.passes = options.passes;
  map.density = scenes.density;
  map.length_scale = b.length_scale;
  if (map.length_scale == 0.0) {
    double sum = 0.0;
    std::size_t edges = 0;
    for (const auto& tree : scenes.trees) {
      for (std::size_t i = 0; i < tree.size(); ++i) {
        if (tree.parent[i] != DensityTree::no_parent) {
          sum += tree.edge_length[i];
          ++edges;
        }
      }
    }
    map.length_scale = edges > 0 && sum > 0.0 ? sum / static_cast<double>(edges) : 1.0;
  }
  map.m_min = b.min_members_min;
  map.m_max = b.min_members_max;
  if (map.m_max == 0.0) {
    std::vector<std::size_t> sizes(scenes.size());
    for (std::size_t s = 0; s < scenes.size(); ++s) sizes[s] = scenes.trees[s].size();
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
    map.m_max = std::max(map.m_min, 0.5 * static_cast<double>(sizes[sizes.size() / 2]));
  }
  return map;
}

/// Prunes every scene with one parameter set, in parallel over scenes, with per-scene buffers reused across
/// evaluations. Per-scene results are combined in scene order, so every total is independent of the threads.
class SceneScorer {
 public:
  /// Copies every tree into its pruner once, validating it (`function` names the caller in messages). O(Σ n_s).
  SceneScorer(const TrainingScenes& scenes, int threads, std::string_view function,
              std::size_t block_nodes = default_training_block_nodes)
      : scenes_(&scenes),
        threads_(threads),
        pruners_(scenes.size()),
        clusterings_(scenes.size()),
        found_(scenes.size()),
        ari_(scenes.size()) {
    for (std::size_t s = 0; s < scenes.size(); ++s) pruners_[s].prepare(scenes.trees[s], true, function);
    // Blocks of consecutive scenes with at least block_nodes nodes each: enough work per block to pay for the
    // thread hand-off. Per-scene results are summed in scene order, so the split never changes a result.
    block_start_.push_back(0);
    std::size_t nodes = 0;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      nodes += scenes.trees[s].size();
      if (nodes >= block_nodes || s + 1 == scenes.size()) {
        block_start_.push_back(s + 1);
        nodes = 0;
      }
    }
  }

  /// Prunes every scene; returns the objective value and fills `score` when given.
  double evaluate(const DensityMstParameters& p, TrainingObjective objective, TrainingScore* score = nullptr) {
    const TrainingScenes& scenes = *scenes_;
    const std::size_t count = scenes.size();
    const bool want_ari = scenes.labelled() && (objective == TrainingObjective::adjusted_rand || score != nullptr);
    parallel_for(
        block_start_.size() - 1,
        [&](std::size_t b) {
          for (std::size_t s = block_start_[b]; s < block_start_[b + 1]; ++s) {
            pruners_[s].run(p, clusterings_[s]);
            found_[s] = clusterings_[s].cluster_count;
            if (want_ari) ari_[s] = adjusted_rand_index(scenes.labels[s], clusterings_[s].labels);
          }
        },
        threads_);
    std::size_t absolute_error = 0;
    std::size_t exact = 0;
    for (std::size_t s = 0; s < count; ++s) {
      const std::size_t e = scenes.expected_counts[s];
      absolute_error += found_[s] > e ? found_[s] - e : e - found_[s];
      exact += found_[s] == e ? 1 : 0;
    }
    const double count_error = static_cast<double>(absolute_error) / static_cast<double>(count);
    double mean_ari = std::numeric_limits<double>::quiet_NaN();
    if (want_ari) {
      double sum = 0.0;
      for (std::size_t s = 0; s < count; ++s) sum += ari_[s];
      mean_ari = sum / static_cast<double>(count);
    }
    if (score != nullptr) {
      score->mean_count_error = count_error;
      score->mean_adjusted_rand = mean_ari;
      score->exact_count_scenes = exact;
      score->clusters_found = found_;
    }
    return objective == TrainingObjective::adjusted_rand ? 1.0 - mean_ari : count_error;
  }

 private:
  const TrainingScenes* scenes_;
  int threads_;
  std::vector<DensityMstPruner> pruners_;
  std::vector<DensityMstClustering> clusterings_;
  std::vector<std::size_t> found_;
  std::vector<double> ari_;
  std::vector<std::size_t> block_start_;  // scenes [block_start_[b], block_start_[b + 1]) form block b
};

/// Nelder–Mead in the unit cube with clamping, seeded restarts and an evaluation cache (see train()).
class TrainingSearch {
 public:
  TrainingSearch(const TrainingScenes& scenes, const TrainingOptions& options, const ParameterMap& map)
      : options_(options),
        map_(map),
        scorer_(scenes, options.threads.count, "cairn::train", options.block_nodes),
        rng_(Rng::stream(options.seed, 0)) {}

  void run() {
    // 1. Initial design: the start point, then a Latin hypercube.
    std::vector<std::pair<double, TrainingPoint>> design;
    const double f0 = value(map_.coordinates(options_.initial.value_or(DensityMstParameters{})));
    design.emplace_back(f0, last_);
    const std::size_t m = options_.initial_samples;
    std::array<std::vector<std::size_t>, training_dimension> strata;
    for (auto& s : strata) {
      s.resize(m);
      std::iota(s.begin(), s.end(), std::size_t{0});
      cairn::shuffle(s.begin(), s.end(), rng_);
    }
    for (std::size_t i = 0; i < m && !done(); ++i) {
      TrainingPoint z{};
      for (std::size_t k = 0; k < training_dimension; ++k) {
        z[k] = (static_cast<double>(strata[k][i]) + uniform01(rng_)) / static_cast<double>(m);
      }
      const double f = value(z);
      design.emplace_back(f, last_);
    }
    std::stable_sort(design.begin(), design.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    report();
    // 2. Nelder–Mead runs: from the best point with shrinking simplices, interleaved with runs from the next
    //    design points, until the budget is spent or the target reached.
    std::size_t next_design = 1;
    static constexpr std::array<double, 3> sizes{0.25, 0.1, 0.04};
    std::size_t idle_runs = 0;  // consecutive runs answered entirely from the cache
    for (std::size_t run = 0; !done() && idle_runs < 16; ++run) {
      restarts_ = run + 1;
      TrainingPoint start = best_point_;
      double size = sizes[(run / 2) % sizes.size()];
      if (run % 2 == 1 && next_design < design.size()) {
        start = design[next_design++].second;
        size = sizes[0];
      }
      const std::size_t before = evaluations_;
      if (!nelder_mead(start, size)) break;
      idle_runs = evaluations_ == before ? idle_runs + 1 : 0;
    }
  }

  [[nodiscard]] const TrainingPoint& best_point() const noexcept { return best_point_; }
  [[nodiscard]] double best_error() const noexcept { return best_error_; }
  [[nodiscard]] std::size_t evaluations() const noexcept { return evaluations_; }
  [[nodiscard]] std::size_t iterations() const noexcept { return iterations_; }
  [[nodiscard]] std::size_t restarts() const noexcept { return restarts_; }

 private:
  struct Vertex {
    TrainingPoint z;
    double f;
    std::size_t age;  // creation stamp: among equal values the newer vertex ranks better (walks plateaus)
  };

  [[nodiscard]] bool done() const noexcept {
    return evaluations_ >= options_.max_evaluations || best_error_ <= options_.target_error;
  }

  static TrainingPoint clamp(TrainingPoint z) noexcept {
    for (auto& v : z) v = std::clamp(v, 0.0, 1.0);
    return z;
  }

  /// The objective at z (clamped into the cube), from the cache when z was seen before.
  double value(const TrainingPoint& raw) {
    const TrainingPoint z = clamp(raw);
    last_ = z;
    if (const auto it = cache_.find(z); it != cache_.end()) return it->second;
    if (evaluations_ >= options_.max_evaluations) return std::numeric_limits<double>::infinity();  // budget spent
    const double f = scorer_.evaluate(map_.parameters(z), options_.objective);
    ++evaluations_;
    cache_.emplace(z, f);
    if (f < best_error_) {
      best_error_ = f;
      best_point_ = z;
    }
    return f;
  }

  Vertex make_vertex(const TrainingPoint& z) {
    const double f = value(z);
    return {last_, f, stamp_++};
  }

  void report() const {
    if (options_.progress)
      options_.progress(TrainingProgress{iterations_, evaluations_, restarts_ == 0 ? 0 : restarts_ - 1, best_error_});
  }

  /// One Nelder–Mead run with the adaptive coefficients of Gao & Han (2012). Returns false when the budget or
  /// the target stops the search.
  bool nelder_mead(const TrainingPoint& start, double size) {
    constexpr std::size_t n = training_dimension;
    constexpr double dim = static_cast<double>(n);
    constexpr double alpha = 1.0;
    constexpr double chi = 1.0 + 2.0 / dim;
    constexpr double rho = 0.75 - 1.0 / (2.0 * dim);
    constexpr double sigma = 1.0 - 1.0 / dim;
    constexpr std::size_t stall_limit = 12 * n;
    constexpr double min_diameter = 1e-4;

    // A random axis-aligned simplex: each edge along a shuffled axis with a random sign, turned inwards at a face.
    std::array<std::size_t, n> axes{};
    std::iota(axes.begin(), axes.end(), std::size_t{0});
    cairn::shuffle(axes.begin(), axes.end(), rng_);
    std::vector<Vertex> simplex;
    simplex.push_back(make_vertex(start));
    for (std::size_t i = 0; i < n && !done(); ++i) {
      TrainingPoint z = simplex[0].z;
      const std::size_t k = axes[i];
      double step = uniform01(rng_) < 0.5 ? -size : size;
      if (z[k] + step < 0.0 || z[k] + step > 1.0) step = -step;
      z[k] += step;
      simplex.push_back(make_vertex(z));
    }
    if (done()) return false;
    const auto order = [](const Vertex& a, const Vertex& b) { return a.f < b.f || (a.f == b.f && a.age > b.age); };
    double run_best = std::numeric_limits<double>::infinity();
    std::size_t stall = 0;
    while (!done()) {
      std::sort(simplex.begin(), simplex.end(), order);
      ++iterations_;
      if (simplex[0].f < run_best) {
        run_best = simplex[0].f;
        stall = 0;
      } else if (++stall > stall_limit) {
        report();
        return true;
      }
      double diameter = 0.0;
      for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t k = 0; k < n; ++k) diameter = std::max(diameter, std::abs(simplex[i].z[k] - simplex[0].z[k]));
      if (diameter < min_diameter) {
        report();
        return true;
      }
      TrainingPoint centroid{};
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < n; ++k) centroid[k] += simplex[i].z[k] / dim;
      const auto along = [&](double t, const TrainingPoint& towards) {
        TrainingPoint z{};
        for (std::size_t k = 0; k < n; ++k) z[k] = centroid[k] + t * (towards[k] - centroid[k]);
        return z;
      };
      Vertex& worst = simplex[n];
      const Vertex reflected = make_vertex(along(-alpha, worst.z));
      if (reflected.f < simplex[0].f) {
        const Vertex expanded = make_vertex(along(-alpha * chi, worst.z));
        worst = expanded.f < reflected.f ? expanded : reflected;
      } else if (reflected.f <= simplex[n - 1].f) {
        worst = reflected;  // ties accepted: the simplex moves across plateaus instead of shrinking on them
      } else {
        const bool outside = reflected.f < worst.f;
        const Vertex contracted = make_vertex(along(outside ? -alpha * rho : rho, worst.z));
        if (outside ? contracted.f <= reflected.f : contracted.f < worst.f) {
          worst = contracted;
        } else {
          for (std::size_t i = 1; i <= n && !done(); ++i) {
            TrainingPoint z{};
            for (std::size_t k = 0; k < n; ++k) z[k] = simplex[0].z[k] + sigma * (simplex[i].z[k] - simplex[0].z[k]);
            simplex[i] = make_vertex(z);
          }
        }
      }
      report();
    }
    return false;
  }

  const TrainingOptions& options_;
  const ParameterMap& map_;
  SceneScorer scorer_;
  Rng rng_;
  std::map<TrainingPoint, double> cache_;
  TrainingPoint last_{};
  TrainingPoint best_point_{};
  double best_error_ = std::numeric_limits<double>::infinity();
  std::size_t evaluations_ = 0;
  std::size_t iterations_ = 0;
  std::size_t restarts_ = 0;
  std::size_t stamp_ = 0;
};

template <class Range>
decltype(auto) range_element(const Range& range, std::size_t i) {
  return std::ranges::begin(range)[static_cast<std::ranges::range_difference_t<const Range>>(i)];
}

}  // namespace detail

/// A range of point sets (std::vector<Eigen::MatrixXd>, a transform view of scenes, …).
template <class R>
concept SceneRange = std::ranges::random_access_range<const R> && std::ranges::sized_range<const R> &&
    PointSet<std::remove_cvref_t<std::ranges::range_reference_t<const R>>>;

/// Builds the density tree of every scene (in parallel over scenes, each tree single-threaded; identical for any
/// thread count) under `metric` with the policy `density`, and pairs them with the expected object counts.
/// O(Σ d·n_s²). Throws cairn::invalid_input for zero scenes, counts.size() ≠ scenes, a count of 0, or a scene
/// the tree rejects (empty, non-finite).
template <SceneRange Scenes, class Metric = Euclidean>
TrainingScenes make_training_scenes(const Scenes& scenes, std::span<const std::size_t> expected_counts,
                                    DensityKind density = DensityKind::inverse_sum, Metric metric = {},
                                    Threads threads = {}) {
  constexpr std::string_view function = "cairn::make_training_scenes";
  const std::size_t count = static_cast<std::size_t>(std::ranges::size(scenes));
  if (count == 0) detail::throw_invalid(function, "scenes", "must not be empty (no scenes)");
  detail::require_same_size(function, "expected_counts", expected_counts.size(), "scenes", count);
  for (std::size_t s = 0; s < count; ++s) {
    if (expected_counts[s] == 0) {
      detail::throw_invalid(function, "expected_counts[" + std::to_string(s) + "]", 0,
                            "must be >= 1 (a clustering has at least one cluster)");
    }
  }
  TrainingScenes out;
  out.density = density;
  out.expected_counts.assign(expected_counts.begin(), expected_counts.end());
  out.trees.resize(count);
  parallel_for(
      count,
      [&](std::size_t s) {
        out.trees[s] =
            make_density_tree(detail::range_element(scenes, s), density, metric, DensityTreeOptions{Threads{1}});
      },
      threads.count);
  return out;
}

/// Labelled scenes: the expected count of each scene is its number of distinct labels, and the labels are kept
/// for the adjusted Rand objective. Throws as make_training_scenes, and when labels.size() differs from the
/// number of scenes or a scene's labels from its number of points.
template <SceneRange Scenes, class Metric = Euclidean>
TrainingScenes make_labelled_training_scenes(const Scenes& scenes, const std::vector<std::vector<std::size_t>>& labels,
                                             DensityKind density = DensityKind::inverse_sum, Metric metric = {},
                                             Threads threads = {}) {
  constexpr std::string_view function = "cairn::make_labelled_training_scenes";
  const std::size_t count = static_cast<std::size_t>(std::ranges::size(scenes));
  if (count == 0) detail::throw_invalid(function, "scenes", "must not be empty (no scenes)");
  detail::require_same_size(function, "labels", labels.size(), "scenes", count);
  std::vector<std::size_t> counts(count);
  for (std::size_t s = 0; s < count; ++s) {
    const std::size_t n = cairn::points(detail::range_element(scenes, s)).size();
    detail::require_same_size(function, "labels[" + std::to_string(s) + "]", labels[s].size(),
                              "scenes[" + std::to_string(s) + "]", n);
    std::vector<std::size_t> distinct = labels[s];
    std::sort(distinct.begin(), distinct.end());
    counts[s] = static_cast<std::size_t>(std::unique(distinct.begin(), distinct.end()) - distinct.begin());
  }
  TrainingScenes out = make_training_scenes(scenes, counts, density, metric, threads);
  out.labels = labels;
  return out;
}

/// A labelled scene: a point set `points` and one integer label per point in `labels` (a std::vector of
/// std::size_t), such as the scenes of cairn::generate_scenes (cairn/datasets.hpp).
template <class S>
concept LabelledScene = requires(const S& scene) {
  requires PointSet<decltype(scene.points)>;
  { scene.labels } -> std::convertible_to<const std::vector<std::size_t>&>;
};

/// Labelled scenes with their object counts (the distinct labels of each scene) and labels.
template <LabelledScene S>
TrainingScenes make_training_scenes(const std::vector<S>& scenes, DensityKind density = DensityKind::inverse_sum,
                                    Threads threads = {}) {
  std::vector<std::vector<std::size_t>> labels(scenes.size());
  for (std::size_t s = 0; s < scenes.size(); ++s) labels[s] = scenes[s].labels;
  std::vector<point_view_t<decltype(scenes.front().points)>> points;  // non-owning views of the scenes' points
  points.reserve(scenes.size());
  for (const S& scene : scenes) points.push_back(cairn::points(scene.points));
  return make_labelled_training_scenes(points, labels, density, Euclidean{}, threads);
}

/// Scores one parameter set on prepared scenes: mean |clusters − expected|, scenes counted exactly, and the mean
/// adjusted Rand index when the scenes are labelled. O(Σ n_s) (plus O(n_s log n_s) per labelled scene); parallel
/// over scenes, identical for any thread count. Throws cairn::invalid_input for invalid scenes or parameters.
inline TrainingScore evaluate_parameters(const TrainingScenes& scenes, const DensityMstParameters& parameters,
                                         Threads threads = {}) {
  constexpr std::string_view function = "cairn::evaluate_parameters";
  detail::validate_training_scenes(function, "scenes", scenes);
  detail::validate_density_mst_parameters(function, parameters);
  detail::SceneScorer scorer(scenes, threads.count, function);
  TrainingScore score;
  scorer.evaluate(parameters, TrainingObjective::object_count, &score);
  return score;
}

/// Trains the seven parameters on `training` (paper §2.3) and, when `validation` is given, scores the result on it
/// with the same parameters.
///
/// The objective — mean |clusters − expected| or 1 − mean ARI — is piecewise constant in the parameters, so the
/// search is derivative-free: the parameters live in the unit cube [0, 1]^7 (C and K linear in their bounds,
/// L as ℓ/L so that 0 means L = +∞, min_members log-uniform); the default parameters and a seeded Latin
/// hypercube of options.initial_samples points are scored first; then Nelder–Mead runs (adaptive coefficients,
/// points clamped to the cube, ties accepted so that a simplex walks across plateaus) alternate between restarts
/// at the best point with shrinking random simplices and starts at the next-best design points, each run ending
/// when its best stalls or its simplex collapses. Repeated points are answered from a cache. Stops at
/// options.max_evaluations or when the best error reaches options.target_error.
///
/// Each evaluation re-prunes every cached tree: O(Σ n_s) time, parallel over scenes. The result depends only
/// on the scenes and options.seed — not on the thread count. options.progress is called on the calling thread.
/// Throws cairn::invalid_input for zero scenes, sizes that disagree, expected counts of 0, the adjusted Rand
/// objective without labels, or invalid bounds/options.
inline TrainingResult train(const TrainingScenes& training, const TrainingOptions& options = {},
                            const TrainingScenes* validation = nullptr) {
  constexpr std::string_view function = "cairn::train";
  detail::validate_training_scenes(function, "training", training);
  if (validation != nullptr) detail::validate_training_scenes(function, "validation", *validation);
  if (options.objective == TrainingObjective::adjusted_rand && !training.labelled()) {
    detail::throw_invalid(function, "options.objective",
                          "adjusted_rand needs labelled training scenes (training.labels)");
  }
  if (options.initial) detail::validate_density_mst_parameters(function, *options.initial);
  const detail::ParameterMap map = detail::resolve_bounds(function, training, options);
  detail::TrainingSearch search(training, options, map);
  search.run();

  TrainingResult result;
  result.parameters = map.parameters(search.best_point());
  result.training_error = search.best_error();
  result.evaluations = search.evaluations();
  result.iterations = search.iterations();
  result.restarts = search.restarts();
  detail::SceneScorer scorer(training, options.threads.count, function, options.block_nodes);
  scorer.evaluate(result.parameters, options.objective, &result.training);
  if (validation != nullptr) {
    detail::SceneScorer validation_scorer(*validation, options.threads.count, function, options.block_nodes);
    TrainingScore score;
    validation_scorer.evaluate(result.parameters, options.objective, &score);
    result.validation = std::move(score);
  }
  return result;
}

/// train() with validation scenes (see above).
inline TrainingResult train(const TrainingScenes& training, const TrainingScenes& validation,
                            const TrainingOptions& options = {}) {
  return train(training, options, &validation);
}

/// Builds the trees of `scenes` (make_training_scenes with options.threads) and trains on them (DESIGN §2a:
/// `cairn::train(scenes, expected_counts, {.seed = 7})`). Throws as make_training_scenes and train.
template <SceneRange Scenes>
TrainingResult train(const Scenes& scenes, std::span<const std::size_t> expected_counts,
                     const TrainingOptions& options = {}, DensityKind density = DensityKind::inverse_sum) {
  return train(make_training_scenes(scenes, expected_counts, density, Euclidean{}, options.threads), options);
}

}  // namespace cairn
