// EDCM (Elkan 2006): the maximum-likelihood fit against a hand-checked vector and the score equations, the two
// edges of the concentration equation, the pseudo-count, the log-likelihood against its formula, and bad input.
#include <cairn/core/random.hpp>
#include <cairn/surprise/detail/edcm_concentration.hpp>
#include <cairn/surprise/edcm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::testing::invalid_input_message;

Eigen::MatrixXd known_histograms() {
  Eigen::MatrixXd d(6, 4);
  d << 3, 0, 1, 0,  //
      2, 1, 0, 0,   //
      0, 4, 2, 1,   //
      1, 1, 1, 0,   //
      5, 0, 0, 2,   //
      0, 2, 3, 0;
  return d;
}

// H(s) = Σ_d [ψ(s + n_d) − ψ(s)] summed term by term.
double harmonic(double s, const std::vector<int>& lengths) {
  double h = 0;
  for (const int n : lengths) {
    for (int k = 0; k < n; ++k) h += 1.0 / (s + k);
  }
  return h;
}

// log q(x) of the EDCM straight from its definition with β (Elkan 2006, eq. 9 of Ranganathan & Dellaert).
double edcm_log_q(const Eigen::VectorXd& x, const Eigen::VectorXd& beta) {
  const double s = beta.sum();
  const double n = x.sum();
  double value = std::lgamma(n + 1) + std::lgamma(s) - std::lgamma(s + n);
  for (Eigen::Index w = 0; w < x.size(); ++w) {
    if (x[w] >= 1) value += std::log(beta[w]) - std::log(x[w]);
  }
  return value;
}

}  // namespace

TEST_CASE(
    "fit_edcm: six 4-word histograms give s = 1.18066873, beta = [0.33733392 x3, 0.16866696] (checked by hand against "
    "the score equations)",
    "[edcm]") {
  const auto fit = cairn::fit_edcm(known_histograms());
  REQUIRE(fit.boundary == cairn::EdcmBoundary::none);
  REQUIRE(fit.converged);
  CHECK(fit.s == Approx(1.18066873).epsilon(1e-8));
  CHECK(fit.beta[0] == Approx(0.33733392).epsilon(1e-7));
  CHECK(fit.beta[1] == Approx(0.33733392).epsilon(1e-7));
  CHECK(fit.beta[2] == Approx(0.33733392).epsilon(1e-7));
  CHECK(fit.beta[3] == Approx(0.16866696).epsilon(1e-7));
  CHECK(fit.beta.sum() == Approx(fit.s).epsilon(1e-14));
  CHECK(fit.word_shares.sum() == Approx(1.0).epsilon(1e-15));
  // The score equations at the solution: β_w = c_w / H(s) and s·H(s) = U = 14.
  const std::vector<int> lengths{4, 3, 7, 3, 7, 5};
  const double h = harmonic(fit.s, lengths);
  CHECK(fit.s * h == Approx(14.0).epsilon(1e-13));
  CHECK(fit.beta[0] == Approx(4.0 / h).epsilon(1e-13));
  CHECK(fit.beta[3] == Approx(2.0 / h).epsilon(1e-13));
  // The log-likelihood is the sum of log q over the rows, and it is maximal: moving s either way lowers it.
  const Eigen::MatrixXd d = known_histograms();
  double ll = 0;
  for (Eigen::Index r = 0; r < d.rows(); ++r) ll += edcm_log_q(d.row(r).transpose(), fit.beta);
  CHECK(fit.log_likelihood == Approx(ll).epsilon(1e-13));
  for (const double factor : {0.9, 1.1}) {
    double moved = 0;
    for (Eigen::Index r = 0; r < d.rows(); ++r) moved += edcm_log_q(d.row(r).transpose(), fit.beta * factor);
    CHECK(moved < ll);
  }
  CHECK(cairn::edcm_log_likelihood(d.row(2).transpose(), fit.model()) ==
        Approx(edcm_log_q(d.row(2).transpose(), fit.beta)).epsilon(1e-13));
}

TEST_CASE("fit_edcm: integer matrices and row-major storage give the same fit", "[edcm]") {
  const Eigen::MatrixXd d = known_histograms();
  const Eigen::MatrixXi di = d.cast<int>();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dr = d;
  CHECK(cairn::fit_edcm(di).s == cairn::fit_edcm(d).s);
  CHECK(cairn::fit_edcm(dr).s == cairn::fit_edcm(d).s);
}

