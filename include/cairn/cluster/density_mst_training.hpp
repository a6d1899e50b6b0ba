// Training the density-MST clusterer from object counts (Mundhenk et al. 2004, §2.3): find the seven parameters
// (C1, K1, L1, C2, K2, L2, min_members) minimising the mean |clusters found − objects expected| over scenes, or,
// when the scenes are labelled, 1 − mean adjusted Rand index. Trees are built once; each evaluation re-prunes them.
// The search is cairn::nelder_mead (cairn/core/optimize/nelder_mead.hpp); its glue is in
// cluster/detail/density_mst_training.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/cluster/density_mst.hpp"
#include "cairn/cluster/density_tree.hpp"
#include "cairn/cluster/detail/density_mst_training.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/metric.hpp"
#include "cairn/core/optimize/nelder_mead.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// What density-MST training minimises.
enum class DensityMstTrainingObjective {
  object_count,   // mean over scenes of |clusters found − objects expected| (the paper's error)
  adjusted_rand,  // 1 − mean over scenes of the adjusted Rand index against the scene's labels
};

namespace detail {
/// Tag of the unchecked DensityMstTrainingScenes constructor, for the make_* functions that checked their input.
struct checked_training_scenes_t {
  explicit checked_training_scenes_t() = default;
};
inline constexpr checked_training_scenes_t checked_training_scenes{};

/// Expected counts: one per scene, each >= 1. Messages name `counts_name` and `scenes_name`.
inline void check_training_counts(std::string_view function, std::string_view counts_name,
                                  std::span<const std::size_t> counts, std::string_view scenes_name,
                                  std::size_t scenes) {
  require_same_size(function, counts_name, counts.size(), scenes_name, scenes);
  for (std::size_t s = 0; s < scenes; ++s) {
    if (counts[s] == 0) {
      throw_invalid(function, std::string(counts_name) + "[" + std::to_string(s) + "]", 0,
                    "must be >= 1 (a clustering has at least one cluster)");
    }
  }
}

/// Labels: one labelling per scene, labels[s].size() = points_of(s).
template <class PointsOf>
void check_training_labels(std::string_view function, std::string_view scenes_name, std::size_t scenes,
                           const std::vector<std::vector<std::size_t>>& labels, PointsOf points_of) {
  require_same_size(function, "labels", labels.size(), scenes_name, scenes);
  for (std::size_t s = 0; s < scenes; ++s) {
    require_same_size(function, "labels[" + std::to_string(s) + "]", labels[s].size(),
                      std::string(scenes_name) + "[" + std::to_string(s) + "]", points_of(s));
  }
}
}  // namespace detail

/// Scenes prepared for training: one density tree per scene (built once, with one density policy), the number
/// of objects expected in each, and optionally each scene's labelling (for the adjusted Rand objective and for
/// reporting the ARI). Checked once, when made; immutable afterwards, so training and scoring trust it.
class DensityMstTrainingScenes {
 public:
  /// Scenes from trees built elsewhere (make_density_tree). O(Σ n_s) to check. Throws cairn::invalid_input
  /// (naming "cairn::DensityMstTrainingScenes") for no trees, expected_counts.size() ≠ trees.size(), a count
  /// of 0, labels neither empty nor one per tree, labels[s].size() ≠ trees[s].size(), a density that is not a
  /// DensityKind, or a malformed tree (empty, sizes that disagree, an order that is not a permutation, a root
  /// with a parent).
  DensityMstTrainingScenes(std::vector<DensityTree> trees, std::vector<std::size_t> expected_counts,
                           DensityKind density = DensityKind::inverse_sum,
                           std::vector<std::vector<std::size_t>> labels = {})
      : trees_(std::move(trees)),
        expected_counts_(std::move(expected_counts)),
        labels_(std::move(labels)),
        density_(density) {
    constexpr std::string_view function = "cairn::DensityMstTrainingScenes";
    if (trees_.empty()) detail::throw_invalid(function, "trees", "must not be empty (no scenes)");
    detail::check_training_counts(function, "expected_counts", expected_counts_, "trees", trees_.size());
    if (!labels_.empty()) {
      detail::check_training_labels(function, "trees", trees_.size(), labels_,
                                    [this](std::size_t s) { return trees_[s].size(); });
    }
    if (density_ != DensityKind::inverse_sum && density_ != DensityKind::sum_inverse) {
      detail::throw_invalid(function, "density", static_cast<int>(density_), "is not a DensityKind");
    }
    detail::DensityMstPruner check;
    for (const DensityTree& tree : trees_) check.prepare(tree, true, function);
  }

