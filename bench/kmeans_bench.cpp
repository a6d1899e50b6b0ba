// cairn_bench_kmeans: k-means on 100 000 × 16 points, k = 16, 100 iterations from given centres (tolerance 0, so the
// run stops only at the iteration limit or when no label changes), Lloyd, Hamerly and Elkan, 1 and 2 threads, double
// and float; the three algorithms with many centres (50 000 × 16, k = 128, 30 iterations, 128 or 16 blobs); and one
// k-means++ seeding. The data: 16 Gaussian blobs (σ = 1, centres uniform in [−4, 4]¹⁶), the initial
// centres 16 distinct data points.
//
// With CAIRN_KMEANS_DATA=DIR the points and centres are read from DIR/points.csv and DIR/centres.csv (written by
// bench/peers/kmeans.py, which times scikit-learn on the same files and then runs this benchmark), and each
// double-precision run writes its labels to DIR/cairn_<algorithm>_labels.csv and its inertia and iterations to
// DIR/cairn_<algorithm>_summary.csv, for the script to compare with scikit-learn's. Without it the same recipe is
// drawn here with cairn's generator (other numbers, the same distribution).
//
// Counters: iterations, inertia, and distance evaluations per second ("pairs_per_s", n·k per Lloyd iteration;
// Hamerly and Elkan counted as if they did Lloyd's work, so the counter is an effective rate).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <cairn/cluster/kmeans.hpp>
#include <cairn/core.hpp>
#include <cairn/io.hpp>

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Data {
  Matrix points;
  Matrix centres;
  FloatMatrix points_float;
  std::string folder;  // CAIRN_KMEANS_DATA, or empty
};

const Data& data() {
  static const Data d = [] {
    Data out;
    const char* folder = std::getenv("CAIRN_KMEANS_DATA");  // NOLINT(concurrency-mt-unsafe): read once
    if (folder != nullptr && *folder != '\0') {
      out.folder = folder;
      out.points = cairn::io::read_csv(std::filesystem::path(folder) / "points.csv").matrix();
      out.centres = cairn::io::read_csv(std::filesystem::path(folder) / "centres.csv").matrix();
    } else {
      constexpr Eigen::Index n = 100000, dim = 16, k = 16;
      cairn::Rng rng(2010);
      Matrix blob(k, dim);
      for (Eigen::Index i = 0; i < blob.size(); ++i) blob.data()[i] = cairn::uniform_real(rng, -4.0, 4.0);
      out.points.resize(n, dim);
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto b = static_cast<Eigen::Index>(cairn::uniform_index(rng, k));
        for (Eigen::Index j = 0; j < dim; ++j) out.points(i, j) = blob(b, j) + cairn::standard_normal(rng);
      }
      out.centres.resize(k, dim);
      for (Eigen::Index c = 0; c < k; ++c) out.centres.row(c) = out.points.row(c * 6151);
    }
    out.points_float = out.points.cast<float>();
    return out;
  }();
  return d;
}

template <class Points>
void run(benchmark::State& state, const Points& points, cairn::KMeansAlgorithm algorithm, const char* name) {
  const Data& d = data();
  const cairn::KMeansOptions options{
      .max_iterations = 100, .tolerance = 0.0, .algorithm = algorithm, .threads = {static_cast<int>(state.range(0))}};
  cairn::KMeansResult result;
  for (auto _ : state) {
    result = cairn::kmeans(points, d.centres, options);
    benchmark::DoNotOptimize(result.inertia);
  }
  state.counters["iterations"] = static_cast<double>(result.iterations);
  state.counters["inertia"] = result.inertia;
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(points.rows()) * static_cast<double>(d.centres.rows()) *
                             static_cast<double>(result.iterations + 1),
                         benchmark::Counter::kIsIterationInvariantRate);
  if constexpr (std::is_same_v<typename Points::Scalar, double>) {
    if (!d.folder.empty() && state.range(0) == 1) {
      std::ofstream labels(std::filesystem::path(d.folder) / (std::string("cairn_") + name + "_labels.csv"));
      for (const auto label : result.labels) labels << label << '\n';
      std::ofstream summary(std::filesystem::path(d.folder) / (std::string("cairn_") + name + "_summary.csv"));
      summary.precision(17);
      summary << "inertia,iterations\n" << result.inertia << ',' << result.iterations << '\n';
    }
  }
}

