// Saving and loading vocabularies in cairn's binary format: a 64-byte little-endian header (magic "CAIRNVOC",
// version, byte-order mark, sizes, CRC-32), then the parameters, words, altitudes and classes, each section followed
// by its CRC-32 (zlib's). The format is specified byte by byte in docs/vocab.md.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "cairn/core/detail/binary_format.hpp"
#include "cairn/core/error.hpp"
#include "cairn/vocab/vocabulary.hpp"

namespace cairn {

/// The version save_vocabulary writes (and the newest load_vocabulary reads).
inline constexpr std::uint32_t vocabulary_format_version = 1;

/// The scalar type of the words in a file.
enum class VocabularyScalar : std::uint32_t { float32 = 1, float64 = 2 };

/// What a file's header and parameters say (read_vocabulary_info reads nothing else).
struct VocabularyFileInfo {
  std::uint32_t version = 0;
  VocabularyScalar scalar = VocabularyScalar::float32;
  std::size_t words = 0;      ///< W
  std::size_t dimension = 0;  ///< d
  std::size_t class_count = 0;
  std::size_t non_paired_class = SetClasses::no_class;
  AltitudePenalty penalty{};
  VocabularyParameters parameters{};
};

namespace detail {

inline constexpr std::array<char, 8> vocabulary_magic{'C', 'A', 'I', 'R', 'N', 'V', 'O', 'C'};
inline constexpr std::size_t vocabulary_header_bytes = 64;
inline constexpr std::size_t vocabulary_parameter_bytes = 72;
inline constexpr std::uint32_t vocabulary_byte_order_mark = 0x01020304U;
// Sanity bounds checked before anything is read into memory (a header can pass its CRC yet come from a newer writer).
inline constexpr std::uint64_t vocabulary_max_words = std::uint64_t{1} << 32;
inline constexpr std::uint64_t vocabulary_max_dimension = std::uint64_t{1} << 24;
inline constexpr std::uint64_t vocabulary_no_class = std::numeric_limits<std::uint64_t>::max();

class VocabularyWriter {
 public:
  VocabularyWriter(std::ostream& out, std::string_view function) : out_(&out), function_(function) {}

  template <class T>
  void section(const T* data, std::size_t count) {
    binary_format::Crc32 crc;
    std::vector<unsigned char> buffer;
    constexpr std::size_t chunk = (std::size_t{1} << 16) / sizeof(T);
    for (std::size_t first = 0; first < count; first += chunk) {
      const std::size_t n = std::min(chunk, count - first);
      buffer.resize(n * sizeof(T));
      for (std::size_t i = 0; i < n; ++i) binary_format::put_le(buffer.data() + i * sizeof(T), data[first + i]);
      crc.update(buffer.data(), buffer.size());
      write(buffer.data(), buffer.size());
    }
    unsigned char tail[4];
    binary_format::put_le(tail, crc.value());
    write(tail, 4);
  }
  void write(const unsigned char* data, std::size_t size) {
    out_->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!*out_) throw_invalid(function_, "stream", "write failed");
  }

 private:
  std::ostream* out_;
  std::string_view function_;
};

class VocabularyReader {
 public:
  VocabularyReader(std::istream& in, std::string_view function) : in_(&in), function_(function) {}

