// Parameter codecs: Peng & Bhanu's (1998) Table 1 values at both ends of every range, the bit order, round trips
// of every index (index → bits → index) and of every 20-bit pattern, the three rules, and bad codecs and calls.
#include <cairn/reinforce/codec.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::CodecRule;
using cairn::ParameterCodec;
using cairn::ParameterGroup;

TEST_CASE("the Phoenix codec has Table 1's four parameters and ranges", "[reinforce][codec]") {
  const ParameterCodec codec = cairn::phoenix_codec();
  REQUIRE(codec.group_count() == 4);
  CHECK(codec.bit_count() == 20);
  CHECK(codec.output_count() == 20);
  CHECK(codec.groups()[0].name == "hsmooth");
  CHECK(codec.groups()[1].name == "maxmin");
  CHECK(codec.groups()[2].name == "splitmin");
  CHECK(codec.groups()[3].name == "height");
  for (std::size_t g = 0; g < 4; ++g) CHECK(codec.offset(g) == 5 * g);
  // The paper's test ranges: hsmooth 1–63, maxmin 100–471, splitmin 9–71, height 1–63.
  CHECK(codec.value(0, 0) == 1.0);
  CHECK(codec.value(0, 31) == 63.0);
  CHECK(codec.value(1, 0) == Approx(100.5).epsilon(1e-14));
  CHECK(codec.value(1, 31) == Approx(std::exp(std::log(100.0) + 1.55) + 0.5).epsilon(1e-14));
  CHECK(codec.value(1, 31) == Approx(471.6).margin(0.05));
  CHECK(codec.value(1, 10) == Approx(100.0 * std::exp(0.5) + 0.5).epsilon(1e-14));
  CHECK(codec.value(2, 0) == 9.0);
  CHECK(codec.value(2, 31) == 71.0);
  CHECK(codec.value(3, 0) == 1.0);
  CHECK(codec.value(3, 31) == 63.0);
  CHECK(codec.value(3, 12) == 25.0);
}

TEST_CASE("bit order: each group's first bit is its least significant", "[reinforce][codec]") {
  const ParameterCodec codec = cairn::phoenix_codec();
  std::vector<std::uint8_t> bits(20, 0);
  bits[0] = 1;   // hsmooth index 1
  bits[9] = 1;   // maxmin index 16
  bits[10] = 1;  // splitmin index 3
  bits[11] = 1;
  bits[19] = 1;  // height index 16
  CHECK(codec.indices(bits) == std::vector<std::size_t>{1, 16, 3, 16});
  CHECK(codec.index(bits, 2) == 3);
  const auto values = codec.decode(bits);
  CHECK(values[0] == 3.0);
  CHECK(values[1] == Approx(std::exp(std::log(100.0) + 0.8) + 0.5).epsilon(1e-14));
  CHECK(values[2] == 15.0);
  CHECK(values[3] == 33.0);
  // Any nonzero byte reads as a 1.
  bits[0] = 7;
  CHECK(codec.index(bits, 0) == 1);
}

