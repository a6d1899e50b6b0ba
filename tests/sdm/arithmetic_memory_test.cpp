// The arithmetic SDM (Mendes, Crisóstomo & Coimbra): L1 activation against a brute-force scan, the first-write copy
// and the learning-rate update against hand calculation, reads against a brute-force mean, store/recall of items
// from noisy cues, determinism across seeds and thread counts, and the bad-input messages.
#include <cairn/sdm/arithmetic_memory.hpp>
#include <cairn/sdm/arithmetic_sequence.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <cairn/core/random.hpp>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using Memory = cairn::ArithmeticSparseDistributedMemory;

std::vector<int> random_bytes(cairn::Rng& rng, std::size_t n) {
  std::vector<int> v(n);
  for (auto& x : v) x = static_cast<int>(rng() % 256);
  return v;
}

std::vector<int> add_noise(cairn::Rng& rng, std::vector<int> v, int amplitude) {
  for (auto& x : v) {
    const int delta = static_cast<int>(rng() % static_cast<std::uint64_t>(2 * amplitude + 1)) - amplitude;
    x = std::clamp(x + delta, 0, 255);
  }
  return v;
}

std::uint32_t l1(std::span<const std::uint8_t> row, const std::vector<int>& a) {
  std::uint32_t d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += static_cast<std::uint32_t>(std::abs(int{row[j]} - a[j]));
  return d;
}

}  // namespace

TEST_CASE("arithmetic sdm: activation is the L1 ball, against a brute-force scan", "[sdm][arithmetic]") {
  // n = 16 uniform bytes: L1 to a random address has mean 16·85.3 and s.d. ~ 16^½·60; r = 1100 activates a few %.
  const Memory memory({.address_values = 16, .locations = 5000, .radius = 1100, .seed = 3});
  CHECK(memory.data_values() == 16);
  cairn::Rng rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    const auto a = random_bytes(rng, 16);
    const auto active = memory.activate(a);
    const auto all = memory.distances(a);
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < memory.locations(); ++i) {
      const auto d = l1(memory.addresses().subspan(i * 16, 16), a);
      CHECK(all[i] == d);
      if (d <= 1100) expected.push_back(i);
    }
    CHECK(active.locations == expected);
    for (std::size_t k = 0; k < active.size(); ++k) CHECK(active.distances[k] == all[active.locations[k]]);
    CHECK(active.size() > 10);
  }
}

TEST_CASE("arithmetic sdm: the first write copies, later writes move by the learning rate", "[sdm][arithmetic]") {
  const std::vector<int> a{10, 20, 30, 40};
  const std::vector<std::vector<int>> placed{{10, 20, 30, 40}, {12, 20, 30, 40}, {200, 200, 200, 200}};
  auto memory = Memory::from_addresses(
      {.address_values = 4, .data_values = 2, .locations = 0, .radius = 5, .learning_rate = 0.25}, placed);
  CHECK(memory.locations() == 3);
  const auto active = memory.write(a, std::vector<int>{100, 0});
  CHECK(active.locations == std::vector<std::size_t>{0, 1});
  CHECK(active.distances == std::vector<std::uint32_t>{0, 2});
  CHECK(memory.stored_values(0)[0] == 100.0F);
  CHECK(memory.write_count(0) == 1);
  CHECK(memory.write_count(2) == 0);
  memory.write(a, std::vector<int>{200, 255});
  CHECK(memory.stored_values(1)[0] == Approx(100 + 0.25 * 100));
  CHECK(memory.stored_values(1)[1] == Approx(0 + 0.25 * 255));
  // k further writes of 255 from s: 255 − (1 − α)^k (255 − s).
  const double s = memory.stored_values(0)[1];
  for (int k = 1; k <= 6; ++k) {
    memory.write(a, std::vector<int>{0, 255});
    CHECK(memory.stored_values(0)[1] == Approx(255 - std::pow(0.75, k) * (255 - s)).epsilon(1e-6));
  }
  CHECK(memory.writes() == 8);
  // Location 2 was never written: a read there has one active location and no data.
  const auto far = memory.read(std::vector<int>{200, 200, 200, 201});
  CHECK(far.active == 1);
  CHECK(far.written == 0);
  CHECK(far.means == std::vector<double>{0.0, 0.0});
  // α = 1 keeps the latest datum.
  auto latest = Memory::from_addresses({.address_values = 4, .locations = 0, .radius = 0}, placed);
  latest.write(a, std::vector<int>{1, 2, 3, 4});
  latest.write(a, std::vector<int>{9, 8, 7, 6});
  CHECK(latest.read(a).values == std::vector<int>{9, 8, 7, 6});
}

