// Rows of docs/reliability.md for the sparse distributed memories (binary and arithmetic), their encoders, the
// activation theory and the memory files: each TEST_CASE is named by its row id and asserts the documented outcome.
#include <cairn/sdm.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

cairn::SdmParameters small(std::size_t bits = 64, std::size_t locations = 100, std::size_t radius = 28) {
  cairn::SdmParameters p;
  p.address_bits = bits;
  p.locations = locations;
  p.radius = radius;
  return p;
}

cairn::ArithmeticSdmParameters small_arithmetic() {
  cairn::ArithmeticSdmParameters p;
  p.address_values = 4;
  p.locations = 50;
  p.radius = 300;
  return p;
}

}  // namespace

// entry: `SparseDistributedMemory` (constructor)
// input: address_bits = 0
TEST_CASE("lib.sdm.SparseDistributedMemory.zero_bits: an address of 0 bits throws", "[reliability][sdm]") {
  CHECK(outcome([] { cairn::SparseDistributedMemory<> m(small(0)); }) ==
        "invalid_input: cairn::SparseDistributedMemory: parameters.address_bits = 0: must be >= 1");
}

// entry: `SparseDistributedMemory` (constructor)
// input: locations = 0
TEST_CASE("lib.sdm.SparseDistributedMemory.zero_locations: zero hard locations throw", "[reliability][sdm]") {
  CHECK(outcome([] { cairn::SparseDistributedMemory<> m(small(64, 0)); }) ==
        "invalid_input: cairn::SparseDistributedMemory: parameters.locations = 0: must be >= 1");
}

// entry: `SparseDistributedMemory` (constructor)
// input: radius 65 for 64-bit addresses
TEST_CASE("lib.sdm.SparseDistributedMemory.radius_above_bits: a radius above the address width throws",
          "[reliability][sdm]") {
  CHECK(outcome([] { cairn::SparseDistributedMemory<> m(small(64, 100, 65)); }) ==
        "invalid_input: cairn::SparseDistributedMemory: parameters.radius = 65: must be <= address_bits = 64");
}

// entry: `SparseDistributedMemory` (constructor)
// input: nearest activation with k = 0
TEST_CASE("lib.sdm.SparseDistributedMemory.nearest_zero: nearest activation with k = 0 throws", "[reliability][sdm]") {
  auto p = small();
  p.activation = cairn::SdmActivation::nearest;
  p.nearest = 0;
  CHECK(outcome([&] { cairn::SparseDistributedMemory<> m(p); }) ==
        "invalid_input: cairn::SparseDistributedMemory: parameters.nearest = 0: must be in [1, locations = 100]");
}

// entry: `SparseDistributedMemory<float>` (constructor)
// input: averaging_rate = 0
TEST_CASE("lib.sdm.SparseDistributedMemory.zero_rate: an averaging rate of 0 throws", "[reliability][sdm]") {
  auto p = small();
  p.averaging_rate = 0.0;
  CHECK(outcome([&] { cairn::SparseDistributedMemory<float> m(p); }) ==
        "invalid_input: cairn::SparseDistributedMemory: parameters.averaging_rate = 0: must be in (0, 1]");
}

// entry: `SparseDistributedMemory` (constructor)
// input: data_bits = 2⁶² with 100 locations (the counter count overflows `std::size_t`)
TEST_CASE("lib.sdm.SparseDistributedMemory.counters_overflow: a counter count past size_t throws before allocating",
          "[reliability][sdm]") {
  auto p = small();
  p.data_bits = std::size_t{1} << 62;
  CHECK(outcome([&] { cairn::SparseDistributedMemory<> m(p); }) ==
        "limit_exceeded: cairn::SparseDistributedMemory: counters of 100 × 4611686018427387904 × 1 bytes overflows "
        "std::size_t");
}

// entry: `SparseDistributedMemory<std::int32_t>` (constructor)
// input: 10⁶ locations of 1000 bits under a memory limit of 100 MB (4 GB of counters)
TEST_CASE("lib.sdm.SparseDistributedMemory.over_memory_limit: counters past the memory limit throw limit_exceeded",
          "[reliability][sdm]") {
  const cairn::testing::MemoryLimit limit(100'000'000);
  CHECK(outcome([] { cairn::SparseDistributedMemory<std::int32_t> m(small(1000, 1'000'000, 451)); }) ==
        "limit_exceeded: cairn::SparseDistributedMemory: hard-location addresses of 128.0 MB exceeds the memory limit "
        "of 100.0 MB");
}

