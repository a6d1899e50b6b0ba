// Internal: reading and writing one number of a CSV field. scan_number accepts what std::from_chars does (plus
// a leading '+') and tells overflow from underflow; fast_decimal is Clinger's exact fast path for short decimals;
// format_number writes the shortest text that reads back bit for bit.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <system_error>

namespace cairn::io::detail {

enum class number_status { ok, not_a_number, overflow };

/// Decimal exponent of the leading non-zero digit of a decimal literal (2 for "123.4", -3 for "0.00123",
/// 398 for "1e398"); only used to tell overflow from underflow when from_chars says out of range.
inline long long leading_exponent(const char* first, const char* last) noexcept {
  const char* p = first;
  if (p != last && (*p == '-' || *p == '+')) ++p;
  long long integer_digits = 0;  // significant digits before the point
  long long leading_zeros = 0;   // zeros after the point before the first non-zero digit (no integer part)
  bool seen_nonzero = false;
  for (; p != last && *p >= '0' && *p <= '9'; ++p) {
    seen_nonzero = seen_nonzero || *p != '0';
    if (seen_nonzero) ++integer_digits;
  }
  if (p != last && *p == '.') {
    for (++p; p != last && *p >= '0' && *p <= '9'; ++p) {
      if (!seen_nonzero && *p == '0') ++leading_zeros;
      seen_nonzero = seen_nonzero || *p != '0';
    }
  }
  long long leading = integer_digits > 0 ? integer_digits - 1 : -leading_zeros - 1;
  if (p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative = false;
    if (p != last && (*p == '-' || *p == '+')) negative = *p++ == '-';
    long long exponent = 0;
    for (; p != last && *p >= '0' && *p <= '9'; ++p) exponent = std::min(exponent * 10 + (*p - '0'), 1LL << 40);
    leading += negative ? -exponent : exponent;
  }
  return leading;
}

/// Parses a number at the start of [first, last): an optional '+' or '-', then what std::from_chars accepts
/// in general format (digits with optional point and exponent, nan, inf, infinity). `stop` is set past it.
/// Underflow gives a signed zero; overflow is reported.
inline number_status scan_number(const char* first, const char* last, double& value, const char*& stop) noexcept {
  const char* start = first;
  if (start != last && *start == '+' && start + 1 != last && start[1] != '-' && start[1] != '+') ++start;
  const auto [ptr, ec] = std::from_chars(start, last, value);
  stop = ptr;
  if (ec == std::errc()) return number_status::ok;
  if (ec == std::errc::result_out_of_range) {
    if (leading_exponent(start, ptr) > 0) return number_status::overflow;
    value = (*start == '-') ? -0.0 : 0.0;
    return number_status::ok;
  }
  return number_status::not_a_number;
}

inline constexpr std::array<double, 23> exact_powers_of_ten{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// Clinger's fast path (Clinger 1990, "How to read floating point numbers accurately"): a plain decimal
/// [sign] digits [. digits] [e [sign] digits] whose integer mantissa m <= 2^53 and decimal exponent |e| <= 22
/// is exactly m * 10^e rounded once, because m and 10^|e| are both exact doubles. That covers most data
/// written with up to 15 significant digits. Returns false for anything else (the caller then uses
/// from_chars, which gives the same value wherever both apply).
inline bool fast_decimal(const char* p, const char* last, double& value, const char*& stop) noexcept {
  const auto digit = [](char ch) { return static_cast<unsigned>(ch - '0') < 10u; };
  bool negative = false;
  if (p != last && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  long digits = 0;
  const char* start = p;
  for (; p != last && digit(*p); ++p) mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  digits = p - start;
  long exponent = 0;
  if (p != last && *p == '.') {
    const char* fraction = ++p;
    for (; p != last && digit(*p); ++p) mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    exponent = -(p - fraction);
    digits += p - fraction;
  }
  if (digits == 0 || digits > 19) return false;  // 19 digits cannot overflow 64 bits
  if (p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative_exponent = false;
    if (p != last && (*p == '-' || *p == '+')) negative_exponent = *p++ == '-';
    if (p == last || !digit(*p)) return false;
    long written = 0;
    for (; p != last && digit(*p); ++p) written = std::min(written * 10 + (*p - '0'), 100000L);
    exponent += negative_exponent ? -written : written;
  }
  if (mantissa > (std::uint64_t{1} << 53) || exponent < -22 || exponent > 22) return false;
  const double m = static_cast<double>(mantissa);
  const double v = exponent < 0 ? m / exact_powers_of_ten[static_cast<std::size_t>(-exponent)]
                                : m * exact_powers_of_ten[static_cast<std::size_t>(exponent)];
  value = negative ? -v : v;
  stop = p;
  return true;
}

inline constexpr std::size_t number_buffer_size = 32;

/// Shortest text that reads back as exactly `value`: integers (|v| < 2^53) without a decimal point or
/// exponent, other values in the shortest round-trip form of std::to_chars, "nan", "inf", "-inf", "-0".
inline char* format_number(char* out, double value) noexcept {
  if (std::isnan(value)) return std::copy_n("nan", 3, out);
  if (std::isinf(value)) return value > 0 ? std::copy_n("inf", 3, out) : std::copy_n("-inf", 4, out);
  constexpr double exact_integer_limit = 9007199254740992.0;  // 2^53
  if (value == std::trunc(value) && std::fabs(value) < exact_integer_limit) {
    if (value == 0 && std::signbit(value)) return std::copy_n("-0", 2, out);
    return std::to_chars(out, out + number_buffer_size, static_cast<std::int64_t>(value)).ptr;
  }
  return std::to_chars(out, out + number_buffer_size, value).ptr;
}

}  // namespace cairn::io::detail
