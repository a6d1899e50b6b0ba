// The parallel loops on the process's thread pool: every block runs once, reductions are bit-identical for any
// thread count, exceptions reach the caller, nested and concurrent calls complete; ordered_parallel_for retires
// units in ascending order, one at a time, within its look-ahead window.
#include <cairn/core.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/catch.hpp"

namespace {
double block_sum(const std::vector<double>& x, std::size_t b, std::size_t block) {
  double s = 0;
  for (std::size_t i = b * block; i < std::min(x.size(), (b + 1) * block); ++i) s += x[i];
  return s;
}
}  // namespace

TEST_CASE("parallel_for runs every block exactly once", "[core][parallel]") {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(1000);
    cairn::parallel_for(
        hits.size(), [&](std::size_t b) { hits[b].fetch_add(1); }, threads);
    for (const auto& h : hits) REQUIRE(h.load() == 1);
  }
  int calls = 0;
  cairn::parallel_for(
      0, [&](std::size_t) { ++calls; }, 2);
  CHECK(calls == 0);
}

TEST_CASE("parallel_reduce is bit-identical for any thread count", "[core][parallel]") {
  cairn::Rng rng(99);
  std::vector<double> x(100003);
  // Values of wildly different magnitude, so that a different summation order would change the result.
  for (auto& v : x) v = cairn::normal(rng, 0.0, 1.0) * std::pow(10.0, cairn::uniform_real(rng, -8, 8));
  const std::size_t block = 1000;
  const std::size_t blocks = cairn::block_count(x.size(), block);
  auto reduce = [&](int threads) {
    return cairn::parallel_reduce(
        blocks, 0.0, [&](std::size_t b) { return block_sum(x, b, block); }, [](double a, double b) { return a + b; },
        threads);
  };
  const double one = reduce(1);
  for (int threads : {2, 3, 4, 7}) REQUIRE(reduce(threads) == one);
  // And equal to the sequential fold in block order.
  double sequential = 0;
  for (std::size_t b = 0; b < blocks; ++b) sequential += block_sum(x, b, block);
  CHECK(one == sequential);
}

TEST_CASE("an exception thrown in a block reaches the caller", "[core][parallel]") {
  auto body = [](std::size_t b) {
    if (b == 17) throw std::runtime_error("block 17 failed");
  };
  CHECK_THROWS_WITH(cairn::parallel_for(64, body, 2), "block 17 failed");
  CHECK_THROWS_WITH(cairn::parallel_for(64, body, 1), "block 17 failed");
}

