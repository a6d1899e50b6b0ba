// cairn_bench_density_tree: the density tree's fast path (blocked SIMD tiles, docs/density_tree.md) against the
// naive reference (a plain double loop, kept here) for n ∈ {300, 1024, 4096, 16384, 32768} × d ∈ {2, 14, 42, 128},
// float and double, 1 and 2 threads; the tile kernel (direct differences vs Eigen GEMM); the 100 000-point run.
//
// Counters (wall time; "pairs" = distance evaluations, n(n−1)/2 for the densities plus n(n−1)/2 for the parents):
//   pairs_per_s   pairs / s
//   GFLOPs        3·d flops per pair (subtract, multiply, add per coordinate; the square root not counted)
//   of_fma        the d multiply-adds per pair over the machine's measured FMA peak for the threads used
//   of_sqrt       one square root per pair over the measured vector sqrt peak for the threads used
//   of_limit      the arithmetic limit's time, max(FMA time, sqrt time) at those peaks, over the measured time
//   vs_naive      (naive runs) fraction of parents equal to the fast path's (1 = same tree)
// The naive reference is single-threaded and, to keep the whole run within ~10 minutes, measured only for
// n ≤ 4096 at every d and for n = 16384 at d ≤ 16 (its time is ~d·n²·1 ns).
// The large run (density_tree/large/100000/16) reports peak_rss_MB = getrusage's ru_maxrss; it is meaningful
// only when that benchmark runs alone in its process:
//   cairn_bench_density_tree --benchmark_filter=large
// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 GEMM kernel (used by the GEMM tile
// benchmark only), at a location in its own intrinsics header; silence it for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>

#include <Eigen/Core>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

#include "machine.hpp"

namespace {

template <class T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

/// n points, uniform in [0, 1)^d, seeded by (n, d).
template <class T>
Matrix<T> uniform_points(std::size_t n, std::size_t d) {
  cairn::Rng rng = cairn::Rng::stream(20040101, n * 1000 + d);
  Matrix<T> x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<T>(cairn::uniform01(rng));
  return x;
}

// ---- the naive reference ----------------------------------------------------------------------------

struct NaiveTree {
  std::vector<double> density;
  std::vector<std::size_t> order, parent, subtree_size;
  std::vector<double> edge_length;
};

/// The textbook O(d·n²) loop in double: ρ_i = 1/Σ_j δ_ij, order by ρ (ties to the lower index), parent = nearest
/// denser point (ties to the lower index), subtree sizes. Row-major coordinates x[i·d + k].
NaiveTree naive_tree(const std::vector<double>& x, std::size_t n, std::size_t d) {
  auto distance = [&](std::size_t i, std::size_t j) {
    double s = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const double t = x[i * d + k] - x[j * d + k];
      s += t * t;
    }
    return std::sqrt(s);
  };
  NaiveTree t;
  t.density.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) s += distance(i, j);
    t.density[i] = s > 0 ? 1 / s : std::numeric_limits<double>::infinity();
  }
  t.order.resize(n);
  std::iota(t.order.begin(), t.order.end(), std::size_t{0});
  std::sort(t.order.begin(), t.order.end(), [&](std::size_t a, std::size_t b) {
    return t.density[a] > t.density[b] || (t.density[a] == t.density[b] && a < b);
  });
  t.parent.assign(n, cairn::DensityTree::no_parent);
  t.edge_length.assign(n, 0.0);
  for (std::size_t r = 1; r < n; ++r) {
    const std::size_t i = t.order[r];
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_j = cairn::DensityTree::no_parent;
    for (std::size_t q = 0; q < r; ++q) {
      const std::size_t j = t.order[q];
      const double dist = distance(i, j);
      if (dist < best || (dist == best && j < best_j)) {
        best = dist;
        best_j = j;
      }
    }
    t.parent[i] = best_j;
    t.edge_length[i] = best;
  }
  t.subtree_size.assign(n, 1);
  for (std::size_t r = n; r-- > 1;) t.subtree_size[t.parent[t.order[r]]] += t.subtree_size[t.order[r]];
  return t;
}

