// Saving and loading the arithmetic SDM (Mendes, Crisóstomo & Coimbra) in the conventions of cairn's SDM format
// (docs/sdm.md): a 128-byte little-endian header with its own magic "CAIRNASD", version, byte-order mark and
// CRC-32, then the metadata, addresses, write counts and stored values, each section followed by its CRC-32.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/sdm/arithmetic_memory.hpp"
#include "cairn/sdm/persistence.hpp"

namespace cairn {

/// The arithmetic SDM file format version this cairn writes and reads.
inline constexpr std::uint32_t arithmetic_sdm_format_version = 1;

namespace detail {

struct ArithmeticSdmAccess {
  static void save(std::ostream& out, const ArithmeticSparseDistributedMemory& m, std::string_view metadata) {
    const ArithmeticSdmParameters& p = m.parameters_;
    if (metadata.size() > sdm_max_metadata) {
      throw_invalid("cairn::save_arithmetic_sdm", "metadata.size()", metadata.size(), "must be < 2^24 bytes");
    }
    unsigned char h[sdm_header_bytes] = {};
    begin_sdm_header(h, arithmetic_sdm_magic, arithmetic_sdm_format_version);
    put_le(h + 16, static_cast<std::uint64_t>(p.address_values));
    put_le(h + 24, static_cast<std::uint64_t>(p.data_values));
    put_le(h + 32, static_cast<std::uint64_t>(p.locations));
    put_le(h + 40, static_cast<std::uint64_t>(p.radius));
    put_le(h + 48, p.learning_rate);
    put_le(h + 56, p.seed);
    put_le(h + 64, m.writes_);
    put_le(h + 72, static_cast<std::uint64_t>(metadata.size()));
    seal_sdm_header(h);
    SdmWriter writer(out);
    writer.write(h, sdm_header_bytes);
    writer.section(reinterpret_cast<const unsigned char*>(metadata.data()), metadata.size());
    writer.section(m.addresses_.data(), m.addresses_.size());
    writer.section(m.write_counts_.data(), m.write_counts_.size());
    writer.section(m.values_.data(), m.values_.size());
    out.flush();
    if (!out) throw_invalid("cairn::save_arithmetic_sdm", "stream", "write failed");
  }