TEST_CASE("thread counts resolve and are validated", "[core][parallel]") {
  const int hardware = cairn::hardware_threads();
  if (std::getenv("CAIRN_MAX_THREADS") == nullptr) {  // else the pool has that many (tests/threads checks it)
    CHECK(hardware == std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  }
  CHECK(cairn::resolve_threads(1) == 1);
  CHECK(cairn::resolve_threads(3) == std::min(3, hardware));
  CHECK(cairn::resolve_threads(0) == hardware);
  CHECK(cairn::resolve_threads(1000000) == hardware);  // capped to the hardware
  CHECK_THROWS_WITH(cairn::resolve_threads(-2), "cairn::resolve_threads: requested = -2: must be >= 0");
  CHECK(cairn::block_count(10, 3) == 4);
  CHECK(cairn::block_count(0, 3) == 0);
}

TEST_CASE("parallel_for with one thread runs the blocks in order on the calling thread", "[core][parallel]") {
  std::vector<std::size_t> order;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  cairn::parallel_for(
      5,
      [&](std::size_t b) {
        order.push_back(b);
        same_thread = same_thread && std::this_thread::get_id() == caller;
      },
      1);
  CHECK(order == std::vector<std::size_t>{0, 1, 2, 3, 4});
  CHECK(same_thread);
}

TEST_CASE("nested parallel calls complete and run every inner block once", "[core][parallel]") {
  for (int threads : {1, 2, 3, 7}) {
    std::vector<std::atomic<int>> hits(8 * 50);
    std::vector<std::vector<std::size_t>> retired(8);
    cairn::parallel_for(
        8,
        [&](std::size_t outer) {
          cairn::parallel_for(
              50, [&](std::size_t inner) { hits[outer * 50 + inner].fetch_add(1); }, threads);
          cairn::ordered_parallel_for(
              20, 3, [](std::size_t, std::size_t) {}, [&](std::size_t u) { retired[outer].push_back(u); }, threads);
        },
        threads);
    for (const auto& h : hits) REQUIRE(h.load() == 1);
    std::vector<std::size_t> ascending(20);
    for (std::size_t u = 0; u < 20; ++u) ascending[u] = u;
    for (const auto& r : retired) REQUIRE(r == ascending);
  }
}

TEST_CASE("parallel_for called from several threads at once runs every block once", "[core][parallel]") {
  constexpr std::size_t callers = 4, blocks = 300;
  std::vector<std::atomic<int>> hits(callers * blocks);
  std::vector<std::thread> threads;
  for (std::size_t c = 0; c < callers; ++c) {
    threads.emplace_back([&, c] {
      for (int repeat = 0; repeat < 20; ++repeat) {
        cairn::parallel_for(
            blocks, [&](std::size_t b) { hits[c * blocks + b].fetch_add(1); }, 2);
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& h : hits) REQUIRE(h.load() == 20);
}

TEST_CASE("after a block throws, the first exception is rethrown and the pool keeps working", "[core][parallel]") {
  for (int threads : {2, 3, 7}) {
    // Every block throws: the message is one block's, and the call does not hang or terminate.
    try {
      cairn::parallel_for(
          100, [](std::size_t b) { throw std::runtime_error("block " + std::to_string(b)); }, threads);
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).rfind("block ", 0) == 0);
    }
    std::atomic<int> count{0};
    cairn::parallel_for(
        100, [&](std::size_t) { count.fetch_add(1); }, threads);
    CHECK(count.load() == 100);
  }
}

// ---- ordered_parallel_for --------------------------------------------------------------------------

namespace {

/// Runs ordered_parallel_for and checks its contract from inside: retire in ascending order and never
/// concurrently, each after its unit's compute, slot = unit % window, at most `window` units in flight and no
/// slot shared by two of them. Returns the retire order.
std::vector<std::size_t> checked_run(std::size_t units, std::size_t window, int threads) {
  std::vector<std::atomic<int>> computed(units);
  std::vector<std::atomic<int>> slot_busy(window);
  std::atomic<std::size_t> retired{0};
  std::atomic<std::size_t> in_flight{0}, most_in_flight{0};
  std::atomic<int> retiring{0};
  std::atomic<int> violations{0};
  std::vector<std::size_t> order;
  cairn::ordered_parallel_for(
      units, window,
      [&](std::size_t u, std::size_t slot) {
        const std::size_t now = in_flight.fetch_add(1) + 1;
        std::size_t most = most_in_flight.load();
        while (now > most && !most_in_flight.compare_exchange_weak(most, now)) {
        }
        if (slot != u % window) violations.fetch_add(1);
        if (u >= retired.load() + window) violations.fetch_add(1);  // ran more than `window` ahead
        if (slot_busy[slot].exchange(1) != 0) violations.fetch_add(1);
        // Some work of unit-dependent length, so that units finish out of order.
        double x = 1.0;
        for (std::size_t i = 0; i < (u * 7919) % 2000; ++i) x = std::sqrt(x + static_cast<double>(i));
        if (x < 0) violations.fetch_add(1);
        computed[u].store(1);
      },
      [&](std::size_t u) {
        if (retiring.fetch_add(1) != 0) violations.fetch_add(1);  // two retires at once
        if (computed[u].load() != 1) violations.fetch_add(1);
        order.push_back(u);
        slot_busy[u % window].store(0);
        in_flight.fetch_sub(1);
        retired.fetch_add(1);
        retiring.fetch_sub(1);
      },
      threads);
  CHECK(violations.load() == 0);
  CHECK(most_in_flight.load() <= window);
  return order;
}

std::vector<std::size_t> iota(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace

TEST_CASE("ordered_parallel_for retires every unit once, in ascending order, within the window", "[core][parallel]") {
  for (int threads : {1, 2, 3, 7}) {
    for (std::size_t window : {1, 2, 5, 15}) {
      for (std::size_t units : {0, 1, 2, 5, 64, 1000}) {
        INFO("threads = " << threads << ", window = " << window << ", units = " << units);
        REQUIRE(checked_run(units, window, threads) == iota(units));
      }
    }
  }
}

TEST_CASE("ordered_parallel_for handles many units", "[core][parallel]") {
  std::size_t sum = 0, next = 0;
  bool ascending = true;
  std::vector<std::size_t> value(7);
  cairn::ordered_parallel_for(
      200000, 7, [&](std::size_t u, std::size_t slot) { value[slot] = u * u % 1009; },
      [&](std::size_t u) {
        ascending = ascending && u == next++;
        sum += value[u % 7];
      },
      2);
  std::size_t expected = 0;
  for (std::size_t u = 0; u < 200000; ++u) expected += u * u % 1009;
  CHECK(ascending);
  CHECK(next == 200000);
  CHECK(sum == expected);
}

TEST_CASE("ordered_parallel_for folds floating-point partials bit-identically for any thread count",
          "[core][parallel]") {
  cairn::Rng rng(7);
  std::vector<double> x(50000);
  for (auto& v : x) v = cairn::normal(rng, 0.0, 1.0) * std::pow(10.0, cairn::uniform_real(rng, -8, 8));
  const std::size_t block = 100;
  const std::size_t units = cairn::block_count(x.size(), block);
  auto fold = [&](int threads, std::size_t window) {
    std::vector<double> partial(window);  // one buffer per slot
    double total = 0;
    cairn::ordered_parallel_for(
        units, window, [&](std::size_t u, std::size_t slot) { partial[slot] = block_sum(x, u, block); },
        [&](std::size_t u) { total = total * 0.5 + partial[u % window]; },  // order-sensitive fold
        threads);
    return total;
  };
  // The reference: the same fold written sequentially.
  double sequential = 0;
  for (std::size_t u = 0; u < units; ++u) sequential = sequential * 0.5 + block_sum(x, u, block);
  for (int threads : {1, 2, 3, 7}) {
    for (std::size_t window : {1, 3, 8}) REQUIRE(fold(threads, window) == sequential);
  }
}

TEST_CASE("ordered_parallel_for with one thread alternates compute and retire on the calling thread",
          "[core][parallel]") {
  std::vector<std::string> events;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  cairn::ordered_parallel_for(
      3, 2,
      [&](std::size_t u, std::size_t slot) {
        events.push_back("c" + std::to_string(u) + "/" + std::to_string(slot));
        same_thread = same_thread && std::this_thread::get_id() == caller;
      },
      [&](std::size_t u) { events.push_back("r" + std::to_string(u)); }, 1);
  CHECK(events == std::vector<std::string>{"c0/0", "r0", "c1/1", "r1", "c2/0", "r2"});
  CHECK(same_thread);
}

TEST_CASE("ordered_parallel_for rethrows the first exception and retires nothing after it", "[core][parallel]") {
  for (int threads : {1, 2, 3, 7}) {
    INFO("threads = " << threads);
    std::vector<std::size_t> retired;
    std::mutex mutex;
    std::vector<std::size_t> started;
    CHECK_THROWS_WITH(cairn::ordered_parallel_for(
                          100, 4,
                          [&](std::size_t u, std::size_t) {
                            {
                              std::lock_guard lock(mutex);
                              started.push_back(u);
                            }
                            if (u == 37) throw std::runtime_error("unit 37 failed");
                          },
                          [&](std::size_t u) { retired.push_back(u); }, threads),
                      "unit 37 failed");
    // Retires are a prefix of 0 … 36; no unit beyond the window of the failed one ever started.
    REQUIRE(retired.size() <= 37);
    CHECK(retired == iota(retired.size()));
    for (std::size_t u : started) CHECK(u < 37 + 4);

    retired.clear();
    CHECK_THROWS_WITH(cairn::ordered_parallel_for(
                          100, 4, [](std::size_t, std::size_t) {},
                          [&](std::size_t u) {
                            retired.push_back(u);
                            if (u == 20) throw std::runtime_error("retire 20 failed");
                          },
                          threads),
                      "retire 20 failed");
    CHECK(retired == iota(21));  // 0 … 20, none after the one that threw
  }
}

TEST_CASE("ordered_parallel_for validates its window", "[core][parallel]") {
  auto nothing = [](std::size_t, std::size_t) {};
  auto none = [](std::size_t) {};
  CHECK_THROWS_AS(cairn::ordered_parallel_for(10, 0, nothing, none, 2), cairn::invalid_input);
  CHECK_THROWS_WITH(cairn::ordered_parallel_for(0, 0, nothing, none, 1),
                    "cairn::ordered_parallel_for: window = 0: must be >= 1");
  CHECK_THROWS_WITH(cairn::ordered_parallel_for(3, 2, nothing, none, -1),
                    "cairn::resolve_threads: requested = -1: must be >= 0");
  int calls = 0;
  cairn::ordered_parallel_for(
      0, 3, [&](std::size_t, std::size_t) { ++calls; }, [&](std::size_t) { ++calls; }, 2);
  CHECK(calls == 0);
}
