// Tests for include/cairn/core/optimize/nelder_mead.hpp: Nelder–Mead with seeded restarts, box clamping, a
// Latin-hypercube design and an evaluation cache. Reference minima are known in closed form: Rosenbrock's
// function has its only minimum at (1, …, 1) with value 0; a quadratic bowl at its centre.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <cairn/core.hpp>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

/// Rosenbrock's function in N dimensions: Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)², minimum 0 at (1, …, 1).
double rosenbrock(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    sum += 100.0 * a * a + b * b;
  }
  return sum;
}

/// A bowl with different curvatures: Σ (i + 1) (x_i − c_i)², c_i = 0.5 i − 2; minimum 0 at c.
double bowl(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - (0.5 * static_cast<double>(i) - 2.0);
    sum += static_cast<double>(i + 1) * d * d;
  }
  return sum;
}

/// Whole steps of the distance from (0.3, …, 0.3): Σ floor(10 |x_i − 0.3|). Flat almost everywhere, 0 exactly
/// on the cube |x_i − 0.3| < 0.1.
double plateaus(std::span<const double> x) {
  double sum = 0.0;
  for (const double v : x) sum += std::floor(10.0 * std::abs(v - 0.3));
  return sum;
}

}  // namespace

TEST_CASE("nelder_mead minimises Rosenbrock's function in 2 and 4 dimensions to 1e-6", "[core][optimize]") {
  cairn::NelderMeadOptions options;
  options.max_evaluations = 20000;
  options.x_tolerance = 1e-11;
  options.target = 1e-20;
  SECTION("2-D from the classic start (-1.2, 1)") {
    const auto r = cairn::nelder_mead(rosenbrock, {-1.2, 1.0}, options);
    REQUIRE(r.point.size() == 2);
    CHECK(std::abs(r.point[0] - 1.0) < 1e-6);
    CHECK(std::abs(r.point[1] - 1.0) < 1e-6);
    CHECK(r.value < 1e-12);
    CHECK(r.value == rosenbrock(r.point));
    CHECK(r.evaluations <= options.max_evaluations);
    CHECK(r.restarts >= 1);
  }
  SECTION("4-D from (-1.2, 1, -1.2, 1)") {
    const auto r = cairn::nelder_mead(rosenbrock, {-1.2, 1.0, -1.2, 1.0}, options);
    REQUIRE(r.point.size() == 4);
    for (const double v : r.point) CHECK(std::abs(v - 1.0) < 1e-6);
    CHECK(r.value < 1e-12);
  }
}

TEST_CASE("nelder_mead finds the centre of a 10-D quadratic bowl", "[core][optimize]") {
  cairn::NelderMeadOptions options;
  options.max_evaluations = 50000;
  options.x_tolerance = 1e-10;
  options.seed = 3;
  const std::vector<double> start(10, 1.0);
  const auto r = cairn::nelder_mead(bowl, start, options);
  REQUIRE(r.point.size() == 10);
  for (std::size_t i = 0; i < 10; ++i) {
    INFO("coordinate " << i);
    CHECK(r.point[i] == Approx(0.5 * static_cast<double>(i) - 2.0).margin(1e-6));
  }
  CHECK(r.value < 1e-10);
}

TEST_CASE("nelder_mead walks across plateaus to the zero plateau and stops at the target", "[core][optimize]") {
  cairn::NelderMeadOptions options;
  options.lower.assign(3, 0.0);
  options.upper.assign(3, 1.0);
  options.max_evaluations = 2000;
  options.target = 0.0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    INFO("seed " << seed);
    options.seed = seed;
    const auto r = cairn::nelder_mead(plateaus, {0.95, 0.9, 0.85}, options);  // starts at value 6 + 5 + 5
    CHECK(r.value == 0.0);
    CHECK(r.stop == cairn::NelderMeadStop::target_reached);
    for (const double v : r.point) CHECK(std::abs(v - 0.3) < 0.1);
    CHECK(r.evaluations < options.max_evaluations);
  }
}

