// Saving and loading sparse distributed memories (and sequence memories) in cairn's binary format: a fixed
// 128-byte little-endian header with magic, version, byte-order mark and CRC-32, then sections each followed by
// its CRC-32 (ISO-HDLC polynomial, as zlib). The format is specified byte by byte in docs/sdm.md.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/core/limits.hpp"
#include "cairn/core/detail/binary_format.hpp"
#include "cairn/core/error.hpp"
#include "cairn/sdm/bits.hpp"
#include "cairn/sdm/memory.hpp"
#include "cairn/sdm/sequence.hpp"

namespace cairn {

/// The counter type recorded in a file.
enum class SdmCounterType : std::uint32_t { int8 = 1, int16 = 2, int32 = 3, float32 = 4 };

template <SdmCounter Counter>
constexpr SdmCounterType sdm_counter_type() noexcept {
  if constexpr (std::is_same_v<Counter, std::int8_t>) return SdmCounterType::int8;
  if constexpr (std::is_same_v<Counter, std::int16_t>) return SdmCounterType::int16;
  if constexpr (std::is_same_v<Counter, std::int32_t>) return SdmCounterType::int32;
  if constexpr (std::is_same_v<Counter, float>) return SdmCounterType::float32;
}

constexpr std::string_view sdm_counter_type_name(SdmCounterType t) noexcept {
  switch (t) {
    case SdmCounterType::int8:
      return "int8";
    case SdmCounterType::int16:
      return "int16";
    case SdmCounterType::int32:
      return "int32";
    case SdmCounterType::float32:
      return "float";
  }
  return "unknown";
}

/// What a file's header says (read_sdm_info reads only the header and the metadata).
struct SdmFileInfo {
  std::uint32_t version = 0;
  SdmCounterType counter_type = SdmCounterType::int8;
  SdmParameters parameters;
  std::uint64_t writes = 0;
  std::uint64_t folds = 0;  ///< 0: a plain memory; k ≥ 1: a k-fold sequence memory
  std::uint64_t views = 0;  ///< stored views of a sequence memory
  std::string metadata;     ///< free text saved with the memory (the cairn tool records its encoding there)
};

inline constexpr std::uint32_t sdm_format_version = 1;

namespace detail {

inline constexpr std::array<char, 8> sdm_magic{'C', 'A', 'I', 'R', 'N', 'S', 'D', 'M'};
inline constexpr std::array<char, 8> arithmetic_sdm_magic{'C', 'A', 'I', 'R', 'N', 'A', 'S', 'D'};  // (its own header)
inline constexpr std::array<char, 8> arithmetic_sequence_sdm_magic{'C', 'A', 'I', 'R', 'N', 'A', 'S', 'Q'};
inline constexpr std::size_t sdm_header_bytes = 128;
inline constexpr std::uint32_t sdm_byte_order_mark = 0x01020304U;
// Sanity bounds checked before anything is allocated (a header passes its CRC, but may come from a newer writer).
inline constexpr std::uint64_t sdm_max_bits = std::uint64_t{1} << 32;
inline constexpr std::uint64_t sdm_max_metadata = std::uint64_t{1} << 24;

// CRC-32 and little-endian integers/floats: shared with the other binary formats (core/detail/binary_format.hpp).
using binary_format::Crc32;
using binary_format::get_le;
using binary_format::put_le;

/// Writes arrays of T little-endian in chunks, with the section's CRC after them.
class SdmWriter {
 public:
  explicit SdmWriter(std::ostream& out) : out_(&out) {}
  template <class T>
  void section(const T* data, std::size_t count) {
    Crc32 crc;
    std::vector<unsigned char> buffer;
    constexpr std::size_t chunk = (std::size_t{1} << 20) / sizeof(T);
    for (std::size_t first = 0; first < count; first += chunk) {
      const std::size_t n = std::min(chunk, count - first);
      buffer.resize(n * sizeof(T));
      for (std::size_t i = 0; i < n; ++i) put_le(buffer.data() + i * sizeof(T), data[first + i]);
      crc.update(buffer.data(), buffer.size());
      write(buffer.data(), buffer.size());
    }
    unsigned char tail[4];
    put_le(tail, crc.value());
    write(tail, 4);
  }
  void write(const unsigned char* data, std::size_t size) {
    out_->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!*out_) throw_invalid("cairn::save_sdm", "stream", "write failed");
  }

