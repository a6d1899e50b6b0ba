// Density-MST clusterer (Mundhenk et al. 2004): one 300-point, 14-dim scene clustered end to end (tree + 2
// pruning passes, one thread; the paper: < 200 ms per image on an Athlon 1400) against a naive O(n²) tree
// (plain double loops, kept here) + the same pruning, measured in the same run; and the cost of re-pruning a
// tree of n = 10³..10⁶ nodes (synthetic trees), which must be linear: the ns/node counter stays flat.
#include <benchmark/benchmark.h>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/cluster/density_mst_clusterer.hpp>
#include <cairn/core/random.hpp>
#include <cairn/io/csv.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The bundled 300 × 14 scene with 5 objects (examples/data/scene_3.csv, scripts/make_scene_data.py).
const RowMatrix& scene() {
  static const RowMatrix x = cairn::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv").matrix();
  return x;
}

/// The naive reference: ρ_i = 1/Σ_j ‖x_i − x_j‖ over all j ≠ i, then for each i the nearest denser j, by
/// plain double loops over a row-major matrix (each pair's distance computed twice per pass).
cairn::DensityTree naive_tree(const RowMatrix& x) {
  const auto n = static_cast<std::size_t>(x.rows());
  const auto d = static_cast<std::size_t>(x.cols());
  const double* data = x.data();
  const auto distance = [&](std::size_t i, std::size_t j) {
    double s = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const double t = data[i * d + k] - data[j * d + k];
      s += t * t;
    }
    return std::sqrt(s);
  };
  cairn::DensityTree tree;
  tree.density.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) sum += distance(i, j);
    tree.density[i] = sum > 0 ? 1.0 / sum : std::numeric_limits<double>::infinity();
  }
  const auto denser = [&](std::size_t j, std::size_t i) {
    return tree.density[j] > tree.density[i] || (tree.density[j] == tree.density[i] && j < i);
  };
  tree.parent.assign(n, cairn::DensityTree::no_parent);
  tree.edge_length.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (!denser(j, i)) continue;
      const double dist = distance(i, j);
      if (dist < best) {
        best = dist;
        tree.parent[i] = j;
      }
    }
    if (tree.parent[i] != cairn::DensityTree::no_parent) tree.edge_length[i] = best;
  }
  tree.order.resize(n);
  std::iota(tree.order.begin(), tree.order.end(), std::size_t{0});
  std::sort(tree.order.begin(), tree.order.end(), denser);
  tree.rank.resize(n);
  for (std::size_t r = 0; r < n; ++r) tree.rank[tree.order[r]] = r;
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) tree.subtree_size[tree.parent[tree.order[r]]] += tree.subtree_size[tree.order[r]];
  return tree;
}

const cairn::DensityMstParameters defaults = cairn::DensityMstParameters::paper();  // the rules, two passes

/// The scene's tree and two pruning passes, with the coordinates in T (the scene is stored as double).
template <class T>
void BM_scene_end_to_end(benchmark::State& state) {
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x = scene().cast<T>();
  std::size_t clusters = 0;
  for (auto _ : state) {
    const cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {1}});
    const auto c = cairn::prune(tree, defaults);
    clusters = c.cluster_count;
    benchmark::DoNotOptimize(c.labels.data());
  }
  state.counters["clusters"] = static_cast<double>(clusters);
}

/// The clusterer object as a user calls it (tree, pruning, centroids and the copy kept for predict).
void BM_scene_clusterer_fit(benchmark::State& state) {
  const RowMatrix& x = scene();
  cairn::DensityMstClusterer<cairn::Euclidean, cairn::InverseSum> clusterer(defaults);
  for (auto _ : state) {
    const auto& c = clusterer.fit(x, {.threads = {1}});
    benchmark::DoNotOptimize(c.labels.data());
  }
}

/// predict on the fitted scene: one query (a training point moved off the data) against the 300 kept points.
void BM_scene_clusterer_predict(benchmark::State& state) {
  const RowMatrix& x = scene();
  cairn::DensityMstClusterer<cairn::Euclidean, cairn::InverseSum> clusterer(defaults);
  clusterer.fit(x, {.threads = {1}});
  Eigen::VectorXd query = x.row(17).transpose();
  query[0] += 0.25;
  for (auto _ : state) {
    const auto p = clusterer.predict(query);
    benchmark::DoNotOptimize(p.parent);
  }
}

void BM_scene_naive_reference(benchmark::State& state) {
  const RowMatrix& x = scene();
  std::size_t clusters = 0;
  for (auto _ : state) {
    const auto tree = naive_tree(x);
    const auto c = cairn::prune(tree, defaults);
    clusters = c.cluster_count;
    benchmark::DoNotOptimize(c.labels.data());
  }
  state.counters["clusters"] = static_cast<double>(clusters);
}

/// Pruning alone on the scene's tree (2 passes, with the input checks of cairn::prune).
void BM_scene_prune_only(benchmark::State& state) {
  const cairn::DensityTree tree(scene(), cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {1}});
  for (auto _ : state) {
    const auto c = cairn::prune(tree, defaults);
    benchmark::DoNotOptimize(c.labels.data());
  }
}