TEST_CASE("arithmetic sdm: a read is the mean over the active written locations", "[sdm][arithmetic]") {
  Memory memory(
      {.address_values = 8, .data_values = 5, .locations = 3000, .radius = 700, .learning_rate = 0.5, .seed = 9});
  cairn::Rng rng(10);
  for (int item = 0; item < 40; ++item) memory.write(random_bytes(rng, 8), random_bytes(rng, 5));
  for (int trial = 0; trial < 10; ++trial) {
    const auto cue = random_bytes(rng, 8);
    const auto r = memory.read(cue);
    const auto active = memory.activate(cue);
    std::vector<double> sum(5, 0.0);
    std::size_t written = 0;
    for (const auto i : active.locations) {
      if (memory.write_count(i) == 0) continue;
      ++written;
      for (std::size_t j = 0; j < 5; ++j) sum[j] += memory.stored_values(i)[j];
    }
    CHECK(r.active == active.size());
    CHECK(r.written == written);
    for (std::size_t j = 0; j < 5; ++j) {
      const double mean = written == 0 ? 0.0 : sum[j] / static_cast<double>(written);
      CHECK(r.means[j] == Approx(mean).epsilon(1e-12));
      CHECK(r.values[j] == static_cast<int>(std::lround(mean)));
    }
  }
}

TEST_CASE("arithmetic sdm: items stored are recalled from noisy cues", "[sdm][arithmetic]") {
  // 30 items of 32 bytes, hetero-associative (address -> a different datum). The L1 distance between random
  // byte vectors has mean 32·85.3 = 2731 and s.d. ~ 32^½·60 = 341: r = 2000 activates ~1.6 % of the locations.
  // Cues carry ±10 noise per byte (L1 ~ 32·5.2 = 168 from the key).
  Memory memory({.address_values = 32, .locations = 20000, .radius = 2000, .seed = 1});
  cairn::Rng rng(2);
  std::vector<std::vector<int>> keys, data;
  for (int item = 0; item < 30; ++item) {
    keys.push_back(random_bytes(rng, 32));
    data.push_back(random_bytes(rng, 32));
    memory.write(keys.back(), data.back());
  }
  double mean_error = 0;
  for (std::size_t item = 0; item < keys.size(); ++item) {
    const auto r = memory.read(add_noise(rng, keys[item], 10));
    REQUIRE(r.written > 0);
    double error = 0;
    for (std::size_t j = 0; j < 32; ++j) error += std::abs(r.values[j] - data[item][j]);
    mean_error += error / 32.0 / static_cast<double>(keys.size());
  }
  // Random data would be ~85 off per byte; the memory's reads are much closer (interference from other items
  // whose balls overlap the cue's pulls the mean a little).
  INFO("mean error per byte " << mean_error);
  CHECK(mean_error < 30.0);  // measured 17.1 for these seeds
}

TEST_CASE("arithmetic sdm: a single item is recalled exactly from any cue that reaches its locations",
          "[sdm][arithmetic]") {
  Memory memory({.address_values = 24, .locations = 5000, .radius = 1600, .learning_rate = 0.3, .seed = 5});
  cairn::Rng rng(6);
  const auto key = random_bytes(rng, 24);
  const auto datum = random_bytes(rng, 24);
  const auto active = memory.write(key, datum);
  REQUIRE(active.size() > 5);
  for (int amplitude : {0, 5, 20}) {
    const auto r = memory.read(add_noise(rng, key, amplitude));
    if (amplitude == 0) CHECK(r.written == active.size());
    INFO("amplitude " << amplitude << ", written " << r.written);
    CHECK(r.written > 0);
    CHECK(r.values == datum);
  }
}