 private:
  std::ostream* out_;
};

/// Reads arrays of T (little-endian) in chunks, growing the destination as data arrives (so a header that
/// promises more than the stream holds cannot allocate it all first), then checks the section's CRC.
class SdmReader {
 public:
  SdmReader(std::istream& in, std::string_view function) : in_(&in), function_(function) {}

  void read(unsigned char* out, std::size_t size, std::string_view what) {
    in_->read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(size));
    if (static_cast<std::size_t>(in_->gcount()) != size) {
      throw_invalid(function_, "stream",
                    "truncated: the " + std::string(what) + " section ends after " + std::to_string(in_->gcount()) +
                        " of " + std::to_string(size) + " bytes (at byte " +
                        std::to_string(offset_ + static_cast<std::size_t>(in_->gcount())) + ")");
    }
    offset_ += size;
  }

  template <class T, class Vector = std::vector<T>>
  Vector section(std::size_t count, std::string_view what) {
    Vector out;
    Crc32 crc;
    std::vector<unsigned char> buffer;
    constexpr std::size_t chunk = (std::size_t{1} << 20) / sizeof(T);
    for (std::size_t first = 0; first < count; first += chunk) {
      const std::size_t n = std::min(chunk, count - first);
      buffer.resize(n * sizeof(T));
      read(buffer.data(), buffer.size(), what);
      crc.update(buffer.data(), buffer.size());
      out.resize(first + n);
      for (std::size_t i = 0; i < n; ++i) out[first + i] = get_le<T>(buffer.data() + i * sizeof(T));
    }
    unsigned char tail[4];
    read(tail, 4, what);
    if (get_le<std::uint32_t>(tail) != crc.value()) {
      throw_invalid(function_, "stream", "corrupted: the " + std::string(what) + " section fails its CRC-32 check");
    }
    return out;
  }

  [[nodiscard]] std::string_view function() const noexcept { return function_; }

 private:
  std::istream* in_;
  std::string_view function_;
  std::size_t offset_ = 0;
};

/// The start of a header every cairn SDM file shares: the 8-byte magic, the format version at byte 8 and the
/// byte-order mark at byte 12 (the caller fills bytes 16-119).
inline void begin_sdm_header(unsigned char* h, const std::array<char, 8>& magic, std::uint32_t version) noexcept {
  std::copy(magic.begin(), magic.end(), reinterpret_cast<char*>(h));
  put_le(h + 8, version);
  put_le(h + 12, sdm_byte_order_mark);
}

/// The end of the header: the CRC-32 of bytes 0-119 at byte 120 (bytes 124-127 stay 0).
inline void seal_sdm_header(unsigned char* h) noexcept {
  Crc32 crc;
  crc.update(h, 120);
  put_le(h + 120, crc.value());
}

/// Checks, in a header read into h, what begin/seal_sdm_header wrote besides the magic (which the caller checks
/// first, to name a foreign file): the CRC-32, zero bytes 124-127, `version` and the byte-order mark. Throws
/// cairn::invalid_input naming `fn`.
inline void check_sdm_header(std::string_view fn, const unsigned char* h, std::uint32_t version) {
  Crc32 crc;
  crc.update(h, 120);
  if (get_le<std::uint32_t>(h + 120) != crc.value()) {
    throw_invalid(fn, "stream", "corrupted: the header fails its CRC-32 check");
  }
  if (get_le<std::uint32_t>(h + 124) != 0) throw_invalid(fn, "stream", "corrupted: header bytes 124-127 are not 0");
  const auto found = get_le<std::uint32_t>(h + 8);
  if (found != version) {
    throw_invalid(fn, "format version", found, "this cairn reads version " + std::to_string(version));
  }
  if (get_le<std::uint32_t>(h + 12) != sdm_byte_order_mark) {
    throw_invalid(fn, "stream", "byte-order mark is not 0x01020304 read little-endian (a foreign writer)");
  }
}

inline bool has_sdm_magic(const unsigned char* h, const std::array<char, 8>& magic) noexcept {
  return std::equal(magic.begin(), magic.end(), reinterpret_cast<const char*>(h));
}

/// The 64-bit header field at `offset`; throws cairn::invalid_input (naming `what`) when it exceeds `limit`.
inline std::size_t bounded_sdm_field(std::string_view fn, const unsigned char* h, std::size_t offset, const char* what,
                                     std::uint64_t limit) {
  const auto v = get_le<std::uint64_t>(h + offset);
  if (v > limit) throw_invalid(fn, what, v, "is out of range for this format");
  return static_cast<std::size_t>(v);
}