  static ArithmeticSparseDistributedMemory load(std::istream& in, std::string* metadata) {
    constexpr const char* fn = "cairn::load_arithmetic_sdm";
    SdmReader reader(in, fn);
    unsigned char h[sdm_header_bytes];
    reader.read(h, sdm_header_bytes, "header");
    if (has_sdm_magic(h, sdm_magic)) {
      throw_invalid(fn, "stream", "holds a binary SDM (magic \"CAIRNSDM\"): use load_sdm");
    }
    if (!has_sdm_magic(h, arithmetic_sdm_magic)) {
      throw_invalid(fn, "stream", "not a cairn arithmetic SDM file (the first 8 bytes are not \"CAIRNASD\")");
    }
    check_sdm_header(fn, h, arithmetic_sdm_format_version);
    auto bounded = [&](std::size_t offset, const char* what, std::uint64_t limit) {
      return bounded_sdm_field(fn, h, offset, what, limit);
    };
    ArithmeticSdmParameters p;
    p.address_values = bounded(16, "address_values", sdm_max_bits);
    p.data_values = bounded(24, "data_values", sdm_max_bits);
    p.locations = bounded(32, "locations", sdm_max_bits);
    p.radius = bounded(40, "radius", std::uint64_t{255} * sdm_max_bits);
    p.learning_rate = get_le<double>(h + 48);
    p.seed = get_le<std::uint64_t>(h + 56);
    const auto writes = get_le<std::uint64_t>(h + 64);
    const std::size_t metadata_bytes = bounded(72, "metadata bytes", sdm_max_metadata);
    if (p.data_values == 0) throw_invalid(fn, "data_values", p.data_values, "must be >= 1 in a file");
    constexpr std::uint64_t max_values = std::uint64_t{1} << 40;
    if (p.address_values != 0 && p.locations > max_values / std::max(p.address_values, p.data_values)) {
      throw_invalid(fn, "locations", p.locations, "times the values per location is out of range for this format");
    }
    // The arrays are read in chunks as they arrive, so a header that promises more than the stream holds fails
    // as truncated before it is all allocated; the memory is allocated only after they were read.
    const auto text = reader.section<unsigned char>(metadata_bytes, "metadata");
    auto addresses = reader.section<std::uint8_t>(p.locations * p.address_values, "addresses");
    auto counts = reader.section<std::uint32_t>(p.locations, "write counts");
    auto values = reader.section<float>(p.locations * p.data_values, "stored values");
    ArithmeticSparseDistributedMemory m(p, ArithmeticSparseDistributedMemory::placed_tag{});  // checks p
    m.addresses_ = std::move(addresses);
    m.write_counts_ = std::move(counts);
    m.values_ = std::move(values);
    m.writes_ = writes;
    if (metadata != nullptr) metadata->assign(text.begin(), text.end());
    return m;
  }
};

}  // namespace detail

/// Writes `memory` (parameters, addresses, write counts, stored values, the number of writes) and free-text
/// `metadata` to `out` (format above; byte layout in docs/sdm_encoders.md). Cost: O(size), 1 MiB of buffer.
/// Throws cairn::invalid_input when the stream fails. Thread safety: reads `memory` only.
inline void save_arithmetic_sdm(std::ostream& out, const ArithmeticSparseDistributedMemory& memory,
                                std::string_view metadata = {}) {
  detail::ArithmeticSdmAccess::save(out, memory, metadata);
}

/// As save_arithmetic_sdm(stream, …), to the file `path` (created or truncated).
inline void save_arithmetic_sdm(const std::string& path, const ArithmeticSparseDistributedMemory& memory,
                                std::string_view metadata = {}) {
  std::ofstream out;
  detail::open_for_write(out, path, "cairn::save_arithmetic_sdm");
  save_arithmetic_sdm(out, memory, metadata);
}

/// Loads a memory saved by save_arithmetic_sdm; every section's CRC-32 is checked; `metadata`, when given,
/// receives the saved text. Throws cairn::invalid_input for a file that is foreign (a binary SDM's included),
/// truncated, corrupted, of another format version, or whose parameters the memory rejects.
inline ArithmeticSparseDistributedMemory load_arithmetic_sdm(std::istream& in, std::string* metadata = nullptr) {
  return detail::ArithmeticSdmAccess::load(in, metadata);
}

/// What a cairn SDM file holds, from its first 8 bytes (its magic).
enum class SdmFileKind : int {
  binary = 0,      ///< "CAIRNSDM": a SparseDistributedMemory or SequenceMemory (load_sdm, load_sequence_sdm)
  arithmetic = 1,  ///< "CAIRNASD": an ArithmeticSparseDistributedMemory (load_arithmetic_sdm)
  unknown = 2,     ///< anything else, or shorter than 8 bytes
};

/// The kind of the file `in` holds, read from its first 8 bytes; the stream is left where it was (seekable
/// streams) or 8 bytes on. Nothing is validated beyond the magic: loading checks the rest. Thread safety: uses `in`.
inline SdmFileKind sdm_file_kind(std::istream& in) {
  unsigned char magic[8] = {};
  const auto start = in.tellg();
  in.read(reinterpret_cast<char*>(magic), 8);
  const bool whole = in.gcount() == 8;
  in.clear();
  if (start != std::istream::pos_type(-1)) in.seekg(start);
  if (!whole) return SdmFileKind::unknown;
  if (detail::has_sdm_magic(magic, detail::sdm_magic)) return SdmFileKind::binary;
  if (detail::has_sdm_magic(magic, detail::arithmetic_sdm_magic)) return SdmFileKind::arithmetic;
  return SdmFileKind::unknown;
}

/// As sdm_file_kind(stream), of the file `path`. Throws cairn::invalid_input when it cannot be opened.
inline SdmFileKind sdm_file_kind(const std::string& path) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::sdm_file_kind");
  return sdm_file_kind(in);
}

inline ArithmeticSparseDistributedMemory load_arithmetic_sdm(const std::string& path, std::string* metadata = nullptr) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::load_arithmetic_sdm");
  return load_arithmetic_sdm(in, metadata);
}

}  // namespace cairn