template <class T>
std::vector<double> row_major_double(const Matrix<T>& x) {
  std::vector<double> out(static_cast<std::size_t>(x.size()));
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index k = 0; k < x.cols(); ++k)
      out[static_cast<std::size_t>(i * x.cols() + k)] = static_cast<double>(x(i, k));
  return out;
}

// ---- counters -----------------------------------------------------------------------------------------

template <class T>
void report(benchmark::State& state, std::size_t n, std::size_t d, int threads, double seconds_per_run) {
  const auto& m = cairn::bench::machine_limits();
  const double pairs = static_cast<double>(n) * static_cast<double>(n - 1);
  const double fma_peak = (sizeof(T) == 4 ? m.fp32_fma_gflops_per_core : m.fp64_fma_gflops_per_core) * 1e9 * threads;
  const double sqrt_peak =
      (sizeof(T) == 4 ? m.fp32_sqrt_per_second_per_core : m.fp64_sqrt_per_second_per_core) * threads;
  const double fma_seconds = pairs * 2.0 * static_cast<double>(d) / fma_peak;
  const double sqrt_seconds = pairs / sqrt_peak;
  state.counters["pairs_per_s"] = pairs / seconds_per_run;
  state.counters["GFLOPs"] = pairs * 3.0 * static_cast<double>(d) / seconds_per_run * 1e-9;
  state.counters["of_fma"] = fma_seconds / seconds_per_run;
  state.counters["of_sqrt"] = sqrt_seconds / seconds_per_run;
  state.counters["of_limit"] = std::max(fma_seconds, sqrt_seconds) / seconds_per_run;
  state.counters["limit_ms"] = std::max(fma_seconds, sqrt_seconds) * 1e3;
  state.counters["threads"] = threads;
}

template <class Body>
double timed_loop(benchmark::State& state, Body&& body) {
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) body();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return seconds / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
}

// ---- benchmarks ---------------------------------------------------------------------------------------

template <class T>
void BM_fast(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = static_cast<std::size_t>(state.range(1));
  const auto threads = static_cast<int>(state.range(2));
  const Matrix<T> x = uniform_points<T>(n, d);
  (void)cairn::bench::machine_limits();  // measured before the timed loop
  const double seconds = timed_loop(state, [&] {
    cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {threads}});
    benchmark::DoNotOptimize(tree.parent.data());
  });
  report<T>(state, n, d, threads, seconds);
}

template <class T>
void BM_naive(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = static_cast<std::size_t>(state.range(1));
  const Matrix<T> x = uniform_points<T>(n, d);
  const std::vector<double> xd = row_major_double(x);
  (void)cairn::bench::machine_limits();
  NaiveTree last;
  const double seconds = timed_loop(state, [&] {
    last = naive_tree(xd, n, d);
    benchmark::DoNotOptimize(last.parent.data());
  });
  report<T>(state, n, d, 1, seconds);
  const cairn::DensityTree fast(x);
  std::size_t same = 0;
  for (std::size_t i = 0; i < n; ++i) same += fast.parent[i] == last.parent[i];
  state.counters["vs_naive"] = static_cast<double>(same) / static_cast<double>(n);
}

/// Generic path (a lambda around cairn::Euclidean, on row-major data so each point is contiguous): what the
/// fast path buys over the same tile loops.
template <class T>
void BM_generic(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = static_cast<std::size_t>(state.range(1));
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x = uniform_points<T>(n, d);
  (void)cairn::bench::machine_limits();
  const auto metric = [](const auto& a, const auto& b) { return cairn::Euclidean{}(a, b); };
  const double seconds = timed_loop(state, [&] {
    cairn::DensityTree tree(x, metric, cairn::InverseSum{}, {.threads = {1}});
    benchmark::DoNotOptimize(tree.parent.data());
  });
  report<T>(state, n, d, 1, seconds);
}