TEST_CASE("arithmetic sdm: deterministic for a seed and for any thread count", "[sdm][arithmetic][threads]") {
  const cairn::ArithmeticSdmParameters p{
      .address_values = 20, .data_values = 7, .locations = 9000, .radius = 1300, .learning_rate = 0.4, .seed = 77};
  Memory one(p);
  Memory two(p);
  CHECK(std::equal(one.addresses().begin(), one.addresses().end(), two.addresses().begin()));
  Memory other({.address_values = 20, .data_values = 7, .locations = 9000, .radius = 1300, .seed = 78});
  CHECK_FALSE(std::equal(one.addresses().begin(), one.addresses().end(), other.addresses().begin()));
  cairn::Rng rng(8);
  for (int item = 0; item < 60; ++item) {
    const auto a = random_bytes(rng, 20);
    const auto d = random_bytes(rng, 7);
    const auto s1 = one.write(a, d, cairn::Threads{1});
    const auto s2 = two.write(a, d, cairn::Threads{2});
    CHECK(s1.locations == s2.locations);
  }
  for (std::size_t i = 0; i < p.locations; ++i) {
    const auto a = one.stored_values(i);
    const auto b = two.stored_values(i);
    REQUIRE(std::equal(a.begin(), a.end(), b.begin()));
  }
  for (int trial = 0; trial < 10; ++trial) {
    const auto cue = random_bytes(rng, 20);
    const auto r1 = one.read(cue, cairn::Threads{1});
    const auto r2 = two.read(cue, cairn::Threads{2});
    CHECK(r1.means == r2.means);  // bit-identical
    CHECK(r1.values == r2.values);
    CHECK(one.distances(cue, cairn::Threads{1}) == one.distances(cue, cairn::Threads{2}));
  }
}

TEST_CASE("arithmetic sdm: byte, int and real inputs agree", "[sdm][arithmetic]") {
  const cairn::ArithmeticSdmParameters p{.address_values = 3, .locations = 200, .radius = 200, .seed = 1};
  Memory a(p);
  Memory b(p);
  a.write(std::vector<std::uint8_t>{1, 2, 250}, std::vector<std::uint8_t>{5, 6, 7});
  b.write(std::vector<double>{1.0, 2.2, 249.6}, std::vector<double>{5, 6, 7});  // addresses round to bytes
  CHECK(a.read(std::vector<int>{1, 2, 250}).means == b.read(std::vector<int>{1, 2, 250}).means);
  // Real data stay real in the stored values.
  Memory c(p);
  c.write(std::vector<int>{1, 2, 250}, std::vector<double>{0.5, 100.25, 254.75});
  const auto r = c.read(std::vector<int>{1, 2, 250});
  if (r.written > 0) {
    CHECK(r.means[1] == Approx(100.25));
    CHECK(r.values == std::vector<int>{1, 100, 255});  // halves away from zero
  }
}

