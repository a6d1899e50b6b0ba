// Saving and loading the arithmetic SDM: stream and file round trips give an identical memory and identical reads;
// every truncation, every single-bit flip, a binary SDM's file, a foreign file and a newer version are rejected
// with cairn::invalid_input, never a crash.
#include <cairn/sdm/arithmetic_persistence.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using Memory = cairn::ArithmeticSparseDistributedMemory;

Memory small_memory() {
  Memory m({.address_values = 6, .data_values = 3, .locations = 40, .radius = 500, .learning_rate = 0.25, .seed = 4});
  cairn::Rng rng(5);
  for (int k = 0; k < 12; ++k) {
    std::vector<int> a(6), d(3);
    for (auto& x : a) x = static_cast<int>(rng() % 256);
    for (auto& x : d) x = static_cast<int>(rng() % 256);
    m.write(a, d);
  }
  return m;
}

std::string saved(const Memory& m, std::string_view metadata = "route 7") {
  std::ostringstream out(std::ios::binary);
  cairn::save_arithmetic_sdm(out, m, metadata);
  return out.str();
}

Memory loaded(const std::string& bytes, std::string* metadata = nullptr) {
  std::istringstream in(bytes, std::ios::binary);
  return cairn::load_arithmetic_sdm(in, metadata);
}

void check_identical(const Memory& a, const Memory& b) {
  CHECK(a.address_values() == b.address_values());
  CHECK(a.data_values() == b.data_values());
  CHECK(a.locations() == b.locations());
  CHECK(a.parameters().radius == b.parameters().radius);
  CHECK(a.parameters().learning_rate == b.parameters().learning_rate);
  CHECK(a.parameters().seed == b.parameters().seed);
  CHECK(a.writes() == b.writes());
  CHECK(std::equal(a.addresses().begin(), a.addresses().end(), b.addresses().begin(), b.addresses().end()));
  for (std::size_t i = 0; i < a.locations(); ++i) {
    CHECK(a.write_count(i) == b.write_count(i));
    const auto x = a.stored_values(i);
    const auto y = b.stored_values(i);
    CHECK(std::equal(x.begin(), x.end(), y.begin(), y.end()));
  }
}

}  // namespace

TEST_CASE("arithmetic sdm persistence: round trips through a stream and a file", "[sdm][arithmetic][persistence]") {
  const Memory m = small_memory();
  const std::string bytes = saved(m);
  // 128 header + (7 + 4) metadata + (240 + 4) addresses + (160 + 4) counts + (480 + 4) values.
  CHECK(bytes.size() == 128 + 11 + 244 + 164 + 484);
  CHECK(bytes.substr(0, 8) == "CAIRNASD");
  std::string metadata;
  Memory back = loaded(bytes, &metadata);
  CHECK(metadata == "route 7");
  check_identical(m, back);
  const std::vector<int> cue{10, 20, 30, 40, 50, 60};
  CHECK(m.read(cue).means == back.read(cue).means);
  // The loaded memory keeps learning like the original.
  Memory original = small_memory();
  original.write(cue, std::vector<int>{1, 2, 3});
  back.write(cue, std::vector<int>{1, 2, 3});
  check_identical(original, back);

  const auto path = (std::filesystem::temp_directory_path() / "cairn_arithmetic_sdm_test.asd").string();
  cairn::save_arithmetic_sdm(path, m);
  check_identical(m, cairn::load_arithmetic_sdm(path));
  std::filesystem::remove(path);
  CHECK(cairn::testing::invalid_input_message([&] { (void)cairn::load_arithmetic_sdm(path); }) ==
        "cairn::load_arithmetic_sdm: path = " + path + ": cannot be opened for reading");
}

TEST_CASE("arithmetic sdm persistence: every truncation is rejected", "[sdm][arithmetic][persistence]") {
  const std::string bytes = saved(small_memory());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    INFO("length " << length);
    const std::string message = cairn::testing::invalid_input_message([&] { (void)loaded(bytes.substr(0, length)); });
    CHECK(message.find("truncated") != std::string::npos);
  }
  // At the section boundaries the message names the section that is cut.
  CHECK(cairn::testing::invalid_input_message([&] { (void)loaded(bytes.substr(0, 128 + 11)); }) ==
        "cairn::load_arithmetic_sdm: stream: truncated: the addresses section ends after 0 of 240 bytes (at byte 139)");
}

TEST_CASE("arithmetic sdm persistence: every flipped bit is detected", "[sdm][arithmetic][persistence]") {
  const std::string bytes = saved(small_memory());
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

TEST_CASE("arithmetic sdm persistence: foreign files", "[sdm][arithmetic][persistence]") {
  using cairn::testing::invalid_input_message;
  CHECK(invalid_input_message([] { (void)loaded(std::string(200, 'x')); }) ==
        "cairn::load_arithmetic_sdm: stream: not a cairn arithmetic SDM file (the first 8 bytes are not \"CAIRNASD\")");
  cairn::SparseDistributedMemory<> binary({.address_bits = 64, .locations = 10, .radius = 20});
  std::ostringstream out(std::ios::binary);
  cairn::save_sdm(out, binary);
  CHECK(invalid_input_message([&] { (void)loaded(out.str()); }) ==
        "cairn::load_arithmetic_sdm: stream: holds a binary SDM (magic \"CAIRNSDM\"): use load_sdm");
  // A newer version with a valid header CRC.
  std::string bytes = saved(small_memory());
  bytes[8] = 2;
  cairn::detail::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(bytes.data()), 120);
  cairn::detail::put_le(reinterpret_cast<unsigned char*>(bytes.data()) + 120, crc.value());
  CHECK(invalid_input_message([&] { (void)loaded(bytes); }) ==
        "cairn::load_arithmetic_sdm: format version = 2: this cairn reads version 1");
}

TEST_CASE("sdm persistence: the file kind from the magic, and each loader names the other kind",
          "[sdm][arithmetic][persistence]") {
  using cairn::testing::invalid_input_message;
  cairn::SparseDistributedMemory<> binary({.address_bits = 64, .locations = 10, .radius = 20});
  std::ostringstream b(std::ios::binary);
  cairn::save_sdm(b, binary);
  const std::string arithmetic = saved(small_memory());
  std::istringstream bin(b.str(), std::ios::binary);
  CHECK(cairn::sdm_file_kind(bin) == cairn::SdmFileKind::binary);
  CHECK(bin.tellg() == 0);  // left where it was: the loader reads the whole file next
  CHECK(cairn::load_sdm(bin).locations() == 10);
  std::istringstream ari(arithmetic, std::ios::binary);
  CHECK(cairn::sdm_file_kind(ari) == cairn::SdmFileKind::arithmetic);
  CHECK(cairn::load_arithmetic_sdm(ari).locations() == 40);
  std::istringstream shorter("CAIRNAS", std::ios::binary);
  CHECK(cairn::sdm_file_kind(shorter) == cairn::SdmFileKind::unknown);
  std::istringstream other(std::string(64, 'x'), std::ios::binary);
  CHECK(cairn::sdm_file_kind(other) == cairn::SdmFileKind::unknown);
  std::istringstream ari2(arithmetic, std::ios::binary);
  CHECK(invalid_input_message([&] { (void)cairn::load_sdm(ari2); }) ==
        "cairn::load_sdm: stream: holds an arithmetic SDM (magic \"CAIRNASD\"): use load_arithmetic_sdm");
  CHECK(invalid_input_message([] { (void)cairn::sdm_file_kind(std::string("/nonexistent/x.sdm")); }) ==
        "cairn::sdm_file_kind: path = /nonexistent/x.sdm: cannot be opened for reading");
}
