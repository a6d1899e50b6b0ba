// Rows of docs/reliability.md for the surprise module (DCM and EDCM likelihoods and fits, the DCM sampler, KL
// divergences, the place models, expected surprise, the landmark detector and matching): each TEST_CASE is named by
// its row id and asserts the documented outcome.
#include <cairn/surprise.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

Eigen::VectorXd alpha3() { return Eigen::Vector3d(1.0, 2.0, 0.5); }

}  // namespace

// input: α of 2 words for a histogram of 3
TEST_CASE("lib.surprise.dcm_log_likelihood.size_mismatch: alpha of another size throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::dcm_log_likelihood(std::vector<double>{1, 2, 0}, Eigen::Vector2d(1.0, 1.0));
        }) ==
        "invalid_input: cairn::dcm_log_likelihood: alpha.size() = 2: must equal the histograms' vocabulary size W = 3");
}

// input: α with a −1
TEST_CASE("lib.surprise.dcm_log_likelihood.negative_alpha: a negative alpha throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::dcm_log_likelihood(std::vector<double>{1, 2, 0}, Eigen::Vector3d(1.0, -1.0, 1.0));
        }) == "invalid_input: cairn::dcm_log_likelihood: alpha[1] = -1: must be >= 0");
}

// input: a count 1.5 (not whole)
TEST_CASE("lib.surprise.dcm_log_likelihood.fractional_count: a fractional count throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::dcm_log_likelihood(std::vector<double>{1.5, 2, 0}, alpha3());
        }) == "invalid_input: cairn::dcm_log_likelihood: histogram[0] = 1.5: count must be a whole number");
}

// input: a NaN count
TEST_CASE("lib.surprise.dcm_log_likelihood.nan_count: a NaN count throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::dcm_log_likelihood(std::vector<double>{1, not_a_number, 0}, alpha3());
        }) == "invalid_input: cairn::dcm_log_likelihood: histogram[1] = nan: count must be finite");
}

// input: no histograms (0 × 3)
TEST_CASE("lib.surprise.fit_dcm.empty: fitting no histograms throws", "[reliability][surprise]") {
  CHECK(outcome([] { (void)cairn::fit_dcm(Eigen::MatrixXd(0, 3)); }) ==
        "invalid_input: cairn::fit_dcm: histograms: must not be empty (no histograms)");
}

// input: a histogram of all zeros
TEST_CASE("lib.surprise.fit_dcm.zero_histogram: an all-zero histogram throws", "[reliability][surprise]") {
  Eigen::MatrixXd x(2, 3);
  x << 1, 2, 0, 0, 0, 0;
  CHECK(outcome([&] { (void)cairn::fit_dcm(x); }) ==
        "invalid_input: cairn::fit_dcm: histograms[1]: must not be empty (all counts are zero)");
}

// input: tolerance 0
TEST_CASE("lib.surprise.fit_dcm.zero_tolerance: tolerance 0 throws", "[reliability][surprise]") {
  Eigen::MatrixXd x(2, 3);
  x << 1, 2, 0, 0, 1, 3;
  cairn::DcmFitOptions options;
  options.tolerance = 0.0;
  CHECK(outcome([&] { (void)cairn::fit_dcm(x, options); }) ==
        "invalid_input: cairn::fit_dcm: options.tolerance = 0: must be > 0 and finite");
}

// input: no histograms (0 × 3)
TEST_CASE("lib.surprise.fit_edcm.empty: fitting no histograms throws", "[reliability][surprise]") {
  CHECK(outcome([] { (void)cairn::fit_edcm(Eigen::MatrixXd(0, 3)); }) ==
        "invalid_input: cairn::fit_edcm: histograms: must not be empty (no histograms)");
}

// input: α with an ∞
TEST_CASE("lib.surprise.DcmSampler.infinite_alpha: an infinite alpha throws", "[reliability][surprise]") {
  CHECK(outcome([] { cairn::DcmSampler sampler(Eigen::Vector3d(1.0, infinity, 1.0)); }) ==
        "invalid_input: cairn::DcmSampler: alpha[1] = inf: must be finite");
}

