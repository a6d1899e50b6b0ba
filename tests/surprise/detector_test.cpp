// The landmark detector: a hand-made series through a scripted place model (smoothed values, maxima, the minimum
// place size, plateaus, even windows, the verdict delay), streaming against an independent batch implementation on
// EDCM and Gaussian place models, thread-count invariance, units, and bad input.
#include <cairn/surprise/gaussian.hpp>
#include <cairn/surprise/landmark_detector.hpp>
#include <cairn/surprise/landmark_matching.hpp>
#include <cairn/surprise/place_model.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::testing::invalid_input_message;

// A place model whose measurements carry their own surprise, and whose samples all have surprise `expected`.
struct ScriptedModel {
  using measurement_type = double;
  double expected = 3.0;
  std::size_t count = 0;
  std::shared_ptr<int> clears = std::make_shared<int>(0);
  [[nodiscard]] double surprise(double z) const { return z; }
  void add(double) { ++count; }
  void clear() {
    count = 0;
    ++*clears;
  }
  [[nodiscard]] double sample(cairn::Rng&) const { return expected; }
  [[nodiscard]] std::size_t size() const { return count; }
};
static_assert(cairn::PlaceModel<ScriptedModel>);
static_assert(cairn::PlaceModel<cairn::EdcmPlaceModel>);
static_assert(cairn::PlaceModel<cairn::GaussianPlaceModel>);
static_assert(!cairn::PlaceModel<double>);

// Places with their own word subsets: `steps` histograms per place, places cycling a, b, c, a, ...
std::vector<cairn::SparseHistogram> planted_route(std::size_t places, std::size_t steps, std::uint64_t seed) {
  const std::size_t words = 60;
  cairn::Rng rng(seed);
  std::vector<cairn::SparseHistogram> out;
  for (std::size_t p = 0; p < places; ++p) {
    const std::size_t base = (p % 3) * 20;
    for (std::size_t t = 0; t < steps; ++t) {
      Eigen::VectorXi x = Eigen::VectorXi::Zero(static_cast<Eigen::Index>(words));
      for (int k = 0; k < 25; ++k) {
        const bool clutter = cairn::uniform01(rng) < 0.1;
        const auto w = clutter ? cairn::uniform_index(rng, words) : base + cairn::uniform_index(rng, 12);
        ++x[static_cast<Eigen::Index>(w)];
      }
      out.push_back(cairn::to_sparse_histogram(x));
    }
  }
  return out;
}

// An independent batch implementation of the rule documented for LandmarkDetector: surprises and expected surprises
// of a place computed from a model rebuilt from the place's measurements, smoothing over the whole series, and the
// first qualifying maximum ending the place.
template <class Model, class Measurement>
std::vector<cairn::SurpriseStep> batch_oracle(const Model& empty, const std::vector<Measurement>& z,
                                              const cairn::LandmarkDetectorOptions& options) {
  const std::size_t n = z.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> s(n, nan), e(n, nan);
  std::size_t place = 0, segment = 0;
  const auto compute_from = [&](std::size_t first) {
    Model model = empty;
    model.clear();
    for (std::size_t j = place; j < n; ++j) {
      if (j >= first && model.size() > 0) {
        e[j] = cairn::in_units(
            cairn::expected_surprise(model, {.samples = options.samples, .seed = options.seed, .threads = 1}, j),
            options.units);
        s[j] = cairn::in_units(model.surprise(z[j]), options.units);
      }
      model.add(z[j]);
    }
  };
  const auto smooth = [&](std::size_t j) {
    const std::size_t before = options.window / 2, after = (options.window + 1) / 2 - 1;
    const std::size_t lo = std::max(segment, j >= before ? j - before : 0), hi = std::min(n - 1, j + after);
    double sum = 0;
    int used = 0;
    for (std::size_t i = lo; i <= hi; ++i) {
      if (std::isfinite(s[i])) sum += s[i], ++used;
    }
    return used == 0 ? nan : sum / used;
  };
  compute_from(0);
  std::vector<cairn::SurpriseStep> steps;
  for (std::size_t f = 0; f < n; ++f) {
    cairn::SurpriseStep step{f, s[f], e[f], smooth(f), false};
    if (f > segment && f + 1 < n && f - place >= options.min_place_measurements) {
      step.is_landmark = step.smoothed > smooth(f - 1) && step.smoothed >= smooth(f + 1) &&
                         step.smoothed > options.threshold_factor * e[f];
    }
    steps.push_back(step);
    if (step.is_landmark) {
      place = f;
      segment = f + 1;
      compute_from(f + 1);
    }
  }
  return steps;
}

