// Local reinforcement learning (Peng & Bhanu 1998) on the segmentation experiment of
// examples/reinforce_segmentation: a full local-learning run (80 training scenes, PCA to 4, K by Calinski–Harabasz
// over 2 … 8, 150 sweeps of 4 → 3 → 20 networks, every reward a Phoenix-like segmentation) on 1 and 2 threads,
// against the same-run reference of the global network (one 4 → 8 → 20 network, 600 sweeps over the 80 scenes).
// Also: one segmentation with its reward (the cost of a reward call) and the learner alone on a tabulated reward
// (the cost of partition + sampling + update without the segmenter).
// GCC 12 with -march=native on AVX-512 reports a false -Wmaybe-uninitialized inside Eigen 3.4's GEMM packing (the PCA's
// products); the warning is in Eigen, not in cairn.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <benchmark/benchmark.h>

#include <cstddef>
#include <span>
#include <vector>

#include <cairn/reinforce.hpp>

#include "../examples/reinforce_segmentation/experiment.hpp"

namespace {

using namespace reinforce_segmentation;

struct Data {
  std::vector<Scene> scenes = make_scenes(80, 20261218);
  Eigen::MatrixXd features = scene_features(scenes);
  cairn::ParameterCodec codec = cairn::phoenix_codec();
};

const Data& data() {
  static const Data d;
  return d;
}

void BM_LocalLearning(benchmark::State& state) {
  const Data& d = data();
  const cairn::RewardFunction reward = [&](std::size_t i, std::span<const double> v) {
    return scene_reward(d.scenes[i], v);
  };
  const int threads = static_cast<int>(state.range(0));
  std::size_t regions = 0;
  for (auto _ : state) {
    const auto model = cairn::train_local_networks(d.features, d.codec, reward, {.seed = 1, .threads = {threads}});
    regions = model.region_count();
    benchmark::DoNotOptimize(model.networks.data());
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["reward_calls"] = 150.0 * 80.0;
  state.counters["rewards_per_s"] = benchmark::Counter(150.0 * 80.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LocalLearning)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GlobalNetwork(benchmark::State& state) {
  const Data& d = data();
  const cairn::RewardFunction reward = [&](std::size_t i, std::span<const double> v) {
    return scene_reward(d.scenes[i], v);
  };
  for (auto _ : state) {
    const auto model = cairn::train_global_network(d.features, d.codec, reward, {.seed = 1});
    benchmark::DoNotOptimize(model.networks.data());
  }
  state.counters["reward_calls"] = 600.0 * 80.0;
  state.counters["rewards_per_s"] = benchmark::Counter(600.0 * 80.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GlobalNetwork)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SegmentAndReward(benchmark::State& state) {
  const Data& d = data();
  const auto values = cairn::fixed_choice(d.codec, default_indices).choose();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene_reward(d.scenes[i], values));
    i = (i + 1) % d.scenes.size();
  }
}
BENCHMARK(BM_SegmentAndReward)->Unit(benchmark::kMicrosecond);

/// The learner alone: the same run with the reward read from a table (a hash of sample and parameter indices).
void BM_LocalLearningTabulatedReward(benchmark::State& state) {
  const Data& d = data();
  const cairn::RewardFunction reward = [](std::size_t i, std::span<const double> v) {
    const auto h = static_cast<unsigned>(i * 2654435761u) ^ static_cast<unsigned>(v[0] * 7 + v[2] * 13 + v[3]);
    return static_cast<double>(h % 1000u) / 999.0;
  };
  for (auto _ : state) {
    const auto model = cairn::train_local_networks(d.features, d.codec, reward, {.seed = 1, .threads = {1}});
    benchmark::DoNotOptimize(model.networks.data());
  }
  state.counters["updates_per_s"] = benchmark::Counter(150.0 * 80.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LocalLearningTabulatedReward)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
