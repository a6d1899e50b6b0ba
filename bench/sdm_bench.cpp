// Sparse distributed memory benchmarks: the activation scan (XOR + popcount over the M addresses, Hamming radius)
// at M = 10⁶, N = 1000 (128 MB of addresses: memory-bandwidth bound) on 1 and 2 threads, each Hamming kernel
// forced, the batched activation (activate_many: B cues for one pass over the addresses, with the time per cue),
// reads and writes at M = 10⁶, N = 1000 and at M = 10⁵, N = 256. Each scan reports its address bytes per second and
// this machine's read bandwidth measured in the same process (bench/machine.hpp), to divide by. Brogliato's published
// single-core scan at the same size is 12.25 ms. The addresses come from the generator bench/peers/sdm.py shares
// (splitmix64 of the word index), so the NumPy peer scans the same data: both print the active count.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include <cairn/sdm.hpp>

#include "machine.hpp"

namespace {

// Word k of the shared stream of seed s: splitmix64 of s + (k + 1)·0x9e3779b97f4a7c15 (one output per state).
std::uint64_t shared_word(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t state = seed + k * 0x9e3779b97f4a7c15ULL;
  return cairn::splitmix64(state);
}

cairn::BitVector shared_vector(std::uint64_t seed, std::size_t row, std::size_t bits) {
  cairn::BitVector v(bits);
  auto words = v.mutable_words();
  for (std::size_t w = 0; w < words.size(); ++w) words[w] = shared_word(seed, row * words.size() + w);
  v.clear_padding();
  return v;
}

struct Setup {
  std::unique_ptr<cairn::SparseDistributedMemory<std::int8_t>> memory;
  cairn::BitVector query;
  cairn::BitVector data;
};

// M locations of N bits at the shared addresses (seed 1), radius r; query = row 0 of seed 2, data of seed 3.
Setup& setup(std::size_t m, std::size_t n, std::size_t r) {
  static std::map<std::size_t, Setup> cache;
  auto [it, fresh] = cache.try_emplace(m * 100000 + n);
  if (fresh) {
    std::vector<cairn::BitVector> addresses;
    addresses.reserve(m);
    for (std::size_t i = 0; i < m; ++i) addresses.push_back(shared_vector(1, i, n));
    cairn::SdmParameters p;
    p.address_bits = n;
    p.locations = 0;
    p.radius = r;
    it->second.memory = std::make_unique<cairn::SparseDistributedMemory<std::int8_t>>(
        cairn::SparseDistributedMemory<std::int8_t>::from_addresses(p, addresses));
    it->second.query = shared_vector(2, 0, n);
    it->second.data = shared_vector(3, 0, n);
  }
  return it->second;
}

void report_bandwidth(benchmark::State& state, std::size_t bytes, int threads) {
  const auto& m = cairn::bench::machine_limits();
  const double peak = threads == 1 ? m.memory_bandwidth_gbs_single_thread : m.memory_bandwidth_gbs;
  state.counters["addr_GBs"] = benchmark::Counter(
      static_cast<double>(bytes) * static_cast<double>(state.iterations()) * 1e-9, benchmark::Counter::kIsRate);
  state.counters["peak_mem_GBs"] = peak;
}

// The activation scan as users call it: activate() with the radius rule (the run-time chosen kernel).
void BM_activate(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  const auto r = static_cast<std::size_t>(state.range(2));
  const int threads = static_cast<int>(state.range(3));
  Setup& s = setup(m, n, r);
  (void)cairn::bench::machine_limits();
  std::size_t active = 0;
  for (auto _ : state) {
    const auto set = s.memory->activate(s.query, cairn::Threads{threads});
    active = set.size();
    benchmark::DoNotOptimize(set.locations.data());
  }
  state.counters["active"] = static_cast<double>(active);
  report_bandwidth(state, m * cairn::bit_words(n) * 8, threads);
  state.SetLabel(std::string(
      cairn::detail::hamming_kernel_name(cairn::detail::hamming_kernel_for(cairn::detail::active_kernel_isa()))));
}

// Batched activation: activate_many over B cues (one pass over the addresses, each 64 KiB block tested against every
// cue while it is in L2). per_cue is the time of one cue (seconds)'s activation; addr_GBs counts the addresses once per
// cue, so it is the bandwidth B single scans would need to match (it can exceed the machine's read bandwidth).
void BM_activate_many(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  const auto r = static_cast<std::size_t>(state.range(2));
  const int threads = static_cast<int>(state.range(3));
  const auto batch = static_cast<std::size_t>(state.range(4));
  Setup& s = setup(m, n, r);
  (void)cairn::bench::machine_limits();
  std::vector<cairn::BitVector> cues;
  for (std::size_t c = 0; c < batch; ++c) cues.push_back(shared_vector(2, c, n));  // cue 0 = BM_activate's query
  std::size_t active = 0;
  for (auto _ : state) {
    const auto sets = s.memory->activate_many(cues, cairn::Threads{threads});
    active = sets[0].size();
    benchmark::DoNotOptimize(sets.data());
  }
  state.counters["active"] = static_cast<double>(active);
  // seconds per cue (rate of cues, inverted): the time of the batch over B
  state.counters["per_cue"] = benchmark::Counter(static_cast<double>(batch) * static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  report_bandwidth(state, m * cairn::bit_words(n) * 8 * batch, threads);
}

// One forced Hamming kernel over all addresses, one thread: the radius test of activate() (hamming_rows_within,
// 4096 locations per call) without the active set's bookkeeping.
void BM_scan_kernel(benchmark::State& state) {
  const auto kernel = static_cast<cairn::detail::hamming_kernel>(state.range(0));
  if (!cairn::detail::hamming_kernel_supported(kernel)) {
    state.SkipWithError("kernel not supported on this CPU");
    return;
  }
  Setup& s = setup(1000000, 1000, 451);
  (void)cairn::bench::machine_limits();
  const std::size_t words = cairn::bit_words(1000);
  const auto addresses = s.memory->addresses();
  std::vector<std::uint32_t> rows(4096);
  std::vector<std::uint32_t> distances(4096);
  std::size_t active = 0;
  for (auto _ : state) {
    active = 0;
    for (std::size_t first = 0; first < 1000000; first += 4096) {
      const std::size_t count = std::min<std::size_t>(4096, 1000000 - first);
      active += cairn::detail::hamming_rows_within(kernel, addresses.data() + first * words, words,
                                                   s.query.words().data(), count, 451, rows.data(), distances.data());
    }
    benchmark::DoNotOptimize(active);
  }
  state.counters["active"] = static_cast<double>(active);
  report_bandwidth(state, 1000000 * words * 8, 1);
  state.SetLabel(std::string(cairn::detail::hamming_kernel_name(kernel)));
}

void BM_read(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(3));
  Setup& s = setup(m, n, static_cast<std::size_t>(state.range(2)));
  s.memory->write(s.query, s.data);
  for (auto _ : state) {
    const auto r = s.memory->read(s.query, cairn::Threads{threads});
    benchmark::DoNotOptimize(r.sums.data());
  }
}

void BM_write(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(3));
  Setup& s = setup(m, n, static_cast<std::size_t>(state.range(2)));
  for (auto _ : state) {
    const auto set = s.memory->write(s.query, s.data, cairn::Threads{threads});
    benchmark::DoNotOptimize(set.locations.data());
  }
}

