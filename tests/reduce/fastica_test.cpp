// FastICA: recovery of a known mixture of non-Gaussian sources (both algorithms, all three contrasts, fewer
// components than dimensions), scikit-learn 1.2.1 fixtures from the same data and initial W, convergence reporting,
// determinism for a seed and across thread counts, and bad input with the library's messages.
#include <cairn/reduce.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reduce_test_support.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;

namespace {

constexpr std::array<cairn::IcaAlgorithm, 2> algorithms{cairn::IcaAlgorithm::symmetric, cairn::IcaAlgorithm::deflation};
constexpr std::array<cairn::IcaContrast, 3> contrasts{cairn::IcaContrast::logcosh, cairn::IcaContrast::exp,
                                                      cairn::IcaContrast::cube};
const char* name_of(cairn::IcaAlgorithm a) { return a == cairn::IcaAlgorithm::symmetric ? "symmetric" : "deflation"; }
const char* name_of(cairn::IcaContrast c) {
  return c == cairn::IcaContrast::logcosh ? "logcosh" : c == cairn::IcaContrast::exp ? "exp" : "cube";
}

/// 4 sources mixed into 7 dimensions (rank 4 plus tiny noise), 3000 samples.
struct Mixture {
  Eigen::MatrixXd sources, x;
};
Mixture mixture(std::uint64_t seed, Eigen::Index n = 3000) {
  Mixture m;
  m.sources = reduce_test::non_gaussian_sources(n, 4, seed);
  cairn::Rng rng(seed + 1);
  Eigen::MatrixXd a(4, 7);
  for (auto& v : a.reshaped()) v = cairn::standard_normal(rng);
  m.x = m.sources * a;
  for (auto& v : m.x.reshaped()) v += 1e-3 * cairn::standard_normal(rng);
  return m;
}

}  // namespace

