// Parallel loops whose results do not depend on the number of threads, run on one process-wide thread pool.
// Work is split into blocks or units by size alone; reductions combine per-block partials in block order and
// ordered_parallel_for retires units in ascending order, so a result is bit-identical for 1, 2 or 64 threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "cairn/core/detail/thread_pool.hpp"
#include "cairn/core/error.hpp"

namespace cairn {

/// How many threads a parallel algorithm may use. 0 = all the hardware offers; counts above hardware_threads()
/// (Threads{100000}, say) are capped to it (see resolve_threads), which never changes a result.
struct Threads {
  int count = 0;
};

/// The most threads any cairn algorithm runs on at once, and the size of the thread pool:
/// std::thread::hardware_concurrency(), or the environment variable CAIRN_MAX_THREADS when it is set to an
/// integer ≥ 1 (to stay below a container's quota, or to test more threads than the machine has); at least 1,
/// at most 256. Read once per process, on first use.
inline int hardware_threads() noexcept { return detail::ThreadPool::hardware_threads(); }

/// The thread count a request resolves to: hardware_threads() for 0, min(requested, hardware_threads())
/// otherwise (more threads than the pool has would only add switching; results do not depend on the count).
/// Throws invalid_input for a negative request.
inline int resolve_threads(int requested) {
  if (requested < 0) detail::throw_invalid("cairn::resolve_threads", "requested", requested, "must be >= 0");
  const int hardware = hardware_threads();
  return requested == 0 ? hardware : std::min(requested, hardware);
}

/// Number of blocks of at most `block_size` items covering `n` items.
constexpr std::size_t block_count(std::size_t n, std::size_t block_size) noexcept {
  return block_size == 0 ? 0 : (n + block_size - 1) / block_size;
}

namespace detail {

/// Participants for a parallel call of `work` items asked to use `threads` (0 = all): 1 when the call is nested
/// in another parallel call (it then runs inline on its thread, so nesting cannot deadlock or oversubscribe).
inline int participants(std::size_t work, int threads) {
  const int t = resolve_threads(threads);
  if (t <= 1 || work <= 1 || ThreadPool::inside_job()) return 1;
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(t), work));
}

/// Runs participant(p) for p = 0 (the calling thread) and up to participants − 1 pool workers.
template <class Participant>
void run_on_pool(int participants, Participant& participant) {
  ThreadPool::instance().run(
      participants - 1, [](void* context, int p) noexcept { (*static_cast<Participant*>(context))(p); }, &participant);
}

/// The first exception of a parallel call, kept for the caller.
class FirstError {
 public:
  void capture() noexcept {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    failed_.store(true, std::memory_order_relaxed);
  }
  [[nodiscard]] bool failed() const noexcept { return failed_.load(std::memory_order_relaxed); }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

}  // namespace detail

/// Calls body(block) for every block in [0, blocks), on up to resolve_threads(threads) threads of the process's
/// thread pool (the calling thread is one of them). Blocks are handed out dynamically, so body must write only to
/// state owned by its block; which thread runs a block never changes a result that depends on blocks only.
/// Called from inside another parallel call (a pool worker or a body), it runs the blocks inline, in order.
/// Exceptions: the first exception thrown by a block is rethrown on the calling thread once every started block
/// has returned; blocks not yet started are then skipped. Throws invalid_input for threads < 0.
/// Thread safety: any number of threads may call it at once; they share the pool's workers.
/// Cost: blocks calls of body, plus a few microseconds to post the call to the pool; the caller never waits for
/// a sleeping worker to wake up, only for those that joined to finish their blocks.
template <class Body>
void parallel_for(std::size_t blocks, Body&& body, int threads = 0) {
  const int t = detail::participants(blocks, threads);
  if (t <= 1) {
    for (std::size_t b = 0; b < blocks; ++b) body(b);
    return;
  }
  std::atomic<std::size_t> next{0};
  detail::FirstError error;
  auto participant = [&](int) noexcept {
    for (std::size_t b = next.fetch_add(1, std::memory_order_relaxed); b < blocks && !error.failed();
         b = next.fetch_add(1, std::memory_order_relaxed)) {
      try {
        body(b);
      } catch (...) {
        error.capture();
      }
    }
  };
  detail::run_on_pool(t, participant);
  error.rethrow();
}