// The two tile kernels on one 128 × 128 tile of distances, single thread: direct differences (the fast path's
// kernel, PackedEuclidean) and ‖x‖² + ‖y‖² − 2·x·y with an Eigen GEMM for the dot products.
// (Kernel: PackedEuclidean of the copy of the kernels selected for this CPU.)
template <class Kernel, class T>
void tile_direct(benchmark::State& state) {
  const auto d = static_cast<std::size_t>(state.range(0));
  constexpr std::size_t B = 128;
  const Matrix<T> x = uniform_points<T>(2 * B, d);
  Kernel packed(2 * B, d);
  packed.pack(cairn::points(x), nullptr);
  std::vector<T> out(B * B);
  (void)cairn::bench::machine_limits();
  const double seconds = timed_loop(state, [&] {
    for (std::size_t g = 0; g < B / 16; ++g)
      for (std::size_t p = 0; p < B / 16; ++p)
        for (std::size_t r0 = 0; r0 < 16; r0 += Kernel::rows)
          packed.block(g * 16 + r0, B / 16 + p, out.data() + (g * B / 16 + p) * 256 + r0 * 16);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  });
  const auto& m = cairn::bench::machine_limits();
  const double pairs = static_cast<double>(B * B);
  state.counters["pairs_per_s"] = pairs / seconds;
  state.counters["of_fma"] = pairs * 2.0 * static_cast<double>(d) /
                             ((sizeof(T) == 4 ? m.fp32_fma_gflops_per_core : m.fp64_fma_gflops_per_core) * 1e9) /
                             seconds;
}

template <class T>
void BM_tile_direct(benchmark::State& state) {
  namespace cd = cairn::detail;
  switch (cd::active_kernel_isa()) {
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
    case cd::kernel_isa::avx512:
      return tile_direct<cd::avx512::PackedEuclidean<T, false>, T>(state);
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX2)
    case cd::kernel_isa::avx2:
      return tile_direct<cd::avx2::PackedEuclidean<T, false>, T>(state);
#endif
#if defined(CAIRN_DETAIL_KERNEL_SSE2)
    case cd::kernel_isa::sse2:
      return tile_direct<cd::sse2::PackedEuclidean<T, false>, T>(state);
#endif
#if defined(CAIRN_DETAIL_KERNEL_NEON)
    case cd::kernel_isa::neon:
      return tile_direct<cd::neon::PackedEuclidean<T, false>, T>(state);
#endif
    default:
      return tile_direct<cd::scalar::PackedEuclidean<T, false>, T>(state);
  }
}

template <class T>
void BM_tile_gemm(benchmark::State& state) {
  const auto d = static_cast<Eigen::Index>(state.range(0));
  constexpr Eigen::Index B = 128;
  Eigen::setNbThreads(1);
  const Matrix<T> x = uniform_points<T>(2 * B, static_cast<std::size_t>(d));
  const Matrix<T> rows = x.topRows(B);
  const Matrix<T> columns = x.bottomRows(B);
  const Eigen::Matrix<T, Eigen::Dynamic, 1> row_norms = rows.rowwise().squaredNorm();
  const Eigen::Matrix<T, 1, Eigen::Dynamic> column_norms = columns.rowwise().squaredNorm().transpose();
  Matrix<T> dot(B, B), out(B, B);
  (void)cairn::bench::machine_limits();
  const double seconds = timed_loop(state, [&] {
    dot.noalias() = rows * columns.transpose();
    out = ((-2 * dot).colwise() + row_norms).rowwise() + column_norms;
    out = out.cwiseMax(T(0)).cwiseSqrt();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  });
  const auto& m = cairn::bench::machine_limits();
  const double pairs = static_cast<double>(B * B);
  state.counters["pairs_per_s"] = pairs / seconds;
  state.counters["of_fma"] = pairs * static_cast<double>(d) * 2.0 /
                             ((sizeof(T) == 4 ? m.fp32_fma_gflops_per_core : m.fp64_fma_gflops_per_core) * 1e9) /
                             seconds;
}

/// n = 100 000, d = 16, float, 2 threads: time and the process's peak resident set (run it alone, see the top).
void BM_large(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = static_cast<std::size_t>(state.range(1));
  const Matrix<float> x = uniform_points<float>(n, d);
  // No machine_limits() here: its 512 MiB bandwidth buffer would be the peak.
  const double seconds = timed_loop(state, [&] {
    cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {2}});
    benchmark::DoNotOptimize(tree.parent.data());
  });
  state.counters["pairs_per_s"] = static_cast<double>(n) * static_cast<double>(n - 1) / seconds;
  state.counters["input_MB"] = static_cast<double>(n * d * sizeof(float)) / (1024.0 * 1024.0);