TEST_CASE("arithmetic sdm: bad input", "[sdm][arithmetic][errors]") {
  using cairn::testing::invalid_input_message;
  CHECK(invalid_input_message([] { Memory m({.address_values = 0, .locations = 10}); }) ==
        "cairn::ArithmeticSparseDistributedMemory: parameters.address_values = 0: must be >= 1");
  CHECK(invalid_input_message([] { Memory m({.address_values = 4, .locations = 0}); }) ==
        "cairn::ArithmeticSparseDistributedMemory: parameters.locations = 0: must be >= 1");
  CHECK(invalid_input_message([] { Memory m({.address_values = 4, .locations = 10, .radius = 1021}); }) ==
        "cairn::ArithmeticSparseDistributedMemory: parameters.radius = 1021: must be <= 255 · address_values = 1020");
  CHECK(invalid_input_message([] {
          Memory m({.address_values = 4, .locations = 10, .learning_rate = std::nan("")});
        }) == "cairn::ArithmeticSparseDistributedMemory: parameters.learning_rate = nan: must be in (0, 1]");
  CHECK(invalid_input_message([] { Memory m({.address_values = 4, .locations = 10, .learning_rate = 0.0}); }) ==
        "cairn::ArithmeticSparseDistributedMemory: parameters.learning_rate = 0: must be in (0, 1]");
  CHECK(invalid_input_message([] { Memory m({.address_values = 4, .locations = 10, .learning_rate = 1.5}); }) ==
        "cairn::ArithmeticSparseDistributedMemory: parameters.learning_rate = 1.5: must be in (0, 1]");

  Memory m({.address_values = 4, .data_values = 2, .locations = 10, .radius = 100});
  CHECK(invalid_input_message([&] {
          (void)m.read(std::vector<int>{1, 2, 3});
        }) == "cairn::ArithmeticSparseDistributedMemory::read: address.size() = 3: must equal address_values = 4");
  CHECK(invalid_input_message([&] {
          (void)m.activate(std::vector<int>{1, 2, 3, 256});
        }) == "cairn::ArithmeticSparseDistributedMemory::activate: address[3] = 256: must be in [0, 255]");
  CHECK(invalid_input_message([&] {
          (void)m.distances(std::vector<int>{-1, 2, 3, 4});
        }) == "cairn::ArithmeticSparseDistributedMemory::distances: address[0] = -1: must be in [0, 255]");
  CHECK(invalid_input_message([&] {
          (void)m.read(std::vector<double>{1, std::nan(""), 3, 4});
        }) == "cairn::ArithmeticSparseDistributedMemory::read: address[1] = nan: must be finite");
  CHECK(invalid_input_message([&] {
          m.write(std::vector<int>{1, 2, 3, 4}, std::vector<double>{1, std::nan("")});
        }) == "cairn::ArithmeticSparseDistributedMemory::write: data[1] = nan: must be finite");
  CHECK(invalid_input_message([&] {
          m.write(std::vector<int>{1, 2, 3, 4}, std::vector<double>{1, 2, 3});
        }) == "cairn::ArithmeticSparseDistributedMemory::write: data.size() = 3: must equal data_values = 2");
  CHECK(invalid_input_message([&] {
          m.write(std::vector<int>{1, 2, 3, 4}, std::vector<double>{1, 255.5});
        }) == "cairn::ArithmeticSparseDistributedMemory::write: data[1] = 255.5: must be in [0, 255]");
  CHECK(invalid_input_message([&] {
          m.write(cairn::SdmActiveSet{{3, 3}, {0, 0}}, std::vector<int>{1, 2});
        }) ==
        "cairn::ArithmeticSparseDistributedMemory::write: active.locations[1] = 3: must be > the previous "
        "location (ascending, no repeats)");
  CHECK(invalid_input_message([&] {
          m.write(cairn::SdmActiveSet{{10}, {0}}, std::vector<int>{1, 2});
        }) == "cairn::ArithmeticSparseDistributedMemory::write: location = 10: must be < locations = 10");
  CHECK(invalid_input_message([&] { (void)m.stored_values(10); }) ==
        "cairn::ArithmeticSparseDistributedMemory::stored_values: location = 10: must be < locations = 10");
  CHECK(m.writes() == 0);  // nothing was written by the failed calls
  CHECK(invalid_input_message([] {
          (void)Memory::from_addresses({.address_values = 2, .locations = 3},
                                       std::vector<std::vector<int>>{{1, 2}, {3, 4}});
        }) ==
        "cairn::ArithmeticSparseDistributedMemory::from_addresses: addresses.size() = 2: must equal "
        "parameters.locations = 3 (or set parameters.locations = 0)");
  CHECK(
      invalid_input_message([] {
        (void)Memory::from_addresses({.address_values = 2, .locations = 0}, std::vector<std::vector<int>>{{1, 2}, {3}});
      }) ==
      "cairn::ArithmeticSparseDistributedMemory::from_addresses: addresses[1].size() = 1: must equal "
      "address_values = 2");
}

