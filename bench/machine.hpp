// This machine's physical limits, measured once per process, so every benchmark can report its figure as a
// fraction of the peak: fp32/fp64 FMA throughput per core, vector sqrt throughput per core, memory bandwidth.
// Method: independent FMA / sqrt chains in the widest vector registers the build targets; a streaming sum.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <new>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#if defined(__AVX512F__) || (defined(__AVX__) && defined(__FMA__))
#include <immintrin.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cairn::bench {

/// Peak figures of this machine, measured in the running process (see machine_limits()).
///
/// Method (all timings are the best of several short runs, so background load only ever lowers a figure):
/// - FMA: `K` independent chains `acc = acc * b + c` (K = 12 vector accumulators, enough to cover FMA latency
///   (4-5 cycles) × FMA ports (2) on current x86 cores), in the widest vectors the build targets: AVX-512 when
///   `__AVX512F__`, AVX2+FMA when `__AVX__ && __FMA__` (intrinsics, so every step is one `vfmadd`), otherwise a
///   portable 128-bit `a * b + c` lane loop. An FMA counts as 2 flops. `b`, `c` are read through `volatile` and the
///   final accumulators are summed into a sink, so the compiler can neither fold nor drop the loop.
/// - sqrt: 12 (AVX2) or 16 (AVX-512) independent chains `acc = sqrt(acc) + c` (values stay near 2.6, normal
///   numbers, so no data-dependent early exit); the add runs on a different pipe and hides under the sqrt.
///   Reported as sqrt results (vector lanes) per second.
/// - memory: a sum of doubles over a 256 MiB buffer (larger than the caches; CAIRN_BENCH_MEMORY_MIB overrides),
///   first touched in parallel; summed with 4 vector accumulators by 1 thread and by hardware_concurrency()
///   threads taking 2 MiB chunks from a shared counter, in passes over one quarter of the buffer at a time
///   (rotating, so each pass reads data evicted from every cache). Bandwidth = bytes / wall time of the pass, in
///   GB/s (10⁹ bytes/s); best of 16 passes each; the all-cores figure is never reported below the 1-thread one.
/// All per-core compute figures are single-thread figures; with SMT siblings a second thread adds nothing.
struct MachineLimits {
  double fp32_fma_gflops_per_core;       ///< peak single-thread fp32 GFLOP/s (FMA counts 2 flops)
  double fp64_fma_gflops_per_core;       ///< peak single-thread fp64 GFLOP/s
  double fp32_sqrt_per_second_per_core;  ///< vector sqrt throughput, results/s
  double fp64_sqrt_per_second_per_core;  ///< vector sqrt throughput, results/s
  double memory_bandwidth_gbs;           ///< sustained read bandwidth, all cores, GB/s
  int cores;                             ///< std::thread::hardware_concurrency()
  // Extras beyond the required fields.
  double memory_bandwidth_gbs_single_thread;  ///< sustained read bandwidth of one thread, GB/s
  int vector_bits;                            ///< register width the kernels used (512, 256 or 128)
  double measure_seconds;                     ///< wall time machine_limits() took
};

