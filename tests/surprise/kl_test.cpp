// Surprise as KL divergence: the EDCM closed form (≥ 0, zero on equal models, against brute-force enumeration of every
// histogram for W ≤ 4, n ≤ 8), the incremental EDCM place model against full re-fits, the Gaussian KL against its
// formula, the Pólya-urn sampler's mean, the expected surprise's thread-count invariance, and bad input.
#include <cairn/surprise/edcm.hpp>
#include <cairn/surprise/expected_surprise.hpp>
#include <cairn/surprise/gaussian.hpp>
#include <cairn/surprise/kl.hpp>
#include <cairn/surprise/place_model.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::testing::invalid_input_message;

cairn::EdcmModel model_from_beta(const Eigen::VectorXd& beta) { return {beta.sum(), beta / beta.sum()}; }

// Every histogram of length n over W words, as count vectors.
void for_each_histogram(int words, int n, const std::function<void(const std::vector<int>&)>& f) {
  std::vector<int> x(static_cast<std::size_t>(words), 0);
  std::function<void(int, int)> place = [&](int w, int left) {
    if (w == words - 1) {
      x[static_cast<std::size_t>(w)] = left;
      f(x);
      return;
    }
    for (int c = 0; c <= left; ++c) {
      x[static_cast<std::size_t>(w)] = c;
      place(w + 1, left - c);
    }
  };
  place(0, n);
}

// log of the EDCM's unnormalised mass n! ∏_{w: x_w ≥ 1} β_w / x_w.
double log_mass(const std::vector<int>& x, const Eigen::VectorXd& beta, int n) {
  double v = std::lgamma(n + 1.0);
  for (std::size_t w = 0; w < x.size(); ++w) {
    if (x[w] > 0) v += std::log(beta[static_cast<Eigen::Index>(w)]) - std::log(x[w]);
  }
  return v;
}

// KL(a‖b) between the EDCMs with β = a, b over histograms of length n, each pmf normalised by summing it explicitly.
double brute_force_kl(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int n) {
  const int words = static_cast<int>(a.size());
  double za = 0, zb = 0;
  for_each_histogram(words, n, [&](const std::vector<int>& x) {
    za += std::exp(log_mass(x, a, n));
    zb += std::exp(log_mass(x, b, n));
  });
  double kl = 0;
  for_each_histogram(words, n, [&](const std::vector<int>& x) {
    const double la = log_mass(x, a, n) - std::log(za);
    const double lb = log_mass(x, b, n) - std::log(zb);
    kl += std::exp(la) * (la - lb);
  });
  return kl;
}

// The closed form written with β as Ranganathan & Dellaert's eq. 12 (in the EDCM parameters s, β): H_a(n) Σ β^a
// ln(β^a/β^b) − Σ_{k<n} ln((s_a + k)/(s_b + k)), term by term.
double closed_form_beta(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int n) {
  const double sa = a.sum(), sb = b.sum();
  double h = 0, gamma = 0;
  for (int k = 0; k < n; ++k) {
    h += 1.0 / (sa + k);
    gamma += std::log((sa + k) / (sb + k));
  }
  double cat = 0;
  for (Eigen::Index w = 0; w < a.size(); ++w) cat += a[w] * std::log(a[w] / b[w]);
  return h * cat - gamma;
}

Eigen::VectorXi random_histogram(cairn::Rng& rng, int words, int max_count, double density) {
  Eigen::VectorXi x = Eigen::VectorXi::Zero(words);
  while (x.sum() == 0) {
    for (int w = 0; w < words; ++w) {
      if (cairn::uniform01(rng) < density) x[w] = 1 + static_cast<int>(cairn::uniform_index(rng, max_count));
    }
  }
  return x;
}

Eigen::MatrixXi stack(const std::vector<Eigen::VectorXi>& rows) {
  Eigen::MatrixXi m(static_cast<Eigen::Index>(rows.size()), rows.front().size());
  for (std::size_t r = 0; r < rows.size(); ++r) m.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
  return m;
}

}  // namespace