  /// For the make_* functions, which check their input before building the trees. Not checked again.
  DensityMstTrainingScenes(detail::checked_training_scenes_t, std::vector<DensityTree> trees,
                           std::vector<std::size_t> expected_counts, DensityKind density,
                           std::vector<std::vector<std::size_t>> labels) noexcept
      : trees_(std::move(trees)),
        expected_counts_(std::move(expected_counts)),
        labels_(std::move(labels)),
        density_(density) {}

  [[nodiscard]] const std::vector<DensityTree>& trees() const noexcept { return trees_; }
  [[nodiscard]] const std::vector<std::size_t>& expected_counts() const noexcept { return expected_counts_; }
  /// Empty, or one labelling per scene (labels()[s].size() = trees()[s].size()).
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& labels() const noexcept { return labels_; }
  /// The density policy the trees were built with (the trained parameters carry it).
  [[nodiscard]] DensityKind density() const noexcept { return density_; }
  [[nodiscard]] std::size_t size() const noexcept { return trees_.size(); }
  [[nodiscard]] bool labelled() const noexcept { return !labels_.empty(); }

 private:
  std::vector<DensityTree> trees_;
  std::vector<std::size_t> expected_counts_;
  std::vector<std::vector<std::size_t>> labels_;
  DensityKind density_ = DensityKind::inverse_sum;
};

/// The search box. C and K are searched linearly; L as ℓ/L ∈ [0, inverse_length_max] (ℓ = length_scale), so
/// that L = +∞ (no hard cut) is the point 0 and large L are not crowded out; min_members log-uniformly.
struct DensityMstTrainingBounds {
  double C_min = -1.0;
  double C_max = 8.0;
  double K_min = -1.0;
  double K_max = 6.0;
  double inverse_length_max = 1.0;  // smallest L searched = length_scale / inverse_length_max
  double length_scale = 0.0;        // ℓ; 0 = the mean edge length over the training trees
  double min_members_min = 1.0;
  double min_members_max = 0.0;  // 0 = half the median scene size (at least min_members_min)
};

/// Progress of a training run, passed to DensityMstTrainingOptions::progress after the initial design and after
/// every optimiser iteration.
struct DensityMstTrainingProgress {
  std::size_t iteration = 0;    // Nelder–Mead iterations so far (0 = after the initial design)
  std::size_t evaluations = 0;  // objective evaluations so far (each re-prunes every scene)
  std::size_t restart = 0;      // the current Nelder–Mead run (0-based)
  double best_error = 0.0;      // best objective value so far
};

struct DensityMstTrainingOptions {
  std::uint64_t seed = 0;  // the only source of randomness (initial design, simplices)
  DensityMstTrainingObjective objective = DensityMstTrainingObjective::object_count;
  std::size_t max_evaluations = 1500;  // objective evaluations (cached repeats are free)
  std::size_t initial_samples = 48;    // Latin-hypercube design points tried before the first simplex
  double target_error = 0.0;           // stop as soon as the best error is at most this
  int passes = 2;                      // pruning passes (not trained; the paper: 2)
  /// An extra start point, scored first (default: DensityMstParameters::paper() with `passes` and the scenes'
  /// density). Training searches the rules (DensityMstSelection::rules), whatever the start's selection.
  /// Values outside the bounds are moved to the nearest bound. Its passes must equal `passes` and its density
  /// the training scenes' density: neither is trained, and a disagreement is rejected, not overwritten.
  std::optional<DensityMstParameters> initial{};
  DensityMstTrainingBounds bounds{};
  Threads threads{};  // scenes are pruned in parallel; results do not depend on it
  std::function<void(const DensityMstTrainingProgress&)> progress{};
  /// Parallel grain: each block of the parallel-for over scenes holds consecutive scenes with at least this many
  /// points in total. The default makes a block about half a millisecond of re-pruning (docs/density_mst.md has the
  /// cost per point), so the paper-sized problem (80 × 300 points) runs on one thread and larger ones in blocks big
  /// enough to pay for the hand-off of every evaluation. Only speed depends on it; results never do.
  std::size_t block_nodes = detail::density_mst_training_block_nodes;
};