TEST_CASE("nelder_mead clamps every point into the box", "[core][optimize]") {
  // (x − 2)² + (y + 3)² + z²: the unconstrained minimum (2, −3, 0) lies outside [0, 1]³ in x and y, so the box
  // minimum is the corner-face point (1, 0, 0) with value 1 + 9.
  std::vector<std::vector<double>> seen;
  const auto f = [&seen](std::span<const double> x) {
    seen.emplace_back(x.begin(), x.end());
    return (x[0] - 2.0) * (x[0] - 2.0) + (x[1] + 3.0) * (x[1] + 3.0) + x[2] * x[2];
  };
  cairn::NelderMeadOptions options;
  options.lower = {0.0, 0.0, 0.0};
  options.upper = {1.0, 1.0, 1.0};
  options.design_points = 10;
  options.max_evaluations = 3000;
  options.x_tolerance = 1e-12;
  const auto r = cairn::nelder_mead(f, {5.0, -5.0, 0.5}, options);  // the start is outside too
  REQUIRE(!seen.empty());
  CHECK(seen.front() == std::vector<double>{1.0, 0.0, 0.5});  // the start, clamped
  for (const auto& x : seen) {
    for (std::size_t k = 0; k < 3; ++k) CHECK((x[k] >= 0.0 && x[k] <= 1.0));
  }
  CHECK(r.point[0] == 1.0);  // exactly on the bounds: clamping, not approach
  CHECK(r.point[1] == 0.0);
  CHECK(std::abs(r.point[2]) < 1e-6);
  CHECK(r.value == Approx(10.0).margin(1e-12));
  CHECK(seen.size() == r.evaluations);  // the cache answered every repeat without calling f

  SECTION("a box with one side open: only the closed side clamps") {
    options.lower = {0.0, -std::numeric_limits<double>::infinity(), 0.0};
    options.upper = {1.0, 1.0, std::numeric_limits<double>::infinity()};
    options.design_points = 0;
    const auto open = cairn::nelder_mead(f, {0.5, 0.5, 0.5}, options);
    CHECK(open.point[0] == 1.0);
    CHECK(open.point[1] == Approx(-3.0).margin(1e-6));
    CHECK(open.point[2] == Approx(0.0).margin(1e-6));
  }
}

TEST_CASE("nelder_mead is deterministic for a seed; the seed changes the points visited", "[core][optimize]") {
  const auto trace_of = [](std::uint64_t seed, std::vector<double>* best) {
    std::vector<std::vector<double>> points;
    const auto f = [&points](std::span<const double> x) {
      points.emplace_back(x.begin(), x.end());
      return rosenbrock(x) + plateaus(x);
    };
    cairn::NelderMeadOptions options;
    options.seed = seed;
    options.lower.assign(4, -2.0);
    options.upper.assign(4, 2.0);
    options.design_points = 16;
    options.max_evaluations = 600;
    options.progress = [best](const cairn::NelderMeadProgress& p) { best->push_back(p.best_value); };
    const auto r = cairn::nelder_mead(f, {0.0, 0.0, 0.0, 0.0}, options);
    CHECK(r.evaluations == points.size());
    CHECK(r.value == rosenbrock(r.point) + plateaus(r.point));
    return points;
  };
  std::vector<double> best_a, best_b, best_c;
  const auto a = trace_of(7, &best_a);
  const auto b = trace_of(7, &best_b);
  const auto c = trace_of(8, &best_c);
  CHECK(a == b);
  CHECK(best_a == best_b);
  CHECK(a != c);
  CHECK(a.front() == c.front());  // the start point comes first whatever the seed
  REQUIRE(!best_a.empty());
  for (std::size_t i = 1; i < best_a.size(); ++i) CHECK(best_a[i] <= best_a[i - 1]);  // the best never worsens
}

