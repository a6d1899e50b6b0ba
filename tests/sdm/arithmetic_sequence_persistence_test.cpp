// Saving and loading the arithmetic SDM's route memory (ArithmeticSequenceMemory): stream and file round trips
// give an identical memory, views and end marks, so routes are followed identically; every truncation, every
// single-bit flip, an end mark other than 0 or 1 (with valid CRCs), plain arithmetic, binary and foreign files and a
// newer version are rejected with cairn::invalid_input, never a crash.
#include <cairn/sdm/arithmetic_persistence.hpp>

#include <cstddef>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>
#include <cairn/sdm/persistence.hpp>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using Route = cairn::ArithmeticSequenceMemory;
using cairn::testing::invalid_input_message;

/// Two routes of 5 and 3 views of 6 byte values in a memory of 60 locations.
Route small_route() {
  Route route({.address_values = 6, .locations = 60, .radius = 400, .learning_rate = 0.5, .seed = 8});
  cairn::Rng rng(9);
  for (const int length : {5, 3}) {
    std::vector<std::vector<int>> sequence;
    for (int t = 0; t < length; ++t) {
      std::vector<int> view(6);
      for (auto& x : view) x = static_cast<int>(rng() % 256);
      sequence.push_back(view);
    }
    route.store(sequence);
  }
  return route;
}

std::string saved(const Route& route, std::string_view metadata = "corridor") {
  std::ostringstream out(std::ios::binary);
  cairn::save_arithmetic_sequence_sdm(out, route, metadata);
  return out.str();
}

Route loaded(const std::string& bytes, std::string* metadata = nullptr) {
  std::istringstream in(bytes, std::ios::binary);
  return cairn::load_arithmetic_sequence_sdm(in, metadata);
}

void check_identical(const Route& a, const Route& b) {
  const auto& x = a.memory();
  const auto& y = b.memory();
  CHECK(x.address_values() == y.address_values());
  CHECK(x.data_values() == y.data_values());
  CHECK(x.locations() == y.locations());
  CHECK(x.parameters().radius == y.parameters().radius);
  CHECK(x.parameters().learning_rate == y.parameters().learning_rate);
  CHECK(x.parameters().seed == y.parameters().seed);
  CHECK(x.writes() == y.writes());
  CHECK(std::equal(x.addresses().begin(), x.addresses().end(), y.addresses().begin(), y.addresses().end()));
  for (std::size_t i = 0; i < x.locations(); ++i) {
    CHECK(x.write_count(i) == y.write_count(i));
    const auto u = x.stored_values(i);
    const auto v = y.stored_values(i);
    CHECK(std::equal(u.begin(), u.end(), v.begin(), v.end()));
  }
  REQUIRE(a.views().size() == b.views().size());
  for (std::size_t i = 0; i < a.views().size(); ++i) CHECK(a.views()[i] == b.views()[i]);
  CHECK(std::equal(a.ends().begin(), a.ends().end(), b.ends().begin(), b.ends().end()));
}

/// Rewrites the CRC-32 of the section [begin, begin + size) stored right after it.
void reseal(std::string& bytes, std::size_t begin, std::size_t size) {
  cairn::detail::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(bytes.data()) + begin, size);
  cairn::detail::put_le(reinterpret_cast<unsigned char*>(bytes.data()) + begin + size, crc.value());
}

}  // namespace

TEST_CASE("arithmetic sequence persistence: round trips through a stream and a file",
          "[sdm][arithmetic][persistence]") {
  const Route route = small_route();
  REQUIRE(route.views().size() == 8);
  const std::string bytes = saved(route);
  // 128 header + (8 + 4) metadata + (360 + 4) addresses + (240 + 4) counts + (1440 + 4) float values
  // + (48 + 4) views + (8 + 4) ends.
  CHECK(bytes.size() == 128 + 12 + 364 + 244 + 1444 + 52 + 12);
  CHECK(bytes.substr(0, 8) == "CAIRNASQ");
  std::string metadata;
  const Route back = loaded(bytes, &metadata);
  CHECK(metadata == "corridor");
  check_identical(route, back);
  // Routes are followed identically from every stored view and from a cue off the route.
  std::vector<std::vector<int>> cues(route.views().begin(), route.views().end());
  cues.push_back({1, 2, 3, 4, 5, 6});
  for (const auto& cue : cues) {
    const auto a = route.follow(cue);
    const auto b = back.follow(cue);
    CHECK(a.views == b.views);
    CHECK(a.matched == b.matched);
    CHECK(a.distance == b.distance);
    CHECK(a.stop == b.stop);
  }
  // The loaded route keeps learning like the original.
  Route original = small_route();
  Route again = loaded(bytes);
  const std::vector<std::vector<int>> more{{9, 9, 9, 9, 9, 9}, {200, 0, 200, 0, 200, 0}};
  original.store(more);
  again.store(more);
  check_identical(original, again);

  const auto path = (std::filesystem::temp_directory_path() / "cairn_arithmetic_sequence_test.asq").string();
  cairn::save_arithmetic_sequence_sdm(path, route);
  check_identical(route, cairn::load_arithmetic_sequence_sdm(path));
  CHECK(cairn::sdm_file_kind(path) == cairn::SdmFileKind::arithmetic_sequence);
  std::filesystem::remove(path);
  CHECK(invalid_input_message([&] { (void)cairn::load_arithmetic_sequence_sdm(path); }) ==
        "cairn::load_arithmetic_sequence_sdm: path = " + path + ": cannot be opened for reading");
  // An empty route (no views) round-trips too.
  const Route empty({.address_values = 4, .locations = 10, .radius = 100});
  const Route empty_back = loaded(saved(empty, ""));
  check_identical(empty, empty_back);
  CHECK(empty_back.views().empty());
}