/// A parameter set scored on a set of scenes.
struct DensityMstTrainingScore {
  double mean_count_error = 0.0;                                         // mean |clusters found − expected|
  double mean_adjusted_rand = std::numeric_limits<double>::quiet_NaN();  // NaN when the scenes are unlabelled
  std::size_t exact_count_scenes = 0;                                    // scenes where found = expected
  std::vector<std::size_t> clusters_found;                               // per scene
};

/// The outcome of a training run.
struct DensityMstTrainingResult {
  DensityMstParameters parameters;   // the best point found (density = the scenes' density, passes = options)
  double training_error = 0.0;       // the objective at `parameters` on the training scenes
  DensityMstTrainingScore training;  // count error (and ARI when labelled) on the training scenes
  std::optional<DensityMstTrainingScore> validation;  // the same on the validation scenes, when given
  std::size_t evaluations = 0;
  std::size_t iterations = 0;
  std::size_t restarts = 0;                               // Nelder–Mead runs started
  NelderMeadStop stop = NelderMeadStop::max_evaluations;  // why the search stopped
};

namespace detail {

template <class Range>
decltype(auto) range_element(const Range& range, std::size_t i) {
  return std::ranges::begin(range)[static_cast<std::ranges::range_difference_t<const Range>>(i)];
}

inline DensityMstTrainingScore training_score(DensityMstSceneScorer& scorer, const DensityMstParameters& p) {
  const DensityMstSceneTotals totals = scorer.evaluate(p, true);
  return {totals.mean_count_error, totals.mean_adjusted_rand, totals.exact_count_scenes, scorer.found()};
}

inline DensityMstSceneScorer training_scorer(const DensityMstTrainingScenes& scenes, int threads,
                                             std::size_t block_nodes) {
  return DensityMstSceneScorer(scenes.trees(), scenes.expected_counts(), scenes.labels(), threads, block_nodes);
}

/// Checks the options and resolves the bounds against the training scenes.
inline DensityMstParameterMap density_mst_parameter_map(std::string_view function,
                                                        const DensityMstTrainingScenes& scenes,
                                                        const DensityMstTrainingOptions& options) {
  const DensityMstTrainingBounds& b = options.bounds;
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
  DensityMstParameterMap map{b.C_min,        b.C_max,           b.K_min,           b.K_max,        b.inverse_length_max,
                             b.length_scale, b.min_members_min, b.min_members_max, options.passes, scenes.density()};
  map.resolve_automatic(scenes.trees());
  return map;
}

/// Builds one tree per scene after the caller checked counts and labels.
template <class Scenes, class Metric>
DensityMstTrainingScenes build_training_scenes(const Scenes& scenes, std::vector<std::size_t> expected_counts,
                                               std::vector<std::vector<std::size_t>> labels, DensityKind density,
                                               const Metric& metric, Threads threads) {
  const std::size_t count = expected_counts.size();
  std::vector<DensityTree> trees(count);
  parallel_for(
      count,
      [&](std::size_t s) {
        trees[s] = make_density_tree(range_element(scenes, s), density, metric, DensityTreeOptions{Threads{1}});
      },
      threads.count);
  return DensityMstTrainingScenes(checked_training_scenes, std::move(trees), std::move(expected_counts), density,
                                  std::move(labels));
}

template <class Scenes>
std::size_t scene_count(std::string_view function, const Scenes& scenes) {
  const auto count = static_cast<std::size_t>(std::ranges::size(scenes));
  if (count == 0) throw_invalid(function, "scenes", "must not be empty (no scenes)");
  return count;
}

}  // namespace detail

