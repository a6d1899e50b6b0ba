// cairn_bench_vocab_kernels: the vocabulary's fused altitude-penalty pass (d² · f(|θ − θ_c|)² over a run of 4 096
// columns, vocab/detail/penalised_rows.hpp) in every copy of its kernel this CPU runs, each forced as the tests force
// it (cairn::detail::set_kernel_isa), and the set-distance matrix of 200 sets of 20 features of 128 floats with each
// copy forced. Same-run reference: the pass as it was written before its AVX2 copy was vectorised (plain
// conditionals for the angle's wrap and the exp's clamps), compiled here for AVX2 — under GCC's -ftrapping-math
// that loop stays scalar (GCC if-converts conditional values only with AVX-512 masking). Compare the pairs_per_s
// counters. Build with the release-portable preset to see the copies as a plain build has them: with -march=native
// on an AVX-512 machine every copy is compiled for AVX-512.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include <cairn/core.hpp>
#include <cairn/core/detail/kernel_isa.hpp>
#include <cairn/vocab.hpp>
#include <cairn/vocab/detail/penalised_rows.hpp>

namespace {

constexpr std::size_t columns = 4096;

struct Row {
  std::vector<float> squared = std::vector<float>(columns);
  std::vector<double> angle = std::vector<double>(columns);
  std::vector<double> out = std::vector<double>(columns);
};

Row& row() {
  static Row r = [] {
    Row out;
    cairn::Rng rng(3);
    for (std::size_t c = 0; c < columns; ++c) {
      out.squared[c] = static_cast<float>(cairn::uniform_real(rng, 0, 4));
      out.angle[c] = cairn::uniform_real(rng, 0, std::numbers::pi / 2);
    }
    return out;
  }();
  return r;
}

/// Forces `isa` for the benchmark, or skips it when this CPU or build lacks that copy.
bool force(benchmark::State& state, cairn::detail::kernel_isa isa) {
  if (!cairn::detail::kernel_isa_supported(isa)) {
    state.SkipWithError("this copy is not in this build or not supported by this CPU");
    return false;
  }
  cairn::detail::set_kernel_isa(isa);
  state.SetLabel(std::string(cairn::detail::kernel_isa_name(isa)));
  return true;
}

void BM_PenalisedRow(benchmark::State& state) {
  const auto isa = static_cast<cairn::detail::kernel_isa>(state.range(0));
  if (!force(state, isa)) return;
  Row& r = row();
  const cairn::AltitudePenalty f;
  double theta = 0.3;
  for (auto _ : state) {
    cairn::detail::penalised_squared_row<float>(isa, r.squared.data(), r.angle.data(), columns, theta, f, r.out.data());
    benchmark::DoNotOptimize(r.out.data());
    benchmark::ClobberMemory();
    theta = theta < 1.2 ? theta + 1e-3 : 0.3;
  }
  cairn::detail::set_kernel_isa(cairn::detail::best_kernel_isa());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(columns), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PenalisedRow)
    ->ArgName("isa")
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::avx512))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::avx2))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::sse2))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::neon))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::scalar));

#if defined(CAIRN_DETAIL_KERNEL_AVX2)
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX2)
#endif
/// The reference: the pass with plain conditionals (the form before the fix), for AVX2.
[[gnu::noinline]] void plain_conditionals_row(const float* __restrict squared, const double* __restrict angle,
                                              std::size_t count, double theta, double a, double b, double k,
                                              double* __restrict out) noexcept {
  for (std::size_t c = 0; c < count; ++c) {
    const double x = cairn::detail::angle_gap<false>(theta, angle[c]);
    const double f = 1.0 + a * cairn::detail::exp_polynomial<false>(b * cairn::detail::exp_polynomial<false>(k * x));
    out[c] = static_cast<double>(squared[c]) * (f * f);
  }
}
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_POP
#endif

void BM_PenalisedRowPlainConditionalsAvx2(benchmark::State& state) {
  if (!cairn::detail::kernel_isa_supported(cairn::detail::kernel_isa::avx2)) {
    state.SkipWithError("AVX2 not supported by this CPU");
    return;
  }
  Row& r = row();
  const cairn::AltitudePenalty f;
  double theta = 0.3;
  for (auto _ : state) {
    plain_conditionals_row(r.squared.data(), r.angle.data(), columns, theta, f.a, f.b, f.c, r.out.data());
    benchmark::DoNotOptimize(r.out.data());
    benchmark::ClobberMemory();
    theta = theta < 1.2 ? theta + 1e-3 : 0.3;
  }
  state.SetLabel("avx2, plain conditionals (reference)");
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(columns), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PenalisedRowPlainConditionalsAvx2);
#endif

const cairn::FeatureStore<float>& sets() {
  static const cairn::FeatureStore<float> store = [] {
    constexpr Eigen::Index set_size = 20, dimension = 128;
    cairn::FeatureStore<float> out(static_cast<std::size_t>(dimension));
    cairn::Rng rng(2016);
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(set_size, dimension);
    std::vector<double> theta(static_cast<std::size_t>(set_size));
    for (int s = 0; s < 200; ++s) {
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        x.data()[i] = static_cast<float>(0.1 * (s % 10) + 0.05 * cairn::standard_normal(rng));
      }
      for (double& t : theta) t = cairn::uniform_real(rng, 0, std::numbers::pi / 2);
      out.add_set(x, theta);
    }
    return out;
  }();
  return store;
}

void BM_SetDistanceMatrixIsa(benchmark::State& state) {
  const auto isa = static_cast<cairn::detail::kernel_isa>(state.range(0));
  if (!force(state, isa)) return;
  const auto& store = sets();
  cairn::SetDistanceOptions options;
  options.threads.count = 1;
  for (auto _ : state) benchmark::DoNotOptimize(cairn::set_distance_matrix(store, options).data());
  cairn::detail::set_kernel_isa(cairn::detail::best_kernel_isa());
  state.counters["set_pairs_per_s"] = benchmark::Counter(200.0 * 200.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SetDistanceMatrixIsa)
    ->ArgName("isa")
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::avx512))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::avx2))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::sse2))
    ->Arg(static_cast<int>(cairn::detail::kernel_isa::scalar))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