TEST_CASE("fit_edcm: sparse histogram sets, vectors of histograms and dense matrices agree", "[edcm]") {
  const Eigen::MatrixXd d = known_histograms();
  const cairn::SparseHistogramSet sparse = cairn::to_sparse_histogram_set(d);
  std::vector<Eigen::VectorXi> rows;
  for (Eigen::Index r = 0; r < d.rows(); ++r) rows.push_back(d.row(r).transpose().cast<int>());
  const auto reference = cairn::fit_edcm(d);
  CHECK(cairn::fit_edcm(sparse).s == reference.s);
  CHECK(cairn::fit_edcm(rows).s == reference.s);
  CHECK(cairn::fit_edcm(sparse).log_likelihood == Approx(reference.log_likelihood).epsilon(1e-15));
  std::vector<Eigen::VectorXi> mismatch = rows;
  mismatch[3] = Eigen::VectorXi::Ones(5);
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(mismatch); }) ==
        "cairn::fit_edcm: histograms[3].vocabulary_size() = 5: must equal histograms[0].vocabulary_size() = 4");
}

TEST_CASE("fit_edcm: the edges U = D and U = sum n_d", "[edcm]") {
  SECTION("every histogram one distinct word: s = 0, shares c_w / D, a categorical likelihood") {
    Eigen::MatrixXd d(3, 3);
    d << 4, 0, 0,  //
        0, 2, 0,   //
        5, 0, 0;
    const auto fit = cairn::fit_edcm(d);
    CHECK(fit.boundary == cairn::EdcmBoundary::single_word);
    CHECK(fit.s == 0.0);
    CHECK(fit.iterations == 0);
    CHECK(fit.word_shares[0] == Approx(2.0 / 3));
    CHECK(fit.word_shares[1] == Approx(1.0 / 3));
    CHECK(fit.word_shares[2] == 0.0);
    CHECK(fit.beta.isZero());
    CHECK(fit.log_likelihood == Approx(2 * std::log(2.0 / 3) + std::log(1.0 / 3)).epsilon(1e-13));
    // The limit is approached: log q at a tiny s tends to the reported value.
    Eigen::VectorXd beta = 1e-9 * fit.word_shares;
    beta[2] = 1e-300;  // a word never seen, kept positive so that the formula is defined
    double ll = 0;
    for (Eigen::Index r = 0; r < d.rows(); ++r) ll += edcm_log_q(d.row(r).transpose(), beta);
    CHECK(ll == Approx(fit.log_likelihood).epsilon(1e-6));
  }
  SECTION("no word repeated: s = infinity, shares c_w / U, a multinomial likelihood") {
    Eigen::MatrixXd d(2, 3);
    d << 1, 1, 0,  //
        1, 0, 1;
    const auto fit = cairn::fit_edcm(d);
    CHECK(fit.boundary == cairn::EdcmBoundary::no_repeats);
    CHECK(std::isinf(fit.s));
    CHECK(fit.word_shares[0] == Approx(0.5));
    CHECK(fit.word_shares[1] == Approx(0.25));
    CHECK(std::isinf(fit.beta[0]));
    // Multinomial: log 2! + log θ_0 + log θ_1 per row.
    const double expected = 2 * std::log(2.0) + 2 * std::log(0.5) + 2 * std::log(0.25);
    CHECK(fit.log_likelihood == Approx(expected).epsilon(1e-13));
    double ll = 0;
    for (Eigen::Index r = 0; r < d.rows(); ++r) ll += edcm_log_q(d.row(r).transpose(), 1e9 * fit.word_shares);
    CHECK(ll == Approx(fit.log_likelihood).epsilon(1e-5));
  }
  SECTION("one histogram of length one is both edges at once: reported as single_word") {
    Eigen::MatrixXd d(1, 2);
    d << 0, 1;
    CHECK(cairn::fit_edcm(d).boundary == cairn::EdcmBoundary::single_word);
  }
}

