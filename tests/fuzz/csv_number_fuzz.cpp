// Fuzz target: the CSV reader's number parser (cairn/io/detail/csv_number.hpp). scan_number must read exactly what
// std::from_chars reads (after an optional '+'), and agree with strtod on the same characters; underflow must give
// a zero of the right sign and overflow be reported; Clinger's fast path, where it applies, must give the same
// bits and stop at the same character; format_number must write text that reads back bit for bit.
#include <cairn/io/detail/csv_number.hpp>

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>

#include "fuzz_support.hpp"

namespace {

bool same_bits(double a, double b) {
  return std::isnan(a) ? std::isnan(b) : std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void check_format(double value) {
  using namespace cairn::io::detail;
  char text[number_buffer_size];
  char* stop = format_number(text, value);
  cairn_fuzz::check(stop > text && stop <= text + number_buffer_size, "format_number wrote outside its buffer");
  double back = 0;
  const char* end = nullptr;
  const auto status = scan_number(text, stop, back, end);
  cairn_fuzz::check(status == number_status::ok && end == stop, "format_number wrote text scan_number refuses",
                    std::string(text, stop));
  cairn_fuzz::check(same_bits(back, value), "format_number did not round-trip", std::string(text, stop));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cairn::io::detail;
  if (size > 512) return 0;  // long inputs add nothing the parsers do not already see in short ones
  const char* first = reinterpret_cast<const char*>(data);
  const char* last = first + size;

  double value = 0;
  const char* stop = nullptr;
  const number_status status = scan_number(first, last, value, stop);

  // The reference: from_chars at the same start (scan_number skips one '+' not followed by a sign).
  const char* start = first;
  if (start != last && *start == '+' && start + 1 != last && start[1] != '-' && start[1] != '+') ++start;
  double expected = 0;
  const auto [ptr, ec] = std::from_chars(start, last, expected);
  if (ec == std::errc::invalid_argument) {
    cairn_fuzz::check(status == number_status::not_a_number, "scan_number read what from_chars refuses");
  } else {
    cairn_fuzz::check(status != number_status::not_a_number, "scan_number refused what from_chars reads");
    cairn_fuzz::check(stop == ptr, "scan_number stopped elsewhere than from_chars");
    // strtod on exactly the characters from_chars read (NUL-terminated, "C" locale by default).
    const std::string token(start, ptr);
    errno = 0;
    char* strtod_end = nullptr;
    const double reference = std::strtod(token.c_str(), &strtod_end);
    const bool range_error = errno == ERANGE;
    cairn_fuzz::check(strtod_end == token.c_str() + token.size(), "strtod read fewer characters than from_chars",
                      token);
    if (ec == std::errc()) {
      cairn_fuzz::check(status == number_status::ok && same_bits(value, expected), "scan_number != from_chars", token);
      cairn_fuzz::check(same_bits(value, reference), "from_chars != strtod", token);
    } else if (status == number_status::overflow) {
      cairn_fuzz::check(std::isinf(reference) && range_error, "overflow reported where strtod is finite", token);
    } else {
      cairn_fuzz::check(status == number_status::ok && value == 0.0, "underflow did not give zero", token);
      cairn_fuzz::check(std::signbit(value) == (*start == '-'), "underflow gave a zero of the wrong sign", token);
      cairn_fuzz::check(std::fabs(reference) < std::numeric_limits<double>::min(),
                        "scan_number gave 0 where strtod gives a normal number", token);
    }
    if (status == number_status::ok) check_format(value);
  }

  double fast = 0;
  const char* fast_stop = nullptr;
  if (fast_decimal(first, last, fast, fast_stop)) {
    cairn_fuzz::check(status == number_status::ok, "fast_decimal read a number scan_number refuses");
    cairn_fuzz::check(fast_stop == stop, "fast_decimal stopped elsewhere than scan_number");
    cairn_fuzz::check(same_bits(fast, value), "fast_decimal != from_chars", std::string(first, stop));
  }

  // Any 64-bit pattern formats and reads back.
  if (size >= 8) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, data, 8);
    check_format(std::bit_cast<double>(bits));
  }
  return 0;
}
