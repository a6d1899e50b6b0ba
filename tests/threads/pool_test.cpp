// The core thread pool under several thread counts: parallel_for, parallel_reduce and ordered_parallel_for give
// bit-identical results for 1, 2, 3 and 7 threads, and a request of 100000 threads is capped at hardware_threads()
// without changing a result. This file also sizes the pool for the whole tests/threads suite (see below).
#include <cairn/core/parallel.hpp>
#include <cairn/core/random.hpp>

#include <cmath>
#include <cstddef>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "support/catch.hpp"
#include "threads_support.hpp"

namespace {

// Before main, so before the first parallel call creates the pool: 8 threads (7 workers and the caller) on any
// machine, so that the 3- and 7-thread runs of this suite really run on 3 and 7 threads where the hardware has
// fewer (hardware_threads() reads CAIRN_MAX_THREADS once).
const bool pool_sized = [] { return ::setenv("CAIRN_MAX_THREADS", "8", 1) == 0; }();

std::vector<double> awkward_values(std::size_t n) {
  cairn::Rng rng(5);
  std::vector<double> v(n);
  for (auto& x : v) x = std::ldexp(cairn::uniform01(rng) - 0.5, static_cast<int>(cairn::uniform_index(rng, 60)) - 30);
  return v;
}

}  // namespace

TEST_CASE("threads: the suite's pool has 8 threads whatever the hardware (CAIRN_MAX_THREADS)", "[threads][pool]") {
  REQUIRE(pool_sized);
  CHECK(cairn::hardware_threads() == 8);
  CHECK(cairn::resolve_threads(0) == 8);
  CHECK(cairn::resolve_threads(7) == 7);
}

TEST_CASE("threads: Threads{100000} is capped at hardware_threads() and changes no result", "[threads][pool]") {
  CHECK(cairn::resolve_threads(100000) == cairn::hardware_threads());
  CHECK(cairn::resolve_threads(1000000) == cairn::hardware_threads());
  // At most hardware_threads() distinct threads ever run blocks of one call, however many are asked for.
  std::mutex mutex;
  std::set<std::thread::id> seen;
  cairn::parallel_for(
      512,
      [&](std::size_t) {
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        std::lock_guard lock(mutex);
        seen.insert(std::this_thread::get_id());
      },
      100000);
  CHECK(seen.size() >= 1);
  CHECK(static_cast<int>(seen.size()) <= cairn::hardware_threads());
  const std::vector<double> v = awkward_values(10000);
  const auto sum = [&](int threads) {
    return cairn::parallel_reduce(
        cairn::block_count(v.size(), 64), 0.0,
        [&](std::size_t b) {
          double s = 0;
          for (std::size_t i = b * 64; i < std::min(v.size(), b * 64 + 64); ++i) s += v[i];
          return s;
        },
        [](double a, double b) { return a + b; }, threads);
  };
  CHECK(sum(100000) == sum(1));
}

TEST_CASE("threads: parallel_for, parallel_reduce and ordered_parallel_for for 1, 2, 3 and 7 threads",
          "[threads][pool]") {
  const std::vector<double> v = awkward_values(20000);
  const std::size_t block = 37;
  const std::size_t blocks = cairn::block_count(v.size(), block);
  // parallel_for writing per-block state
  threads_test::for_each_count(
      [&](int threads) {
        std::vector<double> partial(blocks);
        cairn::parallel_for(
            blocks,
            [&](std::size_t b) {
              double s = 0;
              for (std::size_t i = b * block; i < std::min(v.size(), (b + 1) * block); ++i) s += v[i] * v[i];
              partial[b] = s;
            },
            threads);
        return partial;
      },
      [](const auto& a, const auto& b) { CHECK(a == b); });
  // parallel_reduce: the sum of values of very different magnitudes depends on the order; it must not change
  threads_test::for_each_count(
      [&](int threads) {
        return cairn::parallel_reduce(
            blocks, 0.0,
            [&](std::size_t b) {
              double s = 0;
              for (std::size_t i = b * block; i < std::min(v.size(), (b + 1) * block); ++i) s += v[i];
              return s;
            },
            [](double a, double b) { return a + b; }, threads);
      },
      [](double a, double b) { CHECK(a == b); });
  // ordered_parallel_for: compute per unit into its slot, accumulate in retire (ascending units)
  for (const std::size_t window : {std::size_t{1}, std::size_t{3}, std::size_t{15}}) {
    INFO("window " << window);
    threads_test::for_each_count(
        [&](int threads) {
          std::vector<double> slot(window);
          std::vector<double> running;
          double total = 0;
          cairn::ordered_parallel_for(
              blocks, window,
              [&](std::size_t u, std::size_t s) {
                double x = 0;
                for (std::size_t i = u * block; i < std::min(v.size(), (u + 1) * block); ++i) x += v[i];
                slot[s] = x;
              },
              [&](std::size_t u) {
                total += slot[u % window];
                running.push_back(total);
              },
              threads);
          return running;
        },
        [](const auto& a, const auto& b) { CHECK(a == b); });
  }
}
