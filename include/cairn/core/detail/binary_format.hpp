// Pieces of cairn's binary file formats: CRC-32 (ISO-HDLC, zlib's crc32) and little-endian encoding of integers and
// IEEE-754 floats, whatever the machine's byte order. In a namespace of their own (cairn::detail::binary_format).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace cairn::detail::binary_format {

/// CRC-32 (reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF: zlib's crc32), incremental.
class Crc32 {
 public:
  void update(const unsigned char* data, std::size_t size) noexcept {
    static const std::array<std::uint32_t, 256> table = [] {
      std::array<std::uint32_t, 256> t{};
      for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
        t[i] = c;
      }
      return t;
    }();
    std::uint32_t c = state_;
    for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xffU] ^ (c >> 8);
    state_ = c;
  }
  [[nodiscard]] std::uint32_t value() const noexcept { return state_ ^ 0xFFFFFFFFU; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFU;
};

/// The unsigned integer with T's bits (T an integer, float or double).
template <class T>
using bits_t = std::make_unsigned_t<
    std::conditional_t<std::is_floating_point_v<T>, std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>, T>>;

/// Writes value's bytes at out, least significant first.
template <class T>
void put_le(unsigned char* out, T value) noexcept {
  const auto u = std::bit_cast<bits_t<T>>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) out[i] = static_cast<unsigned char>((u >> (8 * i)) & 0xffU);
}

/// Reads a T written by put_le.
template <class T>
T get_le(const unsigned char* in) noexcept {
  bits_t<T> u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    u = static_cast<bits_t<T>>(u | (static_cast<bits_t<T>>(in[i]) << (8 * i)));
  return std::bit_cast<T>(u);
}

}  // namespace cairn::detail::binary_format