/// A range of point sets (std::vector<Eigen::MatrixXd>, a transform view of scenes, …).
template <class R>
concept SceneRange = std::ranges::random_access_range<const R> && std::ranges::sized_range<const R> &&
    PointSet<std::remove_cvref_t<std::ranges::range_reference_t<const R>>>;

/// Builds the density tree of every scene (in parallel over scenes, each tree single-threaded; identical for any
/// thread count) under `metric` with the policy `density`, and pairs them with the expected object counts.
/// O(Σ d·n_s²). The counts are checked before any tree is built. Throws cairn::invalid_input for zero scenes,
/// expected_counts.size() ≠ scenes, a count of 0, or a scene the tree rejects (empty, non-finite).
template <SceneRange Scenes, class Metric = Euclidean>
DensityMstTrainingScenes make_density_mst_training_scenes(const Scenes& scenes,
                                                          std::span<const std::size_t> expected_counts,
                                                          DensityKind density = DensityKind::inverse_sum,
                                                          Metric metric = {}, Threads threads = {}) {
  constexpr std::string_view function = "cairn::make_density_mst_training_scenes";
  const std::size_t count = detail::scene_count(function, scenes);
  detail::check_training_counts(function, "expected_counts", expected_counts, "scenes", count);
  return detail::build_training_scenes(scenes, {expected_counts.begin(), expected_counts.end()}, {}, density, metric,
                                       threads);
}

/// The same with a labelling of every scene, kept for reporting the adjusted Rand index (and for the adjusted
/// Rand objective); the expected counts are given separately and need not equal the number of distinct labels.
/// Throws as above, and when labels.size() ≠ scenes or labels[s].size() differs from scene s's size.
template <SceneRange Scenes, class Metric = Euclidean>
DensityMstTrainingScenes make_density_mst_training_scenes(const Scenes& scenes,
                                                          std::span<const std::size_t> expected_counts,
                                                          const std::vector<std::vector<std::size_t>>& labels,
                                                          DensityKind density = DensityKind::inverse_sum,
                                                          Metric metric = {}, Threads threads = {}) {
  constexpr std::string_view function = "cairn::make_density_mst_training_scenes";
  const std::size_t count = detail::scene_count(function, scenes);
  detail::check_training_counts(function, "expected_counts", expected_counts, "scenes", count);
  detail::check_training_labels(function, "scenes", count, labels,
                                [&](std::size_t s) { return cairn::points(detail::range_element(scenes, s)).size(); });
  return detail::build_training_scenes(scenes, {expected_counts.begin(), expected_counts.end()}, labels, density,
                                       metric, threads);
}

/// Labelled scenes: the expected count of each scene is its number of distinct labels, and the labels are kept
/// for the adjusted Rand objective. Throws cairn::invalid_input for zero scenes, labels.size() ≠ scenes, a
/// scene's labels of another size than the scene, or a scene the tree rejects (empty, non-finite).
template <SceneRange Scenes, class Metric = Euclidean>
DensityMstTrainingScenes make_labelled_density_mst_training_scenes(const Scenes& scenes,
                                                                   const std::vector<std::vector<std::size_t>>& labels,
                                                                   DensityKind density = DensityKind::inverse_sum,
                                                                   Metric metric = {}, Threads threads = {}) {
  constexpr std::string_view function = "cairn::make_labelled_density_mst_training_scenes";
  const std::size_t count = detail::scene_count(function, scenes);
  detail::check_training_labels(function, "scenes", count, labels,
                                [&](std::size_t s) { return cairn::points(detail::range_element(scenes, s)).size(); });
  std::vector<std::size_t> counts(count);
  for (std::size_t s = 0; s < count; ++s) {
    std::vector<std::size_t> distinct = labels[s];
    std::sort(distinct.begin(), distinct.end());
    counts[s] = static_cast<std::size_t>(std::unique(distinct.begin(), distinct.end()) - distinct.begin());
  }
  // A count of 0 means an empty scene, which make_density_tree rejects with its own message.
  return detail::build_training_scenes(scenes, std::move(counts), labels, density, metric, threads);
}

