// cairn_bench_parallel: what a parallel call costs and what a second thread buys.
//
//   parallel/empty/pool      cairn::parallel_for of 2 empty blocks on 2 threads (the process's thread pool)
//   parallel/empty/openmp    the same loop as `#pragma omp parallel for schedule(dynamic, 1) num_threads(2)`
//                            (only when this benchmark is built with OpenMP)
//   parallel/empty/spawn     the same loop on a std::thread started and joined per call
//   parallel/*/one_thread    the reference: the same 2 blocks with threads = 1 (no pool)
//   parallel/spin/*          the same with 2 blocks of ~20 µs of arithmetic each: does a small call gain?
//   parallel/density_tree    the density tree of n = 4096 uniform points, d = 16, float, 1 and 2 threads
//   parallel/scene           the bundled 300-point, 14-dimensional scene (examples/data/scene_3.csv), float,
//                            1 and 2 threads (the tree may stay on one thread at this size whatever is asked)
// All wall time. Ratios belong to runs of one binary; see docs/performance.md.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>
#include <cairn/io/csv.hpp>

#include <Eigen/Core>

#if defined(CAIRN_BENCH_OPENMP)
#include <omp.h>
#endif

namespace {

/// ~20 µs of dependent arithmetic that the compiler cannot remove.
double spin(std::size_t block) {
  double x = static_cast<double>(block) + 1.0;
  for (int i = 0; i < 20000; ++i) x = x * 0.999999 + 1e-9;
  return x;
}

struct EmptyBody {
  void operator()(std::size_t block) const { benchmark::DoNotOptimize(block); }
};

struct SpinBody {
  void operator()(std::size_t block) const { benchmark::DoNotOptimize(spin(block)); }
};

template <class Body>
void BM_pool(benchmark::State& state) {
  for (auto _ : state) cairn::parallel_for(2, Body{}, 2);
}

template <class Body>
void BM_one_thread(benchmark::State& state) {
  for (auto _ : state) cairn::parallel_for(2, Body{}, 1);
}

#if defined(CAIRN_BENCH_OPENMP)
template <class Body>
void BM_openmp(benchmark::State& state) {
  const Body body;
  for (auto _ : state) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
    for (long long b = 0; b < 2; ++b) body(static_cast<std::size_t>(b));
  }
}
#endif

template <class Body>
void BM_spawn(benchmark::State& state) {
  const Body body;
  for (auto _ : state) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t b = next.fetch_add(1); b < 2; b = next.fetch_add(1)) body(b);
    };
    std::thread helper(worker);
    worker();
    helper.join();
  }
}

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;

void BM_density_tree(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  cairn::Rng rng = cairn::Rng::stream(20040101, n * 1000 + d);
  Matrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(cairn::uniform01(rng));
  for (auto _ : state) {
    const cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {threads}});
    benchmark::DoNotOptimize(tree.parent.data());
  }
}

void BM_scene(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const Matrix x = cairn::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv").matrix().cast<float>();
  for (auto _ : state) {
    const cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {threads}});
    benchmark::DoNotOptimize(tree.parent.data());
  }
}

}  // namespace

BENCHMARK(BM_pool<EmptyBody>)->Name("parallel/empty/pool")->UseRealTime();
#if defined(CAIRN_BENCH_OPENMP)
BENCHMARK(BM_openmp<EmptyBody>)->Name("parallel/empty/openmp")->UseRealTime();
#endif
BENCHMARK(BM_spawn<EmptyBody>)->Name("parallel/empty/spawn")->UseRealTime();
BENCHMARK(BM_one_thread<EmptyBody>)->Name("parallel/empty/one_thread")->UseRealTime();
BENCHMARK(BM_one_thread<SpinBody>)->Name("parallel/spin/one_thread")->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pool<SpinBody>)->Name("parallel/spin/pool")->UseRealTime()->Unit(benchmark::kMicrosecond);
#if defined(CAIRN_BENCH_OPENMP)
BENCHMARK(BM_openmp<SpinBody>)->Name("parallel/spin/openmp")->UseRealTime()->Unit(benchmark::kMicrosecond);
#endif
BENCHMARK(BM_spawn<SpinBody>)->Name("parallel/spin/spawn")->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_density_tree)
    ->Name("parallel/density_tree")
    ->ArgNames({"n", "d", "threads"})
    ->Args({4096, 16, 1})
    ->Args({4096, 16, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_scene)
    ->Name("parallel/scene")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
