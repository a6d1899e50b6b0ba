// The sparse distributed memory: recall of a stored pattern, saturation, the averaging write, active counts
// against Kanerva's (1988) activation probability, the three activation rules against brute-force oracles, every
// Hamming kernel against the portable one, 1 vs 2 threads, iterated reads and bad input.
#include <cairn/sdm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/kernel_isas.hpp"
#include "support/messages.hpp"

namespace {

// p(N, r) = 2^−N Σ_{k ≤ r} C(N, k), in log space (Kanerva 1988, ch. 5).
double activation_probability(std::size_t n, std::size_t r) {
  double total = 0;
  for (std::size_t k = 0; k <= r; ++k) {
    const double log_c = std::lgamma(static_cast<double>(n) + 1) - std::lgamma(static_cast<double>(k) + 1) -
                         std::lgamma(static_cast<double>(n - k) + 1);
    total += std::exp(log_c - static_cast<double>(n) * std::log(2.0));
  }
  return total;
}

cairn::BitVector flip_bits(cairn::BitVector v, std::size_t count, cairn::Rng& rng) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  cairn::shuffle(order.begin(), order.end(), rng);
  for (std::size_t i = 0; i < count; ++i) v.flip(order[i]);
  return v;
}

cairn::SdmParameters small(std::size_t n, std::size_t m, std::size_t r) {
  cairn::SdmParameters p;
  p.address_bits = n;
  p.locations = m;
  p.radius = r;
  p.seed = 11;
  return p;
}

using KernelScope = cairn::testing::KernelScope;

}  // namespace

TEST_CASE("sdm: the theory value p(1000, 451) the tests compare with", "[sdm][memory]") {
  CHECK(activation_probability(1000, 451) == Approx(0.00107185).epsilon(1e-5));
  CHECK(activation_probability(256, 103) == Approx(0.00106685).epsilon(1e-5));
  // The same value from the library's theory helpers.
  CHECK(cairn::activation_probability(256, 103) == Approx(activation_probability(256, 103)).epsilon(1e-12));
  const auto stats = cairn::activation_statistics(256, 103, 200000);
  CHECK(stats.active_sd == Approx(std::sqrt(200000 * stats.probability * (1 - stats.probability))));
}

TEST_CASE("sdm: every Hamming kernel equals the portable one", "[sdm][memory][kernels]") {
  using cairn::detail::hamming_kernel;
  cairn::Rng rng(3);
  for (const std::size_t words : {1U, 3U, 4U, 7U, 8U, 9U, 15U, 16U, 17U, 40U}) {
    const std::size_t count = 37;
    std::vector<std::uint64_t> rows(words * count);
    std::vector<std::uint64_t> query(words);
    for (auto& w : rows) w = rng();
    for (auto& w : query) w = rng();
    for (std::size_t w = 0; w < words; ++w) rows[w] = query[w];           // distance 0
    for (std::size_t w = 0; w < words; ++w) rows[words + w] = ~query[w];  // distance 64·words
    std::vector<std::uint32_t> expected(count);
    cairn::detail::hamming_rows(hamming_kernel::portable, rows.data(), words, query.data(), count, expected.data());
    CHECK(expected[0] == 0);
    CHECK(expected[1] == 64 * words);
    for (std::size_t i = 0; i < count; ++i) {  // the portable kernel against a bit-by-bit count
      std::uint32_t d = 0;
      for (std::size_t b = 0; b < 64 * words; ++b)
        d += static_cast<std::uint32_t>(((rows[i * words + b / 64] ^ query[b / 64]) >> (b % 64)) & 1U);
      REQUIRE(expected[i] == d);
    }
    for (const auto k : cairn::detail::all_hamming_kernels) {
      if (!cairn::detail::hamming_kernel_supported(k)) {
        WARN("Hamming kernel not supported here: " << cairn::detail::hamming_kernel_name(k));
        continue;
      }
      INFO("kernel " << cairn::detail::hamming_kernel_name(k) << ", words " << words);
      std::vector<std::uint32_t> got(count, 12345);
      cairn::detail::hamming_rows(k, rows.data(), words, query.data(), count, got.data());
      CHECK(got == expected);
    }
  }
}

