// The stability selection of cairn::prune (the default, DensityMstSelection::stability: the excess-of-mass
// selection of Campello, Moulavi & Sander 2013 over the density tree's edges) against the paper's rules
// (DensityMstParameters::paper(), Mundhenk et al. 2004) on the same trees, in the same process: the bundled
// 300-point scene and random trees of 10^3 to 10^5 nodes, the layout made once (DensityMstPruner, as re_prune does).
#include <benchmark/benchmark.h>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/core/random.hpp>
#include <cairn/io/csv_reader.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

const cairn::DensityTree& scene_tree() {
  static const cairn::DensityTree tree = [] {
    const auto table = cairn::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv");
    return cairn::make_density_tree(table.matrix(), cairn::DensityKind::sum_inverse, cairn::Euclidean{},
                                    {.threads = {1}});
  }();
  return tree;
}

/// A random recursive tree: node r's parent uniform among nodes 0..r−1 (node index = density rank), exponential
/// edge lengths; seeded.
cairn::DensityTree random_tree(std::size_t n) {
  cairn::Rng rng(2026);
  cairn::DensityTree tree;
  tree.parent.assign(n, cairn::DensityTree::no_parent);
  tree.edge_length.assign(n, 0.0);
  tree.order.resize(n);
  tree.rank.resize(n);
  tree.density.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    tree.order[r] = r;
    tree.rank[r] = r;
    tree.density[r] = static_cast<double>(n - r);
    if (r == 0) continue;
    tree.parent[r] = cairn::uniform_index(rng, r);
    tree.edge_length[r] = -std::log(1.0 - cairn::uniform01(rng));
  }
  tree.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) tree.subtree_size[tree.parent[r]] += tree.subtree_size[r];
  return tree;
}

/// Re-prune one tree; argument 0: 0 = the scene, else the random tree's size; argument 1: 1 = stability, 0 = rules.
void BM_reprune_selection(benchmark::State& state) {
  const cairn::DensityTree tree =
      state.range(0) == 0 ? scene_tree() : random_tree(static_cast<std::size_t>(state.range(0)));
  cairn::DensityMstParameters p =
      state.range(1) == 1 ? cairn::DensityMstParameters{} : cairn::DensityMstParameters::paper();
  cairn::detail::DensityMstPruner pruner;
  pruner.prepare(tree);
  cairn::DensityMstClustering out;
  for (auto _ : state) {
    pruner.run(p, out);
    benchmark::DoNotOptimize(out.labels.data());
  }
  state.counters["clusters"] = static_cast<double>(out.cluster_count);
  state.counters["ns/node"] =
      benchmark::Counter(static_cast<double>(tree.size()) * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_reprune_selection)
    ->ArgsProduct({{0, 1000, 10000, 100000}, {0, 1}})
    ->ArgNames({"n", "stability"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
