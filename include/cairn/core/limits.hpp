// Memory limits said before they bite: a process-wide limit on the size of any single large buffer cairn allocates
// (the CSV table, the density tree, O(n²) distance matrices, the SDM counters, the ROC bootstrap replicates).
// Work that would exceed it stops with cairn::limit_exceeded naming the size and the limit, never std::bad_alloc.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>

#include "cairn/core/error.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace cairn {

/// Thrown when work would need a buffer larger than the memory limit (see set_memory_limit), or when its size
/// overflows std::size_t. A cairn::invalid_input (bad input: an input too large for this machine or this limit),
/// so code and tools that handle invalid_input handle it too; `bytes()` and `limit()` say how far off it was
/// (`bytes()` is std::numeric_limits<std::size_t>::max() when the size itself overflowed).
class limit_exceeded : public invalid_input {
 public:
  limit_exceeded(std::string function, std::string what, const std::string& message, std::size_t bytes,
                 std::size_t limit)
      : invalid_input(std::move(function), std::move(what), message), bytes_(bytes), limit_(limit) {}
  /// The size the work asked for, in bytes.
  [[nodiscard]] std::size_t bytes() const noexcept { return bytes_; }
  /// The limit in force when it asked, in bytes.
  [[nodiscard]] std::size_t limit() const noexcept { return limit_; }

 private:
  std::size_t bytes_;
  std::size_t limit_;
};

namespace detail {

/// The machine's physical memory in bytes (sysconf(_SC_PHYS_PAGES) × sysconf(_SC_PAGE_SIZE)); the largest
/// std::size_t where that is unknown.
inline std::size_t physical_memory_bytes() noexcept {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page_size > 0) {
    const auto p = static_cast<std::size_t>(pages);
    const auto s = static_cast<std::size_t>(page_size);
    if (p <= std::numeric_limits<std::size_t>::max() / s) return p * s;
  }
#endif
  return std::numeric_limits<std::size_t>::max();
}

/// The limit set by set_memory_limit; 0 means "the machine's physical memory".
inline std::atomic<std::size_t>& memory_limit_setting() noexcept {
  static std::atomic<std::size_t> setting{0};
  return setting;
}

/// A size for a message: "512 bytes", "1.5 kB", "8.0 GB" (decimal units, 1 GB = 10⁹ bytes, one decimal).
inline std::string format_bytes(std::size_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  static constexpr const char* units[] = {"kB", "MB", "GB", "TB", "PB", "EB"};
  double value = static_cast<double>(bytes) / 1000.0;
  std::size_t unit = 0;
  // Round first, so that 999 960 bytes prints "1.0 MB" and not "1000.0 kB".
  while (unit + 1 < std::size(units) && value >= 999.95) {
    value /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

}  // namespace detail

/// Sets the process-wide memory limit: the largest single buffer, in bytes, that cairn's input-sized work may
/// allocate. 0 restores the default, the machine's physical memory. The check is per buffer (each large
/// allocation on its own), not a running total of the process. Thread-safe (an atomic store); work already under
/// way keeps the limit it checked against. O(1).
inline void set_memory_limit(std::size_t bytes) noexcept {
  detail::memory_limit_setting().store(bytes, std::memory_order_relaxed);
}

/// The memory limit in force, in bytes: the value given to set_memory_limit, or, by default (or after
/// set_memory_limit(0)), the machine's physical memory from sysconf (the largest std::size_t where the platform
/// does not say). Thread-safe. O(1).
[[nodiscard]] inline std::size_t memory_limit() noexcept {
  const std::size_t setting = detail::memory_limit_setting().load(std::memory_order_relaxed);
  if (setting != 0) return setting;
  static const std::size_t physical = detail::physical_memory_bytes();
  return physical;
}

namespace detail {

/// Throws limit_exceeded unless a buffer of `bytes` fits the memory limit:
/// "cairn::agglomerative: distance matrix of 8.0 GB exceeds the memory limit of 4.0 GB".
/// `function` is the public entry point ("cairn::agglomerative"), `what` the buffer ("distance matrix").
inline void require_memory(std::string_view function, std::string_view what, std::size_t bytes) {
  const std::size_t limit = memory_limit();
  if (bytes <= limit) return;
  std::string message;
  message.append(function).append(": ").append(what).append(" of ").append(format_bytes(bytes));
  message.append(" exceeds the memory limit of ").append(format_bytes(limit));
  throw limit_exceeded(std::string(function), std::string(what), message, bytes, limit);
}

/// The product of `factors` (counts and, last, the element size in bytes), or limit_exceeded when it overflows
/// std::size_t: "cairn::agglomerative: distance matrix of 5000000000 × 5000000000 × 8 bytes overflows
/// std::size_t". A size that overflows is itself an error, never a wrapped value.
inline std::size_t checked_size(std::string_view function, std::string_view what,
                                std::initializer_list<std::size_t> factors) {
  std::size_t product = 1;
  bool overflow = false;
  for (const std::size_t f : factors) {
    if (f == 0) return 0;
    if (product > std::numeric_limits<std::size_t>::max() / f) overflow = true;
    product *= f;  // wraps once overflow is set; the value is then not used
  }
  if (!overflow) return product;
  std::string message;
  message.append(function).append(": ").append(what).append(" of ");
  bool first = true;
  for (const std::size_t f : factors) {
    if (!first) message.append(" × ");
    message.append(std::to_string(f));
    first = false;
  }
  message.append(" bytes overflows std::size_t");
  throw limit_exceeded(std::string(function), std::string(what), message, std::numeric_limits<std::size_t>::max(),
                       memory_limit());
}

/// checked_size then require_memory: the bytes of a buffer of the given dimensions (counts, then the element size),
/// checked against the limit. Returns the size in bytes.
inline std::size_t require_memory_of(std::string_view function, std::string_view what,
                                     std::initializer_list<std::size_t> factors) {
  const std::size_t bytes = checked_size(function, what, factors);
  require_memory(function, what, bytes);
  return bytes;
}

}  // namespace detail
}  // namespace cairn