TEST_CASE("sdm: every Hamming kernel's radius test equals a filter of the portable distances",
          "[sdm][memory][kernels]") {
  using cairn::detail::hamming_kernel;
  cairn::Rng rng(8);
  // counts around the 8-row groups of the VPOPCNTDQ kernel (0-7 rows left over), widths with and without a tail
  for (const std::size_t words : {1U, 2U, 5U, 8U, 9U, 15U, 16U, 17U, 24U}) {
    for (const std::size_t count : {1U, 7U, 8U, 9U, 16U, 61U, 64U, 200U}) {
      std::vector<std::uint64_t> rows(words * count);
      std::vector<std::uint64_t> query(words);
      for (auto& w : query) w = rng();
      for (std::size_t i = 0; i < count; ++i) {  // rows at distances spread over [0, 64·words]: flip ~i% of bits
        for (std::size_t w = 0; w < words; ++w) {
          std::uint64_t flip = 0;
          for (int b = 0; b < 64; ++b) {
            if (cairn::uniform_index(rng, 100) < (i * 7) % 101) flip |= std::uint64_t{1} << b;
          }
          rows[i * words + w] = query[w] ^ flip;
        }
      }
      std::vector<std::uint32_t> all(count);
      cairn::detail::hamming_rows(hamming_kernel::portable, rows.data(), words, query.data(), count, all.data());
      for (const std::uint32_t radius :
           {0U, static_cast<std::uint32_t>(16 * words), static_cast<std::uint32_t>(32 * words),
            static_cast<std::uint32_t>(64 * words)}) {
        std::vector<std::uint32_t> expected_rows, expected_distances;
        for (std::size_t i = 0; i < count; ++i) {
          if (all[i] <= radius) {
            expected_rows.push_back(static_cast<std::uint32_t>(i));
            expected_distances.push_back(all[i]);
          }
        }
        for (const auto k : cairn::detail::all_hamming_kernels) {
          if (!cairn::detail::hamming_kernel_supported(k)) continue;
          INFO("kernel " << cairn::detail::hamming_kernel_name(k) << ", words " << words << ", count " << count
                         << ", radius " << radius);
          std::vector<std::uint32_t> hit_rows(count, 777), hit_distances(count, 777);
          const std::size_t hits = cairn::detail::hamming_rows_within(k, rows.data(), words, query.data(), count,
                                                                      radius, hit_rows.data(), hit_distances.data());
          hit_rows.resize(hits);
          hit_distances.resize(hits);
          CHECK(hit_rows == expected_rows);
          CHECK(hit_distances == expected_distances);
        }
      }
    }
  }
}