TEST_CASE("edcm_kl_divergence: >= 0, 0 on equal models, and the beta form of eq. 12", "[kl]") {
  cairn::Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd a(5), b(5);
    for (int w = 0; w < 5; ++w) {
      a[w] = std::exp(cairn::uniform_real(rng, -6, 2));
      b[w] = std::exp(cairn::uniform_real(rng, -6, 2));
    }
    const auto n = static_cast<std::uint64_t>(1 + cairn::uniform_index(rng, 400));
    const double kl = cairn::edcm_kl_divergence(model_from_beta(a), model_from_beta(b), n);
    INFO("trial " << trial << " n " << n);
    CHECK(kl >= 0);
    CHECK(cairn::edcm_kl_divergence(model_from_beta(a), model_from_beta(a), n) == 0.0);
    CHECK(kl == Approx(closed_form_beta(a, b, static_cast<int>(n))).epsilon(1e-9).margin(1e-12));
  }
}

TEST_CASE("edcm_kl_divergence: the closed form is the exact KL of the explicitly summed pmfs as s -> 0", "[kl]") {
  // The closed form takes the EDCM's normaliser to be Γ(s + n)/Γ(s) (Elkan 2006), exact to first order in s. Against
  // the pmfs summed over every histogram of length n, the relative error must shrink in proportion to s.
  const std::vector<Eigen::VectorXd> shapes{(Eigen::VectorXd(4) << 0.4, 0.3, 0.2, 0.1).finished(),
                                            (Eigen::VectorXd(3) << 0.5, 0.25, 0.25).finished(),
                                            (Eigen::VectorXd(2) << 0.9, 0.1).finished()};
  const std::vector<Eigen::VectorXd> others{(Eigen::VectorXd(4) << 0.1, 0.3, 0.3, 0.3).finished(),
                                            (Eigen::VectorXd(3) << 0.2, 0.5, 0.3).finished(),
                                            (Eigen::VectorXd(2) << 0.6, 0.4).finished()};
  for (std::size_t c = 0; c < shapes.size(); ++c) {
    for (const int n : {1, 2, 5, 8}) {
      double previous = std::numeric_limits<double>::infinity();
      for (const double s : {1e-2, 1e-3, 1e-4}) {
        const Eigen::VectorXd a = s * shapes[c];
        const Eigen::VectorXd b = 1.7 * s * others[c];  // a different concentration and different shares
        const double closed = cairn::edcm_kl_divergence(model_from_beta(a), model_from_beta(b), n);
        const double exact = brute_force_kl(a, b, n);
        const double error = std::fabs(closed - exact) / exact;
        INFO("W " << a.size() << " n " << n << " s " << s << ": closed " << closed << " exact " << exact);
        CHECK(error < 20 * s * n);
        if (n == 1) CHECK(error < 1e-12);  // one token: the EDCM is exactly the categorical π
        if (n > 1 && std::isfinite(previous)) CHECK(error < 0.2 * previous);
        previous = error;
      }
    }
  }
}

TEST_CASE("edcm_kl_divergence: the limits s = 0 and s = infinity", "[kl]") {
  const Eigen::VectorXd shares = (Eigen::VectorXd(3) << 0.5, 0.3, 0.2).finished();
  const cairn::EdcmModel zero{0.0, shares}, infinite{std::numeric_limits<double>::infinity(), shares};
  const cairn::EdcmModel finite{2.5, shares};
  const double tiny = 1e-9, huge = 1e9;
  for (const std::uint64_t n : {2, 7, 50}) {
    INFO("n " << n);
    CHECK(cairn::edcm_kl_divergence(zero, finite, n) ==
          Approx(cairn::edcm_kl_divergence({tiny, shares}, finite, n)).epsilon(1e-6));
    CHECK(cairn::edcm_kl_divergence(infinite, finite, n) ==
          Approx(cairn::edcm_kl_divergence({huge, shares}, finite, n)).epsilon(1e-6));
    CHECK(std::isinf(cairn::edcm_kl_divergence(finite, zero, n)));
    CHECK(std::isinf(cairn::edcm_kl_divergence(finite, infinite, n)));
    CHECK(cairn::edcm_kl_divergence(zero, zero, n) == 0.0);
    CHECK(cairn::edcm_kl_divergence(infinite, infinite, n) == 0.0);
  }
  // One token: only the shares matter.
  CHECK(cairn::edcm_kl_divergence(zero, infinite, 1) == 0.0);
}