/// Deterministic reduction: partial[b] = map(b) for every block in parallel, then
/// result = combine(...combine(combine(init, partial[0]), partial[1])..., partial[blocks-1]) in block order,
/// so the result is bit-identical for any thread count. T must be copyable; map runs as a parallel_for body
/// (same threads, exceptions and thread safety), combine on the calling thread. O(blocks) memory of T.
template <class T, class Map, class Combine>
T parallel_reduce(std::size_t blocks, T init, Map&& map, Combine&& combine, int threads = 0) {
  std::vector<T> partial(blocks, init);
  parallel_for(
      blocks, [&](std::size_t b) { partial[b] = map(b); }, threads);
  T result = std::move(init);
  for (std::size_t b = 0; b < blocks; ++b) result = combine(std::move(result), partial[b]);
  return result;
}

/// A parallel loop over units 0 … units−1 whose results are folded in order: compute(unit, slot) runs in
/// parallel on up to resolve_threads(threads) threads, and retire(unit) is called for every unit strictly in
/// ascending order, one call at a time (never concurrently with another retire), after compute(unit, ·) has
/// returned. Units start in ascending order, and unit u starts only once unit u − window has retired, so at most
/// `window` units are in flight (started, not yet retired). slot = u % window: units in flight have distinct
/// slots, so per-slot buffers, sized once, carry a unit's results from compute to retire. retire(u − window)
/// and every earlier retire happen-before compute(u, ·) starts; later retires may run concurrently with it.
/// A unit waits only when it would run `window` units ahead of the oldest unretired one; there is no barrier.
/// When compute depends on its unit only and retire does the accumulating (floating-point partial sums, say),
/// the result is bit-identical for any thread count.
/// With one thread, or nested in another parallel call, it runs compute(u, u % window); retire(u) for
/// u = 0, 1, … on the calling thread.
/// Parameters: window ≥ 1 (2·threads + 1 keeps threads busy when one unit is slow; 1 serialises).
/// Exceptions: the first exception thrown by compute or retire is rethrown on the calling thread once every
/// started compute has returned; no unit starts and no retire is called after it. Throws invalid_input for
/// window = 0 or threads < 0.
/// Thread safety: compute must touch only its unit's and slot's state; retire may touch anything compute does
/// not. Cost: units calls of each, plus a mutex hand-off per unit.
template <class Compute, class Retire>
void ordered_parallel_for(std::size_t units, std::size_t window, Compute&& compute, Retire&& retire, int threads = 0) {
  if (window == 0) detail::throw_invalid("cairn::ordered_parallel_for", "window", window, "must be >= 1");
  const int t = detail::participants(std::min(units, window), threads);
  if (t <= 1) {
    for (std::size_t u = 0; u < units; ++u) {
      compute(u, u % window);
      retire(u);
    }
    return;
  }
  std::mutex mutex;
  std::condition_variable retired_changed;
  std::size_t next = 0;                     // the next unit to start
  std::size_t retired = 0;                  // units 0 … retired − 1 have retired
  bool retiring = false;                    // a participant is running the retire loop
  std::vector<unsigned char> done(window);  // done[u % window]: unit u in flight has been computed
  detail::FirstError error;
  auto participant = [&](int) noexcept {
    std::unique_lock lock(mutex);
    for (;;) {
      if (error.failed() || next >= units) return;
      const std::size_t u = next++;
      retired_changed.wait(lock, [&] { return error.failed() || u < retired + window; });
      if (error.failed()) return;
      lock.unlock();
      try {
        compute(u, u % window);
      } catch (...) {
        error.capture();
        lock.lock();
        retired_changed.notify_all();
        return;
      }
      lock.lock();
      done[u % window] = 1;
      if (retiring) continue;  // the participant retiring now will reach u
      retiring = true;
      while (!error.failed() && retired < units && done[retired % window]) {
        const std::size_t r = retired;
        lock.unlock();
        try {
          retire(r);
        } catch (...) {
          error.capture();
        }
        lock.lock();
        done[r % window] = 0;
        ++retired;
        retired_changed.notify_all();
      }
      retiring = false;
    }
  };
  detail::run_on_pool(t, participant);
  error.rethrow();
}

}  // namespace cairn
