// Seeded randomness: reproducible, portable, independent streams, and the distributions' moments.
#include <cairn/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Known answers from scripts/fixtures/xoshiro_reference.py, which writes xoshiro256** and splitmix64 out from
// Blackman & Vigna's published reference code in Python (checked there against the published vectors), not from
// this library's output. The header promises portable streams: these pin the engine, its seeding and the streams.
TEST_CASE("Rng(seed): the first outputs of xoshiro256** seeded by splitmix64", "[core][random]") {
  struct Case {
    std::uint64_t seed;
    std::uint64_t first[4];
  };
  const Case cases[] = {
      {0x0ULL, {0x99ec5f36cb75f2b4ULL, 0xbf6e1f784956452aULL, 0x1a5f849d4933e6e0ULL, 0x6aa594f1262d2d2cULL}},
      {0x1ULL, {0xb3f2af6d0fc710c5ULL, 0x853b559647364ceaULL, 0x92f89756082a4514ULL, 0x642e1c7bc266a3a7ULL}},
      {0x2aULL, {0x15780b2e0c2ec716ULL, 0x6104d9866d113a7eULL, 0xae17533239e499a1ULL, 0xecb8ad4703b360a1ULL}},
      {0xffffffffffffffffULL,
       {0x8f5520d52a7ead08ULL, 0xc476a018caa1802dULL, 0x81de31c0d260469eULL, 0xbf658d7e065f3c2fULL}},
  };
  for (const auto& c : cases) {
    INFO("seed " << c.seed);
    cairn::Rng rng(c.seed);
    for (const std::uint64_t expected : c.first) CHECK(rng() == expected);
    cairn::Rng reseeded(12345);
    reseeded.reseed(c.seed);
    CHECK(reseeded() == c.first[0]);
  }
  cairn::Rng defaulted;
  CHECK(defaulted() == 0x99ec5f36cb75f2b4ULL);  // the default seed is 0
  CHECK(cairn::Rng::min() == 0);  // run-time checks, so that a wrong value fails a test rather than the build
  CHECK(cairn::Rng::max() == 0xffffffffffffffffULL);
  std::uint64_t state = 0;
  cairn::splitmix64(state);
  CHECK(cairn::splitmix64(state) == 0x6e789e6aa1b965f4ULL);  // the reference splitmix64.c, second output
  CHECK(cairn::splitmix64(state) == 0x06c45d188009454fULL);
}

TEST_CASE("Rng::stream(seed, k): the first outputs of a few streams", "[core][random]") {
  struct Case {
    std::uint64_t seed;
    std::uint64_t stream;
    std::uint64_t first[3];
  };
  const Case cases[] = {
      {0, 0, {0x3d7e2a675b0b1906ULL, 0xfc568e0e8c5c4559ULL, 0xc2e4dbe4c7c17f70ULL}},
      {0, 1, {0x49c63a59052f915bULL, 0x473493df10a6c2aaULL, 0xf27048d649442e2aULL}},
      {42, 0, {0xb9be6ee7dd6930d8ULL, 0x1d0c65c251393834ULL, 0xb9162f940a57d709ULL}},
      {42, 7, {0xce2f76edccc50889ULL, 0x6117b473248d960bULL, 0x98b575d5519cff36ULL}},
      {2026, 123456789, {0x331d171bfaa72fdfULL, 0xb45a237e769d5092ULL, 0x8ea4770c5d56ca9eULL}},
  };
  for (const auto& c : cases) {
    INFO("seed " << c.seed << ", stream " << c.stream);
    auto rng = cairn::Rng::stream(c.seed, c.stream);
    for (const std::uint64_t expected : c.first) CHECK(rng() == expected);
  }
  constexpr std::uint64_t at_compile_time = cairn::Rng::stream(42, 7)();  // constexpr, compared at run time
  CHECK(at_compile_time == 0xce2f76edccc50889ULL);
}