inline SdmFileInfo read_sdm_header(SdmReader& reader) {
  const std::string_view fn = reader.function();
  unsigned char h[sdm_header_bytes];
  reader.read(h, sdm_header_bytes, "header");
  if (has_sdm_magic(h, arithmetic_sdm_magic)) {
    throw_invalid(fn, "stream", "holds an arithmetic SDM (magic \"CAIRNASD\"): use load_arithmetic_sdm");
  }
  if (has_sdm_magic(h, arithmetic_sequence_sdm_magic)) {
    throw_invalid(fn, "stream",
                  "holds an arithmetic sequence memory (magic \"CAIRNASQ\"): use load_arithmetic_sequence_sdm");
  }
  if (!has_sdm_magic(h, sdm_magic)) {
    throw_invalid(fn, "stream", "not a cairn SDM file (the first 8 bytes are not \"CAIRNSDM\")");
  }
  check_sdm_header(fn, h, sdm_format_version);
  SdmFileInfo info;
  info.version = sdm_format_version;
  const auto counter = get_le<std::uint32_t>(h + 16);
  if (counter < 1 || counter > 4) throw_invalid(fn, "counter type", counter, "must be 1 (int8) … 4 (float)");
  info.counter_type = static_cast<SdmCounterType>(counter);
  const auto activation = get_le<std::uint32_t>(h + 20);
  if (activation > 2) throw_invalid(fn, "activation", activation, "must be 0, 1 or 2");
  info.parameters.activation = static_cast<SdmActivation>(activation);
  auto bounded = [&](std::size_t offset, const char* what, std::uint64_t limit) {
    return bounded_sdm_field(fn, h, offset, what, limit);
  };
  info.parameters.address_bits = bounded(24, "address_bits", sdm_max_bits);
  info.parameters.data_bits = bounded(32, "data_bits", sdm_max_bits);
  info.parameters.locations = bounded(40, "locations", sdm_max_bits);
  info.parameters.radius = bounded(48, "radius", sdm_max_bits);
  info.parameters.nearest = bounded(56, "nearest", sdm_max_bits);
  info.parameters.selected_coordinates = bounded(64, "selected_coordinates", sdm_max_bits);
  info.parameters.averaging_rate = get_le<double>(h + 72);
  info.parameters.seed = get_le<std::uint64_t>(h + 80);
  info.writes = get_le<std::uint64_t>(h + 88);
  info.folds = bounded(96, "folds", sdm_max_bits);
  info.views = bounded(104, "views", sdm_max_bits);
  const std::size_t metadata = bounded(112, "metadata bytes", sdm_max_metadata);
  const auto chars = reader.section<unsigned char>(metadata, "metadata");
  info.metadata.assign(chars.begin(), chars.end());
  return info;
}

struct SdmAccess {
  template <SdmCounter Counter>
  static void save(std::ostream& out, const SparseDistributedMemory<Counter>& m, std::string_view metadata,
                   std::uint64_t folds, std::span<const BitVector> views, std::span<const unsigned char> ends) {
    if (metadata.size() > sdm_max_metadata) {
      throw_invalid("cairn::save_sdm", "metadata.size()", metadata.size(), "must be < 2^24 bytes");
    }
    const SdmParameters& p = m.parameters_;
    unsigned char h[sdm_header_bytes] = {};
    begin_sdm_header(h, sdm_magic, sdm_format_version);
    put_le(h + 16, static_cast<std::uint32_t>(sdm_counter_type<Counter>()));
    put_le(h + 20, static_cast<std::uint32_t>(p.activation));
    put_le(h + 24, static_cast<std::uint64_t>(p.address_bits));
    put_le(h + 32, static_cast<std::uint64_t>(p.data_bits));
    put_le(h + 40, static_cast<std::uint64_t>(p.locations));
    put_le(h + 48, static_cast<std::uint64_t>(p.radius));
    put_le(h + 56, static_cast<std::uint64_t>(p.nearest));
    put_le(h + 64, static_cast<std::uint64_t>(p.selected_coordinates));
    put_le(h + 72, p.averaging_rate);
    put_le(h + 80, p.seed);
    put_le(h + 88, m.writes_);
    put_le(h + 96, folds);
    put_le(h + 104, static_cast<std::uint64_t>(views.size()));
    put_le(h + 112, static_cast<std::uint64_t>(metadata.size()));
    seal_sdm_header(h);
    SdmWriter writer(out);
    writer.write(h, sdm_header_bytes);
    writer.section(reinterpret_cast<const unsigned char*>(metadata.data()), metadata.size());
    writer.section(m.addresses_.data(), m.addresses_.size());
    if (p.activation == SdmActivation::selected_coordinates) {
      writer.section(m.coordinates_.data(), m.coordinates_.size());
    }
    writer.section(m.counters_.data(), m.counters_.size());
    if (folds != 0) {
      std::vector<std::uint64_t> words;
      words.reserve(views.size() * bit_words(p.address_bits));
      for (const auto& v : views) words.insert(words.end(), v.words().begin(), v.words().end());
      writer.section(words.data(), words.size());
      writer.section(ends.data(), ends.size());
    }
  }

