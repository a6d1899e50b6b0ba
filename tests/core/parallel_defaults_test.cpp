// The documented default of the parallel options (core/parallel.hpp): results do not depend on the thread count,
// so only a test of the default itself sees it change.
#include <cairn/core/parallel.hpp>

#include "support/catch.hpp"

TEST_CASE("Threads{} asks for every hardware thread", "[core][parallel]") {
  CHECK(cairn::Threads{}.count == 0);
  CHECK(cairn::resolve_threads(cairn::Threads{}.count) == cairn::hardware_threads());
  CHECK(cairn::resolve_threads(1) == 1);
}