TEST_CASE("uniform01, uniform_index, standard_normal and shuffle: known answers", "[core][random]") {
  cairn::Rng r9(9);
  CHECK(cairn::uniform01(r9) == 0.0025834396857136177);  // (x >> 11) · 2⁻⁵³ is exact
  CHECK(cairn::uniform01(r9) == 0.25148937241585745);
  CHECK(cairn::uniform01(r9) == 0.13246225011289547);
  cairn::Rng r9b(9);
  CHECK(cairn::uniform_real(r9b, -2.0, 2.0) == -2.0 + 4.0 * 0.0025834396857136177);

  struct Draws {
    std::uint64_t n;
    std::uint64_t values[6];
    std::uint64_t next_raw;  // the engine's next output: pins how many draws the rejections used
  };
  const Draws draws[] = {
      {1, {0, 0, 0, 0, 0, 0}, 0x832ed2c5e54dfabbULL},
      {3, {0, 0, 0, 1, 0, 0}, 0x832ed2c5e54dfabbULL},
      {10, {2, 0, 2, 4, 0, 3}, 0x832ed2c5e54dfabbULL},
      {9223372036854775809ULL,  // 2⁶³ + 1: about half of the raw draws are rejected
       {2059341166098043887ULL, 804595326201286720ULL, 2262130911428151894ULL, 2828547163264194247ULL,
        2113187798702690755ULL, 585405555932679409ULL},
       0x56bc6e19ec24df3cULL},
      {18446744073709551615ULL,
       {4118682332196087774ULL, 1609190652402573440ULL, 4524261822856303788ULL, 8186203469158895159ULL,
        1572621373277208149ULL, 5657094326528388494ULL},
       0x832ed2c5e54dfabbULL},
  };
  for (const auto& d : draws) {
    INFO("n = " << d.n);
    cairn::Rng rng(11);
    for (const std::uint64_t expected : d.values) CHECK(cairn::uniform_index(rng, d.n) == expected);
    CHECK(rng() == d.next_raw);
  }

  cairn::Rng r13(13);
  const double normals[] = {-0.6968519482447098, 1.962892907669316, -1.0558483071199332, 2.092064234244492};
  for (const double expected : normals) CHECK(cairn::standard_normal(r13) == Approx(expected).epsilon(1e-14));
  cairn::Rng r13b(13);
  CHECK(cairn::normal(r13b, 10.0, 0.5) == Approx(10.0 + 0.5 * normals[0]).epsilon(1e-14));

  std::vector<int> v(10);
  std::iota(v.begin(), v.end(), 0);
  cairn::Rng r5(5);
  cairn::shuffle(v.begin(), v.end(), r5);
  CHECK(v == std::vector<int>{1, 0, 4, 9, 6, 3, 7, 8, 5, 2});
  CHECK(r5() == 0x61857ad99b23c472ULL);  // shuffle of 10 uses exactly 9 draws (none for i = 1)
}

namespace {
/// An engine that returns the values it is given, in order: the draws' edge cases on purpose.
struct ScriptedEngine {
  using result_type = std::uint64_t;
  std::vector<std::uint64_t> values;
  std::size_t calls = 0;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return values.at(calls++); }
};
}  // namespace

TEST_CASE("uniform_index: Lemire's rejection at its exact threshold", "[core][random]") {
  // n = 2⁶³ + 1: the threshold 2⁶⁴ mod n is 2⁶³ − 1, and the low word of x·n is x + 2⁶³·(x mod 2) mod 2⁶⁴.
  const std::uint64_t n = (std::uint64_t{1} << 63) + 1;
  {  // x = 2⁶⁴ − 1: low word = 2⁶³ − 1, exactly the threshold: accepted; high word 2⁶³.
    ScriptedEngine e{{~std::uint64_t{0}}};
    CHECK(cairn::uniform_index(e, n) == (std::uint64_t{1} << 63));
    CHECK(e.calls == 1);
  }
  {  // x = 2⁶⁴ − 3: low word 2⁶³ − 3 < threshold: rejected; then x = 2⁶³: low word 2⁶³, high word 2⁶².
    ScriptedEngine e{{~std::uint64_t{0} - 2, std::uint64_t{1} << 63}};
    CHECK(cairn::uniform_index(e, n) == (std::uint64_t{1} << 62));
    CHECK(e.calls == 2);
  }
  {  // x = 1: low word = n itself, not below n: accepted without the threshold; high word 0.
    ScriptedEngine e{{1}};
    CHECK(cairn::uniform_index(e, n) == 0);
    CHECK(e.calls == 1);
  }
}

TEST_CASE("standard_normal: the polar method rejects s = 0 and s >= 1", "[core][random]") {
  // uniform01(x) = (x >> 11) · 2⁻⁵³, so x = 0 gives u = −1, x = 2⁶³ gives u = 0 and x = 3·2⁶² gives u = 0.5.
  const std::uint64_t minus_one = 0, zero = std::uint64_t{1} << 63, half = std::uint64_t{3} << 62;
  const double accepted = 0.5 * std::sqrt(-2.0 * std::log(0.25) / 0.25);        // the pair (0.5, 0): s = 0.25
  for (const auto& rejected : {std::vector<std::uint64_t>{zero, zero},          // s = 0
                               std::vector<std::uint64_t>{minus_one, zero},     // s = 1
                               std::vector<std::uint64_t>{minus_one, half}}) {  // s = 1.25
    ScriptedEngine e{rejected};
    e.values.push_back(half);
    e.values.push_back(zero);
    INFO("first pair " << rejected[0] << ", " << rejected[1]);
    CHECK(cairn::standard_normal(e) == Approx(accepted).epsilon(1e-15));
    CHECK(e.calls == 4);
  }
}
