// Fuzz target: the SDM memory file (cairn/sdm/persistence.hpp): read_sdm_info, load_sdm and load_sequence_sdm for
// the counter type the header names. The first input byte is a mode: bit 0 set rewrites every CRC-32 (header and
// sections, at the places the header implies) so that mutations reach the checks behind the checksums. Property:
// cairn::invalid_input, or a memory that can be read at an address and saves to a file that loads back and
// saves to the same bytes.
#include <cairn/sdm/persistence.hpp>

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"

namespace {

using cairn_fuzz::field64;
using cairn_fuzz::times;

void repair(std::string& file) {
  if (file.size() < 128) return;
  cairn::detail::binary_format::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(file.data()), 120);
  cairn::detail::binary_format::put_le(reinterpret_cast<unsigned char*>(file.data() + 120), crc.value());
  const auto counter = static_cast<std::uint32_t>(field64(file, 16) & 0xffffffffU);
  const auto activation = static_cast<std::uint32_t>(field64(file, 20) & 0xffffffffU);
  const std::uint64_t counter_bytes = counter == 1 ? 1 : counter == 2 ? 2 : 4;
  const std::uint64_t n = field64(file, 24), data_bits = field64(file, 32) == 0 ? n : field64(file, 32);
  const std::uint64_t m = field64(file, 40), selected = field64(file, 64), folds = field64(file, 96);
  const std::uint64_t views = field64(file, 104), words = (n + 63) / 64;
  std::vector<std::uint64_t> lengths{field64(file, 112), times(times(m, words), 8)};
  if (activation == 2) lengths.push_back(times(times(m, selected), 4));
  lengths.push_back(times(times(m, data_bits), counter_bytes));
  if (folds != 0) {
    lengths.push_back(times(times(views, words), 8));
    lengths.push_back(views);
  }
  cairn_fuzz::repair_crcs(file, 128, lengths);
}

template <class Memory>
void exercise(const Memory& memory) {
  const auto& p = memory.parameters();
  if (p.locations * (p.address_bits + p.data_bits) > (std::size_t{1} << 22)) return;  // keep each run fast
  const cairn::BitVector zero(p.address_bits);
  if (!cairn_fuzz::documented([&] { (void)memory.read(zero, cairn::Threads{1}); }))
    cairn_fuzz::fail("a loaded memory cannot be read");
}

std::string saved(const auto& memory, const std::string& metadata) {
  std::ostringstream out;
  if (!cairn_fuzz::documented([&] { cairn::save_sdm(out, memory, metadata); })) {
    cairn_fuzz::fail("a loaded memory cannot be saved");
  }
  return out.str();
}

/// Loads `file` as a plain and as a sequence memory; returns how many of the two loaded.
template <class Counter>
int load_all(const std::string& file) {
  int loaded = 0;
  {
    std::istringstream in(file);
    std::string metadata;
    std::optional<cairn::SparseDistributedMemory<Counter>> memory;
    if (cairn_fuzz::documented([&] { memory.emplace(cairn::load_sdm<Counter>(in, &metadata)); })) {
      ++loaded;
      exercise(*memory);
      const std::string first = saved(*memory, metadata);
      std::istringstream again(first);
      std::string metadata2;
      std::optional<cairn::SparseDistributedMemory<Counter>> reloaded;
      try {
        reloaded.emplace(cairn::load_sdm<Counter>(again, &metadata2));
      } catch (const std::exception& e) {
        cairn_fuzz::fail("a saved memory does not load", e.what());
      }
      cairn_fuzz::check(metadata2 == metadata, "metadata changed in a save and load");
      cairn_fuzz::check(saved(*reloaded, metadata2) == first, "save(load(save(x))) != save(x)");
    }
  }
  {
    std::istringstream in(file);
    std::string metadata;
    std::optional<cairn::SequenceMemory<Counter>> memory;
    if (cairn_fuzz::documented([&] { memory.emplace(cairn::load_sequence_sdm<Counter>(in, &metadata)); })) {
      ++loaded;
      exercise(memory->memory());
      const std::string first = saved(*memory, metadata);
      std::istringstream again(first);
      std::optional<cairn::SequenceMemory<Counter>> reloaded;
      try {
        reloaded.emplace(cairn::load_sequence_sdm<Counter>(again));
      } catch (const std::exception& e) {
        cairn_fuzz::fail("a saved sequence memory does not load", e.what());
      }
      cairn_fuzz::check(saved(*reloaded, metadata) == first, "sequence: save(load(save(x))) != save(x)");
    }
  }
  cairn_fuzz::check(loaded < 2, "one file loaded both as a plain and as a sequence memory");
  return loaded;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > (1u << 16)) return 0;
  const bool fix = (data[0] & 1u) != 0;
  std::string file(reinterpret_cast<const char*>(data + 1), size - 1);
  if (fix) repair(file);
  std::istringstream in(file);
  cairn::SdmFileInfo info;
  if (!cairn_fuzz::documented([&] { info = cairn::read_sdm_info(in); })) {
    // The loaders read the same header: they must refuse the file too.
    cairn_fuzz::check(load_all<std::int8_t>(file) == 0, "read_sdm_info refuses a file load_sdm accepts");
    return 0;
  }
  switch (info.counter_type) {
    case cairn::SdmCounterType::int8:
      load_all<std::int8_t>(file);
      break;
    case cairn::SdmCounterType::int16:
      load_all<std::int16_t>(file);
      break;
    case cairn::SdmCounterType::int32:
      load_all<std::int32_t>(file);
      break;
    case cairn::SdmCounterType::float32:
      load_all<float>(file);
      break;
  }
  return 0;
}