  void read(unsigned char* out, std::size_t size, std::string_view what) {
    in_->read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(size));
    const auto got = static_cast<std::size_t>(in_->gcount());
    if (got != size) {
      throw_invalid(function_, "stream",
                    "truncated: the " + std::string(what) + " section ends after " + std::to_string(got) + " of " +
                        std::to_string(size) + " bytes (at byte " + std::to_string(offset_ + got) + ")");
    }
    offset_ += size;
  }
  void check_crc(const binary_format::Crc32& crc, std::string_view what) {
    unsigned char tail[4];
    read(tail, 4, what);
    if (binary_format::get_le<std::uint32_t>(tail) != crc.value()) {
      throw_invalid(function_, "stream", "corrupted: the " + std::string(what) + " section fails its CRC-32 check");
    }
  }
  /// count values of T, the destination grown as data arrives (a header that promises more than the stream holds
  /// cannot make it allocate everything first), then the CRC.
  template <class T, class Out>
  void section(std::size_t count, std::string_view what, Out&& store) {
    binary_format::Crc32 crc;
    std::vector<unsigned char> buffer;
    constexpr std::size_t chunk = (std::size_t{1} << 16) / sizeof(T);
    for (std::size_t first = 0; first < count; first += chunk) {
      const std::size_t n = std::min(chunk, count - first);
      buffer.resize(n * sizeof(T));
      read(buffer.data(), buffer.size(), what);
      crc.update(buffer.data(), buffer.size());
      for (std::size_t i = 0; i < n; ++i) store(first + i, binary_format::get_le<T>(buffer.data() + i * sizeof(T)));
    }
    check_crc(crc, what);
  }
  void expect_end() {
    if (in_->peek() != std::char_traits<char>::eof()) {
      throw_invalid(function_, "stream",
                    "corrupted: unexpected bytes after the classes section (at byte " + std::to_string(offset_) + ")");
    }
  }
  [[nodiscard]] std::string_view function() const noexcept { return function_; }

 private:
  std::istream* in_;
  std::string_view function_;
  std::size_t offset_ = 0;
};

template <class T>
constexpr VocabularyScalar vocabulary_scalar() noexcept {
  return std::is_same_v<T, float> ? VocabularyScalar::float32 : VocabularyScalar::float64;
}