TEST_CASE("log_gamma_difference against differences of std::lgamma", "[kl]") {
  for (const double x : {1e-3, 0.5, 1.0, 3.7, 11.9, 12.0, 40.0, 1e4}) {
    for (const double d : {-0.4 * x, -1e-3 * x, 1e-6, 0.3, 2.0, 25.0, 300.0}) {
      INFO("x " << x << " delta " << d);
      // Reference in long double (64-bit mantissa): its own rounding is 2^11 times smaller than double's.
      const long double xl = x, dl = d;
      const auto reference = static_cast<double>(std::lgamma(xl + dl) - std::lgamma(xl));
      CHECK(cairn::detail::log_gamma_difference(x, d) ==
            Approx(reference).epsilon(1e-13).margin(1e-17 + 1e-18 * std::fabs(std::lgamma(x))));
    }
  }
}

TEST_CASE("EdcmPlaceModel: incremental fits and surprises equal full re-fits", "[kl][place]") {
  for (const auto direction : {cairn::SurpriseDirection::prior_posterior, cairn::SurpriseDirection::posterior_prior}) {
    for (const double eps : {0.0, 0.05}) {
      if (direction == cairn::SurpriseDirection::posterior_prior && eps == 0.0) continue;
      cairn::Rng rng(5);
      const int words = 30;
      cairn::EdcmPlaceModel place(words, {.direction = direction, .pseudo_count = eps});
      std::vector<Eigen::VectorXi> seen;
      for (int step = 0; step < 25; ++step) {
        const Eigen::VectorXi z = random_histogram(rng, words, step % 3 == 0 ? 1 : 6, 0.15);
        INFO("direction " << static_cast<int>(direction) << " eps " << eps << " step " << step);
        if (!seen.empty()) {
          const auto prior = cairn::fit_edcm(stack(seen), {.pseudo_count = eps});
          std::vector<Eigen::VectorXi> with = seen;
          with.push_back(z);
          const auto posterior = cairn::fit_edcm(stack(with), {.pseudo_count = eps});
          const auto n = static_cast<std::uint64_t>(z.sum());
          const double reference = cairn::edcm_surprise(prior.model(), posterior.model(), n, direction);
          CHECK(place.surprise(z) == Approx(reference).epsilon(1e-10).margin(1e-14));
          CHECK(place.surprise(cairn::to_sparse_histogram(z)) == place.surprise(z));
        }
        place.add(z);
        seen.push_back(z);
        const auto fit = cairn::fit_edcm(stack(seen), {.pseudo_count = eps});
        CHECK(place.size() == seen.size());
        CHECK(place.boundary() == fit.boundary);
        if (std::isfinite(fit.s)) CHECK(place.concentration() == Approx(fit.s).epsilon(1e-12));
        CHECK(place.model().word_shares.isApprox(fit.word_shares, 1e-14));
      }
      place.clear();
      CHECK(place.size() == 0);
      CHECK(place.document_frequency(3) == 0);
    }
  }
}