TEST_CASE("fit_edcm: the pseudo-count adds epsilon occurrences of every word", "[edcm]") {
  const Eigen::MatrixXd d = known_histograms();
  const double eps = 0.25;
  const auto fit = cairn::fit_edcm(d, {.pseudo_count = eps});
  REQUIRE(fit.boundary == cairn::EdcmBoundary::none);
  const std::vector<int> lengths{4, 3, 7, 3, 7, 5};
  const double h = harmonic(fit.s, lengths);
  CHECK(fit.s * h == Approx(14.0 + 4 * eps).epsilon(1e-13));
  CHECK(fit.beta[3] == Approx((2.0 + eps) / h).epsilon(1e-13));
  // A word never seen keeps a positive share.
  Eigen::MatrixXd wide = Eigen::MatrixXd::Zero(6, 5);
  wide.leftCols(4) = d;
  const auto wide_fit = cairn::fit_edcm(wide, {.pseudo_count = eps});
  CHECK(wide_fit.beta[4] == Approx(eps / harmonic(wide_fit.s, lengths)).epsilon(1e-13));
  // A pseudo-count so large that U + W·ε ≥ Σ n_d (= 29) reaches the upper edge.
  CHECK(cairn::fit_edcm(d, {.pseudo_count = 4.0}).boundary == cairn::EdcmBoundary::no_repeats);
}

TEST_CASE("fit_edcm: long histograms go through the digamma path and still solve the equation", "[edcm]") {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 5);
  d << 100, 40, 0, 7, 1,  //
      3, 90, 20, 0, 0,    //
      0, 0, 60, 60, 2;
  const auto fit = cairn::fit_edcm(d);
  REQUIRE(fit.boundary == cairn::EdcmBoundary::none);
  const double h = harmonic(fit.s, {148, 113, 122});
  CHECK(fit.s * h == Approx(10.0).epsilon(1e-12));  // U = 4 + 3 + 3
}

TEST_CASE("fit_edcm and edcm_log_likelihood: bad input", "[edcm][input]") {
  Eigen::MatrixXd d = known_histograms();
  d(2, 1) = -1;
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(d); }) ==
        "cairn::fit_edcm: histograms[2][1] = -1: count must be >= 0");
  d(2, 1) = 1.5;
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(d); }) ==
        "cairn::fit_edcm: histograms[2][1] = 1.5: count must be a whole number");
  d(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(d); }) ==
        "cairn::fit_edcm: histograms[2][1] = nan: count must be finite");
  d = known_histograms();
  d.row(4).setZero();
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(d); }) ==
        "cairn::fit_edcm: histograms[4]: must not be empty (all counts are zero)");
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(Eigen::MatrixXd(0, 4)); }) ==
        "cairn::fit_edcm: histograms: must not be empty (no histograms)");
  CHECK(invalid_input_message([&] { (void)cairn::fit_edcm(known_histograms(), {.pseudo_count = -1}); }) ==
        "cairn::fit_edcm: options.pseudo_count = -1: must be finite and >= 0");
  const auto model = cairn::fit_edcm(known_histograms()).model();
  CHECK(invalid_input_message([&] { (void)cairn::edcm_log_likelihood(Eigen::VectorXd::Ones(3), model); }) ==
        "cairn::edcm_log_likelihood: histogram.vocabulary_size() = 3: must equal the model's vocabulary size W = 4");
  CHECK(invalid_input_message([&] { (void)cairn::edcm_log_likelihood(Eigen::VectorXd::Zero(4), model); }) ==
        "cairn::edcm_log_likelihood: histogram: must not be empty (all counts are zero)");
}

TEST_CASE("solve_concentration: Newton stops at the root instead of leaving the bracket", "[edcm]") {
  // Posterior solves as the place model makes them (start at the prior's s, one extra length): at the root the
  // residual is rounding noise and the Newton step can be below u's last bit; that is convergence (an earlier
  // version took it for a step out of the bracket, jumped by e^4 and bisected back for 30-50 steps).
  cairn::detail::LengthMultiset runs;
  cairn::Rng rng(5);
  std::vector<std::uint64_t> lengths;
  for (int d = 0; d < 20; ++d) {
    lengths.push_back(500 + cairn::uniform_index(rng, 200));
    runs.insert(lengths.back());
  }
  const double incidences = 20 * 300;
  const auto prior = cairn::detail::solve_concentration(runs.runs(), incidences);
  REQUIRE(prior.converged);
  std::size_t most = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t n = lengths[static_cast<std::size_t>(cairn::uniform_index(rng, lengths.size()))];
    const double target = incidences + 250 + static_cast<double>(cairn::uniform_index(rng, 60));
    const auto posterior = cairn::detail::solve_concentration(runs.runs(), target, prior.s, 200, 1e-14, {n, 1});
    REQUIRE(posterior.converged);
    most = std::max(most, posterior.iterations);
    // The root: F(s) = target to rounding.
    const double f = cairn::detail::concentration_sum(posterior.s, runs.runs()).value +
                     cairn::detail::concentration_term(posterior.s, n).value;
    CHECK(f == Approx(target).epsilon(1e-13));
  }
  CHECK(most <= 6);
}