/// A labelled scene: a point set `points` and one integer label per point in `labels` (a std::vector of
/// std::size_t), such as the scenes of cairn::generate_scenes (cairn/datasets.hpp).
template <class S>
concept LabelledScene = requires(const S& scene) {
  requires PointSet<decltype(scene.points)>;
  { scene.labels } -> std::convertible_to<const std::vector<std::size_t>&>;
};

/// Labelled scenes with their object counts (the distinct labels of each scene) and labels; Euclidean metric.
/// Throws as make_labelled_density_mst_training_scenes.
template <LabelledScene S>
DensityMstTrainingScenes make_density_mst_training_scenes(const std::vector<S>& scenes,
                                                          DensityKind density = DensityKind::inverse_sum,
                                                          Threads threads = {}) {
  std::vector<std::vector<std::size_t>> labels(scenes.size());
  for (std::size_t s = 0; s < scenes.size(); ++s) labels[s] = scenes[s].labels;
  std::vector<point_view_t<decltype(scenes.front().points)>> points;  // non-owning views of the scenes' points
  points.reserve(scenes.size());
  for (const S& scene : scenes) points.push_back(cairn::points(scene.points));
  return make_labelled_density_mst_training_scenes(points, labels, density, Euclidean{}, threads);
}

/// Scores one parameter set on prepared scenes: mean |clusters − expected|, scenes counted exactly, and the mean
/// adjusted Rand index when the scenes are labelled. O(Σ n_s) (plus O(n_s log n_s) per labelled scene); parallel
/// over scenes, identical for any thread count. Throws cairn::invalid_input for invalid parameters, or
/// parameters.density other than scenes.density() (the trees were built with that policy).
inline DensityMstTrainingScore evaluate_density_mst_parameters(const DensityMstTrainingScenes& scenes,
                                                               const DensityMstParameters& parameters,
                                                               Threads threads = {}) {
  constexpr std::string_view function = "cairn::evaluate_density_mst_parameters";
  detail::validate_density_mst_parameters(function, parameters);
  if (parameters.density != scenes.density()) {
    detail::throw_invalid(function, "parameters.density", std::string(to_string(parameters.density)),
                          std::string("must equal scenes.density() = ") + to_string(scenes.density()) +
                              " (the trees were built with it)");
  }
  auto scorer = detail::training_scorer(scenes, threads.count, detail::density_mst_training_block_nodes);
  return detail::training_score(scorer, parameters);
}