void check_same(const std::vector<cairn::SurpriseStep>& a, const std::vector<cairn::SurpriseStep>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("step " << i);
    CHECK(a[i].index == b[i].index);
    CHECK(a[i].is_landmark == b[i].is_landmark);
    CHECK(((std::isnan(a[i].surprise) && std::isnan(b[i].surprise)) || a[i].surprise == b[i].surprise));
    CHECK(((std::isnan(a[i].expected) && std::isnan(b[i].expected)) || a[i].expected == b[i].expected));
    CHECK(((std::isnan(a[i].smoothed) && std::isnan(b[i].smoothed)) || a[i].smoothed == Approx(b[i].smoothed)));
  }
}

}  // namespace

TEST_CASE("LandmarkDetector: a hand-made series (window 3, expected 3, at least 3 measurements per place)",
          "[detector]") {
  const std::vector<double> z{0, 1, 9, 1, 1, 1, 4, 10, 4, 1, 1, 1, 1, 2, 1};
  ScriptedModel model;
  const auto clears = model.clears;
  cairn::LandmarkDetector detector(model, {.window = 3, .samples = 4, .min_place_measurements = 3});
  CHECK(detector.delay() == 2);
  std::vector<cairn::SurpriseStep> steps;
  for (std::size_t t = 0; t < z.size(); ++t) {
    const auto step = detector.push(z[t]);
    // The verdict on step t − 2 comes with measurement t.
    REQUIRE(step.has_value() == (t >= 2));
    if (step) {
      CHECK(step->index == t - 2);
      steps.push_back(*step);
    }
  }
  for (const auto& step : detector.finish()) steps.push_back(step);
  REQUIRE(steps.size() == z.size());
  // Smoothed by hand: windows j−1 … j+1 within the segment, the NaN of step 0 left out; the landmark at 7 restarts
  // the segment at 8, and the last window is clipped at 14.
  const std::vector<double> smoothed{1,   5, 11.0 / 3, 11.0 / 3, 1,       2,       5,  6,  //
                                     2.5, 2, 1,        1,        4.0 / 3, 4.0 / 3, 1.5};
  for (std::size_t j = 0; j < z.size(); ++j) {
    INFO("step " << j);
    CHECK(steps[j].index == j);
    CHECK(steps[j].smoothed == Approx(smoothed[j]));
    CHECK(steps[j].is_landmark == (j == 7));  // step 1 is a maximum above 3 but its place holds only 1 measurement
    if (j == 0) {
      CHECK(std::isnan(steps[j].surprise));
      CHECK(std::isnan(steps[j].expected));
    } else {
      CHECK(steps[j].surprise == z[j]);
      CHECK(steps[j].expected == 3.0);
    }
  }
  CHECK(*clears == 1);
  CHECK(detector.place_start() == 7);
  CHECK(detector.model().size() == 8);  // measurements 7 … 14
  CHECK(detector.finish().empty());
  CHECK(invalid_input_message([&] { (void)detector.push(1.0); }) ==
        "cairn::LandmarkDetector::push: z: cannot be pushed after finish()");
}

TEST_CASE("LandmarkDetector: plateaus, window 1, an even window, units", "[detector]") {
  SECTION("the first step of a plateau is the maximum; a segment's first step never is") {
    const std::vector<double> z{0, 1, 1, 5, 5, 5, 1, 1, 1};
    const auto series = cairn::detect_landmarks(ScriptedModel{}, z, {.window = 1, .samples = 1});
    CHECK(series.landmarks == std::vector<std::size_t>{3});
    CHECK(series.steps[4].smoothed == 5.0);
    CHECK_FALSE(series.steps[4].is_landmark);
  }
  SECTION("window 4: steps j-2 ... j+1, verdicts 2 steps late") {
    const std::vector<double> z{0, 1, 1, 1, 1, 1, 4, 10, 4, 1, 1, 1};
    cairn::LandmarkDetector detector(ScriptedModel{}, {.window = 4, .samples = 1});
    CHECK(detector.delay() == 2);
    const auto series = cairn::detect_landmarks(ScriptedModel{}, z, {.window = 4, .samples = 1});
    CHECK(series.steps[7].smoothed == Approx((1 + 4 + 10 + 4) / 4.0));
    CHECK(series.steps[6].smoothed == Approx((1 + 1 + 4 + 10) / 4.0));
    CHECK(series.landmarks == std::vector<std::size_t>{7});
  }
  SECTION("an expected surprise above every maximum: no landmark") {
    const std::vector<double> z{0, 1, 1, 1, 1, 1, 4, 10, 4, 1, 1, 1};
    ScriptedModel model;
    model.expected = 100;
    CHECK(cairn::detect_landmarks(model, z, {.window = 3, .samples = 1}).landmarks.empty());
  }
  SECTION("bits divide every value by ln 2 and change no decision") {
    const std::vector<double> z{0, 1, 1, 1, 1, 1, 4, 10, 4, 1, 1, 1};
    const auto nats = cairn::detect_landmarks(ScriptedModel{}, z, {.window = 3, .samples = 1});
    const auto bits =
        cairn::detect_landmarks(ScriptedModel{}, z, {.window = 3, .samples = 1, .units = cairn::SurpriseUnits::bits});
    CHECK(nats.landmarks == bits.landmarks);
    CHECK(bits.steps[7].surprise == Approx(10 / std::numbers::ln2));
    CHECK(bits.steps[7].expected == Approx(3 / std::numbers::ln2));
  }
}

