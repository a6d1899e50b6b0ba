// Rows of docs/reliability.md for the reductions (PCA, FastICA): each TEST_CASE is named by its row id and asserts
// the documented outcome.
#include <cairn/reduce.hpp>

#include <Eigen/Core>

#include <limits>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// Eight points in three dimensions, of full rank.
Eigen::MatrixXd data() {
  Eigen::MatrixXd x(8, 3);
  x << 1, 2, 0, 2, 1, 1, 3, 5, 2, 4, 3, 7, 5, 8, 1, 6, 2, 5, 7, 9, 3, 8, 4, 9;
  return x;
}

}  // namespace

// input: one point
TEST_CASE("lib.reduce.fit_pca.one_point: PCA of one point throws", "[reliability][reduce]") {
  CHECK(outcome([] { (void)cairn::fit_pca(Eigen::MatrixXd::Zero(1, 3)); }) ==
        "invalid_input: cairn::fit_pca: x.size() = 1: needs at least 2 points");
}

// input: a NaN coordinate
TEST_CASE("lib.reduce.fit_pca.nan: a NaN coordinate is named", "[reliability][reduce]") {
  Eigen::MatrixXd x = data();
  x(3, 2) = not_a_number;
  CHECK(outcome([&] { (void)cairn::fit_pca(x); }) == "invalid_input: cairn::fit_pca: x[3][2] = nan: must be finite");
}

// input: coordinates near ±1e200 (the covariance overflows)
TEST_CASE("lib.reduce.fit_pca.overflow: coordinates near 1e200 throw", "[reliability][reduce]") {
  CHECK(outcome([] { (void)cairn::fit_pca(data() * 1e200); }) ==
        "invalid_input: cairn::fit_pca: x[0][0] = 9.9999999999999997e+199: magnitude must be at most 1.37e+153 for 8 "
        "points of 3 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: 4 components of 3-dimensional data
TEST_CASE("lib.reduce.fit_pca.too_many_components: more components than dimensions throw", "[reliability][reduce]") {
  cairn::PcaOptions options;
  options.components = 4;
  CHECK(outcome([&] { (void)cairn::fit_pca(data(), options); }) ==
        "invalid_input: cairn::fit_pca: options.components = 4: must be <= min(n, d) = 3 (n = 8 points of dimension d "
        "= 3)");
}

// input: eight identical points, whiten
TEST_CASE("lib.reduce.fit_pca.identical_whiten: whitening identical points throws", "[reliability][reduce]") {
  cairn::PcaOptions options;
  options.whiten = true;
  CHECK(outcome([&] { (void)cairn::fit_pca(Eigen::MatrixXd::Constant(8, 3, 2.0), options); }) ==
        "invalid_input: cairn::fit_pca: x: component 0 has variance 0, near zero (<= options.whiten_tolerance = 1e-10 "
        "times the largest variance 0): the data has rank 0 and whitening would divide by that variance; ask for at "
        "most 0 components, or whiten = false");
}

// input: eight identical points, no whitening
// outcome: total variance 0, every explained-variance ratio 0
TEST_CASE("lib.reduce.fit_pca.identical: identical points have zero variance", "[reliability][reduce]") {
  const auto pca = cairn::fit_pca(Eigen::MatrixXd::Constant(8, 3, 2.0));
  CHECK(pca.total_variance == 0.0);
  CHECK(pca.explained_variance_ratio.isZero(0.0));
}

// entry: `Pca::transform`
// input: rows of 2 columns for a 3-dimensional fit
TEST_CASE("lib.reduce.Pca.transform_columns: transforming rows of the wrong width throws", "[reliability][reduce]") {
  const auto pca = cairn::fit_pca(data());
  CHECK(outcome([&] { (void)pca.transform(Eigen::MatrixXd::Zero(2, 2)); }) ==
        "invalid_input: cairn::Pca::transform: x.cols() = 2: must equal the fitted dimension = 3");
}

// input: one point
TEST_CASE("lib.reduce.fit_fastica.one_point: FastICA of one point throws", "[reliability][reduce]") {
  CHECK(outcome([] { (void)cairn::fit_fastica(Eigen::MatrixXd::Zero(1, 3)); }) ==
        "invalid_input: cairn::fit_fastica: x.size() = 1: needs at least 2 points");
}

// input: max_iterations = 0
TEST_CASE("lib.reduce.fit_fastica.zero_iterations: max_iterations 0 throws", "[reliability][reduce]") {
  cairn::FastIcaOptions options;
  options.max_iterations = 0;
  CHECK(outcome([&] { (void)cairn::fit_fastica(data(), options); }) ==
        "invalid_input: cairn::fit_fastica: options.max_iterations = 0: must be >= 1");
}

// input: α = 3
TEST_CASE("lib.reduce.fit_fastica.alpha: alpha outside [1, 2] throws", "[reliability][reduce]") {
  cairn::FastIcaOptions options;
  options.alpha = 3.0;
  CHECK(outcome([&] { (void)cairn::fit_fastica(data(), options); }) ==
        "invalid_input: cairn::fit_fastica: options.alpha = 3: must be in [1, 2]");
}

// input: thread count −1
TEST_CASE("lib.reduce.fit_fastica.threads_negative: a thread count of -1 throws", "[reliability][reduce]") {
  cairn::FastIcaOptions options;
  options.threads.count = -1;
  CHECK(outcome([&] { (void)cairn::fit_fastica(data(), options); }) ==
        "invalid_input: cairn::fit_fastica: options.threads.count = -1: must be >= 0");
}

// input: eight identical points
TEST_CASE("lib.reduce.fit_fastica.identical: identical points (rank 0) throw", "[reliability][reduce]") {
  CHECK(outcome([] { (void)cairn::fit_fastica(Eigen::MatrixXd::Constant(8, 3, 2.0)); }) ==
        "invalid_input: cairn::fit_fastica: x: whitened direction 0 has variance 0, near zero (<= "
        "options.whiten_tolerance = 1e-10 times the largest variance 0): the data has rank 0 and whitening would "
        "divide by that variance; ask for at most 0 components");
}

// input: coordinates near ±1e200
TEST_CASE("lib.reduce.fit_fastica.overflow: coordinates near 1e200 throw", "[reliability][reduce]") {
  CHECK(outcome([] { (void)cairn::fit_fastica(data() * 1e200); }) ==
        "invalid_input: cairn::fit_fastica: x[0][0] = 9.9999999999999997e+199: magnitude must be at most 1.37e+153 for "
        "8 points of 3 coordinates (squared distances would overflow double); scale the coordinates down");
}
