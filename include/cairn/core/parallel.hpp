// A parallel-for over blocks whose results do not depend on the number of threads.
// Work is split into blocks by size alone; reductions combine per-block partials in block order,
// so a result is bit-identical for 1, 2 or 64 threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(CAIRN_HAS_OPENMP)
#include <omp.h>
#endif

#include "cairn/core/error.hpp"

namespace cairn {

/// How many threads a parallel algorithm may use. 0 = all the hardware offers (or OMP_NUM_THREADS).
struct Threads {
  int count = 0;
};

/// The thread count a request resolves to (always ≥ 1).
inline int resolve_threads(int requested) {
  if (requested < 0) detail::throw_invalid("cairn::resolve_threads", "requested", requested, "must be >= 0");
  if (requested > 0) return requested;
#if defined(CAIRN_HAS_OPENMP)
  return std::max(1, omp_get_max_threads());
#else
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
#endif
}

/// Number of blocks of at most `block_size` items covering `n` items.
constexpr std::size_t block_count(std::size_t n, std::size_t block_size) noexcept {
  return block_size == 0 ? 0 : (n + block_size - 1) / block_size;
}

/// Calls body(block) for every block in [0, blocks), spread over up to `threads` threads.
/// Blocks are handed out dynamically; body must write only to state owned by its block.
/// An exception thrown by any block is rethrown on the calling thread (the first one caught).
template <class Body>
void parallel_for(std::size_t blocks, Body&& body, int threads = 0) {
  const int t = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(resolve_threads(threads)), std::max<std::size_t>(blocks, 1)));
  if (t <= 1 || blocks <= 1) {
    for (std::size_t b = 0; b < blocks; ++b) body(b);
    return;
  }
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&](std::size_t b) {
    try {
      body(b);
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
#if defined(CAIRN_HAS_OPENMP)
  const auto count = static_cast<long long>(blocks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(t)
  for (long long b = 0; b < count; ++b) guarded(static_cast<std::size_t>(b));
#else
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t b = next.fetch_add(1); b < blocks; b = next.fetch_add(1)) guarded(b);
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(t - 1));
  for (int i = 1; i < t; ++i) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
#endif
  if (error) std::rethrow_exception(error);
}

/// Deterministic reduction: partial[b] = map(b) for every block in parallel, then
/// result = combine(...combine(combine(init, partial[0]), partial[1])..., partial[blocks-1]) in block order.
template <class T, class Map, class Combine>
T parallel_reduce(std::size_t blocks, T init, Map&& map, Combine&& combine, int threads = 0) {
  std::vector<T> partial(blocks, init);
  parallel_for(
      blocks, [&](std::size_t b) { partial[b] = map(b); }, threads);
  T result = std::move(init);
  for (std::size_t b = 0; b < blocks; ++b) result = combine(std::move(result), partial[b]);
  return result;
}

}  // namespace cairn