TEST_CASE("EdcmPlaceModel: a place at the edges of the fit still gives finite prior-posterior surprises",
          "[kl][place]") {
  cairn::EdcmPlaceModel place(6);
  // Every histogram one distinct word (s = 0), then one with no repeats, then ordinary ones.
  const std::vector<Eigen::VectorXi> series{
      (Eigen::VectorXi(6) << 3, 0, 0, 0, 0, 0).finished(), (Eigen::VectorXi(6) << 0, 2, 0, 0, 0, 0).finished(),
      (Eigen::VectorXi(6) << 1, 1, 1, 0, 0, 0).finished(), (Eigen::VectorXi(6) << 0, 0, 1, 1, 1, 1).finished(),
      (Eigen::VectorXi(6) << 2, 0, 1, 0, 3, 0).finished()};
  place.add(series[0]);
  CHECK(place.boundary() == cairn::EdcmBoundary::single_word);
  for (std::size_t i = 1; i < series.size(); ++i) {
    std::vector<Eigen::VectorXi> seen(series.begin(), series.begin() + static_cast<std::ptrdiff_t>(i));
    std::vector<Eigen::VectorXi> with(series.begin(), series.begin() + static_cast<std::ptrdiff_t>(i + 1));
    const double reference = cairn::edcm_surprise(cairn::fit_edcm(stack(seen)).model(),
                                                  cairn::fit_edcm(stack(with)).model(), series[i].sum());
    const double value = place.surprise(series[i]);
    INFO("step " << i);
    CHECK(std::isfinite(value));
    CHECK(value == Approx(reference).epsilon(1e-10));
    place.add(series[i]);
  }
  // Only one-token histograms with distinct words: s = ∞ after the second... a single token is both edges.
  cairn::EdcmPlaceModel tokens(4);
  tokens.add((Eigen::VectorXi(4) << 1, 1, 0, 0).finished());
  CHECK(tokens.boundary() == cairn::EdcmBoundary::no_repeats);
  CHECK(tokens.surprise((Eigen::VectorXi(4) << 0, 0, 1, 1).finished()) ==
        Approx(cairn::edcm_kl_divergence(
                   cairn::fit_edcm((Eigen::MatrixXi(1, 4) << 1, 1, 0, 0).finished()).model(),
                   cairn::fit_edcm((Eigen::MatrixXi(2, 4) << 1, 1, 0, 0, 0, 0, 1, 1).finished()).model(), 2))
            .epsilon(1e-12));
}

TEST_CASE("EdcmPlaceModel::sample: the Polya urn has the DCM mean n * beta_w / s", "[kl][place]") {
  cairn::EdcmPlaceModel place(8, {.pseudo_count = 0.1});
  place.add((Eigen::VectorXi(8) << 5, 2, 0, 0, 1, 0, 0, 0).finished());
  place.add((Eigen::VectorXi(8) << 5, 2, 0, 0, 1, 0, 0, 0).finished());
  place.add((Eigen::VectorXi(8) << 0, 3, 3, 0, 2, 0, 0, 0).finished());
  const Eigen::VectorXd shares = place.model().word_shares;
  cairn::Rng rng(99);
  const int draws = 40000;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(8);
  for (int i = 0; i < draws; ++i) {
    const auto h = place.sample(rng);
    CHECK(h.total_count() == 8);  // every histogram of the place has length 8
    for (const auto& e : h.entries()) mean[static_cast<Eigen::Index>(e.word)] += static_cast<double>(e.count);
  }
  mean /= draws;
  for (Eigen::Index w = 0; w < 8; ++w) {
    INFO("word " << w);
    CHECK(mean[w] == Approx(8 * shares[w]).margin(0.05));
  }
}