// entry: `SparseDistributedMemory::write`
// input: an address of 63 bits for a 64-bit memory
TEST_CASE("lib.sdm.SparseDistributedMemory.write_width: writing an address of the wrong width throws",
          "[reliability][sdm]") {
  cairn::SparseDistributedMemory<> m(small());
  CHECK(outcome([&] { (void)m.write(cairn::BitVector(63), cairn::BitVector(64)); }) ==
        "invalid_input: cairn::SparseDistributedMemory::activate: address.size() = 63: must equal 64 bits");
}

// entry: `SparseDistributedMemory::read`
// input: an address far from every location (radius 0)
// outcome: no active location: `SdmRead` with 0 active locations and an all-zero value (documented, no throw)
TEST_CASE("lib.sdm.SparseDistributedMemory.read_nothing_active: a read that activates nothing returns zeros",
          "[reliability][sdm]") {
  cairn::SparseDistributedMemory<> m(small(64, 10, 0));
  cairn::BitVector address(64);
  address.set(3);
  const auto r = m.read(address);
  CHECK(r.active == 0);
  CHECK(r.bits.count() == 0);
}

// entry: `SequenceMemory` (constructor)
// input: folds = 0
TEST_CASE("lib.sdm.SequenceMemory.zero_folds: a sequence memory of 0 folds throws", "[reliability][sdm]") {
  CHECK(outcome([] { cairn::SequenceMemory<> m(small(), 0); }) ==
        "invalid_input: cairn::SequenceMemory: folds = 0: must be >= 1");
}

// entry: `SequenceMemory::store`
// input: an empty sequence
TEST_CASE("lib.sdm.SequenceMemory.empty_sequence: storing an empty sequence throws", "[reliability][sdm]") {
  cairn::SequenceMemory<> m(small(), 1);
  CHECK(outcome([&] { m.store(std::vector<cairn::BitVector>{}); }) ==
        "invalid_input: cairn::SequenceMemory::store: sequence: must not be empty");
}

// entry: `ArithmeticSparseDistributedMemory` (constructor)
// input: address_values = 0
TEST_CASE("lib.sdm.ArithmeticSparseDistributedMemory.zero_values: addresses of 0 values throw", "[reliability][sdm]") {
  auto p = small_arithmetic();
  p.address_values = 0;
  CHECK(outcome([&] { cairn::ArithmeticSparseDistributedMemory m(p); }) ==
        "invalid_input: cairn::ArithmeticSparseDistributedMemory: parameters.address_values = 0: must be >= 1");
}

// entry: `ArithmeticSparseDistributedMemory` (constructor)
// input: learning_rate = 1.5
TEST_CASE("lib.sdm.ArithmeticSparseDistributedMemory.rate: a learning rate above 1 throws", "[reliability][sdm]") {
  auto p = small_arithmetic();
  p.learning_rate = 1.5;
  CHECK(outcome([&] { cairn::ArithmeticSparseDistributedMemory m(p); }) ==
        "invalid_input: cairn::ArithmeticSparseDistributedMemory: parameters.learning_rate = 1.5: must be in (0, 1]");
}

// entry: `ArithmeticSparseDistributedMemory` (constructor)
// input: data_values = 2⁶² (the value count overflows `std::size_t`)
TEST_CASE("lib.sdm.ArithmeticSparseDistributedMemory.values_overflow: a value count past size_t throws",
          "[reliability][sdm]") {
  auto p = small_arithmetic();
  p.data_values = std::size_t{1} << 62;
  CHECK(outcome([&] { cairn::ArithmeticSparseDistributedMemory m(p); }) ==
        "limit_exceeded: cairn::ArithmeticSparseDistributedMemory: stored values of 50 × 4611686018427387904 × 4 bytes "
        "overflows std::size_t");
}

// entry: `ArithmeticSparseDistributedMemory::read`
// input: an address value of 256 (not a byte)
TEST_CASE("lib.sdm.ArithmeticSparseDistributedMemory.value_range: an address value of 256 throws",
          "[reliability][sdm]") {
  const cairn::ArithmeticSparseDistributedMemory m(small_arithmetic());
  CHECK(outcome([&] {
          (void)m.read(std::vector<int>{1, 2, 256, 4});
        }) == "invalid_input: cairn::ArithmeticSparseDistributedMemory::read: address[2] = 256: must be in [0, 255]");
}

// entry: `ArithmeticSparseDistributedMemory::read`
// input: an address of 3 values for 4
TEST_CASE("lib.sdm.ArithmeticSparseDistributedMemory.width: an address of the wrong length throws",
          "[reliability][sdm]") {
  const cairn::ArithmeticSparseDistributedMemory m(small_arithmetic());
  CHECK(outcome([&] {
          (void)m.read(std::vector<int>{1, 2, 3});
        }) ==
        "invalid_input: cairn::ArithmeticSparseDistributedMemory::read: address.size() = 3: must equal address_values "
        "= 4");
}