TEST_CASE("sdm: every Hamming kernel's many-query radius test equals one query at a time", "[sdm][memory][kernels]") {
  using cairn::detail::hamming_kernel;
  cairn::Rng rng(9);
  for (const std::size_t words : {1U, 3U, 16U, 17U}) {
    for (const std::size_t count : {5U, 8U, 67U}) {
      std::vector<std::uint64_t> rows(words * count);
      for (auto& w : rows) w = rng();
      for (const std::size_t cues : {1U, 3U, 8U}) {
        // query c: row c with c + 1 random bits flipped per word (hits at small radii), or a random vector
        std::vector<std::vector<std::uint64_t>> query(cues, std::vector<std::uint64_t>(words));
        std::vector<const std::uint64_t*> pointers;
        for (std::size_t c = 0; c < cues; ++c) {
          for (std::size_t w = 0; w < words; ++w) {
            query[c][w] = c % 3 == 2 ? rng() : rows[(c % count) * words + w] ^ (std::uint64_t{1} << (rng() % 64));
          }
          pointers.push_back(query[c].data());
        }
        const auto radius = static_cast<std::uint32_t>(28 * words);
        for (const auto k : cairn::detail::all_hamming_kernels) {
          if (!cairn::detail::hamming_kernel_supported(k)) continue;
          INFO("kernel " << cairn::detail::hamming_kernel_name(k) << ", words " << words << ", count " << count
                         << ", cues " << cues);
          std::vector<std::uint32_t> many_rows(cues * count), many_distances(cues * count);
          std::vector<std::size_t> hits(cues);
          cairn::detail::hamming_rows_within_many(k, rows.data(), words, pointers.data(), cues, count, radius,
                                                  many_rows.data(), many_distances.data(), hits.data());
          for (std::size_t c = 0; c < cues; ++c) {
            std::vector<std::uint32_t> one_rows(count), one_distances(count);
            const std::size_t n =
                cairn::detail::hamming_rows_within(hamming_kernel::portable, rows.data(), words, pointers[c], count,
                                                   radius, one_rows.data(), one_distances.data());
            REQUIRE(hits[c] == n);
            for (std::size_t h = 0; h < n; ++h) {
              CHECK(many_rows[c * count + h] == one_rows[h]);
              CHECK(many_distances[c * count + h] == one_distances[h]);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("sdm: activate_many equals activate cue by cue, for every instruction set and thread count",
          "[sdm][memory]") {
  static const auto isas = cairn::testing::kernel_isas_under_test("sdm batched activation");
  CAIRN_TEST_FOR_EACH_KERNEL_ISA(isas);
  for (const std::size_t bits : {300U, 1000U}) {
    // 9000 locations: two scan blocks and a partial one; 1000 bits: the unrolled 16-word kernel
    const cairn::SparseDistributedMemory<> memory(small(bits, 9000, bits * 45 / 100));
    cairn::Rng rng(21);
    std::vector<cairn::BitVector> cues;
    for (int c = 0; c < 10; ++c) cues.push_back(cairn::BitVector::random(bits, rng));  // two groups of queries
    cues.push_back(memory.address(8999));  // distance 0 to the last location
    for (const int threads : {1, 2}) {
      INFO("bits " << bits << ", threads " << threads);
      const auto many = memory.activate_many(cues, cairn::Threads{threads});
      REQUIRE(many.size() == cues.size());
      for (std::size_t c = 0; c < cues.size(); ++c) {
        const auto one = memory.activate(cues[c], cairn::Threads{1});
        CHECK(many[c].locations == one.locations);
        CHECK(many[c].distances == one.distances);
      }
      CHECK(!many.back().empty());
      CHECK(many.back().locations.back() == 8999);
      const auto reads = memory.read_many(cues, cairn::Threads{threads});
      CHECK(reads[3].sums == memory.read(cues[3]).sums);
    }
  }
  const cairn::SparseDistributedMemory<> memory(small(64, 100, 20));
  CHECK(memory.activate_many(std::vector<cairn::BitVector>{}).empty());
  CHECK_THROWS_WITH(memory.activate_many(std::vector<cairn::BitVector>{cairn::BitVector(64), cairn::BitVector(63)}),
                    Catch::Contains("cues[1].size()"));
}

TEST_CASE("sdm: activate_many with the nearest and selected-coordinate rules equals activate cue by cue",
          "[sdm][memory]") {
  static const auto isas = cairn::testing::kernel_isas_under_test("sdm batched activation (nearest)");
  CAIRN_TEST_FOR_EACH_KERNEL_ISA(isas);
  // 9000 locations: two scan blocks and a partial one. N = 24 makes distances tie often (ties go to the lower
  // index); k = 5000 needs candidates from several blocks; k = 9000 takes every location.
  for (const std::size_t bits : {24U, 300U, 1000U}) {
    for (const std::size_t k : {1U, 7U, 5000U, 9000U}) {
      auto p = small(bits, 9000, 0);
      p.activation = cairn::SdmActivation::nearest;
      p.nearest = k;
      const cairn::SparseDistributedMemory<> memory(p);
      cairn::Rng rng(22);
      std::vector<cairn::BitVector> cues;
      for (int c = 0; c < 9; ++c) cues.push_back(cairn::BitVector::random(bits, rng));
      cues.push_back(memory.address(8999));
      cues.push_back(cues.front());  // a cue twice
      for (const int threads : {1, 2}) {
        INFO("bits " << bits << ", k " << k << ", threads " << threads);
        const auto many = memory.activate_many(cues, cairn::Threads{threads});
        REQUIRE(many.size() == cues.size());
        for (std::size_t c = 0; c < cues.size(); ++c) {
          const auto one = memory.activate(cues[c], cairn::Threads{1});
          CHECK(one.size() == k);
          CHECK(many[c].locations == one.locations);
          CHECK(many[c].distances == one.distances);
        }
        const auto reads = memory.read_many(cues, cairn::Threads{threads});
        CHECK(reads[2].sums == memory.read(cues[2]).sums);
      }
    }
  }
}

TEST_CASE("sdm: activate_many with Jaeckel's selected coordinates equals activate cue by cue", "[sdm][memory]") {
  for (const std::size_t k : {1U, 3U, 8U}) {
    auto p = small(200, 9000, 0);
    p.activation = cairn::SdmActivation::selected_coordinates;
    p.selected_coordinates = k;
    const cairn::SparseDistributedMemory<> memory(p);
    cairn::Rng rng(23);
    std::vector<cairn::BitVector> cues;
    for (int c = 0; c < 12; ++c) cues.push_back(cairn::BitVector::random(200, rng));
    cues.push_back(memory.address(4097));  // agrees with location 4097 everywhere
    for (const int threads : {1, 2}) {
      INFO("k " << k << ", threads " << threads);
      const auto many = memory.activate_many(cues, cairn::Threads{threads});
      REQUIRE(many.size() == cues.size());
      for (std::size_t c = 0; c < cues.size(); ++c) {
        const auto one = memory.activate(cues[c], cairn::Threads{1});
        CHECK(many[c].locations == one.locations);
        CHECK(many[c].distances == one.distances);
      }
      CHECK(std::find(many.back().locations.begin(), many.back().locations.end(), 4097) != many.back().locations.end());
    }
  }
}

TEST_CASE("sdm: activation by radius matches a brute-force scan for every instruction set", "[sdm][memory]") {
  const cairn::SparseDistributedMemory<> memory(small(300, 5000, 128));
  cairn::Rng rng(5);
  const auto a = cairn::BitVector::random(300, rng);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < memory.locations(); ++i) {
    if (cairn::hamming_distance(memory.address(i), a) <= 128) expected.push_back(i);
  }
  REQUIRE(!expected.empty());
  for (const auto isa : cairn::detail::all_kernel_isas) {
    if (!cairn::detail::kernel_isa_supported(isa)) continue;
    const KernelScope scope(isa);
    INFO("isa " << cairn::detail::kernel_isa_name(isa));
    const auto active = memory.activate(a);
    CHECK(active.locations == expected);
    for (std::size_t j = 0; j < active.size(); ++j) {
      CHECK(active.distances[j] == cairn::hamming_distance(memory.address(active.locations[j]), a));
    }
  }
}

TEST_CASE("sdm: a single stored pattern is recalled exactly from a cue within the radius", "[sdm][memory]") {
  cairn::SparseDistributedMemory<> memory(small(1000, 20000, 451));
  cairn::Rng rng(17);
  const auto x = cairn::BitVector::random(1000, rng);
  memory.write(x, x);
  CHECK(memory.writes() == 1);
  const auto stored = memory.activate(x).locations;
  for (const std::size_t noise : {0U, 50U, 100U, 150U, 300U}) {
    INFO("cue at distance " << noise);
    const auto cue = flip_bits(x, noise, rng);
    const auto r = memory.read(cue);
    const auto active = memory.activate(cue).locations;
    std::vector<std::size_t> shared;
    std::set_intersection(stored.begin(), stored.end(), active.begin(), active.end(), std::back_inserter(shared));
    // Any location shared with the write carries x exactly; with none the read is all zeros.
    if (noise <= 150) REQUIRE(!shared.empty());  // M·O(150) ≈ 5 shared of 20 000 (Kanerva 1988, ch. 6)
    CHECK(r.bits == (shared.empty() ? cairn::BitVector(1000) : x));
  }
  // Unwritten bits read 0 (sum 0): an address far from x shares no location with it.
  const auto far = memory.read(flip_bits(x, 1000, rng));
  CHECK(far.bits.count() == 0);
  CHECK(std::all_of(far.sums.begin(), far.sums.end(), [](double s) { return s == 0; }));
}

TEST_CASE("sdm: hetero-associative pairs of different widths", "[sdm][memory]") {
  auto p = small(256, 4000, 103);
  p.data_bits = 40;
  p.radius = 110;
  cairn::SparseDistributedMemory<> memory(p);
  cairn::Rng rng(23);
  std::vector<cairn::BitVector> keys, values;
  for (int i = 0; i < 10; ++i) {
    keys.push_back(cairn::BitVector::random(256, rng));
    values.push_back(cairn::BitVector::random(40, rng));
    memory.write(keys.back(), values.back());
  }
  for (int i = 0; i < 10; ++i) CHECK(memory.read(flip_bits(keys[i], 10, rng)).bits == values[i]);
}

TEST_CASE("sdm: int8 counters saturate at ±127 after 200 writes and never wrap", "[sdm][memory]") {
  cairn::SparseDistributedMemory<std::int8_t> memory(small(64, 50, 64));  // r = N: every location active
  cairn::Rng rng(1);
  const auto a = cairn::BitVector::random(64, rng);
  const auto d = cairn::BitVector::random(64, rng);
  for (int i = 0; i < 200; ++i) memory.write(a, d);
  for (std::size_t loc = 0; loc < memory.locations(); ++loc) {
    const auto c = memory.counters(loc);
    for (std::size_t b = 0; b < 64; ++b) REQUIRE(static_cast<int>(c[b]) == (d[b] ? 127 : -127));
  }
  CHECK(memory.saturated_counters() == 50 * 64);
  const auto r = memory.read(a);
  CHECK(r.bits == d);
  CHECK(std::abs(r.sums[0]) == 127.0 * 50);
  // One write of the opposite data moves every counter by one, off the limit.
  cairn::BitVector inverse(64);
  for (std::size_t b = 0; b < 64; ++b) inverse.set(b, !d[b]);
  memory.write(a, inverse);
  CHECK(static_cast<int>(memory.counters(0)[0]) == (d[0] ? 126 : -126));
  CHECK(memory.saturated_counters() == 0);
}

TEMPLATE_TEST_CASE("sdm: wider integer counters saturate at their own limit", "[sdm][memory]", std::int16_t,
                   std::int32_t) {
  cairn::SparseDistributedMemory<TestType> memory(small(8, 2, 8));
  const auto a = cairn::BitVector::from_string("10110010");
  for (int i = 0; i < 300; ++i) memory.write(a, a);
  CHECK(static_cast<long long>(memory.counters(0)[0]) == 300);
  CHECK(static_cast<long long>(memory.counters(0)[1]) == -300);
  CHECK(memory.saturated_counters() == 0);
}

TEST_CASE("sdm: the averaging write gives 1 - (1 - alpha)^k", "[sdm][memory]") {
  auto p = small(16, 3, 16);
  p.averaging_rate = 0.2;
  cairn::SparseDistributedMemory<float> memory(p);
  const auto ones = cairn::BitVector::from_string("1111111111111111");
  for (int k = 1; k <= 12; ++k) {
    memory.write(ones, ones);
    const double expected = 1.0 - std::pow(1.0 - 0.2, k);
    for (std::size_t loc = 0; loc < 3; ++loc) CHECK(memory.counters(loc)[5] == Approx(expected).epsilon(1e-5));
  }
  CHECK(memory.read(ones).bits == ones);
}

TEST_CASE("sdm: measured active counts lie within 4 s.d. of M p(N, r) over seeds", "[sdm][memory]") {
  // N = 256, r = 103 (p = 0.00106685) with M = 200 000: 213.4 ± 14.6 active expected.
  const double p = activation_probability(256, 103);
  const double m = 200000;
  const double mean = m * p;
  const double sd = std::sqrt(m * p * (1 - p));
  double total = 0;
  int reads = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto params = small(256, 200000, 103);
    params.seed = seed;
    const cairn::SparseDistributedMemory<> memory(params);
    cairn::Rng rng(100 + seed);
    for (int i = 0; i < 5; ++i) {
      const auto n = static_cast<double>(memory.activate(cairn::BitVector::random(256, rng)).size());
      INFO("seed " << seed << ", read " << i << ": " << n << " active, theory " << mean << " ± " << sd);
      CHECK(std::abs(n - mean) <= 4 * sd);
      total += n;
      ++reads;
    }
  }
  CHECK(std::abs(total / reads - mean) <= 4 * sd / std::sqrt(static_cast<double>(reads)));
}

TEST_CASE("sdm: the k nearest locations against a sort of all distances", "[sdm][memory]") {
  auto p = small(128, 3000, 0);
  p.activation = cairn::SdmActivation::nearest;
  p.nearest = 25;
  const cairn::SparseDistributedMemory<> memory(p);
  cairn::Rng rng(8);
  const auto a = cairn::BitVector::random(128, rng);
  std::vector<std::pair<std::size_t, std::size_t>> all;
  for (std::size_t i = 0; i < memory.locations(); ++i)
    all.emplace_back(cairn::hamming_distance(memory.address(i), a), i);
  std::sort(all.begin(), all.end());
  std::vector<std::size_t> expected;
  for (std::size_t j = 0; j < 25; ++j) expected.push_back(all[j].second);
  std::sort(expected.begin(), expected.end());
  const auto active = memory.activate(a);
  CHECK(active.size() == 25);
  CHECK(active.locations == expected);
}

TEST_CASE("sdm: Jaeckel's selected-coordinate design", "[sdm][memory]") {
  auto p = small(200, 40000, 0);
  p.activation = cairn::SdmActivation::selected_coordinates;
  p.selected_coordinates = 8;  // p = 2^-8: 156.25 ± 12.5 active expected
  cairn::SparseDistributedMemory<> memory(p);
  cairn::Rng rng(9);
  const auto a = cairn::BitVector::random(200, rng);
  const auto active = memory.activate(a);
  std::vector<std::size_t> expected;
  const auto coords = memory.selected_coordinates();
  for (std::size_t i = 0; i < memory.locations(); ++i) {
    const auto address = memory.address(i);
    bool match = true;
    for (std::size_t j = 0; j < 8; ++j) {
      REQUIRE(coords[i * 8 + j] < 200);
      if (j > 0) REQUIRE(coords[i * 8 + j] > coords[i * 8 + j - 1]);  // distinct, sorted
      match = match && address[coords[i * 8 + j]] == a[coords[i * 8 + j]];
    }
    if (match) expected.push_back(i);
  }
  CHECK(active.locations == expected);
  CHECK(std::abs(static_cast<double>(active.size()) - 156.25) <= 4 * 12.4);
  memory.write(a, a);
  CHECK(memory.read(a).bits == a);
}

TEST_CASE("sdm: hard locations placed from data", "[sdm][memory]") {
  cairn::Rng rng(2);
  std::vector<cairn::BitVector> sample;
  for (int i = 0; i < 50; ++i) sample.push_back(cairn::BitVector::random(100, rng));
  auto p = small(100, 20, 30);
  const auto memory = cairn::SparseDistributedMemory<>::from_sample(p, sample);
  for (std::size_t i = 0; i < 20; ++i) {
    CHECK(std::find(sample.begin(), sample.end(), memory.address(i)) != sample.end());
  }
  CHECK(memory.activate(memory.address(3)).distances.front() == 0);
  p.locations = 0;
  const auto placed = cairn::SparseDistributedMemory<>::from_addresses(p, sample);
  CHECK(placed.locations() == 50);
  CHECK(placed.address(7) == sample[7]);
}

TEST_CASE("sdm: results are identical for 1 and 2 threads", "[sdm][memory]") {
  auto p = small(500, 30000, 220);
  cairn::SparseDistributedMemory<> one(p);
  cairn::SparseDistributedMemory<> two(p);
  auto pf = p;
  pf.averaging_rate = 0.3;
  cairn::SparseDistributedMemory<float> fone(pf);
  cairn::SparseDistributedMemory<float> ftwo(pf);
  cairn::Rng rng(4);
  for (int i = 0; i < 20; ++i) {
    const auto a = cairn::BitVector::random(500, rng);
    const auto d = cairn::BitVector::random(500, rng);
    one.write(a, d, cairn::Threads{1});
    two.write(a, d, cairn::Threads{2});
    fone.write(a, d, cairn::Threads{1});
    ftwo.write(a, d, cairn::Threads{2});
  }
  CHECK(std::equal(one.counters().begin(), one.counters().end(), two.counters().begin()));
  CHECK(std::equal(fone.counters().begin(), fone.counters().end(), ftwo.counters().begin()));
  const auto q = cairn::BitVector::random(500, rng);
  CHECK(one.activate(q, cairn::Threads{1}).locations == two.activate(q, cairn::Threads{2}).locations);
  CHECK(fone.read(q, cairn::Threads{1}).sums == ftwo.read(q, cairn::Threads{2}).sums);
}

TEST_CASE("sdm: iterated reads reach a fixed point from a noisy cue", "[sdm][memory]") {
  cairn::SparseDistributedMemory<> memory(small(256, 20000, 103));
  cairn::Rng rng(12);
  std::vector<cairn::BitVector> items;
  for (int i = 0; i < 30; ++i) {
    items.push_back(cairn::BitVector::random(256, rng));
    memory.write(items.back(), items.back());
  }
  const auto result = memory.recall(flip_bits(items[4], 30, rng), {.max_steps = 10});
  CHECK(result.stop == cairn::RecallStop::fixed_point);
  CHECK(result.converged());
  CHECK(result.bits == items[4]);
  CHECK(result.steps >= 2);  // the first read corrects the cue, the second confirms it
  CHECK(result.min_active > 0);
  const auto limited = memory.recall(flip_bits(items[4], 30, rng), {.max_steps = 1});
  CHECK(limited.stop == cairn::RecallStop::step_limit);
  // An empty region: a memory of one location far from the cue activates nothing.
  cairn::SparseDistributedMemory<> lonely(small(64, 1, 0));
  cairn::BitVector cue = lonely.address(0);
  cue.flip(0);
  CHECK(lonely.recall(cue).stop == cairn::RecallStop::no_active);
}

TEST_CASE("sdm: bad input is rejected with the library's messages", "[sdm][memory]") {
  using cairn::testing::invalid_input_message;
  CHECK(invalid_input_message([] { cairn::SparseDistributedMemory<> m(small(100, 10, 101)); }) ==
        "cairn::SparseDistributedMemory: parameters.radius = 101: must be <= address_bits = 100");
  CHECK(invalid_input_message([] { cairn::SparseDistributedMemory<> m(small(0, 10, 0)); }) ==
        "cairn::SparseDistributedMemory: parameters.address_bits = 0: must be >= 1");
  CHECK(invalid_input_message([] { cairn::SparseDistributedMemory<> m(small(10, 0, 1)); }) ==
        "cairn::SparseDistributedMemory: parameters.locations = 0: must be >= 1");
  CHECK(invalid_input_message([] {
          auto p = small(10, 5, 1);
          p.activation = cairn::SdmActivation::nearest;
          p.nearest = 6;
          cairn::SparseDistributedMemory<> m(p);
        }) == "cairn::SparseDistributedMemory: parameters.nearest = 6: must be in [1, locations = 5]");
  CHECK(invalid_input_message([] {
          auto p = small(10, 5, 1);
          p.averaging_rate = 0;
          cairn::SparseDistributedMemory<float> m(p);
        }) == "cairn::SparseDistributedMemory: parameters.averaging_rate = 0: must be in (0, 1]");
  cairn::SparseDistributedMemory<> memory(small(10, 5, 3));
  CHECK(invalid_input_message([&] { memory.write(cairn::BitVector(10), cairn::BitVector(9)); }) ==
        "cairn::SparseDistributedMemory::write: data.size() = 9: must equal 10 bits");
  CHECK(invalid_input_message([&] { (void)memory.read(cairn::BitVector(11)); }) ==
        "cairn::SparseDistributedMemory::activate: address.size() = 11: must equal 10 bits");
  cairn::SdmActiveSet repeated;
  repeated.locations = {1, 1};
  repeated.distances = {0, 0};
  CHECK(invalid_input_message([&] { memory.write(repeated, cairn::BitVector(10)); }) ==
        "cairn::SparseDistributedMemory::write_part: active.locations[1] = 1: must be greater than the previous "
        "location (ascending, no repeats)");
  CHECK(invalid_input_message([&] { (void)memory.recall(cairn::BitVector(10), {.max_steps = 0}); }) ==
        "cairn::SparseDistributedMemory::recall: options.max_steps = 0: must be >= 1");
}