TEST_CASE("LandmarkDetector on EDCM place models: streaming equals an independent batch run", "[detector]") {
  const auto route = planted_route(5, 14, 7);
  const std::vector<std::size_t> boundaries{14, 28, 42, 56};
  for (const std::size_t window : {1, 3, 4, 5}) {
    for (const auto direction :
         {cairn::SurpriseDirection::prior_posterior, cairn::SurpriseDirection::posterior_prior}) {
      for (const double factor : {1.0, 4.0}) {
        const double eps = direction == cairn::SurpriseDirection::posterior_prior ? 0.01 : 0.0;
        const cairn::EdcmPlaceModel empty(60, {.direction = direction, .pseudo_count = eps});
        // N = 50: with N = 20 the Monte Carlo error of the expected surprise puts κ·e on the smoothed plateau of
        // the third boundary for about 1 seed in 10 at w = 5, κ = 4 (none of 40 seeds with N ≥ 50).
        const cairn::LandmarkDetectorOptions options{
            .window = window, .samples = 50, .seed = 3, .threshold_factor = factor, .threads = 2};
        INFO("window " << window << " direction " << static_cast<int>(direction) << " factor " << factor);
        const auto series = cairn::detect_landmarks(empty, route, options);
        check_same(series.steps, batch_oracle(empty, route, options));
        // Every planted change is found within the smoother's reach, 2 steps.
        for (const std::size_t boundary : boundaries) {
          bool found = false;
          for (const std::size_t l : series.landmarks) found = found || (l + 2 >= boundary && l <= boundary + 2);
          CHECK(found);
        }
        // And few others, in the paper's direction (posterior-prior reacts to every clutter word the place has not
        // seen yet: with ε = 0.01 such a word costs about ln(1/ε) nats).
        if (factor == 4.0 && window >= 3 && direction == cairn::SurpriseDirection::prior_posterior) {
          CHECK(series.landmarks.size() <= 6);
        }
      }
    }
  }
}

TEST_CASE("LandmarkDetector: results do not depend on the thread count; a dense set gives the same series",
          "[detector]") {
  const auto route = planted_route(4, 12, 19);
  const cairn::EdcmPlaceModel empty(60);
  const auto one = cairn::detect_landmarks(empty, route, {.samples = 30, .seed = 8, .threads = 1});
  const auto many = cairn::detect_landmarks(empty, route, {.samples = 30, .seed = 8, .threads = 0});
  check_same(one.steps, many.steps);
  Eigen::MatrixXi dense = Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(route.size()), 60);
  for (std::size_t d = 0; d < route.size(); ++d) {
    for (const auto& e : route[d].entries()) {
      dense(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(e.word)) = static_cast<int>(e.count);
    }
  }
  check_same(cairn::detect_landmarks(empty, dense, {.samples = 30, .seed = 8, .threads = 1}).steps, one.steps);
}

TEST_CASE("LandmarkDetector on a Gaussian place model: laser areas through rooms", "[detector]") {
  // Areas (m²) of rooms 40, 12, 40, 25 m², 20 steps each, with ±0.3 m² jitter.
  std::vector<double> areas;
  cairn::Rng rng(4);
  for (const double room : {40.0, 12.0, 40.0, 25.0}) {
    for (int t = 0; t < 20; ++t) areas.push_back(room + cairn::uniform_real(rng, -0.3, 0.3));
  }
  const cairn::GaussianPlaceModel empty({.min_sd = 0.2});
  const cairn::LandmarkDetectorOptions options{.window = 3, .samples = 50, .seed = 1};
  const auto series = cairn::detect_landmarks(empty, areas, options);
  check_same(series.steps, batch_oracle(empty, areas, options));
  // Each room change is found one step late at most (the 3-step average holds the jump for steps 19, 20, 21).
  for (const std::size_t boundary : {20, 40, 60}) {
    bool found = false;
    for (const std::size_t l : series.landmarks) found = found || (l >= boundary && l <= boundary + 1);
    CHECK(found);
  }
  // Inside a room the smoothed surprise rises above the expected surprise now and then (the paper's rule, factor 1);
  // a factor of 4 leaves only the room changes.
  auto strict = options;
  strict.threshold_factor = 4;
  const auto few = cairn::detect_landmarks(empty, areas, strict);
  check_same(few.steps, batch_oracle(empty, areas, strict));
  CHECK(few.landmarks == std::vector<std::size_t>{21, 41, 61});
}