void lloyd(benchmark::State& state) { run(state, data().points, cairn::KMeansAlgorithm::lloyd, "lloyd"); }
void hamerly(benchmark::State& state) { run(state, data().points, cairn::KMeansAlgorithm::hamerly, "hamerly"); }
void elkan(benchmark::State& state) { run(state, data().points, cairn::KMeansAlgorithm::elkan, "elkan"); }
void elkan_float(benchmark::State& state) {
  run(state, data().points_float, cairn::KMeansAlgorithm::elkan, "elkan_float");
}

/// Many centres: 50 000 × 16 points in `blobs` Gaussian blobs (σ = 1, centres uniform in [−10, 10]¹⁶), k = 128
/// from 128 distinct data points, 30 iterations, tolerance 0. With 128 blobs each centre finds its own blob; with
/// 16, eight centres share a blob (the second-nearest centre is close, the others far).
struct ManyCentres {
  Matrix points;
  Matrix centres;
};
ManyCentres make_many_centres(Eigen::Index blobs) {
  constexpr Eigen::Index n = 50000, dim = 16, k = 128;
  cairn::Rng rng(2003);
  Matrix blob(blobs, dim);
  for (Eigen::Index i = 0; i < blob.size(); ++i) blob.data()[i] = cairn::uniform_real(rng, -10.0, 10.0);
  ManyCentres out;
  out.points.resize(n, dim);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto b = static_cast<Eigen::Index>(cairn::uniform_index(rng, static_cast<std::uint64_t>(blobs)));
    for (Eigen::Index j = 0; j < dim; ++j) out.points(i, j) = blob(b, j) + cairn::standard_normal(rng);
  }
  out.centres.resize(k, dim);
  for (Eigen::Index c = 0; c < k; ++c) out.centres.row(c) = out.points.row(c * 389);
  return out;
}
void many(benchmark::State& state) {
  const auto algorithm = static_cast<cairn::KMeansAlgorithm>(state.range(0));
  static const ManyCentres separate = make_many_centres(128), shared = make_many_centres(16);
  const ManyCentres& m = state.range(1) == 128 ? separate : shared;
  const cairn::KMeansOptions options{.max_iterations = 30, .tolerance = 0.0, .algorithm = algorithm, .threads = {1}};
  cairn::KMeansResult result;
  for (auto _ : state) {
    result = cairn::kmeans(m.points, m.centres, options);
    benchmark::DoNotOptimize(result.inertia);
  }
  state.SetLabel(algorithm == cairn::KMeansAlgorithm::lloyd     ? "lloyd"
                 : algorithm == cairn::KMeansAlgorithm::hamerly ? "hamerly"
                                                                : "elkan");
  state.counters["iterations"] = static_cast<double>(result.iterations);
  state.counters["inertia"] = result.inertia;
}

void lloyd_float(benchmark::State& state) {
  run(state, data().points_float, cairn::KMeansAlgorithm::lloyd, "lloyd_float");
}
void hamerly_float(benchmark::State& state) {
  run(state, data().points_float, cairn::KMeansAlgorithm::hamerly, "hamerly_float");
}

void seeding(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    const auto r =
        cairn::kmeans(d.points, 16, {.max_iterations = 1, .seed = 1, .threads = {static_cast<int>(state.range(0))}});
    benchmark::DoNotOptimize(r.inertia);
  }
}

}  // namespace

BENCHMARK(lloyd)->Name("kmeans/lloyd/double/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(hamerly)->Name("kmeans/hamerly/double/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(elkan)->Name("kmeans/elkan/double/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(elkan_float)
    ->Name("kmeans/elkan/float/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(many)
    ->Name("kmeans_k128")
    ->ArgNames({"algorithm", "blobs"})
    ->ArgsProduct({{0, 1, 2}, {128, 16}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(lloyd_float)
    ->Name("kmeans/lloyd/float/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(hamerly_float)
    ->Name("kmeans/hamerly/float/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(seeding)
    ->Name("kmeans/kmeans++_and_one_iteration/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
