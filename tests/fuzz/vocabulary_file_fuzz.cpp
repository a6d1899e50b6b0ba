// Fuzz target: the vocabulary file (cairn/vocab/persistence.hpp): read_vocabulary_info and load_vocabulary<float>
// and <double>. The first input byte is a mode: bit 0 set rewrites every CRC-32 (header, parameters and sections)
// so that mutations reach the checks behind the checksums. Property: cairn::invalid_input, or a vocabulary that
// saves to a file that loads back and saves to the same bytes.
#include <cairn/vocab/persistence.hpp>

#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"

namespace {

using cairn_fuzz::field64;
using cairn_fuzz::times;

void repair(std::string& file) {
  if (file.size() < 64) return;
  cairn::detail::binary_format::Crc32 crc;
  crc.update(reinterpret_cast<const unsigned char*>(file.data()), 60);
  cairn::detail::binary_format::put_le(reinterpret_cast<unsigned char*>(file.data() + 60), crc.value());
  const std::uint64_t scalar_bytes = (field64(file, 16) & 0xffffffffU) == 2 ? 8 : 4;
  const std::uint64_t W = field64(file, 24), d = field64(file, 32);
  cairn_fuzz::repair_crcs(file, 64, {72, times(times(W, d), scalar_bytes), times(W, 8), times(W, 8)});
}

template <class T>
void load(const std::string& file) {
  std::istringstream in(file);
  cairn::Vocabulary<T> vocabulary;
  if (!cairn_fuzz::documented([&] { vocabulary = cairn::load_vocabulary<T>(in); })) return;
  const auto save = [](const cairn::Vocabulary<T>& v) {
    std::ostringstream out;
    if (!cairn_fuzz::documented([&] { cairn::save_vocabulary(out, v); })) {
      cairn_fuzz::fail("a loaded vocabulary cannot be saved", cairn_fuzz::last_refusal());
    }
    return out.str();
  };
  const std::string first = save(vocabulary);
  // What the loader ignores (reserved bytes) may differ from the input, so the check is save(load(saved)) == saved.
  std::istringstream again(first);
  cairn::Vocabulary<T> reloaded;
  try {
    reloaded = cairn::load_vocabulary<T>(again);
  } catch (const std::exception& e) {
    cairn_fuzz::fail("a saved vocabulary does not load", e.what());
  }
  cairn_fuzz::check(save(reloaded) == first, "save(load(save(x))) != save(x)");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > (1u << 16)) return 0;
  const bool fix = (data[0] & 1u) != 0;
  std::string file(reinterpret_cast<const char*>(data + 1), size - 1);
  if (fix) repair(file);
  {
    std::istringstream in(file);
    (void)cairn_fuzz::documented([&] { (void)cairn::read_vocabulary_info(in); });
  }
  load<float>(file);
  load<double>(file);
  return 0;
}