inline VocabularyFileInfo read_vocabulary_header(VocabularyReader& reader) {
  namespace bf = binary_format;
  const std::string_view fn = reader.function();
  unsigned char h[vocabulary_header_bytes];
  reader.read(h, vocabulary_header_bytes, "header");
  if (!std::equal(vocabulary_magic.begin(), vocabulary_magic.end(), reinterpret_cast<const char*>(h))) {
    throw_invalid(fn, "stream", "not a cairn vocabulary file (the first 8 bytes are not \"CAIRNVOC\")");
  }
  bf::Crc32 crc;
  crc.update(h, 60);
  if (bf::get_le<std::uint32_t>(h + 60) != crc.value()) {
    throw_invalid(fn, "stream", "corrupted: the header fails its CRC-32 check");
  }
  VocabularyFileInfo info;
  info.version = bf::get_le<std::uint32_t>(h + 8);
  if (info.version == 0 || info.version > vocabulary_format_version) {
    throw_invalid(fn, "file version", info.version,
                  "this build reads vocabulary files up to version " + std::to_string(vocabulary_format_version));
  }
  if (bf::get_le<std::uint32_t>(h + 12) != vocabulary_byte_order_mark) {
    throw_invalid(fn, "stream", "corrupted: bad byte-order mark");
  }
  const auto scalar = bf::get_le<std::uint32_t>(h + 16);
  if (scalar != 1 && scalar != 2) throw_invalid(fn, "file scalar type", scalar, "must be 1 (float32) or 2 (float64)");
  info.scalar = static_cast<VocabularyScalar>(scalar);
  const auto W = bf::get_le<std::uint64_t>(h + 24);
  const auto d = bf::get_le<std::uint64_t>(h + 32);
  const auto classes = bf::get_le<std::uint64_t>(h + 40);
  const auto non_paired = bf::get_le<std::uint64_t>(h + 48);
  if (W == 0 || W > vocabulary_max_words) throw_invalid(fn, "file words", W, "must be in 1 … 2^32");
  if (d == 0 || d > vocabulary_max_dimension) throw_invalid(fn, "file dimension", d, "must be in 1 … 2^24");
  if (classes == 0 || classes > W) {
    throw_invalid(fn, "file class count", classes, "must be in 1 … W = " + std::to_string(W));
  }
  if (non_paired != vocabulary_no_class && non_paired >= classes) {
    throw_invalid(fn, "file non-paired class", non_paired, "must be < the class count " + std::to_string(classes));
  }
  info.words = static_cast<std::size_t>(W);
  info.dimension = static_cast<std::size_t>(d);
  info.class_count = static_cast<std::size_t>(classes);
  info.non_paired_class =
      non_paired == vocabulary_no_class ? SetClasses::no_class : static_cast<std::size_t>(non_paired);

  unsigned char p[vocabulary_parameter_bytes];
  reader.read(p, vocabulary_parameter_bytes, "parameters");
  bf::Crc32 pcrc;
  pcrc.update(p, vocabulary_parameter_bytes);
  reader.check_crc(pcrc, "parameters");
  info.penalty.a = bf::get_le<double>(p + 0);
  info.penalty.b = bf::get_le<double>(p + 8);
  info.penalty.c = bf::get_le<double>(p + 16);
  const auto flag = [&](std::size_t at, unsigned limit, std::string_view what) {
    if (p[at] > limit) throw_invalid(fn, "file " + std::string(what), static_cast<unsigned>(p[at]), "is out of range");
    return static_cast<unsigned>(p[at]);
  };
  info.penalty.enabled = flag(24, 1, "penalty flag") == 1;
  info.parameters.enhanced = flag(25, 1, "enhanced flag") == 1;
  info.parameters.classes.clustering = static_cast<SetClustering>(flag(26, 1, "clustering"));
  info.parameters.classes.linkage = static_cast<Linkage>(flag(27, 3, "linkage"));
  info.parameters.classes.symmetrisation = static_cast<Symmetrisation>(flag(28, 3, "symmetrisation"));
  info.parameters.angle_mean = static_cast<AngleMean>(flag(29, 1, "angle mean"));
  info.parameters.words = static_cast<std::size_t>(bf::get_le<std::uint64_t>(p + 32));
  info.parameters.classes.epsilon = bf::get_le<double>(p + 40);
  info.parameters.classes.min_points = static_cast<std::size_t>(bf::get_le<std::uint64_t>(p + 48));
  info.parameters.classes.threshold = bf::get_le<double>(p + 56);
  info.parameters.seed = bf::get_le<std::uint64_t>(p + 64);
  for (const double v : {info.penalty.a, info.penalty.b, info.penalty.c}) {
    if (!std::isfinite(v)) throw_invalid(fn, "file penalty parameter", v, "must be finite");
  }
  check_penalty(fn, info.penalty);  // what save_vocabulary requires: f >= 0 (else load then save would fail)
  return info;
}

inline void open_vocabulary_for_read(std::ifstream& in, const std::string& path, std::string_view fn) {
  in.open(path, std::ios::binary);
  if (!in) throw_invalid(fn, "path", path, "cannot be opened for reading");
}

}  // namespace detail