using cairn::detail::hamming_kernel;

}  // namespace

// One thread: CPU time (pin the process, e.g. taskset -c 1, on a shared machine). Two threads: wall time (the
// main thread's CPU time would count only its half).
BENCHMARK(BM_activate)->Args({1000000, 1000, 451, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_activate)->Args({1000000, 1000, 451, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_activate)->Args({100000, 256, 103, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_activate)->Args({100000, 256, 103, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_activate_many)
    ->Args({1000000, 1000, 451, 1, 4})
    ->Args({1000000, 1000, 451, 1, 16})
    ->Args({1000000, 1000, 451, 1, 64})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_activate_many)
    ->Args({1000000, 1000, 451, 2, 16})
    ->Args({1000000, 1000, 451, 2, 64})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_scan_kernel)
    ->Arg(static_cast<int>(hamming_kernel::avx512_vpopcntdq))
    ->Arg(static_cast<int>(hamming_kernel::avx2_lookup))
    ->Arg(static_cast<int>(hamming_kernel::popcnt))
    ->Arg(static_cast<int>(hamming_kernel::portable))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read)->Args({1000000, 1000, 451, 1})->Args({100000, 256, 103, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write)->Args({1000000, 1000, 451, 1})->Args({100000, 256, 103, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read)
    ->Args({1000000, 1000, 451, 2})
    ->Args({100000, 256, 103, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write)
    ->Args({1000000, 1000, 451, 2})
    ->Args({100000, 256, 103, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