// input: α all zero
TEST_CASE("lib.surprise.DcmSampler.zero_alpha: an all-zero alpha throws", "[reliability][surprise]") {
  CHECK(outcome([] { cairn::DcmSampler sampler(Eigen::Vector3d(0.0, 0.0, 0.0)); }) ==
        "invalid_input: cairn::DcmSampler: alpha: must have an entry > 0 (all are zero)");
}

// input: σ = 0
TEST_CASE("lib.surprise.gaussian_kl_divergence.zero_sd: a zero standard deviation throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::gaussian_kl_divergence({0.0, 1.0}, {0.0, 0.0});
        }) == "invalid_input: cairn::gaussian_kl_divergence: b.sd = 0: must be finite and > 0");
}

// input: a NaN mean
TEST_CASE("lib.surprise.gaussian_kl_divergence.nan_mean: a NaN mean throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          (void)cairn::gaussian_kl_divergence({not_a_number, 1.0}, {0.0, 1.0});
        }) == "invalid_input: cairn::gaussian_kl_divergence: a.mean = nan: must be finite");
}

// entry: `GaussianPlaceModel` (constructor)
// input: min_sd = 0
TEST_CASE("lib.surprise.GaussianPlaceModel.zero_min_sd: min_sd 0 throws", "[reliability][surprise]") {
  CHECK(outcome([] {
          cairn::GaussianPlaceModel model(cairn::GaussianPlaceOptions{{}, 0.0});
        }) == "invalid_input: cairn::GaussianPlaceModel: options.min_sd = 0: must be finite and > 0");
}

// entry: `GaussianPlaceModel::surprise`
// input: an empty place
TEST_CASE("lib.surprise.GaussianPlaceModel.empty_surprise: the surprise of an empty place throws",
          "[reliability][surprise]") {
  const cairn::GaussianPlaceModel model;
  CHECK(outcome([&] { (void)model.surprise(1.0); }) ==
        "invalid_input: cairn::GaussianPlaceModel::surprise: size() = 0: must be >= 1: the place holds no measurement "
        "to fit a prior to");
}

// entry: `GaussianPlaceModel::add`
// input: z = +∞
TEST_CASE("lib.surprise.GaussianPlaceModel.add_inf: adding an infinite measurement throws", "[reliability][surprise]") {
  cairn::GaussianPlaceModel model;
  CHECK(outcome([&] { model.add(infinity); }) ==
        "invalid_input: cairn::GaussianPlaceModel::add: z = inf: must be finite");
  CHECK(model.size() == 0);
}

// entry: `GaussianPlaceModel::add`
// input: the same value 1000 times
// outcome: σ = min_sd (the floor), surprise of that value finite
TEST_CASE("lib.surprise.GaussianPlaceModel.identical: identical measurements keep the floor spread",
          "[reliability][surprise]") {
  cairn::GaussianPlaceModel model;
  for (int i = 0; i < 1000; ++i) model.add(4.0);
  CHECK(model.model().sd == 1.0);
  CHECK(std::isfinite(model.surprise(4.0)));
}

// input: samples = 0
TEST_CASE("lib.surprise.expected_surprise.zero_samples: zero samples throw", "[reliability][surprise]") {
  cairn::GaussianPlaceModel model;
  model.add(1.0);
  CHECK(outcome([&] { (void)cairn::expected_surprise(model, cairn::ExpectedSurpriseOptions{0}); }) ==
        "invalid_input: cairn::expected_surprise: options.samples = 0: must be >= 1");
}

// input: an empty place
TEST_CASE("lib.surprise.expected_surprise.empty_place: the expected surprise of an empty place throws",
          "[reliability][surprise]") {
  CHECK(outcome([] { (void)cairn::expected_surprise(cairn::GaussianPlaceModel{}); }) ==
        "invalid_input: cairn::expected_surprise: model.size() = 0: must be >= 1: the place holds no measurement to "
        "sample from");
}

