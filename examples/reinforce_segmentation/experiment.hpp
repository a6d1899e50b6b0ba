// Peng & Bhanu's (1998, §5.1) experiment on synthetic scenes: learn the four Phoenix parameters of Table 1 from the
// segmentation's overlap with the true object, by local learning, one global network, simple case-based learning,
// against fixed default parameters. Shared by example_reinforce_segmentation and `cairn reinforce demo`.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <cairn/core/parallel.hpp>
#include <cairn/io/svg_plot.hpp>
#include <cairn/reinforce.hpp>

#include "phoenix.hpp"
#include "scenes.hpp"

namespace reinforce_segmentation {

/// The experiment's sizes: Peng & Bhanu's (80 training and 420 test images; 150 local and 600 global sweeps) or
/// smaller for a quick run.
struct ExperimentSizes {
  std::size_t train = 80;
  std::size_t test = 420;
  int image_size = 64;
  std::size_t local_sweeps = 150;
  std::size_t global_sweeps = 600;
  std::size_t k_min = 2;
  std::size_t k_max = 8;
  std::size_t search_draws = 1000;  ///< case-based learning: seeded draws before coordinate ascent

  static ExperimentSizes quick() { return {40, 60, 48, 30, 60, 2, 6, 200}; }
};

/// The fixed "no learning" parameters: hsmooth 9, maxmin 157.3, splitmin 39, height 19 (Table 1 indices 4, 9, 15, 9).
inline const std::vector<std::size_t> default_indices{4, 9, 15, 9};

inline PhoenixParameters phoenix_parameters(std::span<const double> values) {
  return {static_cast<int>(std::lround(values[0])), values[1], static_cast<int>(std::lround(values[2])), values[3]};
}

/// The reward of parameters on a scene: the best region's overlap with the object (best_overlap).
inline double scene_reward(const Scene& scene, std::span<const double> values) {
  return best_overlap(segment(scene.image, phoenix_parameters(values)), scene.mask);
}

/// The feature matrix of scenes (one row of image_features per scene).
inline Eigen::MatrixXd scene_features(const std::vector<Scene>& scenes) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(scenes.size()), static_cast<Eigen::Index>(feature_count));
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const auto f = image_features(scenes[i].image);
    for (std::size_t j = 0; j < feature_count; ++j) x(Eigen::Index(i), Eigen::Index(j)) = f[j];
  }
  return x;
}

struct MethodResult {
  std::string name;
  double train_reward = 0.0;         ///< mean reward of the chosen parameters on the training scenes
  double test_reward = 0.0;          ///< … on the test scenes
  std::vector<double> test_by_kind;  ///< per SceneKind
  double seconds = 0.0;              ///< training time
  std::size_t reward_calls = 0;      ///< rewards asked during training
};

struct ExperimentResult {
  ExperimentSizes sizes;
  std::vector<MethodResult> methods;  ///< local, global, case-based, default
  std::size_t regions = 0;            ///< K chosen by Calinski–Harabasz
  std::vector<cairn::KScore> k_scores;
  std::vector<std::size_t> region_sizes;
  std::vector<std::vector<std::size_t>> region_kinds;  ///< per region, how many training scenes of each kind
  std::vector<double> local_curve;                     ///< per sweep: mean over regions of the sweep's mean reward
  std::vector<double> global_curve;                    ///< per sweep: the global network's mean reward
  double explained_variance = 0.0;                     ///< share of the features' variance in the 4 components
};

/// Mean reward of a chooser over scenes (chosen values → scene_reward), scenes in parallel.
template <class Choose>
MethodResult score_method(std::string name, const std::vector<Scene>& train, const Eigen::MatrixXd& train_features,
                          const std::vector<Scene>& test, const Eigen::MatrixXd& test_features, Choose&& choose,
                          int threads) {
  MethodResult result;
  result.name = std::move(name);
  const auto mean_over = [&](const std::vector<Scene>& scenes, const Eigen::MatrixXd& features,
                             std::vector<double>* by_kind) {
    std::vector<double> rewards(scenes.size());
    cairn::parallel_for(
        scenes.size(),
        [&](std::size_t i) {
          const auto values = choose(features.row(static_cast<Eigen::Index>(i)));
          rewards[i] = scene_reward(scenes[i], values);
        },
        threads);
    double total = 0.0;
    std::vector<double> sums(scene_kinds.size(), 0.0), counts(scene_kinds.size(), 0.0);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      total += rewards[i];
      const auto kind = static_cast<std::size_t>(scenes[i].kind);
      sums[kind] += rewards[i];
      counts[kind] += 1.0;
    }
    if (by_kind != nullptr) {
      by_kind->resize(sums.size());
      for (std::size_t k = 0; k < sums.size(); ++k) (*by_kind)[k] = counts[k] > 0 ? sums[k] / counts[k] : 0.0;
    }
    return total / static_cast<double>(scenes.size());
  };
  result.train_reward = mean_over(train, train_features, nullptr);
  result.test_reward = mean_over(test, test_features, &result.test_by_kind);
  return result;
}

