// Fuzz target: the arithmetic SDM file (cairn/sdm/arithmetic_persistence.hpp): sdm_file_kind and
// load_arithmetic_sdm. The first input byte is a mode: bit 0 set rewrites every CRC-32 (header and sections) so
// that mutations reach the checks behind the checksums. Property: cairn::invalid_input, or a memory that can be
// read at an address and saves to a file that loads back and saves to the same bytes.
#include <cairn/sdm/arithmetic_persistence.hpp>

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace {

using cairn_fuzz::field64;
using cairn_fuzz::times;

void repair(std::string& file) {
  if (file.size() < 128) return;
  cairn::detail::binary_format::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(file.data()), 120);
  cairn::detail::binary_format::put_le(reinterpret_cast<unsigned char*>(file.data() + 120), crc.value());
  const std::uint64_t n = field64(file, 16), d = field64(file, 24), m = field64(file, 32);
  cairn_fuzz::repair_crcs(file, 128, {field64(file, 72), times(m, n), times(m, 4), times(times(m, d), 4)});
}

std::string saved(const cairn::ArithmeticSparseDistributedMemory& memory, const std::string& metadata) {
  std::ostringstream out;
  if (!cairn_fuzz::documented([&] { cairn::save_arithmetic_sdm(out, memory, metadata); })) {
    cairn_fuzz::fail("a loaded memory cannot be saved");
  }
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > (1u << 16)) return 0;
  const bool fix = (data[0] & 1u) != 0;
  std::string file(reinterpret_cast<const char*>(data + 1), size - 1);
  if (fix) repair(file);
  {
    std::istringstream in(file);
    (void)cairn_fuzz::documented([&] { (void)cairn::sdm_file_kind(in); });
  }
  std::istringstream in(file);
  std::string metadata;
  std::optional<cairn::ArithmeticSparseDistributedMemory> memory;
  if (!cairn_fuzz::documented([&] { memory.emplace(cairn::load_arithmetic_sdm(in, &metadata)); })) return 0;

  const auto& p = memory->parameters();
  if (p.locations * (p.address_values + p.data_values) <= (std::size_t{1} << 20)) {
    const std::vector<int> address(p.address_values, 128);
    if (!cairn_fuzz::documented([&] { (void)memory->read(address, cairn::Threads{1}); }))
      cairn_fuzz::fail("a loaded memory cannot be read");
  }
  const std::string first = saved(*memory, metadata);
  std::istringstream again(first);
  std::string metadata2;
  std::optional<cairn::ArithmeticSparseDistributedMemory> reloaded;
  try {
    reloaded.emplace(cairn::load_arithmetic_sdm(again, &metadata2));
  } catch (const std::exception& e) {
    cairn_fuzz::fail("a saved memory does not load", e.what());
  }
  cairn_fuzz::check(metadata2 == metadata, "metadata changed in a save and load");
  cairn_fuzz::check(saved(*reloaded, metadata2) == first, "save(load(save(x))) != save(x)");
  return 0;
}
