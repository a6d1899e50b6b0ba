// Saving and loading the arithmetic SDM (Mendes, Crisóstomo & Coimbra 2008) and its route memory in the conventions of
// cairn's SDM format (docs/sdm.md): a 128-byte little-endian header with its own magic ("CAIRNASD", or "CAIRNASQ" for
// an ArithmeticSequenceMemory), version, byte-order mark and CRC-32, then the metadata, addresses, write counts and
// stored values (and a route's stored views and their end marks), each section followed by its CRC-32.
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
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/sdm/arithmetic_memory.hpp"
#include "cairn/sdm/arithmetic_sequence.hpp"
#include "cairn/sdm/persistence.hpp"

namespace cairn {

/// The arithmetic SDM file format version this cairn writes and reads (plain memories and route memories alike).
inline constexpr std::uint32_t arithmetic_sdm_format_version = 1;

namespace detail {

/// What a route memory's file adds to the memory: the stored views and their end marks.
struct ArithmeticRouteSections {
  std::vector<std::vector<int>> views;
  std::vector<unsigned char> ends;
};

struct ArithmeticSdmAccess {
  /// Writes the memory; with `route`, as a route memory (magic CAIRNASQ, the views count at byte 80, then the
  /// views and end marks after the stored values).
  static void save(std::ostream& out, const ArithmeticSparseDistributedMemory& m, std::string_view metadata,
                   std::string_view fn, const ArithmeticSequenceMemory* route = nullptr) {
    const ArithmeticSdmParameters& p = m.parameters_;
    if (metadata.size() > sdm_max_metadata)
      throw_invalid(fn, "metadata.size()", metadata.size(), "must be < 2^24 bytes");
    unsigned char h[sdm_header_bytes] = {};
    begin_sdm_header(h, route != nullptr ? arithmetic_sequence_sdm_magic : arithmetic_sdm_magic,
                     arithmetic_sdm_format_version);
    put_le(h + 16, static_cast<std::uint64_t>(p.address_values));
    put_le(h + 24, static_cast<std::uint64_t>(p.data_values));
    put_le(h + 32, static_cast<std::uint64_t>(p.locations));
    put_le(h + 40, static_cast<std::uint64_t>(p.radius));
    put_le(h + 48, p.learning_rate);
    put_le(h + 56, p.seed);
    put_le(h + 64, m.writes_);
    put_le(h + 72, static_cast<std::uint64_t>(metadata.size()));
    put_le(h + 80, static_cast<std::uint64_t>(route != nullptr ? route->views().size() : 0));
    seal_sdm_header(h);
    SdmWriter writer(out);
    writer.write(h, sdm_header_bytes);
    writer.section(reinterpret_cast<const unsigned char*>(metadata.data()), metadata.size());
    writer.section(m.addresses_.data(), m.addresses_.size());
    writer.section(m.write_counts_.data(), m.write_counts_.size());
    writer.section(m.values_.data(), m.values_.size());
    if (route != nullptr) {
      std::vector<std::uint8_t> bytes;
      bytes.reserve(route->views().size() * p.address_values);
      for (const auto& view : route->views()) {
        for (const int v : view) bytes.push_back(static_cast<std::uint8_t>(v));  // in [0, 255]: checked on entry
      }
      writer.section(bytes.data(), bytes.size());
      writer.section(route->ends().data(), route->ends().size());
    }
    out.flush();
    if (!out) throw_invalid(fn, "stream", "write failed");
  }