TEST_CASE("fit_fastica: recovers a known mixture of non-Gaussian sources", "[reduce][fastica]") {
  const auto m = mixture(7);
  for (const auto algorithm : algorithms) {
    for (const auto contrast : contrasts) {
      INFO(name_of(algorithm) << ", " << name_of(contrast));
      const auto ica =
          cairn::fit_fastica(m.x, {.components = 4, .algorithm = algorithm, .contrast = contrast, .seed = 3});
      CHECK(ica.converged);
      CHECK(ica.iterations >= 1);
      CHECK(ica.last_change < 1e-4);
      REQUIRE(ica.components.rows() == 4);
      REQUIRE(ica.components.cols() == 7);
      const Eigen::MatrixXd s = ica.transform(m.x);
      CHECK(reduce_test::worst_matched_correlation(m.sources, s) > 0.995);
      // Unit variance (divisor n) and uncorrelated sources.
      const Eigen::MatrixXd sc = s.rowwise() - s.colwise().mean();
      const Eigen::MatrixXd cov = sc.transpose() * sc / static_cast<double>(s.rows());
      CHECK((cov - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() < 1e-9);
      // The data lies (up to the noise) in the span of the mixing: the round trip restores it.
      CHECK(reduce_test::max_abs_difference(ica.inverse_transform(s), m.x) < 1e-2);
      CHECK((ica.components * ica.mixing - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}

TEST_CASE("fit_fastica: scikit-learn 1.2.1 FastICA from the same data and initial W", "[reduce][fastica][sklearn]") {
  const Eigen::MatrixXd x = reduce_test::read_matrix("data.csv");
  const Eigen::MatrixXd w_init = reduce_test::read_matrix("w_init.csv");
  const auto results = reduce_test::read_results("fastica.csv");
  REQUIRE(results.size() == 7);
  for (const auto& [name, expected] : results) {
    INFO(name);
    cairn::FastIcaOptions options;
    options.components = 4;
    options.algorithm =
        name.rfind("symmetric", 0) == 0 ? cairn::IcaAlgorithm::symmetric : cairn::IcaAlgorithm::deflation;
    options.contrast = name.find("_exp") != std::string::npos    ? cairn::IcaContrast::exp
                       : name.find("_cube") != std::string::npos ? cairn::IcaContrast::cube
                                                                 : cairn::IcaContrast::logcosh;
    if (name.find("logcosh15") != std::string::npos) options.alpha = 1.5;
    if (name.find("arbitrary") != std::string::npos) options.whitening = cairn::IcaWhitening::arbitrary_variance;
    options.max_iterations = 400;
    options.initial_unmixing = w_init;
    const auto ica = cairn::fit_fastica(x, options);
    CHECK(ica.converged);
    CHECK(static_cast<double>(ica.iterations) == expected.at("iterations")(0, 0));
    CHECK(reduce_test::max_abs_difference(ica.mean, expected.at("mean")) < 1e-12);
    CHECK(reduce_test::max_abs_difference(ica.whitening, expected.at("whitening")) < 1e-9);
    const double scale = expected.at("components").cwiseAbs().maxCoeff();
    CHECK(reduce_test::max_abs_difference(ica.components, expected.at("components")) < 1e-7 * scale);
    CHECK(reduce_test::max_abs_difference(ica.mixing, expected.at("mixing")) <
          1e-7 * expected.at("mixing").cwiseAbs().maxCoeff());
    const Eigen::MatrixXd s = ica.transform(x.topRows(5));
    CHECK(reduce_test::max_abs_difference(s, expected.at("transform")) < 1e-7 * std::max(1.0, s.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("fit_fastica: deterministic for a seed, and across thread counts", "[reduce][fastica][threads]") {
  const auto m = mixture(21, 5000);  // five blocks of samples
  for (const auto algorithm : algorithms) {
    INFO(name_of(algorithm));
    const cairn::FastIcaOptions options{.components = 3, .algorithm = algorithm, .seed = 9};
    auto one_options = options;
    one_options.threads = cairn::Threads{1};
    const auto one = cairn::fit_fastica(m.x, one_options);
    auto two_options = options;
    two_options.threads = cairn::Threads{2};
    const auto two = cairn::fit_fastica(m.x, two_options);
    const auto again = cairn::fit_fastica(m.x, two_options);
    CHECK(one.iterations == two.iterations);
    CHECK((one.components.array() == two.components.array()).all());
    CHECK((two.components.array() == again.components.array()).all());
    // Another seed starts elsewhere; the components found are the same up to sign and order.
    auto other = two_options;
    other.seed = 10;
    const auto moved = cairn::fit_fastica(m.x, other);
    CHECK(!(moved.components.array() == two.components.array()).all());
    CHECK(reduce_test::worst_matched_correlation(one.transform(m.x), moved.transform(m.x)) > 0.99);
    // A user initial W equal to the seeded draw gives the seeded result.
    cairn::Rng rng(9);
    Eigen::MatrixXd w(3, 3);
    for (Eigen::Index i = 0; i < 3; ++i)
      for (Eigen::Index j = 0; j < 3; ++j) w(i, j) = cairn::standard_normal(rng);
    auto given = two_options;
    given.initial_unmixing = w;
    given.seed = 12345;
    CHECK((cairn::fit_fastica(m.x, given).components.array() == two.components.array()).all());
  }
}

TEST_CASE("fit_fastica: a run that hits the iteration limit says so", "[reduce][fastica]") {
  const auto m = mixture(5);
  for (const auto algorithm : algorithms) {
    INFO(name_of(algorithm));
    const auto ica = cairn::fit_fastica(m.x, {.components = 4, .algorithm = algorithm, .max_iterations = 1, .seed = 1});
    CHECK_FALSE(ica.converged);
    CHECK(ica.iterations == 1);
    CHECK(ica.last_change >= 1e-4);
    const auto tight = cairn::fit_fastica(
        m.x, {.components = 4, .algorithm = algorithm, .max_iterations = 5, .tolerance = 0.0, .seed = 1});
    CHECK_FALSE(tight.converged);
    CHECK(tight.iterations == 5);
    if (algorithm == cairn::IcaAlgorithm::deflation)
      CHECK(tight.component_iterations == std::vector<std::size_t>(4, 5));
  }
}

TEST_CASE("fit_fastica: float input and point ranges", "[reduce][fastica]") {
  const auto m = mixture(13, 800);
  const Eigen::MatrixXf xf = m.x.cast<float>();
  const auto f = cairn::fit_fastica(xf, {.components = 2, .seed = 4});
  const auto d = cairn::fit_fastica(Eigen::MatrixXd(xf.cast<double>()), {.components = 2, .seed = 4});
  CHECK((f.components.array() == d.components.array()).all());
  std::vector<std::vector<double>> rows(800, std::vector<double>(7));
  for (std::size_t i = 0; i < 800; ++i)
    for (std::size_t k = 0; k < 7; ++k) rows[i][k] = m.x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
  const auto r = cairn::fit_fastica(rows, {.components = 2, .seed = 4});
  const auto e = cairn::fit_fastica(m.x, {.components = 2, .seed = 4});
  CHECK((r.components.array() == e.components.array()).all());
}

TEST_CASE("fit_fastica: bad input is rejected with the library's messages", "[reduce][fastica][errors]") {
  const auto m = mixture(3, 50);
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, {.components = 8}); }) ==
        "cairn::fit_fastica: options.components = 8: must be <= min(n, d) = 7 (n = 50 points of dimension d = 7)");
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x.topRows(1)); }) ==
        "cairn::fit_fastica: x.size() = 1: needs at least 2 points");
  Eigen::MatrixXd bad = m.x;
  bad(4, 2) = -std::numeric_limits<double>::infinity();
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(bad); }) ==
        "cairn::fit_fastica: x[4][2] = -inf: must be finite");
  bad(4, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(bad); }) ==
        "cairn::fit_fastica: x[4][2] = nan: must be finite");
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, {.alpha = 2.5}); }) ==
        "cairn::fit_fastica: options.alpha = 2.5: must be in [1, 2]");
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, {.max_iterations = 0}); }) ==
        "cairn::fit_fastica: options.max_iterations = 0: must be >= 1");
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, {.tolerance = -1.0}); }) ==
        "cairn::fit_fastica: options.tolerance = -1: must be finite and >= 0");
  cairn::FastIcaOptions wrong{.components = 2};
  wrong.initial_unmixing = Eigen::MatrixXd::Identity(3, 3);
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, wrong); }) ==
        "cairn::fit_fastica: options.initial_unmixing = 3 x 3: must be c x c = 2 x 2");
  wrong.initial_unmixing = Eigen::MatrixXd::Ones(2, 2);
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, wrong); }) ==
        "cairn::fit_fastica: options.initial_unmixing: is singular (W Wᵀ has a zero eigenvalue)");
  wrong.initial_unmixing = Eigen::MatrixXd::Zero(2, 2);
  wrong.algorithm = cairn::IcaAlgorithm::deflation;
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, wrong); }) ==
        "cairn::fit_fastica: options.initial_unmixing: row 0 is zero");
  wrong.initial_unmixing = Eigen::MatrixXd::Constant(2, 2, NAN);
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, wrong); }) ==
        "cairn::fit_fastica: options.initial_unmixing[0][0] = nan: must be finite");
  CHECK(invalid_input_message([&] { (void)cairn::fit_fastica(m.x, {.threads = {-1}}); }) ==
        "cairn::fit_fastica: options.threads.count = -1: must be >= 0");
  // Rank-deficient whitening: 4 sources in 7 dimensions without noise have rank 4; a fifth component would whiten a
  // direction of zero variance and is reported, never divided by.
  const Eigen::MatrixXd exact = m.sources * Eigen::MatrixXd::Identity(4, 7);
  const auto message = invalid_input_message([&] { (void)cairn::fit_fastica(exact, {.components = 5}); });
  CHECK_THAT(message, Catch::Matchers::StartsWith("cairn::fit_fastica: x: whitened direction 4 has variance "));
  CHECK_THAT(message, Catch::Matchers::Contains("the data has rank 4 and whitening would divide by that variance"));
  CHECK(cairn::fit_fastica(exact, {.components = 4}).converged);
}
