// Metrics: hand-computed values, Hamming on packed words, user functors, and bad input.
#include <cairn/core.hpp>

#include <array>
#include <bit>
#include <vector>

#include "support/catch.hpp"

TEST_CASE("metrics on hand-computed examples", "[core][metric]") {
  const std::array<double, 3> a{1, 2, 3}, b{4, 6, 3};
  CHECK(cairn::Euclidean{}(a, b) == 5.0);
  CHECK(cairn::SquaredEuclidean{}(a, b) == 25.0);
  CHECK(cairn::L1{}(a, b) == 7.0);
  // cos = (4 + 12 + 9) / (√14 · √61)
  CHECK(cairn::Cosine{}(a, b) == Approx(1.0 - 25.0 / std::sqrt(14.0 * 61.0)).epsilon(1e-15));
  CHECK(cairn::Cosine{}(a, a) == Approx(0.0).margin(1e-15));
  const std::array<double, 2> x{1, 0}, y{-1, 0};
  CHECK(cairn::Cosine{}(x, y) == 2.0);
  // Mixed point types with the same coordinates.
  const Eigen::Vector3d e(4, 6, 3);
  CHECK(cairn::Euclidean{}(a, e) == 5.0);
  // Integer coordinates accumulate in double.
  const std::array<int, 2> i{0, 0}, j{3, 4};
  CHECK(cairn::Euclidean{}(i, j) == 5.0);
}

TEST_CASE("Hamming counts differing bits over packed 64-bit words", "[core][metric]") {
  const std::array<std::uint64_t, 2> a{0xFFULL, 0x0ULL}, b{0x0FULL, 0x8000000000000001ULL};
  CHECK(cairn::Hamming{}(a, b) == 4.0 + 2.0);
  CHECK(cairn::Hamming::bits(a, a) == 0);
  cairn::Rng rng(11);
  std::vector<std::uint64_t> u(16), v(16);
  for (auto& w : u) w = rng();
  for (auto& w : v) w = rng();
  std::size_t brute = 0;
  for (std::size_t w = 0; w < 16; ++w)
    for (int bit = 0; bit < 64; ++bit) brute += ((u[w] >> bit) & 1U) != ((v[w] >> bit) & 1U);
  CHECK(cairn::Hamming::bits(u, v) == brute);
}

TEST_CASE("metrics reject points of different dimensions and zero vectors for cosine", "[core][metric]") {
  const std::vector<double> a{1, 2, 3}, b{1, 2};
  CHECK_THROWS_WITH(cairn::Euclidean{}(a, b), "cairn::Euclidean: b dimension = 2: must equal a's dimension 3");
  CHECK_THROWS_AS(cairn::L1{}(a, b), cairn::invalid_input);
  const std::vector<double> zero{0, 0, 0};
  CHECK_THROWS_WITH(cairn::Cosine{}(zero, a), "cairn::Cosine: a: is the zero vector: the angle is undefined");
  CHECK_THROWS_AS(cairn::Cosine{}(a, zero), std::invalid_argument);
}

TEST_CASE("a stateful user functor is a metric", "[core][metric]") {
  struct Weighted {
    std::vector<double> weights;
    mutable int calls = 0;
    double operator()(const std::array<double, 2>& p, const std::array<double, 2>& q) const {
      ++calls;
      return weights[0] * std::abs(p[0] - q[0]) + weights[1] * std::abs(p[1] - q[1]);
    }
  };
  static_assert(cairn::MetricFor<Weighted, std::array<double, 2>>);
  const Weighted w{{2.0, 0.5}};
  CHECK(w({0, 0}, {1, 4}) == 4.0);
  CHECK(w.calls == 1);
}