TEST_CASE("arithmetic sequence persistence: every truncation is rejected", "[sdm][arithmetic][persistence]") {
  const std::string bytes = saved(small_route());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    INFO("length " << length);
    const std::string message = invalid_input_message([&] { (void)loaded(bytes.substr(0, length)); });
    CHECK(message.find("truncated") != std::string::npos);
  }
  // At the boundaries of the route's own sections the message names the section that is cut.
  const std::size_t views_start = 128 + 12 + 364 + 244 + 1444;
  CHECK(invalid_input_message([&] { (void)loaded(bytes.substr(0, views_start)); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: truncated: the views section ends after 0 of 48 bytes (at byte " +
            std::to_string(views_start) + ")");
  CHECK(invalid_input_message([&] { (void)loaded(bytes.substr(0, views_start + 52)); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: truncated: the ends section ends after 0 of 8 bytes (at byte " +
            std::to_string(views_start + 52) + ")");
}

TEST_CASE("arithmetic sequence persistence: every flipped bit is detected", "[sdm][arithmetic][persistence]") {
  const std::string bytes = saved(small_route());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string corrupt = bytes;
      corrupt[i] = static_cast<char>(corrupt[i] ^ (1 << bit));
      INFO("byte " << i << ", bit " << bit);
      bool rejected = false;
      try {
        (void)loaded(corrupt);
      } catch (const cairn::invalid_input&) {
        rejected = true;
      }
      CHECK(rejected);
    }
  }
}

TEST_CASE("arithmetic sequence persistence: corrupted contents behind valid CRCs", "[sdm][arithmetic][persistence]") {
  std::string bytes = saved(small_route());
  const std::size_t ends_start = bytes.size() - 4 - 8;
  bytes[ends_start + 2] = 2;  // an end mark that is neither 0 nor 1
  reseal(bytes, ends_start, 8);
  CHECK(invalid_input_message([&] { (void)loaded(bytes); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: corrupted: end mark 2 is neither 0 nor 1");
  // A header whose data width differs from its address width cannot be a route memory.
  std::string wide = saved(small_route());
  cairn::detail::put_le(reinterpret_cast<unsigned char*>(wide.data()) + 24, std::uint64_t{3});
  reseal(wide, 0, 120);
  CHECK(invalid_input_message([&] { (void)loaded(wide); }) ==
        "cairn::load_arithmetic_sequence_sdm: data_values = 3: must equal address_values = 6 in a sequence memory");
  // A newer version with a valid header CRC.
  std::string newer = saved(small_route());
  newer[8] = 2;
  reseal(newer, 0, 120);
  CHECK(invalid_input_message([&] { (void)loaded(newer); }) ==
        "cairn::load_arithmetic_sequence_sdm: format version = 2: this cairn reads version 1");
}

TEST_CASE("arithmetic sequence persistence: foreign files, and each loader names the other kinds",
          "[sdm][arithmetic][persistence]") {
  CHECK(invalid_input_message([] { (void)loaded(std::string(200, 'x')); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: not a cairn arithmetic sequence memory file (the first 8 bytes "
        "are not \"CAIRNASQ\")");
  // A plain arithmetic memory's file.
  std::ostringstream plain(std::ios::binary);
  cairn::save_arithmetic_sdm(plain, small_route().memory());
  CHECK(invalid_input_message([&] { (void)loaded(plain.str()); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: holds a plain arithmetic SDM (magic \"CAIRNASD\"): use "
        "load_arithmetic_sdm");
  // A binary SDM's file.
  cairn::SparseDistributedMemory<> binary({.address_bits = 64, .locations = 10, .radius = 20});
  std::ostringstream b(std::ios::binary);
  cairn::save_sdm(b, binary);
  CHECK(invalid_input_message([&] { (void)loaded(b.str()); }) ==
        "cairn::load_arithmetic_sequence_sdm: stream: holds a binary SDM (magic \"CAIRNSDM\"): use load_sdm");
  // The route's file given to the other loaders.
  const std::string bytes = saved(small_route());
  std::istringstream a1(bytes, std::ios::binary);
  CHECK(invalid_input_message([&] { (void)cairn::load_arithmetic_sdm(a1); }) ==
        "cairn::load_arithmetic_sdm: stream: holds an arithmetic sequence memory (magic \"CAIRNASQ\"): use "
        "load_arithmetic_sequence_sdm");
  std::istringstream a2(bytes, std::ios::binary);
  CHECK(invalid_input_message([&] { (void)cairn::load_sdm(a2); }) ==
        "cairn::load_sdm: stream: holds an arithmetic sequence memory (magic \"CAIRNASQ\"): use "
        "load_arithmetic_sequence_sdm");
  std::istringstream a3(bytes, std::ios::binary);
  CHECK(cairn::sdm_file_kind(a3) == cairn::SdmFileKind::arithmetic_sequence);
  CHECK(a3.tellg() == 0);
  CHECK(cairn::load_arithmetic_sequence_sdm(a3).views().size() == 8);
}
