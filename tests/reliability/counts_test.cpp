// Integer counts that must not wrap: the ROC radix sort's 32-bit digit counts, exercised with synthetic counts past
// 2^31 (no huge allocation), and its size check.
#include <cairn/roc.hpp>

#include <cstdint>
#include <limits>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

TEST_CASE("radix sort: digit counts past 2^31 become exact offsets", "[counts]") {
  // Three digits holding 2^31 + 5, 2^31 − 10 and 4 keys (2^32 − 1 in all): the offsets must not wrap.
  std::vector<std::uint32_t> counts{(1u << 31) + 5u, (1u << 31) - 10u, 4u};
  const std::uint32_t total = cairn::detail::counts_to_offsets(counts.data(), counts.size());
  CHECK(total == std::numeric_limits<std::uint32_t>::max());
  CHECK(counts == std::vector<std::uint32_t>{0u, (1u << 31) + 5u, std::numeric_limits<std::uint32_t>::max() - 4u});
}

TEST_CASE("radix sort: 2^32 keys are refused before a count could wrap", "[counts]") {
  CHECK_NOTHROW(cairn::detail::check_radix_count(std::numeric_limits<std::uint32_t>::max()));
  CHECK(cairn::testing::outcome([] { cairn::detail::check_radix_count(std::size_t{1} << 32); }) ==
        "invalid_input: cairn::detail::radix_sort_bits: keys.size() = 4294967296: must be below 2^32 (32-bit digit "
        "counts)");
}
