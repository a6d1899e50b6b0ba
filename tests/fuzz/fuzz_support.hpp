// Shared by the fuzz targets: the property every target checks ("a documented exception or a valid result"), a
// reader that decodes the fuzz input into choices and values, and the CRC-32 repair that lets a mutated binary
// file reach the checks behind its checksums.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <cairn/core/detail/binary_format.hpp>
#include <cairn/core/error.hpp>

namespace cairn_fuzz {

/// Reports a broken property on stderr and aborts (libFuzzer then keeps the input; the replay test fails).
[[noreturn]] inline void fail(std::string_view what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz property violated: %.*s%s%.*s\n", static_cast<int>(what.size()), what.data(),
               detail.empty() ? "" : ": ", static_cast<int>(detail.size()), detail.data());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, std::string_view what, std::string_view detail = {}) {
  if (!ok) fail(what, detail);
}

/// The message of the last documented exception documented() caught (to say why an input was refused).
inline std::string& last_refusal() {
  static std::string message;
  return message;
}

/// Runs f(); returns true when it returned, false when it threw the documented exception type `Documented`
/// (cairn::invalid_input unless told otherwise). Any other exception breaks the property.
template <class Documented = cairn::invalid_input, class F>
bool documented(F&& f) {
  try {
    f();
    return true;
  } catch (const Documented& e) {
    last_refusal() = e.what();
    return false;
  } catch (const std::exception& e) {
    fail(std::string("undocumented exception ") + typeid(e).name(), e.what());
  } catch (...) {
    fail("an exception not derived from std::exception");
  }
}

/// Decodes the fuzz input front to back; past its end every value reads as 0 (so any input is a valid program).
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}

  [[nodiscard]] std::size_t remaining() const noexcept { return static_cast<std::size_t>(end_ - p_); }
  std::uint8_t byte() noexcept { return p_ == end_ ? 0 : *p_++; }
  std::uint64_t bits(int bytes) noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t{byte()} << (8 * i);
    return v;
  }
  /// An integer in [lo, hi] (hi - lo < 2^32).
  std::size_t in_range(std::size_t lo, std::size_t hi) noexcept {
    const std::uint64_t span = hi - lo + 1;
    const int bytes = span <= 0x100 ? 1 : span <= 0x10000 ? 2 : 4;
    return lo + static_cast<std::size_t>(bits(bytes) % span);
  }
  bool flag() noexcept { return (byte() & 1) != 0; }
  /// A double from a menu that favours the edge cases (0, ±1, tiny, huge, NaN, ±Inf, subnormal, small integers)
  /// or, one time in four, any 64-bit pattern.
  double value() noexcept {
    const std::uint8_t kind = byte();
    switch (kind % 16) {
      case 0:
        return 0.0;
      case 1:
        return -0.0;
      case 2:
        return std::numeric_limits<double>::quiet_NaN();
      case 3:
        return std::numeric_limits<double>::infinity();
      case 4:
        return -std::numeric_limits<double>::infinity();
      case 5:
        return std::numeric_limits<double>::max();
      case 6:
        return std::numeric_limits<double>::denorm_min();
      case 7:
        return 1e200 * (kind & 0x80 ? -1 : 1);
      case 8:
        return 1e-200;
      case 9:
      case 10:
      case 11:
        return static_cast<double>(static_cast<std::int8_t>(byte()));
      case 12:
        return static_cast<double>(static_cast<std::int16_t>(bits(2))) / 64.0;
      default: {
        const std::uint64_t b = bits(8);
        double v;
        std::memcpy(&v, &b, sizeof v);
        return v;
      }
    }
  }
  /// A finite, moderate double (small integers or a 16-bit fixed-point value).
  double moderate() noexcept {
    return byte() & 1 ? static_cast<double>(static_cast<std::int8_t>(byte()))
                      : static_cast<double>(static_cast<std::int16_t>(bits(2))) / 256.0;
  }
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_), remaining());
    p_ = end_;
    return s;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

/// Rewrites, in `file`, the CRC-32 after each section: sections start at `offset`, each `length` bytes followed
/// by its 4-byte little-endian CRC. Stops at the first section that runs past the end of the file.
inline void repair_crcs(std::string& file, std::size_t offset, const std::vector<std::uint64_t>& lengths) {
  for (const std::uint64_t length : lengths) {
    if (length > file.size() || offset + length + 4 > file.size()) return;
    cairn::detail::binary_format::Crc32 crc;
    crc.update(reinterpret_cast<const unsigned char*>(file.data() + offset), static_cast<std::size_t>(length));
    cairn::detail::binary_format::put_le(reinterpret_cast<unsigned char*>(file.data() + offset + length), crc.value());
    offset += static_cast<std::size_t>(length) + 4;
  }
}

/// The little-endian 64-bit field at `offset` of `file` (0 past its end).
inline std::uint64_t field64(const std::string& file, std::size_t offset) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8 && offset + i < file.size(); ++i) {
    v |= std::uint64_t{static_cast<unsigned char>(file[offset + i])} << (8 * i);
  }
  return v;
}

/// Saturating a · b (a length computed from a mutated header must not wrap around).
inline std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

}  // namespace cairn_fuzz
