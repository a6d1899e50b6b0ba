// The memory-limit facility (cairn/core/limits.hpp): the limit, its default, the message, the overflow check.
#include <cairn/core/limits.hpp>

#include <limits>
#include <string>

#include "support/catch.hpp"

namespace {

// Restores the default limit when a test ends, so tests do not leak a limit into each other.
struct LimitGuard {
  explicit LimitGuard(std::size_t bytes) { cairn::set_memory_limit(bytes); }
  ~LimitGuard() { cairn::set_memory_limit(0); }
  LimitGuard(const LimitGuard&) = delete;
  LimitGuard& operator=(const LimitGuard&) = delete;
};

std::string limit_message(std::size_t bytes) {
  try {
    cairn::detail::require_memory("cairn::agglomerative", "distance matrix", bytes);
  } catch (const cairn::limit_exceeded& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace

TEST_CASE("memory_limit defaults to the physical memory and set_memory_limit(0) restores it", "[limits]") {
  const std::size_t physical = cairn::detail::physical_memory_bytes();
  CHECK(physical > (std::size_t{1} << 24));  // any machine that runs the tests has more than 16 MiB
  CHECK(cairn::memory_limit() == physical);
  {
    LimitGuard guard(12345);
    CHECK(cairn::memory_limit() == 12345);
  }
  CHECK(cairn::memory_limit() == physical);
}

TEST_CASE("require_memory names the size and the limit", "[limits]") {
  LimitGuard guard(4'000'000'000);
  CHECK_NOTHROW(cairn::detail::require_memory("f", "buffer", 4'000'000'000));
  CHECK(limit_message(8'000'000'000) ==
        "cairn::agglomerative: distance matrix of 8.0 GB exceeds the memory limit of 4.0 GB");
  try {
    cairn::detail::require_memory("cairn::f", "table", 4'000'000'001);
    FAIL("no exception");
  } catch (const cairn::invalid_input& e) {  // a limit_exceeded is an invalid_input (the tool's exit 2)
    const auto* limit = dynamic_cast<const cairn::limit_exceeded*>(&e);
    REQUIRE(limit != nullptr);
    CHECK(limit->bytes() == 4'000'000'001);
    CHECK(limit->limit() == 4'000'000'000);
    CHECK(e.function() == "cairn::f");
    CHECK(e.argument() == "table");
    CHECK(std::string(e.what()) == "cairn::f: table of 4.0 GB exceeds the memory limit of 4.0 GB");
  }
}

TEST_CASE("format_bytes uses decimal units with one decimal", "[limits]") {
  using cairn::detail::format_bytes;
  CHECK(format_bytes(0) == "0 bytes");
  CHECK(format_bytes(1) == "1 byte");
  CHECK(format_bytes(999) == "999 bytes");
  CHECK(format_bytes(1000) == "1.0 kB");
  CHECK(format_bytes(1500) == "1.5 kB");
  CHECK(format_bytes(999'960) == "1.0 MB");
  CHECK(format_bytes(2'500'000'000) == "2.5 GB");
  CHECK(format_bytes(std::numeric_limits<std::size_t>::max()) == "18.4 EB");
}

TEST_CASE("checked_size refuses a product that overflows std::size_t", "[limits]") {
  using cairn::detail::checked_size;
  CHECK(checked_size("f", "matrix", {3, 4, 8}) == 96);
  CHECK(checked_size("f", "matrix", {0, std::numeric_limits<std::size_t>::max(), 8}) == 0);
  const std::size_t n = std::size_t{1} << 31;
  CHECK(checked_size("f", "matrix", {n, n, 2}) == (std::size_t{1} << 63));
  try {
    (void)checked_size("cairn::agglomerative", "distance matrix", {5'000'000'000, 5'000'000'000, 8});
    FAIL("no exception");
  } catch (const cairn::limit_exceeded& e) {
    CHECK(std::string(e.what()) ==
          "cairn::agglomerative: distance matrix of 5000000000 × 5000000000 × 8 bytes overflows std::size_t");
    CHECK(e.bytes() == std::numeric_limits<std::size_t>::max());
  }
}

TEST_CASE("require_memory_of checks the size and then the limit", "[limits]") {
  LimitGuard guard(1000);
  CHECK(cairn::detail::require_memory_of("f", "m", {10, 10, 8}) == 800);
  CHECK_THROWS_AS(cairn::detail::require_memory_of("f", "m", {10, 20, 8}), cairn::limit_exceeded);
}