TEST_CASE("LandmarkDetector: bad options and measurements", "[detector][input]") {
  CHECK(invalid_input_message([] { cairn::LandmarkDetector(ScriptedModel{}, {.window = 0}); }) ==
        "cairn::LandmarkDetector: options.window = 0: must be >= 1");
  CHECK(invalid_input_message([] { cairn::LandmarkDetector(ScriptedModel{}, {.samples = 0}); }) ==
        "cairn::LandmarkDetector: options.samples = 0: must be >= 1");
  CHECK(invalid_input_message([] { cairn::LandmarkDetector(ScriptedModel{}, {.min_place_measurements = 0}); }) ==
        "cairn::LandmarkDetector: options.min_place_measurements = 0: must be >= 1");
  CHECK(invalid_input_message([] { cairn::LandmarkDetector(ScriptedModel{}, {.threshold_factor = -1}); }) ==
        "cairn::LandmarkDetector: options.threshold_factor = -1: must be finite and >= 0");
  cairn::LandmarkDetector detector(cairn::EdcmPlaceModel(4), {.samples = 2});
  const std::vector<cairn::WordCount> beyond{{1, 2}, {9, 1}};
  CHECK(invalid_input_message([&] {
          (void)detector.push(cairn::SparseHistogram(5, {{0, 1}}));
        }) == "cairn::EdcmPlaceModel::add: z.vocabulary_size() = 5: must equal the model's vocabulary size W = 4");
  CHECK(detector.size() == 0);
  (void)detector.push(cairn::SparseHistogram(4, {{0, 1}, {2, 3}}));
  CHECK(invalid_input_message([&] { (void)detector.push(cairn::SparseHistogram(4)); }) ==
        "cairn::EdcmPlaceModel::surprise: z: must not be empty (all counts are zero)");
  CHECK(detector.size() == 1);
  const std::vector<double> areas{1.0, std::numeric_limits<double>::quiet_NaN()};
  CHECK(invalid_input_message([&] { (void)cairn::detect_landmarks(cairn::GaussianPlaceModel{}, areas); }) ==
        "cairn::GaussianPlaceModel::surprise: z = nan: must be finite");
}

TEST_CASE("match_landmarks: one-to-one within the tolerance, the 2 x 2 table", "[detector][matching]") {
  const std::vector<std::size_t> boundaries{10, 20, 30, 40};
  const std::vector<std::size_t> detected{3, 11, 12, 19, 33, 50};
  const auto m = cairn::match_landmarks(detected, boundaries, 60, 2);
  // 10 ← 11, 20 ← 19; 30 is 3 away from 33 (missed), 40 has nothing; 3, 12, 33, 50 are spurious.
  CHECK(m.pairs == std::vector<std::pair<std::size_t, std::size_t>>{{10, 11}, {20, 19}});
  CHECK(m.missed == std::vector<std::size_t>{30, 40});
  CHECK(m.spurious == std::vector<std::size_t>{3, 12, 33, 50});
  CHECK(m.true_positives == 2);
  CHECK(m.false_negatives == 2);
  CHECK(m.false_positives == 4);
  CHECK(m.true_negatives == 52);
  CHECK(m.recall() == 0.5);
  CHECK(m.precision() == Approx(1.0 / 3));
  // The greedy order gives each boundary the earliest detection in reach: 9 → 10's, 11 → 12's.
  const std::vector<std::size_t> close{9, 11};
  const std::vector<std::size_t> pair{10, 12};
  CHECK(cairn::match_landmarks(close, pair, 20, 1).true_positives == 2);
  CHECK(invalid_input_message([&] { (void)cairn::match_landmarks(detected, boundaries, 40, 2); }) ==
        "cairn::match_landmarks: detected = 50: must be < steps = 40");
  const std::vector<std::size_t> twice{4, 4};
  CHECK(invalid_input_message([&] { (void)cairn::match_landmarks(twice, boundaries, 60, 2); }) ==
        "cairn::match_landmarks: detected = 4: is given twice");
}