TEST_CASE("every index round-trips through its bits", "[reinforce][codec]") {
  const ParameterCodec codec = cairn::phoenix_codec();
  std::vector<std::size_t> indices(4), back(4);
  std::vector<std::uint8_t> bits(20);
  for (std::size_t g = 0; g < 4; ++g) {
    for (std::size_t i = 0; i < 32; ++i) {
      for (std::size_t h = 0; h < 4; ++h) indices[h] = h == g ? i : (7 * i + 3 * h) % 32;
      codec.encode(indices, bits);
      codec.indices(bits, back);
      CHECK(back == indices);
      CHECK(codec.encode(indices) == bits);
    }
  }
  // And every one of the 2^20 patterns round-trips the other way (bits → indices → bits).
  std::size_t mismatches = 0;
  for (std::size_t pattern = 0; pattern < (std::size_t{1} << 20); ++pattern) {
    for (std::size_t b = 0; b < 20; ++b) bits[b] = static_cast<std::uint8_t>((pattern >> b) & 1U);
    codec.indices(bits, back);
    std::vector<std::uint8_t> again(20);
    codec.encode(back, again);
    if (again != bits) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("linear, logarithmic and table rules; unused outputs after the groups", "[reinforce][codec]") {
  const ParameterCodec codec({ParameterGroup::linear("a", 2, -1.0, 0.5), ParameterGroup::logarithmic("b", 1, 0.0, 1.0),
                              ParameterGroup::from_table("c", 2, {10.0, 20.0, 40.0, 80.0})},
                             7);
  CHECK(codec.bit_count() == 5);
  CHECK(codec.output_count() == 7);
  CHECK(codec.groups()[2].rule == CodecRule::table);
  CHECK(codec.value(0, 3) == 0.5);
  CHECK(codec.value(1, 1) == Approx(std::exp(1.0)).epsilon(1e-15));
  CHECK(codec.value(2, 2) == 40.0);
  const std::vector<std::size_t> indices = {2, 1, 3};
  const auto bits = codec.encode(indices);
  CHECK(bits == std::vector<std::uint8_t>{0, 1, 1, 1, 1, 0, 0});
  std::vector<std::uint8_t> noisy = bits;
  noisy[5] = 1, noisy[6] = 1;  // bits after the groups do not matter
  CHECK(codec.indices(noisy) == indices);
  CHECK(codec.decode(noisy) == std::vector<double>{0.0, std::exp(1.0), 80.0});
  // The one-argument constructor reads exactly the groups' bits.
  const ParameterCodec whole({ParameterGroup::linear("choice", 3, 0.0, 1.0)});
  CHECK(whole.output_count() == 3);
  CHECK(whole.decode(std::vector<std::uint8_t>{1, 0, 1}) == std::vector<double>{5.0});
}

TEST_CASE("bad codecs and bad calls are rejected naming the value", "[reinforce][codec]") {
  using cairn::testing::invalid_input_message;
  CHECK(invalid_input_message([] { (void)ParameterCodec({}, 4); }) ==
        "cairn::ParameterCodec: groups: must not be empty");
  CHECK(invalid_input_message([] {
          (void)ParameterCodec({ParameterGroup::linear("a", 2, 0, 1), ParameterGroup::linear("b", 0, 0, 1)}, 4);
        }) == "cairn::ParameterCodec: groups[1].bits = 0: must be in [1, 30]");
  CHECK(invalid_input_message([] { (void)ParameterCodec({ParameterGroup::linear("a", 31, 0, 1)}, 40); }) ==
        "cairn::ParameterCodec: groups[0].bits = 31: must be in [1, 30]");
  CHECK(invalid_input_message([] {
          (void)ParameterCodec({ParameterGroup::linear("a", 5, 0, 1), ParameterGroup::linear("b", 5, 0, 1)}, 8);
        }) == "cairn::ParameterCodec: outputs = 8: the groups need 10 bits, more than the outputs");
  CHECK(invalid_input_message([] { (void)ParameterCodec({ParameterGroup::from_table("t", 2, {})}, 2); }) ==
        "cairn::ParameterCodec: groups[0].table: must not be empty");
  CHECK(invalid_input_message([] {
          (void)ParameterCodec({ParameterGroup::from_table("t", 2, {1, 2, 3})}, 2);
        }) == "cairn::ParameterCodec: groups[0].table.size() = 3: must equal 2^bits = 4");
  CHECK(invalid_input_message([] {
          (void)ParameterCodec({ParameterGroup::from_table("t", 1, {1, std::numeric_limits<double>::infinity()})}, 1);
        }) == "cairn::ParameterCodec: groups[0].table[1] = inf: must be finite");
  CHECK(invalid_input_message([] {
          (void)ParameterCodec({ParameterGroup::linear("a", 1, 0, std::numeric_limits<double>::quiet_NaN())}, 1);
        }) == "cairn::ParameterCodec: groups[0].step = nan: must be finite");

  const ParameterCodec codec = cairn::phoenix_codec();
  CHECK(invalid_input_message([&] { (void)codec.decode(std::vector<std::uint8_t>(19)); }) ==
        "cairn::ParameterCodec::decode: bits.size() = 19: must equal outputs = 20");
  CHECK(invalid_input_message([&] { (void)codec.index(std::vector<std::uint8_t>(20), 4); }) ==
        "cairn::ParameterCodec::index: group = 4: must be < group_count() = 4");
  CHECK(invalid_input_message([&] { (void)codec.value(1, 32); }) ==
        "cairn::ParameterCodec::value: index = 32: must be < 2^bits = 32 of group maxmin");
  CHECK(invalid_input_message([&] {
          (void)codec.encode(std::vector<std::size_t>{0, 0, 40, 0});
        }) == "cairn::ParameterCodec::encode: indices[2] = 40: must be < 2^bits = 32 of group splitmin");
  CHECK(invalid_input_message([&] {
          (void)codec.encode(std::vector<std::size_t>{0, 0, 0});
        }) == "cairn::ParameterCodec::encode: indices.size() = 3: must equal group_count() = 4");
  std::vector<double> values(3);
  CHECK(invalid_input_message([&] { codec.decode(std::vector<std::uint8_t>(20), values); }) ==
        "cairn::ParameterCodec::decode: values.size() = 3: must equal group_count() = 4");
}

TEST_CASE("a Gray-coded group: neighbouring indices one bit apart, every index round-trips", "[reinforce][codec]") {
  ParameterGroup group = ParameterGroup::linear("window", 5, 1.0, 2.0);
  group.code = cairn::IndexCode::gray;
  const ParameterCodec codec({ParameterGroup::linear("first", 2, 0.0, 1.0), group}, 8);
  std::vector<std::uint8_t> previous;
  for (std::size_t i = 0; i < 32; ++i) {
    const auto bits = codec.encode(std::vector<std::size_t>{3, i});
    CHECK(codec.indices(bits) == std::vector<std::size_t>{3, i});
    CHECK(codec.decode(bits)[1] == 1.0 + 2.0 * static_cast<double>(i));
    if (!previous.empty()) {
      int differing = 0;
      for (std::size_t b = 0; b < bits.size(); ++b) differing += bits[b] != previous[b] ? 1 : 0;
      CHECK(differing == 1);
    }
    previous = bits;
  }
  // Index 2 is Gray word 3 = 0b011: the group's first two bits (outputs 2 and 3) set.
  CHECK(codec.encode(std::vector<std::size_t>{0, 2}) == std::vector<std::uint8_t>{0, 0, 1, 1, 0, 0, 0, 0});
  // Every 5-bit word decodes to a distinct index.
  std::vector<int> seen(32, 0);
  for (std::size_t word = 0; word < 32; ++word) {
    std::vector<std::uint8_t> bits(8, 0);
    for (std::size_t b = 0; b < 5; ++b) bits[2 + b] = static_cast<std::uint8_t>((word >> b) & 1U);
    ++seen[codec.index(bits, 1)];
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == 32);
}
