// Seeded randomness: reproducible, portable, independent streams, and the distributions' moments.
#include <cairn/core.hpp>

#include <algorithm>
#include <numeric>
#include <set>
#include <vector>

#include "support/catch.hpp"

TEST_CASE("splitmix64 matches its published first output", "[core][random]") {
  std::uint64_t state = 0;
  CHECK(cairn::splitmix64(state) == 0xe220a8397b1dcdafULL);  // Vigna's reference splitmix64.c, seed 0
}

TEST_CASE("the same seed gives the same sequence; different seeds and streams differ", "[core][random]") {
  cairn::Rng a(42), b(42), c(43);
  std::vector<std::uint64_t> va, vb, vc;
  for (int i = 0; i < 100; ++i) {
    va.push_back(a());
    vb.push_back(b());
    vc.push_back(c());
  }
  CHECK(va == vb);
  CHECK(va != vc);
  auto s0 = cairn::Rng::stream(42, 0), s0_again = cairn::Rng::stream(42, 0), s1 = cairn::Rng::stream(42, 1);
  const auto first = s0();
  CHECK(first == s0_again());
  CHECK(first != s1());
  static_assert(std::uniform_random_bit_generator<cairn::Rng>);
}

TEST_CASE("uniform draws stay in range and are close to uniform", "[core][random]") {
  cairn::Rng rng(7);
  std::vector<int> counts(10, 0);
  const int draws = 100000;
  double sum = 0;
  for (int i = 0; i < draws; ++i) {
    const auto k = cairn::uniform_index(rng, 10);
    REQUIRE(k < 10);
    ++counts[k];
    const double u = cairn::uniform01(rng);
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  // Each count ~ Binomial(1e5, 0.1): s.d. ≈ 95; 6 s.d. bounds.
  for (int c : counts) CHECK(std::abs(c - draws / 10) < 600);
  CHECK(sum / draws == Approx(0.5).margin(0.005));
  CHECK(cairn::uniform_index(rng, 1) == 0);
}

TEST_CASE("standard normal deviates have mean 0 and variance 1", "[core][random]") {
  cairn::Rng rng(2026);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = cairn::standard_normal(rng);
    s += z;
    s2 += z * z;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  CHECK(std::abs(mean) < 0.015);      // s.e. 0.0022
  CHECK(std::abs(var - 1.0) < 0.02);  // s.e. 0.0032
}

TEST_CASE("shuffle is a seeded permutation", "[core][random]") {
  std::vector<int> v(50), w;
  std::iota(v.begin(), v.end(), 0);
  w = v;
  cairn::Rng r1(5), r2(5);
  cairn::shuffle(v.begin(), v.end(), r1);
  cairn::shuffle(w.begin(), w.end(), r2);
  CHECK(v == w);
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(50);
  std::iota(identity.begin(), identity.end(), 0);
  CHECK(sorted == identity);
  CHECK(v != identity);
}