// entry: `NaturalBinaryCode` (constructor)
// input: bits_per_value = 0
TEST_CASE("lib.sdm.NaturalBinaryCode.zero_bits: a code of 0 bits throws", "[reliability][sdm]") {
  CHECK(outcome([] { cairn::NaturalBinaryCode code(0); }) ==
        "invalid_input: cairn::NaturalBinaryCode: bits_per_value = 0: must be >= 1");
}

// entry: `NaturalBinaryCode` (constructor)
// input: bits_per_value = 17
TEST_CASE("lib.sdm.NaturalBinaryCode.wide: a code of 17 bits throws", "[reliability][sdm]") {
  CHECK(outcome([] { cairn::NaturalBinaryCode code(17); }) ==
        "invalid_input: cairn::NaturalBinaryCode: bits_per_value = 17: must be <= 16");
}

// entry: `encode_values`
// input: no values
TEST_CASE("lib.sdm.encode_values.empty: encoding no values throws", "[reliability][sdm]") {
  const cairn::NaturalBinaryCode code(4);
  CHECK(outcome([&] { (void)cairn::encode_values(code, std::vector<int>{}); }) ==
        "invalid_input: cairn::encode_values: values: must not be empty");
}

// entry: `encode_values`
// input: a value 16 for a 4-bit code
TEST_CASE("lib.sdm.encode_values.out_of_range: a value past the code's range throws", "[reliability][sdm]") {
  const cairn::NaturalBinaryCode code(4);
  CHECK(outcome([&] {
          (void)cairn::encode_values(code, std::vector<int>{3, 16});
        }) == "invalid_input: cairn::encode_values: values[1] = 16: must be in [0, 15]");
}

// input: bits = 0
TEST_CASE("lib.sdm.activation_probability.zero_bits: activation probability of 0 bits throws", "[reliability][sdm]") {
  CHECK(outcome([] { (void)cairn::activation_probability(0, 0); }) ==
        "invalid_input: cairn::activation_probability: bits = 0: must be > 0");
}

// input: radius 11 for 10 bits
TEST_CASE("lib.sdm.activation_probability.radius_above_bits: a radius above the bits throws", "[reliability][sdm]") {
  CHECK(outcome([] { (void)cairn::activation_probability(10, 11); }) ==
        "invalid_input: cairn::activation_probability: radius = 11: must be <= bits = 10");
}

// entry: `BitVector::from_string`
// input: the text "0120"
TEST_CASE("lib.sdm.BitVector.bad_character: a character other than 0 and 1 throws", "[reliability][sdm]") {
  CHECK(outcome([] { (void)cairn::BitVector::from_string("0120"); }) ==
        "invalid_input: cairn::BitVector::from_string: text[2] = 2: must be '0' or '1'");
}

// input: an empty stream
TEST_CASE("lib.sdm.load_sdm.empty: loading an empty stream throws", "[reliability][sdm]") {
  std::istringstream in(std::string{});
  CHECK(outcome([&] { (void)cairn::load_sdm<std::int8_t>(in); }) ==
        "invalid_input: cairn::load_sdm: stream: truncated: the header section ends after 0 of 128 bytes (at byte 0)");
}

// input: a saved memory cut in half
TEST_CASE("lib.sdm.load_sdm.truncated: loading a truncated file throws", "[reliability][sdm]") {
  std::ostringstream out;
  cairn::save_sdm(out, cairn::SparseDistributedMemory<>(small()));
  const std::string bytes = out.str();
  std::istringstream in(bytes.substr(0, bytes.size() / 2));
  CHECK(outcome([&] { (void)cairn::load_sdm<std::int8_t>(in); }) ==
        "invalid_input: cairn::load_sdm: stream: truncated: the counters section ends after 2734 of 6400 bytes (at "
        "byte 3670)");
}

// input: a saved memory under a memory limit of 1 kB
TEST_CASE("lib.sdm.load_sdm.over_memory_limit: a file describing more than the memory limit throws limit_exceeded",
          "[reliability][sdm]") {
  std::ostringstream out;
  cairn::save_sdm(out, cairn::SparseDistributedMemory<>(small()));
  std::istringstream in(out.str());
  const cairn::testing::MemoryLimit limit(1000);
  CHECK(outcome([&] { (void)cairn::load_sdm<std::int8_t>(in); }) ==
        "limit_exceeded: cairn::load_sdm: counters of 6.4 kB exceeds the memory limit of 1.0 kB");
}
