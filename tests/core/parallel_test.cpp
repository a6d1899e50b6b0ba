// The parallel-for: every block runs once, reductions are bit-identical for any thread count,
// exceptions reach the caller.
#include <cairn/core.hpp>

#include <atomic>
#include <stdexcept>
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
  CHECK(cairn::resolve_threads(3) == 3);
  CHECK(cairn::resolve_threads(0) >= 1);
  CHECK_THROWS_WITH(cairn::resolve_threads(-2), "cairn::resolve_threads: requested = -2: must be >= 0");
  CHECK(cairn::block_count(10, 3) == 4);
  CHECK(cairn::block_count(0, 3) == 0);
}
