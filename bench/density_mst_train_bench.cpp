// Training the density-MST clusterer from object counts (Mundhenk et al. 2004 §2.3): one training run's wall time
// and objective evaluations per second on the paper-sized problem (80 scenes × 300 features × 44 dims), with the
// references measured in the same run: building the 80 trees once, and an evaluation through the public prune()
// (which copies and validates each tree on every call) instead of the training's prepared pruners.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/datasets/synthetic_scenes.hpp>
#include <cairn/cluster/density_mst_training.hpp>

namespace {

const std::vector<cairn::SyntheticScene>& paper_scenes() {
  static const std::vector<cairn::SyntheticScene> scenes = [] {
    cairn::SceneOptions options;
    options.spatial = true;
    return cairn::generate_scenes(cairn::ObjectCatalogue::paper_like(), 80, options, 1001);
  }();
  return scenes;
}

const cairn::DensityMstTrainingScenes& paper_training(cairn::DensityKind density) {
  static const cairn::DensityMstTrainingScenes inverse_sum =
      cairn::make_density_mst_training_scenes(paper_scenes(), cairn::DensityKind::inverse_sum);
  static const cairn::DensityMstTrainingScenes sum_inverse =
      cairn::make_density_mst_training_scenes(paper_scenes(), cairn::DensityKind::sum_inverse);
  return density == cairn::DensityKind::inverse_sum ? inverse_sum : sum_inverse;
}

std::size_t total_nodes(const cairn::DensityMstTrainingScenes& scenes) {
  std::size_t n = 0;
  for (const auto& tree : scenes.trees()) n += tree.size();
  return n;
}

/// The 80 trees, built once per training run (the O(d·n²) part; training itself never touches the points).
void BM_BuildTrainingTrees(benchmark::State& state) {
  const auto& scenes = paper_scenes();
  const cairn::Threads threads{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    auto training = cairn::make_density_mst_training_scenes(scenes, cairn::DensityKind::inverse_sum, threads);
    benchmark::DoNotOptimize(training.trees().data());
  }
  state.counters["scenes/s"] =
      benchmark::Counter(static_cast<double>(scenes.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BuildTrainingTrees)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

const cairn::DensityMstTrainingScenes& large_training() {
  static const cairn::DensityMstTrainingScenes scenes = [] {
    cairn::SceneOptions options;
    options.spatial = true;
    options.features_per_scene = 1200;
    return cairn::make_density_mst_training_scenes(
        cairn::generate_scenes(cairn::ObjectCatalogue::paper_like(), 80, options, 1003));
  }();
  return scenes;
}

/// One objective evaluation: re-prune all 80 prepared trees with one parameter set and count the clusters.
/// Arguments: threads, parallel grain (DensityMstTrainingOptions::block_nodes), scene size (300 = the paper's, or
/// 1200).
void BM_TrainingEvaluation(benchmark::State& state) {
  const auto& training = state.range(2) == 300 ? paper_training(cairn::DensityKind::inverse_sum) : large_training();
  auto scorer = cairn::detail::training_scorer(training, static_cast<int>(state.range(0)),
                                               static_cast<std::size_t>(state.range(1)));
  const auto p = cairn::DensityMstParameters::paper();  // the rules, the paper's density
  for (auto _ : state) benchmark::DoNotOptimize(scorer.evaluate(p, false).mean_count_error);
  state.counters["evaluations/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["nodes/s"] =
      benchmark::Counter(static_cast<double>(total_nodes(training)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TrainingEvaluation)
    ->Args({1, 32768, 300})
    ->Args({2, 32768, 300})
    ->Args({2, 4096, 300})
    ->Args({1, 32768, 1200})
    ->Args({2, 32768, 1200})
    ->ArgNames({"threads", "block_nodes", "points"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

/// The same evaluation with labels (one thread): the adjusted Rand objective adds an O(n log n) contingency table
/// per scene.
void BM_TrainingEvaluationAri(benchmark::State& state) {
  const auto& training = paper_training(cairn::DensityKind::inverse_sum);
  auto scorer = cairn::detail::training_scorer(training, 1, cairn::detail::density_mst_training_block_nodes);
  const auto p = cairn::DensityMstParameters::paper();  // the rules, the paper's density
  for (auto _ : state) benchmark::DoNotOptimize(scorer.evaluate(p, true).mean_adjusted_rand);
  state.counters["evaluations/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TrainingEvaluationAri)->Unit(benchmark::kMicrosecond);

/// Reference: the same evaluation through the public prune(), one call per scene on one thread.
void BM_TrainingEvaluationViaPrune(benchmark::State& state) {
  const auto& training = paper_training(cairn::DensityKind::inverse_sum);
  const auto p = cairn::DensityMstParameters::paper();  // the rules, the paper's density
  for (auto _ : state) {
    std::size_t error = 0;
    for (std::size_t s = 0; s < training.size(); ++s) {
      const std::size_t found = cairn::prune(training.trees()[s], p).cluster_count;
      const std::size_t e = training.expected_counts()[s];
      error += found > e ? found - e : e - found;
    }
    benchmark::DoNotOptimize(error);
  }
  state.counters["evaluations/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TrainingEvaluationViaPrune)->Unit(benchmark::kMicrosecond);

/// One whole training run (trees cached): the default 1500 evaluations, seed 1, counts only.
void BM_TrainingRun(benchmark::State& state) {
  const auto density = state.range(1) == 0 ? cairn::DensityKind::inverse_sum : cairn::DensityKind::sum_inverse;
  const auto& training = paper_training(density);
  cairn::DensityMstTrainingOptions options;
  options.seed = 1;
  options.threads = cairn::Threads{static_cast<int>(state.range(0))};
  std::size_t evaluations = 0;
  double error = 0.0;
  for (auto _ : state) {
    const auto result = cairn::train_density_mst(training, options);
    evaluations = result.evaluations;
    error = result.training_error;
    benchmark::DoNotOptimize(result.parameters.C1);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["training_error"] = error;
}
BENCHMARK(BM_TrainingRun)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->ArgNames({"threads", "sum_inverse"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