namespace detail {

// ---- vector abstraction: one struct per (scalar type, ISA) ------------------------------------------------
#if defined(__AVX512F__)
inline constexpr int kVectorBits = 512;
inline constexpr int kSqrtChains = 16;
struct VecF32 {
  using T = float;
  using V = __m512;
  static constexpr int lanes = 16;
  static V set1(T x) { return _mm512_set1_ps(x); }
  static V load(const T* p) { return _mm512_loadu_ps(p); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  // maskz with a full mask is the same vsqrtps; plain _mm512_sqrt_ps trips GCC 12's -Wuninitialized.
  static V sqrt(V a) { return _mm512_maskz_sqrt_ps(static_cast<__mmask16>(0xFFFF), a); }
  static T sum(V a) {  // not _mm512_reduce_add_ps: GCC 12 warns (-Wmaybe-uninitialized) inside it
    alignas(64) T t[16];
    _mm512_store_ps(t, a);
    T s = 0;
    for (T x : t) s += x;
    return s;
  }
};
struct VecF64 {
  using T = double;
  using V = __m512d;
  static constexpr int lanes = 8;
  static V set1(T x) { return _mm512_set1_pd(x); }
  static V load(const T* p) { return _mm512_loadu_pd(p); }
  static V add(V a, V b) { return _mm512_add_pd(a, b); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }
  static V sqrt(V a) { return _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), a); }
  static T sum(V a) {
    alignas(64) T t[8];
    _mm512_store_pd(t, a);
    T s = 0;
    for (T x : t) s += x;
    return s;
  }
};
#elif defined(__AVX__) && defined(__FMA__)
inline constexpr int kVectorBits = 256;
inline constexpr int kSqrtChains = 12;
struct VecF32 {
  using T = float;
  using V = __m256;
  static constexpr int lanes = 8;
  static V set1(T x) { return _mm256_set1_ps(x); }
  static V load(const T* p) { return _mm256_loadu_ps(p); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static V sqrt(V a) { return _mm256_sqrt_ps(a); }
  static T sum(V a) {
    alignas(32) T t[8];
    _mm256_store_ps(t, a);
    T s = 0;
    for (T x : t) s += x;
    return s;
  }
};
struct VecF64 {
  using T = double;
  using V = __m256d;
  static constexpr int lanes = 4;
  static V set1(T x) { return _mm256_set1_pd(x); }
  static V load(const T* p) { return _mm256_loadu_pd(p); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static T sum(V a) {
    alignas(32) T t[4];
    _mm256_store_pd(t, a);
    return (t[0] + t[1]) + (t[2] + t[3]);
  }
};
#else
// Portable fallback: fixed-size lane arrays; the compiler vectorises these loops where it can.
inline constexpr int kVectorBits = 128;
inline constexpr int kSqrtChains = 12;
template <class Scalar, int Lanes>
struct VecPortable {
  using T = Scalar;
  struct V {
    T x[Lanes];
  };
  static constexpr int lanes = Lanes;
  static V set1(T s) {
    V r;
    for (int i = 0; i < Lanes; ++i) r.x[i] = s;
    return r;
  }
  static V load(const T* p) {
    V r;
    for (int i = 0; i < Lanes; ++i) r.x[i] = p[i];
    return r;
  }
  static V add(V a, V b) {
    for (int i = 0; i < Lanes; ++i) a.x[i] += b.x[i];
    return a;
  }
  static V fma(V a, V b, V c) {
    for (int i = 0; i < Lanes; ++i) a.x[i] = a.x[i] * b.x[i] + c.x[i];
    return a;
  }
  static V sqrt(V a) {
    for (int i = 0; i < Lanes; ++i) a.x[i] = std::sqrt(a.x[i]);
    return a;
  }
  static T sum(V a) {
    T s = 0;
    for (int i = 0; i < Lanes; ++i) s += a.x[i];
    return s;
  }
};
using VecF32 = VecPortable<float, 4>;
using VecF64 = VecPortable<double, 2>;
#endif

inline constexpr int kFmaChains = 12;

/// Runs `iterations` steps of kFmaChains independent vector FMA chains; returns a value depending on all of them.
/// Work: iterations × kFmaChains × Vec::lanes FMAs = 2× that many flops.
template <class Vec>
typename Vec::T fma_chains(std::uint64_t iterations) {
  using T = typename Vec::T;
  static volatile T b_in = static_cast<T>(0.9999);
  static volatile T c_in = static_cast<T>(0.0001);
  const auto b = Vec::set1(b_in);
  const auto c = Vec::set1(c_in);
  typename Vec::V acc[kFmaChains];
  for (int k = 0; k < kFmaChains; ++k) acc[k] = Vec::set1(static_cast<T>(1 + k) / static_cast<T>(16));
  for (std::uint64_t i = 0; i < iterations; ++i) {
    for (int k = 0; k < kFmaChains; ++k) acc[k] = Vec::fma(acc[k], b, c);
  }
  for (int k = 1; k < kFmaChains; ++k) acc[0] = Vec::add(acc[0], acc[k]);
  return Vec::sum(acc[0]);
}

/// Runs `iterations` steps of kSqrtChains independent chains acc = sqrt(acc) + c.
/// Work: iterations × kSqrtChains × Vec::lanes square roots.
template <class Vec>
typename Vec::T sqrt_chains(std::uint64_t iterations) {
  using T = typename Vec::T;
  static volatile T c_in = static_cast<T>(1);
  const auto c = Vec::set1(c_in);
  typename Vec::V acc[kSqrtChains];
  for (int k = 0; k < kSqrtChains; ++k) acc[k] = Vec::set1(static_cast<T>(2 + k));
  for (std::uint64_t i = 0; i < iterations; ++i) {
    for (int k = 0; k < kSqrtChains; ++k) acc[k] = Vec::add(Vec::sqrt(acc[k]), c);
  }
  for (int k = 1; k < kSqrtChains; ++k) acc[0] = Vec::add(acc[0], acc[k]);
  return Vec::sum(acc[0]);
}

/// Sum of data[0, n) with 4 vector accumulators (a streaming read; n need not be a multiple of the width).
inline double sum_stream(const double* data, std::size_t n) {
  using Vec = VecF64;
  constexpr std::size_t step = 4 * static_cast<std::size_t>(Vec::lanes);
  auto a0 = Vec::set1(0), a1 = Vec::set1(0), a2 = Vec::set1(0), a3 = Vec::set1(0);
  std::size_t i = 0;
  for (; i + step <= n; i += step) {
    a0 = Vec::add(a0, Vec::load(data + i));
    a1 = Vec::add(a1, Vec::load(data + i + Vec::lanes));
    a2 = Vec::add(a2, Vec::load(data + i + 2 * Vec::lanes));
    a3 = Vec::add(a3, Vec::load(data + i + 3 * Vec::lanes));
  }
  double s = Vec::sum(Vec::add(Vec::add(a0, a1), Vec::add(a2, a3)));
  for (; i < n; ++i) s += data[i];
  return s;
}

/// A large, page-aligned buffer of doubles (huge pages requested on Linux), first touched in parallel.
class StreamBuffer {
 public:
  static constexpr std::size_t kAlign = std::size_t{2} << 20;

