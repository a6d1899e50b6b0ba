// Error messages name the function, the argument and the value; validation helpers catch bad input.
#include <cairn/core.hpp>

#include <cmath>
#include <vector>

#include "support/catch.hpp"

TEST_CASE("invalid_input carries function, argument and a readable message", "[core][error]") {
  try {
    cairn::detail::throw_invalid("cairn::auc", "scores[3]", std::nan(""), "must be finite");
    FAIL("no exception");
  } catch (const cairn::invalid_input& e) {
    CHECK(std::string(e.what()) == "cairn::auc: scores[3] = nan: must be finite");
    CHECK(e.function() == "cairn::auc");
    CHECK(e.argument() == "scores[3]");
  }
  CHECK_THROWS_AS(cairn::detail::throw_invalid("f", "x", 1, "bad"), std::invalid_argument);
  CHECK_THROWS_WITH(cairn::detail::throw_invalid("f", "x", 0.1, "bad"), "f: x = 0.10000000000000001: bad");
  CHECK_THROWS_WITH(cairn::detail::throw_invalid("f", "x", std::int8_t{-3}, "bad"), "f: x = -3: bad");
  CHECK_THROWS_WITH(cairn::detail::throw_invalid("f", "x", "is empty"), "f: x: is empty");
}

TEST_CASE("validation helpers", "[core][error]") {
  using namespace cairn::detail;
  CHECK_THROWS_WITH(require_non_empty("f", "scores", 0), "f: scores: must not be empty");
  CHECK_NOTHROW(require_non_empty("f", "scores", 1));
  CHECK_THROWS_WITH(require_same_size("f", "labels", 3, "scores", 4),
                    "f: labels.size() = 3: must equal scores.size() = 4");
  CHECK_NOTHROW(require_same_size("f", "labels", 4, "scores", 4));
  CHECK_THROWS_WITH(require_finite("f", "delta", INFINITY), "f: delta = inf: must be finite");
  const std::vector<float> v{1.f, 2.f, NAN};
  CHECK_THROWS_WITH(require_all_finite("f", "scores", v, v.size()), "f: scores[2] = nan: must be finite");
  const std::vector<int> ints{1, 2, 3};
  CHECK_NOTHROW(require_all_finite("f", "labels", ints, ints.size()));
  CHECK_THROWS_WITH(require(false, "f", "radius", -1, "must be >= 0"), "f: radius = -1: must be >= 0");
}

TEST_CASE("values_view sees contiguous ranges and Eigen vectors without copying", "[core][values]") {
  std::vector<double> v{1, 2, 3};
  const auto view = cairn::values_view(v);
  CHECK(view.span().data() == v.data());
  Eigen::VectorXf e(3);
  e << 4, 5, 6;
  const auto ev = cairn::values_view(e);
  CHECK(ev.span().data() == e.data());
  Eigen::MatrixXd M(2, 3);
  M << 1, 2, 3, 4, 5, 6;
  const auto row = cairn::values_view(M.row(1));  // strided: copied
  REQUIRE(row.size() == 3);
  CHECK(row[2] == 6.0);
  const auto expr = cairn::values_view(e * 2.0f);
  CHECK(expr[0] == 8.0f);
}