TEST_CASE("gaussian_kl_divergence against the formula; GaussianPlaceModel against direct fits", "[kl][gaussian]") {
  const auto formula = [](double mq, double sq, double mp, double sp) {
    return std::log(sp / sq) + (sq * sq + (mq - mp) * (mq - mp)) / (2 * sp * sp) - 0.5;
  };
  CHECK(cairn::gaussian_kl_divergence({1.0, 2.0}, {1.0, 2.0}) == 0.0);
  CHECK(cairn::gaussian_kl_divergence({0.0, 1.0}, {1.0, 1.0}) == Approx(0.5));
  CHECK(cairn::gaussian_kl_divergence({3.0, 0.5}, {2.0, 1.5}) == Approx(formula(3.0, 0.5, 2.0, 1.5)).epsilon(1e-14));
  CHECK(cairn::gaussian_surprise({3.0, 0.5}, {2.0, 1.5}, cairn::SurpriseDirection::posterior_prior,
                                 cairn::SurpriseUnits::bits) ==
        Approx(formula(2.0, 1.5, 3.0, 0.5) / std::numbers::ln2).epsilon(1e-14));

  cairn::GaussianPlaceModel place({.min_sd = 0.25});
  const std::vector<double> values{10.0, 10.0, 10.4, 9.1, 12.0, 30.0, 10.2};
  std::vector<double> seen;
  const auto fit = [](const std::vector<double>& v) {
    double mean = 0;
    for (const double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double ss = 0;
    for (const double x : v) ss += (x - mean) * (x - mean);
    return cairn::NormalModel{mean, std::max(0.25, std::sqrt(ss / static_cast<double>(v.size())))};
  };
  for (const double z : values) {
    if (!seen.empty()) {
      std::vector<double> with = seen;
      with.push_back(z);
      const auto q = fit(seen), p = fit(with);
      CHECK(place.surprise(z) == Approx(formula(q.mean, q.sd, p.mean, p.sd)).epsilon(1e-12).margin(1e-15));
    }
    place.add(z);
    seen.push_back(z);
    CHECK(place.model().mean == Approx(fit(seen).mean).epsilon(1e-14));
    CHECK(place.model().sd == Approx(fit(seen).sd).epsilon(1e-12));
  }
}

TEST_CASE("JointPlaceModel: the surprises of several sensors add", "[kl][place]") {
  cairn::EdcmPlaceModel appearance(5);
  cairn::GaussianPlaceModel laser({.min_sd = 0.5});
  cairn::JointPlaceModel joint(appearance, laser);
  static_assert(cairn::PlaceModel<decltype(joint)>);
  const auto h1 = cairn::to_sparse_histogram((Eigen::VectorXi(5) << 2, 1, 0, 0, 0).finished());
  const auto h2 = cairn::to_sparse_histogram((Eigen::VectorXi(5) << 0, 1, 3, 0, 1).finished());
  joint.add({h1, 12.0});
  appearance.add(h1);
  laser.add(12.0);
  CHECK(joint.surprise({h2, 14.0}) == appearance.surprise(h2) + laser.surprise(14.0));
  cairn::Rng rng(3);
  const auto [h, area] = joint.sample(rng);
  CHECK(h.total_count() == 3);
  CHECK(std::isfinite(area));
}

TEST_CASE("expected_surprise: the same value for any thread count, seeded per stream", "[kl][expected]") {
  cairn::Rng rng(21);
  cairn::EdcmPlaceModel place(200);
  for (int i = 0; i < 12; ++i) place.add(random_histogram(rng, 200, 4, 0.1));
  const double one = cairn::expected_surprise(place, {.samples = 37, .seed = 4, .threads = 1}, 9);
  CHECK(one > 0);
  for (const int threads : {2, 3, 8, 0}) {
    CHECK(cairn::expected_surprise(place, {.samples = 37, .seed = 4, .threads = threads}, 9) == one);
  }
  CHECK(cairn::expected_surprise(place, {.samples = 37, .seed = 4, .threads = 1}, 10) != one);
  CHECK(cairn::expected_surprise(place, {.samples = 37, .seed = 5, .threads = 1}, 9) != one);
  // The mean of N = 1 draws is that draw's surprise.
  cairn::Rng engine = cairn::Rng::stream(cairn::Rng::stream(4, 9)(), 0);
  CHECK(cairn::expected_surprise(place, {.samples = 1, .seed = 4, .threads = 1}, 9) ==
        place.surprise(place.sample(engine)));
}

TEST_CASE("surprise, place models and expected surprise: bad input", "[kl][input]") {
  const cairn::EdcmModel a{1.0, Eigen::VectorXd::Constant(3, 1.0 / 3)};
  const cairn::EdcmModel b{1.0, Eigen::VectorXd::Constant(4, 0.25)};
  CHECK(invalid_input_message([&] { (void)cairn::edcm_kl_divergence(a, b, 3); }) ==
        "cairn::edcm_kl_divergence: b.word_shares.size() = 4: must equal a.word_shares.size() = 3");
  CHECK(invalid_input_message([&] { (void)cairn::edcm_kl_divergence(a, a, 0); }) ==
        "cairn::edcm_kl_divergence: n = 0: must be >= 1 (the histogram length)");
  CHECK(invalid_input_message([&] {
          (void)cairn::edcm_kl_divergence({std::numeric_limits<double>::quiet_NaN(), a.word_shares}, a, 2);
        }) == "cairn::edcm_kl_divergence: a.s = nan: must be >= 0");
  CHECK(invalid_input_message([&] {
          (void)cairn::gaussian_kl_divergence({0, 0}, {0, 1});
        }) == "cairn::gaussian_kl_divergence: a.sd = 0: must be finite and > 0");

  CHECK(invalid_input_message([] { cairn::EdcmPlaceModel(0); }) ==
        "cairn::EdcmPlaceModel: vocabulary_size = 0: must be >= 1");
  CHECK(invalid_input_message(
            [] { cairn::EdcmPlaceModel(4, {.direction = cairn::SurpriseDirection::posterior_prior}); }) ==
        "cairn::EdcmPlaceModel: options.pseudo_count = 0: must be > 0 with SurpriseDirection::posterior_prior "
        "(a word never seen at the place would make the divergence infinite)");
  cairn::EdcmPlaceModel place(4);
  CHECK(invalid_input_message([&] { (void)place.surprise(Eigen::VectorXi::Ones(4)); }) ==
        "cairn::EdcmPlaceModel::surprise: size() = 0: must be >= 1: the place holds no measurement to fit a prior to");
  CHECK(invalid_input_message([&] { (void)cairn::expected_surprise(place); }) ==
        "cairn::expected_surprise: model.size() = 0: must be >= 1: the place holds no measurement to sample from");
  place.add(Eigen::VectorXi::Ones(4));
  CHECK(invalid_input_message([&] { (void)cairn::expected_surprise(place, {.samples = 0}); }) ==
        "cairn::expected_surprise: options.samples = 0: must be >= 1");
  CHECK(invalid_input_message([&] { (void)place.surprise(Eigen::VectorXi::Ones(5)); }) ==
        "cairn::EdcmPlaceModel::surprise: z.vocabulary_size() = 5: must equal the model's vocabulary size W = 4");
  CHECK(invalid_input_message([&] { (void)place.surprise((Eigen::VectorXd(4) << 1, -2, 0, 0).finished()); }) ==
        "cairn::EdcmPlaceModel::surprise: z[1] = -2: count must be >= 0");
  CHECK(invalid_input_message([&] { (void)place.surprise((Eigen::VectorXd(4) << 1, 0.5, 0, 0).finished()); }) ==
        "cairn::EdcmPlaceModel::surprise: z[1] = 0.5: count must be a whole number");
  CHECK(invalid_input_message([&] {
          (void)place.surprise((Eigen::VectorXd(4) << 1, std::numeric_limits<double>::quiet_NaN(), 0, 0).finished());
        }) == "cairn::EdcmPlaceModel::surprise: z[1] = nan: count must be finite");
  CHECK(invalid_input_message([&] { place.add(Eigen::VectorXi::Zero(4)); }) ==
        "cairn::EdcmPlaceModel::add: z: must not be empty (all counts are zero)");
  const std::vector<cairn::WordCount> beyond{{1, 2}, {7, 1}};
  CHECK(invalid_input_message([&] {
          (void)place.surprise(cairn::SparseHistogramView{4, beyond});
        }) == "cairn::EdcmPlaceModel::surprise: z word index = 7: must be < the vocabulary size W = 4");

  CHECK(invalid_input_message([] { cairn::GaussianPlaceModel({.min_sd = 0}); }) ==
        "cairn::GaussianPlaceModel: options.min_sd = 0: must be finite and > 0");
  cairn::GaussianPlaceModel laser;
  CHECK(invalid_input_message([&] { laser.add(std::numeric_limits<double>::infinity()); }) ==
        "cairn::GaussianPlaceModel::add: z = inf: must be finite");
}