  StreamBuffer(std::size_t bytes, int threads)
      : n_(bytes / sizeof(double)),
        data_(static_cast<double*>(::operator new (n_ * sizeof(double), std::align_val_t{kAlign}))) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    (void)madvise(data_, n_ * sizeof(double), MADV_HUGEPAGE);
#endif
    run(threads, [](int, double* p, std::size_t m, std::size_t first) {
      for (std::size_t i = 0; i < m; ++i) p[i] = static_cast<double>((first + i) & 7U);
    });
  }
  StreamBuffer(const StreamBuffer&) = delete;
  StreamBuffer& operator=(const StreamBuffer&) = delete;
  ~StreamBuffer() { ::operator delete (data_, std::align_val_t{kAlign}); }

  std::size_t size() const { return n_; }
  std::size_t bytes() const { return n_ * sizeof(double); }
  const double* data() const { return data_; }

  /// Slice [begin, end) of thread `t` out of `threads` (contiguous, 4 KiB-aligned boundaries).
  std::pair<std::size_t, std::size_t> slice(int t, int threads) const {
    constexpr std::size_t page = 4096 / sizeof(double);
    auto edge = [&](int k) {
      const std::size_t e = n_ / static_cast<std::size_t>(threads) * static_cast<std::size_t>(k) / page * page;
      return k == threads ? n_ : e;
    };
    return {edge(t), edge(t + 1)};
  }

  /// Sums elements [first, last) with `threads` threads; returns wall seconds. Threads take 2 MiB chunks from a
  /// shared counter, so a thread that the OS deschedules (a loaded machine) delays the pass by one chunk at most.
  double timed_sum(int threads, std::size_t first, std::size_t last) {
    constexpr std::size_t chunk = (std::size_t{2} << 20) / sizeof(double);
    last = std::min(last, n_);
    first = std::min(first, last);
    const std::size_t chunks = (last - first + chunk - 1) / chunk;
    std::vector<double> partial(static_cast<std::size_t>(std::max(1, threads)), 0.0);
    std::atomic<std::size_t> next{0};
    const double seconds = run(threads, [&](int t, double*, std::size_t, std::size_t) {
      double s = 0;
      for (std::size_t c = next.fetch_add(1); c < chunks; c = next.fetch_add(1)) {
        const std::size_t begin = first + c * chunk;
        s += sum_stream(data_ + begin, std::min(chunk, last - begin));
      }
      partial[static_cast<std::size_t>(t)] = s;
    });
    double s = 0;
    for (double x : partial) s += x;
    benchmark::DoNotOptimize(s);
    return seconds;
  }