/// Runs the four methods. `log` (may be empty) hears one line per stage.
inline ExperimentResult run_experiment(const ExperimentSizes& sizes, std::uint64_t seed, int threads,
                                       const std::function<void(const std::string&)>& log = {}) {
  using clock = std::chrono::steady_clock;
  const auto say = [&](const std::string& line) {
    if (log) log(line);
  };
  ExperimentResult out;
  out.sizes = sizes;
  const std::vector<Scene> train = make_scenes(sizes.train, cairn::Rng::stream(seed, 1)(), sizes.image_size);
  const std::vector<Scene> test = make_scenes(sizes.test, cairn::Rng::stream(seed, 2)(), sizes.image_size);
  const Eigen::MatrixXd train_features = scene_features(train);
  const Eigen::MatrixXd test_features = scene_features(test);
  const cairn::ParameterCodec codec = cairn::phoenix_codec();
  std::atomic<std::size_t> calls{0};
  const cairn::RewardFunction reward = [&](std::size_t i, std::span<const double> values) {
    calls.fetch_add(1, std::memory_order_relaxed);
    return scene_reward(train[i], values);
  };

  // Local learning.
  auto start = clock::now();
  const cairn::LocalModel local =
      cairn::train_local_networks(train_features, codec, reward,
                                  {.partition = {.k_min = sizes.k_min, .k_max = sizes.k_max},
                                   .sweeps = sizes.local_sweeps,
                                   .seed = seed,
                                   .threads = {threads}});
  const double local_seconds = std::chrono::duration<double>(clock::now() - start).count();
  const std::size_t local_calls = calls.exchange(0);
  out.regions = local.region_count();
  out.k_scores = local.k_scores;
  out.explained_variance = local.projection.pca.explained_variance_ratio.sum();
  for (const auto& region : local.regions) {
    out.region_sizes.push_back(region.samples.size());
    std::vector<std::size_t> kinds(scene_kinds.size(), 0);
    for (const std::size_t i : region.samples) ++kinds[static_cast<std::size_t>(train[i].kind)];
    out.region_kinds.push_back(kinds);
  }
  for (std::size_t s = 0; s < sizes.local_sweeps; ++s) {
    double total = 0.0;
    std::size_t used = 0;
    for (const auto& region : local.regions) {
      if (region.mean_reward.empty()) continue;
      total += region.mean_reward[std::min(s, region.mean_reward.size() - 1)];  // a stopped region keeps its last
      ++used;
    }
    out.local_curve.push_back(used > 0 ? total / static_cast<double>(used) : 0.0);
  }
  say("local: K = " + std::to_string(out.regions));

  // One global network.
  start = clock::now();
  const cairn::LocalModel global =
      cairn::train_global_network(train_features, codec, reward, {.sweeps = sizes.global_sweeps, .seed = seed});
  const double global_seconds = std::chrono::duration<double>(clock::now() - start).count();
  const std::size_t global_calls = calls.exchange(0);
  out.global_curve = global.regions[0].mean_reward;
  say("global network trained");

  // Simple case-based learning on the same regions.
  start = clock::now();
  const cairn::CaseBasedModel cases =
      cairn::train_case_based(train_features, codec, reward,
                              {.partition = {.k_min = sizes.k_min, .k_max = sizes.k_max},
                               .search = {.random_draws = sizes.search_draws, .seed = seed},
                               .seed = seed,
                               .threads = {threads}});
  const double case_seconds = std::chrono::duration<double>(clock::now() - start).count();
  const std::size_t case_calls = calls.exchange(0);
  say("case-based learning done");

  const cairn::FixedChoice fixed = cairn::fixed_choice(codec, default_indices);
  const auto route = [](const auto& model) { return [&model](const auto& row) { return model.choose(row); }; };
  out.methods.push_back(score_method("local", train, train_features, test, test_features, route(local), threads));
  out.methods.back().seconds = local_seconds;
  out.methods.back().reward_calls = local_calls;
  out.methods.push_back(score_method("global", train, train_features, test, test_features, route(global), threads));
  out.methods.back().seconds = global_seconds;
  out.methods.back().reward_calls = global_calls;
  out.methods.push_back(score_method("CBL", train, train_features, test, test_features, route(cases), threads));
  out.methods.back().seconds = case_seconds;
  out.methods.back().reward_calls = case_calls;
  out.methods.push_back(score_method(
      "default", train, train_features, test, test_features, [&](const auto&) { return fixed.choose(); }, threads));
  return out;
}

/// Block means of `values` over `block` consecutive entries (Peng & Bhanu average every 4 iterations in Fig. 7).
inline std::vector<double> block_means(const std::vector<double>& values, std::size_t block) {
  std::vector<double> out;
  for (std::size_t i = 0; i < values.size(); i += block) {
    const std::size_t end = std::min(values.size(), i + block);
    double total = 0.0;
    for (std::size_t j = i; j < end; ++j) total += values[j];
    out.push_back(total / static_cast<double>(end - i));
  }
  return out;
}

/// The learning curves (Peng & Bhanu's Fig. 7) as an SVG: mean reward per sweep, averaged over blocks of 4 sweeps.
inline void write_learning_curves(const ExperimentResult& result, const std::string& path) {
  cairn::io::SvgPlot plot({.title = "Mean reward received during learning",
                           .x_label = "sweep through the training samples",
                           .y_label = "mean reward (best-region overlap)",
                           .width = 640,
                           .height = 420,
                           .y_range = std::pair{0.0, 1.0},
                           .legend_position = cairn::io::LegendPosition::bottom_right});
  const auto series = [](const std::vector<double>& curve) {
    const std::vector<double> y = block_means(curve, 4);
    std::vector<double> x(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) x[i] = 4.0 * static_cast<double>(i) + 2.0;
    return std::pair{x, y};
  };
  const auto [lx, ly] = series(result.local_curve);
  const auto [gx, gy] = series(result.global_curve);
  plot.line(lx, ly, {.label = "local: " + std::to_string(result.regions) + " networks 4-3-20, mean over regions"});
  plot.line(gx, gy, {.label = "global: one network 4-8-20"});
  plot.write(path);
}

}  // namespace reinforce_segmentation