/// A synthetic tree: a random density order, each node's parent uniform among the denser nodes (a random
/// recursive tree, depth O(log n)), node indices shuffled so that memory access is as scattered as in a real
/// tree; lengths exponential so that the soft length rule cuts a few edges.
const cairn::DensityTree& synthetic_tree(std::size_t n) {
  static std::map<std::size_t, cairn::DensityTree> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  cairn::Rng rng(n);
  cairn::DensityTree tree;
  tree.order.resize(n);
  std::iota(tree.order.begin(), tree.order.end(), std::size_t{0});
  cairn::shuffle(tree.order.begin(), tree.order.end(), rng);
  tree.rank.resize(n);
  tree.density.resize(n);
  tree.parent.assign(n, cairn::DensityTree::no_parent);
  tree.edge_length.assign(n, 0.0);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = tree.order[r];
    tree.rank[i] = r;
    tree.density[i] = static_cast<double>(n - r);
    if (r == 0) continue;
    tree.parent[i] = tree.order[cairn::uniform_index(rng, r)];
    tree.edge_length[i] = -std::log(1.0 - cairn::uniform01(rng));
  }
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) tree.subtree_size[tree.parent[tree.order[r]]] += tree.subtree_size[tree.order[r]];
  return cache.emplace(n, std::move(tree)).first->second;
}

// Parameters that make both passes cut: the soft length rule fires on the exponential tail.
const cairn::DensityMstParameters reprune_parameters{
    .C1 = 2.0, .K1 = 0.0, .C2 = 2.0, .K2 = 0.0, .min_members = 5, .selection = cairn::DensityMstSelection::rules};

/// Re-pruning as training and DensityMstClusterer::re_prune do it: the tree laid out once, buffers reused.
void BM_reprune(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& tree = synthetic_tree(n);
  cairn::detail::DensityMstPruner pruner;
  pruner.prepare(tree);  // once per tree
  cairn::DensityMstClustering clustering;
  for (auto _ : state) {
    pruner.run(reprune_parameters, clustering);
    benchmark::DoNotOptimize(clustering.labels.data());
  }
  state.counters["ns/node"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["clusters"] = static_cast<double>(clustering.cluster_count);
}

/// The one-off layout of a tree for re-pruning (checks, children lists, depth-first preorder).
void BM_prepare(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& tree = synthetic_tree(n);
  cairn::detail::DensityMstPruner pruner;
  for (auto _ : state) {
    pruner.prepare(tree);
    benchmark::ClobberMemory();
  }
  state.counters["ns/node"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// cairn::prune: layout, input checks and pruning, with fresh allocations.
void BM_prune_checked(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& tree = synthetic_tree(n);
  for (auto _ : state) {
    const auto c = cairn::prune(tree, reprune_parameters);
    benchmark::DoNotOptimize(c.labels.data());
  }
  state.counters["ns/node"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_scene_end_to_end<float>)->Name("BM_scene_end_to_end_float")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_scene_end_to_end<double>)->Name("BM_scene_end_to_end_double")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_scene_clusterer_fit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_scene_clusterer_predict)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_scene_naive_reference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_scene_prune_only)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_reprune)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_prepare)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_prune_checked)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // By name without "/repeats:N": the fastest repetition, or the median when only aggregates are reported.
  std::map<std::string, double> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      std::string name = run.run_name.str();
      if (const auto at = name.find("/repeats:"); at != std::string::npos) name.erase(at);
      const double t = run.cpu_accumulated_time / static_cast<double>(run.iterations);
      if (run.run_type == Run::RT_Iteration) {
        const auto [it, inserted] = seconds.emplace(name, t);
        if (!inserted) it->second = std::min(it->second, t);
      } else if (run.aggregate_name == "median") {
        seconds.emplace(name, t);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& s = reporter.seconds;
  const auto get = [&](const char* name) {
    const auto it = s.find(name);
    return it == s.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  };
  const double naive = get("BM_scene_naive_reference");
  // CPU time: the machine is shared, and every benchmark here runs on one thread.
  std::printf(
      "\nCPU time per call (fastest repetition, or the median of the aggregates). Scene 300 x 14, tree + 2 passes, 1 "
      "thread (target <= 50 us; paper: "
      "< 200 ms on an Athlon 1400); nan = not run:\n");
  for (const char* name : {"BM_scene_end_to_end_float", "BM_scene_end_to_end_double", "BM_scene_clusterer_fit"}) {
    std::printf("  %-30s %8.1f us   naive reference / this = %5.1fx\n", name, get(name) * 1e6, naive / get(name));
  }
  std::printf("  %-30s %8.1f us\n  %-30s %8.1f us\n", "BM_scene_naive_reference", naive * 1e6, "BM_scene_prune_only",
              get("BM_scene_prune_only") * 1e6);
  std::printf("\nRe-prune ns/node (linear when flat):");
  for (long n = 1000; n <= 1000000; n *= 10) {
    std::printf(" n=%ld: %.1f", n, get(("BM_reprune/" + std::to_string(n)).c_str()) / static_cast<double>(n) * 1e9);
  }
  std::printf("\n");
  benchmark::Shutdown();
}