  template <SdmCounter Counter>
  static SparseDistributedMemory<Counter> load(SdmReader& reader, const SdmFileInfo& info) {
    const std::string_view fn = reader.function();
    if (info.counter_type != sdm_counter_type<Counter>()) {
      throw_invalid(fn, "counter type", std::string(sdm_counter_type_name(info.counter_type)),
                    "the file's counters are not the requested " +
                        std::string(sdm_counter_type_name(sdm_counter_type<Counter>())));
    }
    SparseDistributedMemory<Counter> m(info.parameters, typename SparseDistributedMemory<Counter>::unallocated_tag{});
    if (m.parameters_.locations * (m.parameters_.address_bits + m.parameters_.data_bits) > (std::uint64_t{1} << 44)) {
      throw_invalid(fn, "stream", "locations × bits is out of range for this format (over 2^44)");
    }
    const std::size_t words = bit_words(m.parameters_.address_bits);
    // The memory the file describes, against the memory limit, before its sections are read.
    require_memory_of(fn, "hard-location addresses", {m.parameters_.locations, words, sizeof(std::uint64_t)});
    require_memory_of(fn, "counters", {m.parameters_.locations, m.parameters_.data_bits, sizeof(Counter)});
    m.addresses_ =
        reader.section<std::uint64_t, sdm_vector<std::uint64_t>>(m.parameters_.locations * words, "addresses");
    const std::size_t rem = m.parameters_.address_bits % 64;
    if (rem != 0) {
      for (std::size_t i = 0; i < m.parameters_.locations; ++i) {
        if ((m.addresses_[i * words + words - 1] >> rem) != 0) {
          throw_invalid(fn, "stream", "corrupted: address " + std::to_string(i) + " has bits beyond address_bits");
        }
      }
    }
    if (m.parameters_.activation == SdmActivation::selected_coordinates) {
      m.coordinates_ =
          reader.section<std::uint32_t>(m.parameters_.locations * m.parameters_.selected_coordinates, "coordinates");
      for (const auto c : m.coordinates_) {
        if (c >= m.parameters_.address_bits) throw_invalid(fn, "stream", "corrupted: a coordinate is >= address_bits");
      }
    }
    m.counters_ =
        reader.section<Counter, sdm_vector<Counter>>(m.parameters_.locations * m.parameters_.data_bits, "counters");
    if constexpr (!std::is_floating_point_v<Counter>) {
      for (const auto c : m.counters_) {
        if (c < -std::numeric_limits<Counter>::max()) {
          throw_invalid(fn, "stream", "corrupted: a counter is below -max");
        }
      }
    }
    m.writes_ = info.writes;
    return m;
  }
};

inline void open_for_read(std::ifstream& in, const std::string& path, std::string_view fn) {
  in.open(path, std::ios::binary);
  if (!in) throw_invalid(fn, "path", path, "cannot be opened for reading");
}
inline void open_for_write(std::ofstream& out, const std::string& path, std::string_view fn) {
  out.open(path, std::ios::binary | std::ios::trunc);
  if (!out) throw_invalid(fn, "path", path, "cannot be opened for writing");
}

}  // namespace detail

/// Writes `memory` (parameters, addresses, Jaeckel's coordinates if any, counters, the number of writes) and
/// free-text `metadata` to `out` in cairn's SDM format (docs/sdm.md). Cost: O(size) time, 1 MiB of buffer.
/// Throws cairn::invalid_input when the stream fails. Thread safety: reads `memory` only.
template <SdmCounter Counter>
void save_sdm(std::ostream& out, const SparseDistributedMemory<Counter>& memory, std::string_view metadata = {}) {
  detail::SdmAccess::save(out, memory, metadata, 0, {}, {});
}

