#include <cairn/core.hpp>
#include "support/catch.hpp"
TEST_CASE("placeholder core") { REQUIRE(cairn::Euclidean{}(std::array<double,2>{0,0}, std::array<double,2>{3,4}) == 5.0); }