/// Writes `vocabulary` to `out` in the format of docs/vocab.md (version vocabulary_format_version). Byte-identical
/// for equal vocabularies on any machine. O(W·d). Throws cairn::invalid_input for an inconsistent vocabulary (sizes
/// that disagree, a class out of range, non-finite words or altitudes) or a failed write.
template <class T>
requires std::is_floating_point_v<T>
void save_vocabulary(std::ostream& out, const Vocabulary<T>& vocabulary) {
  namespace bf = detail::binary_format;
  constexpr std::string_view fn = "cairn::save_vocabulary";
  const std::size_t W = vocabulary.size();
  const std::size_t d = vocabulary.dimension();
  if (W == 0) detail::throw_invalid(fn, "vocabulary", "has no words");
  detail::require_same_size(fn, "vocabulary.words.rows()", static_cast<std::size_t>(vocabulary.words.rows()),
                            "vocabulary.theta", W);
  detail::require_same_size(fn, "vocabulary.word_class", vocabulary.word_class.size(), "vocabulary.theta", W);
  if (d == 0) detail::throw_invalid(fn, "vocabulary.words.cols()", d, "must be at least 1");
  if (vocabulary.class_count == 0 || vocabulary.class_count > W) {
    detail::throw_invalid(fn, "vocabulary.class_count", vocabulary.class_count, "must be in 1 … W");
  }
  if (vocabulary.non_paired_class != SetClasses::no_class && vocabulary.non_paired_class >= vocabulary.class_count) {
    detail::throw_invalid(fn, "vocabulary.non_paired_class", vocabulary.non_paired_class, "must be < class_count");
  }
  for (std::size_t w = 0; w < W; ++w) {
    if (vocabulary.word_class[w] >= vocabulary.class_count) {
      detail::throw_invalid(fn, "vocabulary.word_class[" + std::to_string(w) + "]", vocabulary.word_class[w],
                            "must be < class_count = " + std::to_string(vocabulary.class_count));
    }
  }
  detail::require_all_finite(fn, "vocabulary.theta", vocabulary.theta, W);
  if (!vocabulary.words.allFinite()) detail::throw_invalid(fn, "vocabulary.words", "must be finite");
  detail::check_penalty(fn, vocabulary.penalty);

  unsigned char h[detail::vocabulary_header_bytes] = {};
  std::copy(detail::vocabulary_magic.begin(), detail::vocabulary_magic.end(), reinterpret_cast<char*>(h));
  bf::put_le(h + 8, vocabulary_format_version);
  bf::put_le(h + 12, detail::vocabulary_byte_order_mark);
  bf::put_le(h + 16, static_cast<std::uint32_t>(detail::vocabulary_scalar<T>()));
  bf::put_le(h + 24, static_cast<std::uint64_t>(W));
  bf::put_le(h + 32, static_cast<std::uint64_t>(d));
  bf::put_le(h + 40, static_cast<std::uint64_t>(vocabulary.class_count));
  bf::put_le(h + 48, vocabulary.non_paired_class == SetClasses::no_class
                         ? detail::vocabulary_no_class
                         : static_cast<std::uint64_t>(vocabulary.non_paired_class));
  bf::Crc32 crc;
  crc.update(h, 60);
  bf::put_le(h + 60, crc.value());
  detail::VocabularyWriter writer(out, fn);
  writer.write(h, sizeof h);

  const VocabularyParameters& q = vocabulary.parameters;
  unsigned char p[detail::vocabulary_parameter_bytes] = {};
  bf::put_le(p + 0, vocabulary.penalty.a);
  bf::put_le(p + 8, vocabulary.penalty.b);
  bf::put_le(p + 16, vocabulary.penalty.c);
  p[24] = vocabulary.penalty.enabled ? 1 : 0;
  p[25] = q.enhanced ? 1 : 0;
  p[26] = static_cast<unsigned char>(q.classes.clustering);
  p[27] = static_cast<unsigned char>(q.classes.linkage);
  p[28] = static_cast<unsigned char>(q.classes.symmetrisation);
  p[29] = static_cast<unsigned char>(q.angle_mean);
  bf::put_le(p + 32, static_cast<std::uint64_t>(q.words));
  bf::put_le(p + 40, q.classes.epsilon);
  bf::put_le(p + 48, static_cast<std::uint64_t>(q.classes.min_points));
  bf::put_le(p + 56, q.classes.threshold);
  bf::put_le(p + 64, q.seed);
  bf::Crc32 pcrc;
  pcrc.update(p, sizeof p);
  writer.write(p, sizeof p);
  unsigned char tail[4];
  bf::put_le(tail, pcrc.value());
  writer.write(tail, 4);

  writer.section(vocabulary.words.data(), W * d);  // row-major: word by word
  writer.section(vocabulary.theta.data(), W);
  std::vector<std::uint64_t> classes(vocabulary.word_class.begin(), vocabulary.word_class.end());
  writer.section(classes.data(), W);
}