/// As save_sdm(stream, …), to the file `path` (created or truncated).
template <SdmCounter Counter>
void save_sdm(const std::string& path, const SparseDistributedMemory<Counter>& memory, std::string_view metadata = {}) {
  std::ofstream out;
  detail::open_for_write(out, path, "cairn::save_sdm");
  save_sdm(out, memory, metadata);
}

/// Writes a sequence memory: its memory, fold count, stored views and their end marks.
template <SdmCounter Counter>
void save_sdm(std::ostream& out, const SequenceMemory<Counter>& memory, std::string_view metadata = {}) {
  detail::SdmAccess::save(out, memory.memory(), metadata, memory.folds(), memory.views(), memory.ends());
}

template <SdmCounter Counter>
void save_sdm(const std::string& path, const SequenceMemory<Counter>& memory, std::string_view metadata = {}) {
  std::ofstream out;
  detail::open_for_write(out, path, "cairn::save_sdm");
  save_sdm(out, memory, metadata);
}

/// The header and metadata of an SDM file, without the arrays (to learn the counter type before loading).
/// Throws cairn::invalid_input for a foreign, truncated or corrupted header.
inline SdmFileInfo read_sdm_info(std::istream& in) {
  detail::SdmReader reader(in, "cairn::read_sdm_info");
  return detail::read_sdm_header(reader);
}

inline SdmFileInfo read_sdm_info(const std::string& path) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::read_sdm_info");
  return read_sdm_info(in);
}

/// Loads a memory saved by save_sdm (a plain memory; a sequence memory's file is rejected). Every section's
/// CRC-32 is checked; `metadata`, when given, receives the saved text. Throws cairn::invalid_input for a file
/// that is foreign, truncated, corrupted, of another format version, or whose counters are not `Counter`.
template <SdmCounter Counter = std::int8_t>
SparseDistributedMemory<Counter> load_sdm(std::istream& in, std::string* metadata = nullptr) {
  detail::SdmReader reader(in, "cairn::load_sdm");
  const SdmFileInfo info = detail::read_sdm_header(reader);
  if (info.folds != 0) {
    detail::throw_invalid("cairn::load_sdm", "stream", "holds a sequence memory: use load_sequence_sdm");
  }
  auto memory = detail::SdmAccess::load<Counter>(reader, info);
  if (metadata != nullptr) *metadata = info.metadata;
  return memory;
}

template <SdmCounter Counter = std::int8_t>
SparseDistributedMemory<Counter> load_sdm(const std::string& path, std::string* metadata = nullptr) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::load_sdm");
  return load_sdm<Counter>(in, metadata);
}

/// Loads a sequence memory saved by save_sdm. Throws as load_sdm, and for a file of a plain memory.
template <SdmCounter Counter = std::int8_t>
SequenceMemory<Counter> load_sequence_sdm(std::istream& in, std::string* metadata = nullptr) {
  constexpr const char* fn = "cairn::load_sequence_sdm";
  detail::SdmReader reader(in, fn);
  const SdmFileInfo info = detail::read_sdm_header(reader);
  if (info.folds == 0) detail::throw_invalid(fn, "stream", "holds a plain memory: use load_sdm");
  auto memory = detail::SdmAccess::load<Counter>(reader, info);
  const std::size_t n = info.parameters.address_bits;
  const std::size_t words = bit_words(n);
  const auto view_words = reader.section<std::uint64_t>(static_cast<std::size_t>(info.views) * words, "views");
  auto ends = reader.section<unsigned char>(static_cast<std::size_t>(info.views), "ends");
  std::vector<BitVector> views;
  views.reserve(static_cast<std::size_t>(info.views));
  for (std::size_t i = 0; i < info.views; ++i) {
    views.push_back(BitVector::from_words(n, std::span<const std::uint64_t>(view_words.data() + i * words, words)));
    if (views.back().words()[words - 1] != view_words[i * words + words - 1]) {
      detail::throw_invalid(fn, "stream", "corrupted: view " + std::to_string(i) + " has bits beyond address_bits");
    }
  }
  if (metadata != nullptr) *metadata = info.metadata;
  return SequenceMemory<Counter>(std::move(memory), static_cast<std::size_t>(info.folds), std::move(views),
                                 std::move(ends));
}

template <SdmCounter Counter = std::int8_t>
SequenceMemory<Counter> load_sequence_sdm(const std::string& path, std::string* metadata = nullptr) {
  std::ifstream in;
  detail::open_for_read(in, path, "cairn::load_sequence_sdm");
  return load_sequence_sdm<Counter>(in, metadata);
}

}  // namespace cairn