TEST_CASE("nelder_mead stops for the reason it gives", "[core][optimize]") {
  cairn::NelderMeadOptions options;
  options.max_evaluations = 57;
  std::size_t calls = 0;
  const auto counted = [&calls](std::span<const double> x) {
    ++calls;
    return rosenbrock(x);
  };
  const auto budget = cairn::nelder_mead(counted, {-1.2, 1.0}, options);
  CHECK(budget.stop == cairn::NelderMeadStop::max_evaluations);
  CHECK(budget.evaluations == 57);
  CHECK(calls == 57);

  options.max_evaluations = 100000;
  options.max_restarts = 0;
  options.x_tolerance = 1e-3;
  const auto one_run = cairn::nelder_mead(rosenbrock, {-1.2, 1.0}, options);
  CHECK(one_run.stop == cairn::NelderMeadStop::max_restarts);
  CHECK(one_run.restarts == 1);

  options = {};
  options.lower = {0.0};
  options.upper = {1.0};
  const auto constant = cairn::nelder_mead([](std::span<const double>) { return 4.0; }, {0.5}, options);
  CHECK(constant.stop == cairn::NelderMeadStop::no_new_points);  // the cache soon knows every point a run tries
  CHECK(constant.value == 4.0);
  CHECK(constant.point == std::vector<double>{0.5});  // ties never replace the first best point

  options.target = 5.0;
  const auto at_start = cairn::nelder_mead([](std::span<const double>) { return 4.0; }, {0.5}, options);
  CHECK(at_start.stop == cairn::NelderMeadStop::target_reached);
  CHECK(at_start.evaluations == 1);
  CHECK(at_start.restarts == 0);
  CHECK(cairn::to_string(cairn::NelderMeadStop::no_new_points) == "no_new_points");
}

TEST_CASE("nelder_mead treats NaN as +inf and never returns it as the best", "[core][optimize]") {
  const auto f = [](std::span<const double> x) {
    return x[0] < 0.0 ? std::numeric_limits<double>::quiet_NaN() : (x[0] - 1.0) * (x[0] - 1.0);
  };
  cairn::NelderMeadOptions options;
  options.max_evaluations = 500;
  options.x_tolerance = 1e-10;
  const auto r = cairn::nelder_mead(f, {0.1}, options);
  CHECK(r.point[0] == Approx(1.0).margin(1e-6));
  CHECK(!std::isnan(r.value));
}

TEST_CASE("nelder_mead rejects bad input", "[core][optimize]") {
  using cairn::testing::invalid_input_message;
  const auto f = [](std::span<const double> x) { return x.empty() ? 0.0 : x[0]; };
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, std::vector<double>{}); }) ==
        "cairn::nelder_mead: start: must not be empty (N = 0: nothing to minimise)");
  CHECK(invalid_input_message([&] {
          cairn::nelder_mead(f, {1.0, std::numeric_limits<double>::quiet_NaN()});
        }) == "cairn::nelder_mead: start[1] = nan: must be finite");
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {std::numeric_limits<double>::infinity()}); }) ==
        "cairn::nelder_mead: start[0] = inf: must be finite");
  cairn::NelderMeadOptions options;
  options.max_evaluations = 0;
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.max_evaluations = 0: must be >= 1");
  options = {};
  options.lower = {0.0};
  CHECK(invalid_input_message([&] {
          cairn::nelder_mead(f, {1.0, 2.0}, options);
        }) == "cairn::nelder_mead: options.lower.size() = 1: must equal start.size() = 2");
  options.lower = {0.0, 3.0};
  options.upper = {1.0, 2.0};
  CHECK(invalid_input_message([&] {
          cairn::nelder_mead(f, {1.0, 2.0}, options);
        }) == "cairn::nelder_mead: options.upper[1] = 2: must be >= options.lower[1] = 3");
  options.lower = {0.0, std::numeric_limits<double>::quiet_NaN()};
  CHECK(invalid_input_message([&] {
          cairn::nelder_mead(f, {1.0, 2.0}, options);
        }) == "cairn::nelder_mead: options.lower[1] = nan: must be a number below +inf");
  options = {};
  options.design_points = 4;
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.design_points = 4: needs finite options.lower and options.upper for every "
        "coordinate (coordinate 0 has none)");
  options = {};
  options.initial_steps = {0.25, -1.0};
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.initial_steps[1] = -1: must be finite and > 0");
  options.initial_steps = {};
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.initial_steps: must not be empty");
  options = {};
  options.x_tolerance = -1.0;
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.x_tolerance = -1: must be finite and >= 0");
  options = {};
  options.target = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { cairn::nelder_mead(f, {1.0}, options); }) ==
        "cairn::nelder_mead: options.target = nan: must not be nan");
  CHECK_THROWS_AS(cairn::nelder_mead(f, std::vector<double>{}), cairn::invalid_input);
}
