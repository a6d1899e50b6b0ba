// cairn_bench_machine: this machine's limits (FMA and sqrt throughput, memory bandwidth) as benchmarks,
// single thread and all cores, plus the cached machine_limits() figures every other benchmark divides by.
// Counters: FLOPs / sqrts / bytes are per-second rates over wall time; of_peak is the fraction of the limit.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include <benchmark/benchmark.h>

#include "machine.hpp"

namespace {

using cairn::bench::machine_limits;
namespace detail = cairn::bench::detail;

constexpr std::uint64_t kFmaSteps = 4096;   // per benchmark iteration: 4096 × 12 vector FMAs
constexpr std::uint64_t kSqrtSteps = 1024;  // per benchmark iteration: 1024 × 12-16 vector sqrts

// The cached limits, reported once as plain counters (what other benchmarks compare against).
void BM_machine_limits(benchmark::State& state) {
  const auto& m = machine_limits();
  for (auto _ : state) benchmark::DoNotOptimize(m.cores);
  cairn::bench::report_limits(state);
  state.counters["peak_mem_1t_GBs"] = m.memory_bandwidth_gbs_single_thread;
  state.counters["vector_bits"] = m.vector_bits;
  state.counters["measure_s"] = m.measure_seconds;
}
BENCHMARK(BM_machine_limits)->Name("machine/limits")->Iterations(1);

// Runs the timed loop; returns this thread's wall seconds over it (threads start together, so this is the
// run's wall time). Measured here so of_peak can be a plain number rather than a "/s" rate.
template <class Body>
double timed_loop(benchmark::State& state, Body&& body) {
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) body();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// of_peak: this run's total rate over the limit for its thread count (mean of the per-thread shares).
void report_fraction(benchmark::State& state, double thread_work, double seconds, double peak_for_threads) {
  const double share = thread_work / seconds / (peak_for_threads / state.threads());
  state.counters["of_peak"] = benchmark::Counter(share, benchmark::Counter::kAvgThreads);
}

// FMA throughput: every thread runs its own independent chains; FLOPs is the total over all threads.
template <class Vec>
void BM_fma(benchmark::State& state, double peak_gflops_per_core) {
  const double seconds = timed_loop(state, [] { benchmark::DoNotOptimize(detail::fma_chains<Vec>(kFmaSteps)); });
  const double flops =
      2.0 * static_cast<double>(kFmaSteps) * detail::kFmaChains * Vec::lanes * static_cast<double>(state.iterations());
  state.counters["FLOPs"] = benchmark::Counter(flops, benchmark::Counter::kIsRate);
  report_fraction(state, flops, seconds, peak_gflops_per_core * 1e9 * state.threads());
}

// Vector sqrt throughput in results per second, total over all threads.
template <class Vec>
void BM_sqrt(benchmark::State& state, double peak_per_second_per_core) {
  const double seconds = timed_loop(state, [] { benchmark::DoNotOptimize(detail::sqrt_chains<Vec>(kSqrtSteps)); });
  const double results =
      static_cast<double>(kSqrtSteps) * detail::kSqrtChains * Vec::lanes * static_cast<double>(state.iterations());
  state.counters["sqrts"] = benchmark::Counter(results, benchmark::Counter::kIsRate);
  report_fraction(state, results, seconds, peak_per_second_per_core * state.threads());
}

// Streaming read of a 256 MiB buffer (detail::stream_bytes()) shared by all threads; each thread sums its own
// contiguous slice.
detail::StreamBuffer& stream_buffer() {
  static detail::StreamBuffer buffer(detail::stream_bytes(), machine_limits().cores);
  return buffer;
}

void BM_memory_read(benchmark::State& state) {
  const auto& m = machine_limits();
  auto& buffer = stream_buffer();
  const auto [begin, end] = buffer.slice(state.thread_index(), state.threads());
  const double seconds = timed_loop(
      state, [&, b = begin, e = end] { benchmark::DoNotOptimize(detail::sum_stream(buffer.data() + b, e - b)); });
  const double bytes = static_cast<double>(end - begin) * sizeof(double) * static_cast<double>(state.iterations());
  state.counters["bytes"] = benchmark::Counter(bytes, benchmark::Counter::kIsRate);
  const double peak = state.threads() == 1 ? m.memory_bandwidth_gbs_single_thread : m.memory_bandwidth_gbs;
  report_fraction(state, bytes, seconds, peak * 1e9);
}

void register_benchmarks() {
  const auto& m = machine_limits();
  const int cores = m.cores;
  // UseRealTime: rates are total work over wall time, so 2 threads on 2 cores show twice the 1-thread rate.
  auto threads = [cores](benchmark::internal::Benchmark* b) {
    b->UseRealTime()->Threads(1);
    if (cores >= 2) b->Threads(2);
    if (cores > 2) b->Threads(cores);
  };
  threads(benchmark::RegisterBenchmark("machine/fma_fp32", BM_fma<detail::VecF32>, m.fp32_fma_gflops_per_core));
  threads(benchmark::RegisterBenchmark("machine/fma_fp64", BM_fma<detail::VecF64>, m.fp64_fma_gflops_per_core));
  threads(benchmark::RegisterBenchmark("machine/sqrt_fp32", BM_sqrt<detail::VecF32>, m.fp32_sqrt_per_second_per_core));
  threads(benchmark::RegisterBenchmark("machine/sqrt_fp64", BM_sqrt<detail::VecF64>, m.fp64_sqrt_per_second_per_core));
  auto* mem = benchmark::RegisterBenchmark("machine/memory_read", BM_memory_read)->UseRealTime()->Threads(1);
  if (cores > 1) mem->Threads(cores);
}

std::string fixed(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const auto& m = machine_limits();
  benchmark::AddCustomContext("cpu_model", cairn::bench::cpu_model());
  benchmark::AddCustomContext("vector_bits", std::to_string(m.vector_bits));
  benchmark::AddCustomContext("peak_fp32_gflops_per_core", fixed(m.fp32_fma_gflops_per_core, 1));
  benchmark::AddCustomContext("peak_fp64_gflops_per_core", fixed(m.fp64_fma_gflops_per_core, 1));
  benchmark::AddCustomContext("peak_fp32_gsqrt_per_core", fixed(m.fp32_sqrt_per_second_per_core * 1e-9, 2));
  benchmark::AddCustomContext("peak_fp64_gsqrt_per_core", fixed(m.fp64_sqrt_per_second_per_core * 1e-9, 2));
  benchmark::AddCustomContext("memory_gbs_all_cores", fixed(m.memory_bandwidth_gbs, 1));
  benchmark::AddCustomContext("memory_gbs_one_thread", fixed(m.memory_bandwidth_gbs_single_thread, 1));
  register_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