/// As save_vocabulary(stream, …), to the file `path` (created or truncated). Throws also when the file cannot be
/// opened.
template <class T>
requires std::is_floating_point_v<T>
void save_vocabulary(const std::string& path, const Vocabulary<T>& vocabulary) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) detail::throw_invalid("cairn::save_vocabulary", "path", path, "cannot be opened for writing");
  save_vocabulary(out, vocabulary);
  out.flush();
  if (!out) detail::throw_invalid("cairn::save_vocabulary", "path", path, "write failed");
}

/// The header and parameters of a vocabulary file (to learn its scalar type and sizes before loading). Throws
/// cairn::invalid_input as load_vocabulary for a bad header or parameters section.
inline VocabularyFileInfo read_vocabulary_info(std::istream& in) {
  detail::VocabularyReader reader(in, "cairn::read_vocabulary_info");
  return detail::read_vocabulary_header(reader);
}

inline VocabularyFileInfo read_vocabulary_info(const std::string& path) {
  std::ifstream in;
  detail::open_vocabulary_for_read(in, path, "cairn::read_vocabulary_info");
  return read_vocabulary_info(in);
}

/// Loads a vocabulary saved by save_vocabulary with the same scalar type T. Every section's CRC-32 is checked.
/// O(W·d). Throws cairn::invalid_input, naming what is wrong, for a file that is not a vocabulary, of a newer
/// version, truncated, corrupted (a CRC that fails, a value out of range, bytes after the end), or of the other
/// scalar type.
template <class T = float>
requires std::is_floating_point_v<T> Vocabulary<T> load_vocabulary(std::istream& in) {
  constexpr std::string_view fn = "cairn::load_vocabulary";
  detail::VocabularyReader reader(in, fn);
  const VocabularyFileInfo info = detail::read_vocabulary_header(reader);
  if (info.scalar != detail::vocabulary_scalar<T>()) {
    detail::throw_invalid(
        fn, "file scalar type", info.scalar == VocabularyScalar::float32 ? "float32" : "float64",
        std::is_same_v<T, float> ? "load it with load_vocabulary<double>" : "load it with load_vocabulary<float>");
  }
  Vocabulary<T> v;
  v.penalty = info.penalty;
  v.parameters = info.parameters;
  v.class_count = info.class_count;
  v.non_paired_class = info.non_paired_class;
  const std::size_t W = info.words, d = info.dimension;
  std::vector<T> words;
  reader.section<T>(W * d, "words", [&](std::size_t, T value) { words.push_back(value); });
  reader.section<double>(W, "altitudes", [&](std::size_t, double value) { v.theta.push_back(value); });
  std::vector<std::uint64_t> classes;
  reader.section<std::uint64_t>(W, "classes", [&](std::size_t, std::uint64_t value) { classes.push_back(value); });
  // values checked after their CRC: a flipped bit reads as corruption, a bad value from a writer as itself
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (!std::isfinite(words[i]))
      detail::throw_invalid(fn, "file word " + std::to_string(i / d), words[i], "must be finite");
  }
  for (std::size_t w = 0; w < W; ++w) {
    if (!std::isfinite(v.theta[w]))
      detail::throw_invalid(fn, "file altitude " + std::to_string(w), v.theta[w], "must be finite");
    if (classes[w] >= info.class_count) {
      detail::throw_invalid(fn, "file class of word " + std::to_string(w), classes[w],
                            "must be < the class count " + std::to_string(info.class_count));
    }
    v.word_class.push_back(static_cast<std::size_t>(classes[w]));
  }
  v.words = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      words.data(), static_cast<Eigen::Index>(W), static_cast<Eigen::Index>(d));
  reader.expect_end();
  return v;
}

/// As load_vocabulary(stream), from the file `path`. Throws also when the file cannot be opened.
template <class T = float>
requires std::is_floating_point_v<T> Vocabulary<T> load_vocabulary(const std::string& path) {
  std::ifstream in;
  detail::open_vocabulary_for_read(in, path, "cairn::load_vocabulary");
  return load_vocabulary<T>(in);
}

}  // namespace cairn