  /// Reads a memory; `route` null: a plain memory's file (CAIRNASD), else a route memory's (CAIRNASQ), whose views
  /// and end marks land in *route.
  static ArithmeticSparseDistributedMemory load(std::istream& in, std::string* metadata, std::string_view fn,
                                                ArithmeticRouteSections* route = nullptr) {
    SdmReader reader(in, fn);
    unsigned char h[sdm_header_bytes];
    reader.read(h, sdm_header_bytes, "header");
    if (has_sdm_magic(h, sdm_magic)) {
      throw_invalid(fn, "stream", "holds a binary SDM (magic \"CAIRNSDM\"): use load_sdm");
    }
    if (route == nullptr && has_sdm_magic(h, arithmetic_sequence_sdm_magic)) {
      throw_invalid(fn, "stream",
                    "holds an arithmetic sequence memory (magic \"CAIRNASQ\"): use load_arithmetic_sequence_sdm");
    }
    if (route != nullptr && has_sdm_magic(h, arithmetic_sdm_magic)) {
      throw_invalid(fn, "stream", "holds a plain arithmetic SDM (magic \"CAIRNASD\"): use load_arithmetic_sdm");
    }
    if (route == nullptr && !has_sdm_magic(h, arithmetic_sdm_magic)) {
      throw_invalid(fn, "stream", "not a cairn arithmetic SDM file (the first 8 bytes are not \"CAIRNASD\")");
    }
    if (route != nullptr && !has_sdm_magic(h, arithmetic_sequence_sdm_magic)) {
      throw_invalid(fn, "stream",
                    "not a cairn arithmetic sequence memory file (the first 8 bytes are not \"CAIRNASQ\")");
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
    const std::size_t views = bounded(80, "views", sdm_max_bits);
    if (p.data_values == 0) throw_invalid(fn, "data_values", p.data_values, "must be >= 1 in a file");
    constexpr std::uint64_t max_values = std::uint64_t{1} << 40;
    if (p.address_values != 0 && p.locations > max_values / std::max(p.address_values, p.data_values)) {
      throw_invalid(fn, "locations", p.locations, "times the values per location is out of range for this format");
    }
    if (route == nullptr && views != 0) {
      throw_invalid(fn, "views", views, "must be 0 in a plain memory's file (corrupted header)");
    }
    if (route != nullptr) {
      if (p.data_values != p.address_values) {
        throw_invalid(fn, "data_values", p.data_values,
                      "must equal address_values = " + std::to_string(p.address_values) + " in a sequence memory");
      }
      if (p.address_values != 0 && views > max_values / p.address_values) {
        throw_invalid(fn, "views", views, "times address_values is out of range for this format");
      }
    }
    // The arrays are read in chunks as they arrive, so a header that promises more than the stream holds fails
    // as truncated before it is all allocated; the memory is allocated only after they were read.
    const auto text = reader.section<unsigned char>(metadata_bytes, "metadata");
    auto addresses = reader.section<std::uint8_t>(p.locations * p.address_values, "addresses");
    auto counts = reader.section<std::uint32_t>(p.locations, "write counts");
    auto values = reader.section<float>(p.locations * p.data_values, "stored values");
    if (route != nullptr) {
      const auto bytes = reader.section<std::uint8_t>(views * p.address_values, "views");
      route->ends = reader.section<unsigned char>(views, "ends");
      for (std::size_t i = 0; i < views; ++i) {
        if (route->ends[i] > 1) {
          throw_invalid(fn, "stream", "corrupted: end mark " + std::to_string(i) + " is neither 0 nor 1");
        }
      }
      route->views.assign(views, std::vector<int>(p.address_values));
      for (std::size_t i = 0; i < views; ++i) {
        for (std::size_t j = 0; j < p.address_values; ++j) route->views[i][j] = bytes[i * p.address_values + j];
      }
    }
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
  detail::ArithmeticSdmAccess::save(out, memory, metadata, "cairn::save_arithmetic_sdm");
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
  return detail::ArithmeticSdmAccess::load(in, metadata, "cairn::load_arithmetic_sdm");
}

/// What a cairn SDM file holds, from its first 8 bytes (its magic).
enum class SdmFileKind : int {
  binary = 0,               ///< "CAIRNSDM": a SparseDistributedMemory or SequenceMemory (load_sdm, load_sequence_sdm)
  arithmetic = 1,           ///< "CAIRNASD": an ArithmeticSparseDistributedMemory (load_arithmetic_sdm)
  unknown = 2,              ///< anything else, or shorter than 8 bytes
  arithmetic_sequence = 3,  ///< "CAIRNASQ": an ArithmeticSequenceMemory (load_arithmetic_sequence_sdm)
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
  if (detail::has_sdm_magic(magic, detail::arithmetic_sequence_sdm_magic)) return SdmFileKind::arithmetic_sequence;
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

/// Writes a route memory: its memory as save_arithmetic_sdm does, under the magic "CAIRNASQ" with the number of
/// stored views at header byte 80, then two more sections — the stored views (views × n bytes, in stored order) and
/// their end marks (one byte each, 1 for the last view of a sequence) — each followed by its CRC-32 (byte layout
/// in docs/sdm_encoders.md). Cost: O(size). Throws cairn::invalid_input when the stream fails. Thread safety: reads
/// `route` only.
inline void save_arithmetic_sequence_sdm(std::ostream& out, const ArithmeticSequenceMemory& route,
                                         std::string_view metadata = {}) {
  detail::ArithmeticSdmAccess::save(out, route.memory(), metadata, "cairn::save_arithmetic_sequence_sdm", &route);
}

/// As save_arithmetic_sequence_sdm(stream, …), to the file `path` (created or truncated).
inline void save_arithmetic_sequence_sdm(const std::string& path, const ArithmeticSequenceMemory& route,
                                         std::string_view metadata = {}) {
  std::ofstream out;
  detail::open_for_write(out, path, "cairn::save_arithmetic_sequence_sdm");
  save_arithmetic_sequence_sdm(out, route, metadata);
}

/// Loads a route memory saved by save_arithmetic_sequence_sdm: the same memory, views and end marks, so it follows
/// routes exactly as the saved one. Every section's CRC-32 is checked; `metadata`, when given, receives the saved
/// text. Throws cairn::invalid_input for a file that is foreign (a plain arithmetic SDM's and a binary SDM's
/// included, each named), truncated, corrupted (an end mark other than 0 or 1 included), of another format version,
/// or whose parameters the memory rejects.
inline ArithmeticSequenceMemory load_arithmetic_sequence_sdm(std::istream& in, std::string* metadata = nullptr) {
  detail::ArithmeticRouteSections route;
  ArithmeticSparseDistributedMemory memory =
      detail::ArithmeticSdmAccess::load(in, metadata, "cairn::load_arithmetic_sequence_sdm", &route);
  return ArithmeticSequenceMemory(std::move(memory), std::move(route.views), std::move(route.ends));
}

/// As load_arithmetic_sequence_sdm(stream, …), from the file `path`.
inline ArithmeticSequenceMemory load_arithmetic_sequence_sdm(const std::string& path, std::string* metadata = nullptr) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::load_arithmetic_sequence_sdm");
  return load_arithmetic_sequence_sdm(in, metadata);
}

}  // namespace cairn
