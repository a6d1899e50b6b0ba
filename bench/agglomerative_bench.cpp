// cairn_bench_agglomerative: the dendrogram of 5 000 points in 16 dimensions (Gaussian blobs of four widths around
// 10 centres plus 5 % uniform noise, the recipe of bench/peers/linkage.py with cairn's own seeded generator) for
// single, complete, average and Ward linkage, 1 and 2 threads, the chain on the full matrix (the default at this size)
// and on the condensed one; and the parts: the distance matrices by the kernel, and the nearest-neighbour chain
// alone. Times: wall and CPU time of the whole process (every thread). With CAIRN_PEER_DIR set (by
// bench/peers/linkage.py), also the dendrograms of that script's CSV file, written back for it to compare.
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <cairn/cluster/agglomerative.hpp>
#include <cairn/core.hpp>
#include <cairn/io/csv_reader.hpp>

#include <Eigen/Core>

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const Matrix& data() {
  static const Matrix x = [] {
    cairn::Rng rng(1983);
    const std::size_t n = 5000, d = 16;
    Matrix centres(10, d);
    std::vector<double> spread(10);
    const double widths[4] = {0.5, 1.0, 1.5, 2.0};
    for (Eigen::Index c = 0; c < 10; ++c) {
      for (Eigen::Index k = 0; k < centres.cols(); ++k) centres(c, k) = cairn::uniform_real(rng, -10, 10);
      spread[static_cast<std::size_t>(c)] = widths[cairn::uniform_index(rng, 4)];
    }
    Matrix p(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      const bool noise = cairn::uniform01(rng) < 0.05;
      const auto c = static_cast<Eigen::Index>(cairn::uniform_index(rng, 10));
      for (Eigen::Index k = 0; k < p.cols(); ++k) {
        p(i, k) = noise ? cairn::uniform_real(rng, -12, 12)
                        : cairn::normal(rng, centres(c, k), spread[static_cast<std::size_t>(c)]);
      }
    }
    return p;
  }();
  return x;
}

/// matrix: 1 = the full n × n matrix (the default here), 0 = condensed.
void linkage_full(benchmark::State& state) {
  const auto linkage = static_cast<cairn::Linkage>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const std::size_t full = state.range(2) != 0 ? 16384 : 0;
  state.SetLabel(std::string(cairn::linkage_name(linkage)));
  cairn::Dendrogram d;
  for (auto _ : state) {
    d = cairn::agglomerative(data(), {linkage, {threads}, full});
    benchmark::DoNotOptimize(d.merges.data());
  }
  state.counters["top_height"] = d.merges.back().height;
}
BENCHMARK(linkage_full)
    ->ArgNames({"linkage", "threads", "full"})
    ->ArgsProduct({{0, 1, 2, 3}, {1, 2}, {1}})
    ->ArgsProduct({{1, 2, 3}, {1}, {0}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void linkage_condensed_distances(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto c = cairn::detail::run_condensed_euclidean(cairn::detail::active_kernel_isa(), cairn::points(data()), threads);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(linkage_condensed_distances)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void linkage_square_distances(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto c = cairn::detail::run_square_euclidean(cairn::detail::active_kernel_isa(), cairn::points(data()), threads);
    benchmark::DoNotOptimize(c.row(0));
  }
}
BENCHMARK(linkage_square_distances)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void linkage_square_chain_only(benchmark::State& state) {
  const auto linkage = static_cast<cairn::Linkage>(state.range(0));
  state.SetLabel(std::string(cairn::linkage_name(linkage)));
  for (auto _ : state) {
    state.PauseTiming();
    auto square = cairn::detail::run_square_euclidean(cairn::detail::active_kernel_isa(), cairn::points(data()), 1);
    state.ResumeTiming();
    auto raw = cairn::detail::nn_chain_square(square, cairn::detail::linkage_update(linkage),
                                              cairn::detail::active_kernel_isa());
    benchmark::DoNotOptimize(raw.height.data());
  }
}
BENCHMARK(linkage_square_chain_only)
    ->ArgNames({"linkage"})
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void linkage_chain_only(benchmark::State& state) {
  const auto linkage = static_cast<cairn::Linkage>(state.range(0));
  state.SetLabel(std::string(cairn::linkage_name(linkage)));
  const auto condensed =
      cairn::detail::run_condensed_euclidean(cairn::detail::active_kernel_isa(), cairn::points(data()), 1);
  const std::size_t n = static_cast<std::size_t>(data().rows());
  for (auto _ : state) {
    state.PauseTiming();
    auto copy = condensed.clone();
    state.ResumeTiming();
    auto raw =
        cairn::detail::nn_chain(copy, n, cairn::detail::linkage_update(linkage), cairn::detail::active_kernel_isa());
    benchmark::DoNotOptimize(raw.height.data());
  }
}
BENCHMARK(linkage_chain_only)
    ->ArgNames({"linkage"})
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The dendrogram of DIR/blobs_5000x16.csv (bench/peers/linkage.py's file), written to
/// DIR/dendrogram_<linkage>_bench.csv as a,b,height,size (heights with 17 digits) for the script to compare.
void linkage_peer_file(benchmark::State& state, const std::string& dir) {
  const auto linkage = static_cast<cairn::Linkage>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  state.SetLabel(std::string(cairn::linkage_name(linkage)));
  const auto table = cairn::io::read_csv(dir + "/blobs_5000x16.csv");
  const Eigen::Map<const Matrix> x(table.values.data(), static_cast<Eigen::Index>(table.rows),
                                   static_cast<Eigen::Index>(table.values.size() / table.rows));
  cairn::Dendrogram d;
  for (auto _ : state) {
    d = cairn::agglomerative(x, {linkage, {threads}});
    benchmark::DoNotOptimize(d.merges.data());
  }
  std::ofstream out(dir + "/dendrogram_" + std::string(cairn::linkage_name(linkage)) + "_bench.csv");
  out << "a,b,height,size\n" << std::setprecision(17);
  for (const auto& m : d.merges) out << m.a << ',' << m.b << ',' << m.height << ',' << m.size << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* dir = std::getenv("CAIRN_PEER_DIR")) {
    benchmark::RegisterBenchmark("linkage_peer", linkage_peer_file, std::string(dir))
        ->ArgNames({"linkage", "threads"})
        ->ArgsProduct({{0, 1, 2, 3}, {1, 2}})
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