/// Trains the seven parameters on `training` (Mundhenk et al. 2004, §2.3) and, when `validation` is given,
/// scores the result on it with the same parameters.
///
/// The objective — mean |clusters − expected| or 1 − mean ARI — is piecewise constant in the parameters, so the
/// search is derivative-free (cairn::nelder_mead): the parameters live in the unit cube [0, 1]^7 (C and K linear
/// in their bounds, L as ℓ/L so that 0 means L = +∞, min_members log-uniform); the start point (options.initial,
/// or DensityMstParameters::paper()) and a seeded Latin hypercube of options.initial_samples points are scored first;
/// then Nelder–Mead runs (adaptive coefficients, points clamped to the cube, ties accepted so that a simplex
/// walks across plateaus) alternate between restarts at the best point with shrinking random simplices (edges
/// 0.25, 0.1, 0.04) and starts at the next-best design points, each run ending when its best stalls for 84
/// iterations or its simplex shrinks below 1e-4. Repeated points are answered from a cache. Stops at
/// options.max_evaluations, when the best error reaches options.target_error, or after 16 runs in a row that
/// met only cached points.
///
/// Each evaluation re-prunes every cached tree: O(Σ n_s) time, parallel over scenes. The result depends only
/// on the scenes and options.seed — not on the thread count. options.progress is called on the calling thread.
/// Throws cairn::invalid_input for the adjusted Rand objective without labels, validation scenes of another
/// density policy than the training scenes, invalid bounds/options, an invalid options.initial, or one whose
/// passes differ from options.passes or whose density differs from training.density().
inline DensityMstTrainingResult train_density_mst(const DensityMstTrainingScenes& training,
                                                  const DensityMstTrainingOptions& options = {},
                                                  const DensityMstTrainingScenes* validation = nullptr) {
  constexpr std::string_view function = "cairn::train_density_mst";
  if (options.objective == DensityMstTrainingObjective::adjusted_rand && !training.labelled()) {
    detail::throw_invalid(function, "options.objective",
                          "adjusted_rand needs labelled training scenes (training.labels())");
  }
  if (validation != nullptr && validation->density() != training.density()) {
    detail::throw_invalid(function, "validation.density()", std::string(to_string(validation->density())),
                          std::string("must equal training.density() = ") + to_string(training.density()));
  }
  const detail::DensityMstParameterMap map = detail::density_mst_parameter_map(function, training, options);
  DensityMstParameters start = DensityMstParameters::paper();  // the rules' values, whatever the defaults are
  start.passes = options.passes;
  start.density = training.density();
  if (options.initial) {
    start = *options.initial;
    detail::validate_density_mst_parameters(function, start);
    if (start.passes != options.passes) {
      detail::throw_invalid(
          function, "options.initial->passes", start.passes,
          "must equal options.passes = " + std::to_string(options.passes) + " (passes are not trained)");
    }
    if (start.density != training.density()) {
      detail::throw_invalid(function, "options.initial->density", std::string(to_string(start.density)),
                            std::string("must equal training.density() = ") + to_string(training.density()) +
                                " (the trees were built with it)");
    }
  }

  auto scorer = detail::training_scorer(training, options.threads.count, options.block_nodes);
  detail::DensityMstSearch search;
  search.seed = options.seed;
  search.max_evaluations = options.max_evaluations;
  search.design_points = options.initial_samples;
  search.target = options.target_error;
  search.adjusted_rand = options.objective == DensityMstTrainingObjective::adjusted_rand;
  if (options.progress) {
    search.progress = [&options](const NelderMeadProgress& p) {
      options.progress(DensityMstTrainingProgress{p.iteration, p.evaluations, p.restart, p.best_value});
    };
  }
  const NelderMeadResult found = search.run(scorer, map, start);

  DensityMstTrainingResult result;
  result.parameters = map.parameters(found.point);
  result.training_error = found.value;
  result.evaluations = found.evaluations;
  result.iterations = found.iterations;
  result.restarts = found.restarts;
  result.stop = found.stop;
  result.training = detail::training_score(scorer, result.parameters);
  if (validation != nullptr) {
    auto validation_scorer = detail::training_scorer(*validation, options.threads.count, options.block_nodes);
    result.validation = detail::training_score(validation_scorer, result.parameters);
  }
  return result;
}

/// train_density_mst() with validation scenes (see above).
inline DensityMstTrainingResult train_density_mst(const DensityMstTrainingScenes& training,
                                                  const DensityMstTrainingScenes& validation,
                                                  const DensityMstTrainingOptions& options = {}) {
  return train_density_mst(training, options, &validation);
}

/// Builds the trees of `scenes` (make_density_mst_training_scenes with options.threads) and trains on them:
/// `cairn::train_density_mst(scenes, expected_counts, {.seed = 7})`. Throws as make_density_mst_training_scenes
/// and train_density_mst.
template <SceneRange Scenes>
DensityMstTrainingResult train_density_mst(const Scenes& scenes, std::span<const std::size_t> expected_counts,
                                           const DensityMstTrainingOptions& options = {},
                                           DensityKind density = DensityKind::inverse_sum) {
  return train_density_mst(
      make_density_mst_training_scenes(scenes, expected_counts, density, Euclidean{}, options.threads), options);
}

}  // namespace cairn
