// cairn_bench_dbscan: DBSCAN on 20 000 points at d = 2 and d = 16 (12 Gaussian blobs of standard deviation 0.5, 0.75,
// 1 or 1.5, centres uniform in [-L, L]^d with L = 30 for d = 2 and 10 for d = 16, plus 10 % uniform noise: the recipe
// of bench/peers/dbscan.py, with cairn's own seeded generator), 1 and 2 threads;
// the ε-neighbour search alone by the grid, the blocked kernel and the generic path, to place the grid/kernel
// switch (docs/dbscan.md, "Grid or kernel").
//   d = 2:  ε = 0.3, min_points = 10        d = 16: ε = 3.0, min_points = 10
// Counters: clusters, noise, pairs (ε-neighbour pairs found), pairs_per_s (distance evaluations n(n−1)/2 per second;
// for the grid the same n(n−1)/2, so that the figures compare).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <cairn/cluster/dbscan.hpp>
#include <cairn/core.hpp>
#include <cairn/io/csv_reader.hpp>

#include <Eigen/Core>

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Matrix blobs(std::size_t n, std::size_t d) {
  cairn::Rng rng(1996 + d);
  Matrix centres(12, static_cast<Eigen::Index>(d));
  std::vector<double> spread(12);
  const double widths[4] = {0.5, 0.75, 1.0, 1.5};
  const double half = d == 2 ? 30.0 : 10.0;
  for (Eigen::Index c = 0; c < 12; ++c) {
    for (Eigen::Index k = 0; k < centres.cols(); ++k) centres(c, k) = cairn::uniform_real(rng, -half, half);
    spread[static_cast<std::size_t>(c)] = widths[cairn::uniform_index(rng, 4)];
  }
  Matrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const bool noise = cairn::uniform01(rng) < 0.1;
    const auto c = static_cast<Eigen::Index>(cairn::uniform_index(rng, 12));
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      x(i, k) = noise ? cairn::uniform_real(rng, -1.2 * half, 1.2 * half)
                      : cairn::normal(rng, centres(c, k), spread[static_cast<std::size_t>(c)]);
    }
  }
  return x;
}

double epsilon_for(std::size_t d) { return d == 2 ? 0.3 : 3.0; }

const Matrix& data(std::size_t d) {
  static const Matrix two = blobs(20000, 2), sixteen = blobs(20000, 16);
  return d == 2 ? two : sixteen;
}

void set_pairs_rate(benchmark::State& state, std::size_t n) {
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(n - 1) / 2.0,
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void dbscan_full(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Matrix& x = data(d);
  cairn::DbscanResult r;
  for (auto _ : state) {
    r = cairn::dbscan(x, {epsilon_for(d), 10, {threads}});
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["clusters"] = static_cast<double>(r.clusters);
  state.counters["noise"] = static_cast<double>(r.noise);
  std::size_t pairs = 0;
  for (const auto c : r.neighbours) pairs += c - 1;
  state.counters["pairs"] = static_cast<double>(pairs / 2);
  set_pairs_rate(state, static_cast<std::size_t>(x.rows()));
}
BENCHMARK(dbscan_full)
    ->ArgNames({"d", "threads"})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The neighbour search alone: 0 = grid, 1 = blocked kernel (active ISA), 2 = generic path (a wrapped metric).
void dbscan_search(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  const auto route = state.range(1);
  const Matrix& x = data(d);
  const auto view = cairn::points(x);
  const double limit = cairn::detail::squared_limit(epsilon_for(d));
  cairn::detail::NeighbourRuns pairs;
  for (auto _ : state) {
    if (route == 0) {
      pairs = cairn::detail::grid_range_pairs<double>(view, limit, 1);
    } else if (route == 1) {
      pairs = cairn::detail::run_range_pairs<double>(cairn::detail::active_kernel_isa(), view, limit, 1);
    } else {
      const auto metric = [](const auto& a, const auto& b) { return cairn::Euclidean{}(a, b); };
      pairs = cairn::detail::metric_range_pairs(view, metric, epsilon_for(d), 1);
    }
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(cairn::detail::pair_count(pairs));
  set_pairs_rate(state, static_cast<std::size_t>(x.rows()));
}
BENCHMARK(dbscan_search)
    ->ArgNames({"d", "route"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({16, 0})
    ->Args({16, 1})
    ->Args({16, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// The data sets of bench/peers/dbscan.py (its CSV files, so that both sides cluster the same numbers), when the
/// script runs this benchmark with CAIRN_PEER_DIR set: DBSCAN on DIR/NAME.csv, labels written to
/// DIR/NAME_bench_labels.csv (index,label; noise −1) for the script to compare with scikit-learn's.
void dbscan_peer_file(benchmark::State& state, const std::string& dir, const std::string& name, double epsilon,
                      std::size_t min_points) {
  const int threads = static_cast<int>(state.range(0));
  const auto table = cairn::io::read_csv(dir + "/" + name + ".csv");
  const Eigen::Map<const Matrix> x(table.values.data(), static_cast<Eigen::Index>(table.rows),
                                   static_cast<Eigen::Index>(table.values.size() / table.rows));
  cairn::DbscanResult r;
  for (auto _ : state) {
    r = cairn::dbscan(x, {epsilon, min_points, {threads}});
    benchmark::DoNotOptimize(r.labels.data());
  }
  state.counters["clusters"] = static_cast<double>(r.clusters);
  state.counters["noise"] = static_cast<double>(r.noise);
  std::ofstream out(dir + "/" + name + "_bench_labels.csv");
  out << "index,label\n";
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    out << i << ',' << (cairn::is_noise(r.labels[i]) ? -1 : static_cast<long long>(r.labels[i])) << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* dir = std::getenv("CAIRN_PEER_DIR")) {
    const struct {
      const char* name;
      double epsilon;
      std::size_t min_points;
    } cases[] = {{"blobs_2d", 0.3, 10}, {"blobs_16d", 3.0, 10}};
    for (const auto& c : cases) {
      benchmark::RegisterBenchmark((std::string("dbscan_peer/") + c.name).c_str(), dbscan_peer_file, std::string(dir),
                                   std::string(c.name), c.epsilon, c.min_points)
          ->ArgName("threads")
          ->Arg(1)
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