// entry: `EdcmPlaceModel` (constructor)
// input: W = 0
TEST_CASE("lib.surprise.EdcmPlaceModel.zero_words: a vocabulary of 0 words throws", "[reliability][surprise]") {
  CHECK(outcome([] { cairn::EdcmPlaceModel model(0); }) ==
        "invalid_input: cairn::EdcmPlaceModel: vocabulary_size = 0: must be >= 1");
}

// entry: `EdcmPlaceModel` (constructor)
// input: W = 2⁶² (a size no machine holds)
TEST_CASE("lib.surprise.EdcmPlaceModel.huge_vocabulary: a vocabulary of 2^62 words throws before allocating",
          "[reliability][surprise]") {
  CHECK(outcome([] { cairn::EdcmPlaceModel model(std::size_t{1} << 62); }) ==
        "invalid_input: cairn::EdcmPlaceModel: vocabulary_size = 4611686018427387904: must be < 2^32");
}

// entry: `EdcmPlaceModel::surprise`
// input: a histogram over 4 words for a place over 3
TEST_CASE("lib.surprise.EdcmPlaceModel.vocabulary_mismatch: a histogram over another vocabulary throws",
          "[reliability][surprise]") {
  cairn::EdcmPlaceModel model(3);
  model.add(cairn::SparseHistogram(3, {{0, 2}, {2, 1}}));
  CHECK(outcome([&] {
          (void)model.surprise(cairn::SparseHistogram(4, {{0, 1}}));
        }) ==
        "invalid_input: cairn::EdcmPlaceModel::surprise: z.vocabulary_size() = 4: must equal the model's vocabulary "
        "size W = 3");
}

// entry: `LandmarkDetector` (constructor)
// input: window = 0
TEST_CASE("lib.surprise.LandmarkDetector.zero_window: window 0 throws", "[reliability][surprise]") {
  cairn::LandmarkDetectorOptions options;
  options.window = 0;
  CHECK(outcome([&] { cairn::LandmarkDetector detector(cairn::GaussianPlaceModel{}, options); }) ==
        "invalid_input: cairn::LandmarkDetector: options.window = 0: must be >= 1");
}

// entry: `LandmarkDetector` (constructor)
// input: threads = −1
TEST_CASE("lib.surprise.LandmarkDetector.threads_negative: a thread count of -1 throws", "[reliability][surprise]") {
  cairn::LandmarkDetectorOptions options;
  options.threads = -1;
  CHECK(outcome([&] { cairn::LandmarkDetector detector(cairn::GaussianPlaceModel{}, options); }) ==
        "invalid_input: cairn::LandmarkDetector: options.threads = -1: must be >= 0");
}

// entry: `LandmarkDetector` (constructor)
// input: threshold_factor = NaN
TEST_CASE("lib.surprise.LandmarkDetector.nan_threshold: a NaN threshold factor throws", "[reliability][surprise]") {
  cairn::LandmarkDetectorOptions options;
  options.threshold_factor = not_a_number;
  CHECK(outcome([&] { cairn::LandmarkDetector detector(cairn::GaussianPlaceModel{}, options); }) ==
        "invalid_input: cairn::LandmarkDetector: options.threshold_factor = nan: must be finite and >= 0");
}

// input: a detection at step 10 of a 10-step series
TEST_CASE("lib.surprise.match_landmarks.out_of_range: a detection past the series throws", "[reliability][surprise]") {
  const std::vector<std::size_t> detected{10};
  const std::vector<std::size_t> boundaries{3};
  CHECK(outcome([&] { (void)cairn::match_landmarks(detected, boundaries, 10, 1); }) ==
        "invalid_input: cairn::match_landmarks: detected = 10: must be < steps = 10");
}

// input: a boundary given twice
TEST_CASE("lib.surprise.match_landmarks.duplicate: a boundary given twice throws", "[reliability][surprise]") {
  const std::vector<std::size_t> detected{2};
  const std::vector<std::size_t> boundaries{3, 3};
  CHECK(outcome([&] { (void)cairn::match_landmarks(detected, boundaries, 10, 1); }) ==
        "invalid_input: cairn::match_landmarks: boundaries = 3: is given twice");
}