  /// Calls f(thread, slice pointer, slice length, slice start) on `threads` threads at once (the caller is
  /// thread 0); returns the wall seconds from the common start to the last thread's end.
  template <class F>
  double run(int threads, F&& f) {
    threads = std::max(1, threads);
    std::atomic<int> ready{0};
    std::atomic<bool> go{false};
    auto work = [&](int t) {
      const auto [begin, end] = slice(t, threads);
      ready.fetch_add(1);
      while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
      f(t, data_ + begin, end - begin, begin);
    };
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    while (ready.load() < threads - 1) std::this_thread::yield();
    const auto t0 = std::chrono::steady_clock::now();
    go.store(true, std::memory_order_release);
    work(0);
    for (auto& th : pool) th.join();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  std::size_t n_;
  double* data_;
};

/// Best (shortest) wall time of `runs` calls of f().
template <class F>
double best_seconds(int runs, F&& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  return best;
}

/// Best-of-`runs` single-thread FMA rate in GFLOP/s.
template <class Vec>
double measure_fma_gflops(std::uint64_t iterations, int runs) {
  const double s = best_seconds(runs, [&] { benchmark::DoNotOptimize(fma_chains<Vec>(iterations)); });
  return 2.0 * static_cast<double>(iterations) * kFmaChains * Vec::lanes / s * 1e-9;
}

/// Best-of-`runs` single-thread vector sqrt rate in results per second.
template <class Vec>
double measure_sqrt_per_second(std::uint64_t iterations, int runs) {
  const double s = best_seconds(runs, [&] { benchmark::DoNotOptimize(sqrt_chains<Vec>(iterations)); });
  return static_cast<double>(iterations) * kSqrtChains * Vec::lanes / s;
}

/// Default size of the buffer behind the memory-bandwidth figure: 256 MiB, 8× the 32 MiB L3 of one Zen core
/// complex. (512 MiB would be safer still, but first touch costs ~3-5 ms per MiB on a Firecracker VM, whose host
/// backs guest memory lazily; 256 MiB keeps machine_limits() near or under 1 s there.)
inline constexpr std::size_t kStreamBytes = std::size_t{256} << 20;

/// Buffer size used: kStreamBytes, or CAIRN_BENCH_MEMORY_MIB mebibytes when that variable is set (≥ 16).
inline std::size_t stream_bytes() {
  if (const char* env = std::getenv("CAIRN_BENCH_MEMORY_MIB")) {
    const long mib = std::strtol(env, nullptr, 10);
    if (mib >= 16) return static_cast<std::size_t>(mib) << 20;
  }
  return kStreamBytes;
}

inline MachineLimits measure_machine_limits() {
  const auto start = std::chrono::steady_clock::now();
  MachineLimits m{};
  m.cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  m.vector_bits = kVectorBits;
  // Each run is 0.3-1 ms at peak; best of 7 (about 20 ms in all).
  m.fp32_fma_gflops_per_core = measure_fma_gflops<VecF32>(std::uint64_t{1} << 18, 7);
  m.fp64_fma_gflops_per_core = measure_fma_gflops<VecF64>(std::uint64_t{1} << 18, 7);
  m.fp32_sqrt_per_second_per_core = measure_sqrt_per_second<VecF32>(std::uint64_t{1} << 14, 7);
  m.fp64_sqrt_per_second_per_core = measure_sqrt_per_second<VecF64>(std::uint64_t{1} << 14, 7);
  {
    // Short passes over one quarter of the buffer at a time, rotating, so each pass reads data last touched
    // three quarters of the buffer (192 MiB by default) earlier, i.e. from DRAM; many short passes make it likely that
    // some run without the OS descheduling a thread. Best of 16 passes per thread count (~50 ms in all).
    StreamBuffer buffer(stream_bytes(), m.cores);
    constexpr std::size_t kSegments = 4;
    const std::size_t segment = buffer.size() / kSegments;
    const double gb = static_cast<double>(segment * sizeof(double)) * 1e-9;
    double one = 1e300, all = 1e300;
    std::size_t next = 0;
    for (int r = 0; r < 16; ++r) {
      for (int threads : {1, m.cores}) {
        const std::size_t first = (next++ % kSegments) * segment;
        const double seconds = buffer.timed_sum(threads, first, first + segment);
        if (threads == 1) one = std::min(one, seconds);
        if (threads == m.cores) all = std::min(all, seconds);
      }
    }
    m.memory_bandwidth_gbs_single_thread = gb / one;
    m.memory_bandwidth_gbs = std::max(gb / all, m.memory_bandwidth_gbs_single_thread);
  }
  m.measure_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

}  // namespace detail

/// This machine's limits, measured on the first call and cached for the process (thread-safe). The first call
/// takes 0.1-0.5 s (up to 1-2 s on a VM whose host backs fresh memory lazily: first touch of the buffer) and
/// allocates the stream buffer for that time only. Call it outside the timed loop (before
/// `for (auto _ : state)`), so no benchmark's timing includes it.
inline const MachineLimits& machine_limits() {
  static const MachineLimits limits = detail::measure_machine_limits();
  return limits;
}

/// The CPU model name from /proc/cpuinfo ("unknown" where that file is missing).
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        const auto first = line.find_first_not_of(" \t", colon + 1);
        return first == std::string::npos ? std::string{} : line.substr(first);
      }
    }
  }
  return "unknown";
}

/// Adds the machine limits to a benchmark's counters (plain values, not rates):
/// peak_fp32_GFLOPs, peak_fp64_GFLOPs, peak_fp32_sqrt_Gps, peak_fp64_sqrt_Gps, peak_mem_GBs, cores.
inline void report_limits(benchmark::State& state) {
  const MachineLimits& m = machine_limits();
  state.counters["peak_fp32_GFLOPs"] = m.fp32_fma_gflops_per_core;
  state.counters["peak_fp64_GFLOPs"] = m.fp64_fma_gflops_per_core;
  state.counters["peak_fp32_sqrt_Gps"] = m.fp32_sqrt_per_second_per_core * 1e-9;
  state.counters["peak_fp64_sqrt_Gps"] = m.fp64_sqrt_per_second_per_core * 1e-9;
  state.counters["peak_mem_GBs"] = m.memory_bandwidth_gbs;
  state.counters["cores"] = m.cores;
}

}  // namespace cairn::bench