// Four hard locations placed by hand (n = 2), radius 10, learning rate 1 (a write leaves the datum):
//   h0 = (0, 0), h1 = (10, 0), h2 = (100, 100), h3 = (20, 0).
// Writing x = (10, 0) at itself activates h0 (L1 10), h1 (0) and h3 (10); writing y = (100, 100) activates h2.
TEST_CASE("arithmetic sdm: iterated recall against a hand-worked memory", "[sdm][arithmetic]") {
  const std::vector<std::vector<int>> places{{0, 0}, {10, 0}, {100, 100}, {20, 0}};
  Memory memory =
      Memory::from_addresses({.address_values = 2, .locations = 0, .radius = 10, .learning_rate = 1.0}, places);
  memory.write(std::vector<int>{10, 0}, std::vector<int>{10, 0});
  memory.write(std::vector<int>{100, 100}, std::vector<int>{100, 100});
  SECTION("a fixed point after two reads") {
    // read (0, 0): h0, h1 active (h3 at 20), both hold (10, 0) -> (10, 0); read (10, 0): h0, h1, h3 -> (10, 0).
    const auto r = memory.recall(std::vector<int>{0, 0});
    CHECK(r.stop == cairn::RecallStop::fixed_point);
    CHECK(r.converged());
    CHECK(r.steps == 2);
    CHECK(r.values == std::vector<int>{10, 0});
    CHECK(r.min_active == 2);
    CHECK(r.mean_active == Approx(2.5));
  }
  SECTION("the step limit") {
    const auto r = memory.recall(std::vector<int>{0, 0}, {.max_steps = 1});
    CHECK(r.stop == cairn::RecallStop::step_limit);
    CHECK(!r.converged());
    CHECK(r.steps == 1);
    CHECK(r.values == std::vector<int>{10, 0});
  }
  SECTION("no written location near the cue") {
    // (50, 50) is at L1 >= 90 from every location: nothing active, the read is all 0
    const auto far = memory.recall(std::vector<int>{50, 50});
    CHECK(far.stop == cairn::RecallStop::no_active);
    CHECK(far.steps == 1);
    CHECK(far.min_active == 0);
    CHECK(far.values == std::vector<int>{0, 0});
  }
  SECTION("a 2-cycle") {
    // h0 = (0, 0) holds (30, 0) and h1 = (30, 0) holds (0, 0), radius 5: reads alternate between the two.
    Memory swap = Memory::from_addresses({.address_values = 2, .locations = 0, .radius = 5, .learning_rate = 1.0},
                                         std::vector<std::vector<int>>{{0, 0}, {30, 0}});
    swap.write(std::vector<int>{0, 0}, std::vector<int>{30, 0});
    swap.write(std::vector<int>{30, 0}, std::vector<int>{0, 0});
    const auto r = swap.recall(std::vector<int>{0, 0});
    CHECK(r.stop == cairn::RecallStop::cycle);
    CHECK(r.cycle_length == 2);
    CHECK(r.steps == 2);
    CHECK(r.values == std::vector<int>{0, 0});
  }
  SECTION("bad input") {
    CHECK_THROWS_WITH(memory.recall(std::vector<int>{0, 0}, {.max_steps = 0}),
                      Catch::Contains("options.max_steps = 0: must be >= 1"));
    CHECK_THROWS_WITH(memory.recall(std::vector<int>{0}), Catch::Contains("address.size()"));
    const Memory hetero({.address_values = 2, .data_values = 3, .locations = 10, .radius = 10});
    CHECK_THROWS_WITH(hetero.recall(std::vector<int>{0, 0}), Catch::Contains("data_values = 3: must equal"));
  }
}

// A route of three views placed as hard locations (radius 4, learning rate 1): A = (0, 0) -> B = (40, 0) -> C =
// (80, 0); each write activates only the location at its address, so read(A) = B and read(B) = C exactly.
TEST_CASE("arithmetic sdm: a stored route is followed to its end, and a far cue is lost", "[sdm][arithmetic]") {
  const std::vector<std::vector<int>> route{{0, 0}, {40, 0}, {80, 0}};
  Memory memory = Memory::from_addresses({.address_values = 2, .locations = 0, .radius = 4, .learning_rate = 1.0},
                                         std::vector<std::vector<int>>{{0, 0}, {40, 0}, {80, 0}, {200, 200}});
  cairn::ArithmeticSequenceMemory sequence(std::move(memory), {}, {});
  sequence.store(route);
  CHECK(sequence.views().size() == 3);
  CHECK(sequence.memory().writes() == 2);
  CHECK(sequence.ends()[2] == 1);
  const auto r = sequence.follow(std::vector<int>{2, 1});  // L1 3 from A: activates h0
  CHECK(r.stop == cairn::FollowStop::end_of_sequence);
  CHECK(r.steps() == 2);
  CHECK(r.matched == std::vector<std::size_t>{0, 1, 2});
  CHECK(r.distance == std::vector<std::size_t>{3, 0, 0});
  CHECK(r.views[1] == std::vector<int>{40, 0});
  CHECK(r.views[2] == std::vector<int>{80, 0});
  // the default lost distance is 255·2/6 = 85: (40, 40) is 40 from B (matched), but activates no location
  const auto lost = sequence.follow(std::vector<int>{40, 40});
  CHECK(lost.stop == cairn::FollowStop::no_active);
  CHECK(lost.matched == std::vector<std::size_t>{1});
  CHECK(lost.steps() == 0);
  // (0, 200) is 200 from A, beyond 85: lost at once
  const auto far = sequence.follow(std::vector<int>{0, 200});
  CHECK(far.stop == cairn::FollowStop::too_far);
  CHECK(far.steps() == 0);
  CHECK(sequence.follow(std::vector<int>{0, 0}, {.max_steps = 1}).stop == cairn::FollowStop::step_limit);
  CHECK_THROWS_WITH(cairn::ArithmeticSequenceMemory({.address_values = 2, .data_values = 3, .locations = 5}),
                    Catch::Contains("parameters.data_values = 3"));
}