#if defined(__unix__) || defined(__APPLE__)
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
#if defined(__APPLE__)
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0);
#else
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
#endif
#endif
}

/// The machine's measured limits that of_fma / of_sqrt / of_limit divide by (bench/machine.hpp), once per run.
void BM_machine(benchmark::State& state) {
  const auto& m = cairn::bench::machine_limits();
  for (auto _ : state) benchmark::DoNotOptimize(m.cores);
  cairn::bench::report_limits(state);
}

constexpr std::int64_t kSizes[] = {300, 1024, 4096, 16384, 32768};
constexpr std::int64_t kDimensions[] = {2, 14, 42, 128};

void fast_grid(benchmark::internal::Benchmark* b) {
  for (const auto n : kSizes)
    for (const auto d : kDimensions)
      for (const std::int64_t threads : {1, 2}) b->Args({n, d, threads});
  b->Args({16384, 16, 1})->Args({16384, 16, 2});  // the target size
}

void naive_grid(benchmark::internal::Benchmark* b) {
  for (const auto n : kSizes)
    for (const auto d : kDimensions)
      if (n <= 4096 || (n == 16384 && d <= 16)) b->Args({n, d});
  b->Args({16384, 16});
}

/// Wall time in milliseconds, at least 0.2 s per benchmark.
void timed_ms(benchmark::internal::Benchmark* b) { b->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(0.2); }

/// The generic path at n = 4096 for every d of the grid.
void generic_grid(benchmark::internal::Benchmark* b) {
  for (const std::int64_t d : {2, 14, 42, 128}) b->Args({4096, d});
}

/// One 128 x 128 tile for every d of the grid, wall time in microseconds.
void tile_dimensions(benchmark::internal::Benchmark* b) {
  b->ArgName("d");
  for (const std::int64_t d : {2, 14, 42, 128}) b->Arg(d);
  b->UseRealTime()->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_machine)->Name("density_tree/machine_limits")->Iterations(1);
BENCHMARK(BM_fast<float>)
    ->Name("density_tree/fast/float")
    ->ArgNames({"n", "d", "threads"})
    ->Apply(fast_grid)
    ->Apply(timed_ms);
BENCHMARK(BM_fast<double>)
    ->Name("density_tree/fast/double")
    ->ArgNames({"n", "d", "threads"})
    ->Apply(fast_grid)
    ->Apply(timed_ms);
BENCHMARK(BM_naive<float>)->Name("density_tree/naive/float")->ArgNames({"n", "d"})->Apply(naive_grid)->Apply(timed_ms);
BENCHMARK(BM_naive<double>)
    ->Name("density_tree/naive/double")
    ->ArgNames({"n", "d"})
    ->Apply(naive_grid)
    ->Apply(timed_ms);
BENCHMARK(BM_generic<float>)
    ->Name("density_tree/generic/float")
    ->ArgNames({"n", "d"})
    ->Apply(generic_grid)
    ->Apply(timed_ms);
BENCHMARK(BM_tile_direct<float>)->Name("density_tree/tile/direct/float")->Apply(tile_dimensions);
BENCHMARK(BM_tile_gemm<float>)->Name("density_tree/tile/gemm/float")->Apply(tile_dimensions);
BENCHMARK(BM_tile_direct<double>)->Name("density_tree/tile/direct/double")->Apply(tile_dimensions);
BENCHMARK(BM_tile_gemm<double>)->Name("density_tree/tile/gemm/double")->Apply(tile_dimensions);
BENCHMARK(BM_large)
    ->Name("density_tree/large")
    ->ArgNames({"n", "d"})
    ->Args({100000, 16})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The copy of the kernels this run uses (chosen from the CPU, or CAIRN_KERNEL_ISA), in the output's context.
[[maybe_unused]] const bool kernel_isa_in_context = [] {
  benchmark::AddCustomContext("kernel_isa",
                              std::string(cairn::detail::kernel_isa_name(cairn::detail::active_kernel_isa())));
  return true;
}();

BENCHMARK_MAIN();
