// The fused expected surprise: EdcmPlaceModel::sample_surprise equals surprise(sample()) bit for bit (every direction,
// pseudo-count and edge of the fit), expected_surprise gives the same value with either method and any thread count,
// and the urn that sample() runs (fresh indicators first, then the words, then the repeats) draws from the DCM:
// its per-word means and variances are the DCM's, and its mean surprise and number of distinct words agree with
// those of an independent sampler (DcmSampler's sequential Pólya urn) within the Monte Carlo error.
#include <cairn/surprise/dcm_sampler.hpp>
#include <cairn/surprise/expected_surprise.hpp>
#include <cairn/surprise/place_model.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"

namespace {

// A place of `histograms` histograms over W words: words drawn from the first `support` indices, counts 1–4.
std::vector<cairn::SparseHistogram> make_place(std::uint64_t seed, std::size_t W, std::size_t support,
                                               std::size_t histograms, std::size_t words) {
  cairn::Rng rng(seed);
  std::vector<cairn::SparseHistogram> place;
  for (std::size_t d = 0; d < histograms; ++d) {
    Eigen::VectorXi x = Eigen::VectorXi::Zero(static_cast<Eigen::Index>(W));
    for (std::size_t i = 0; i < words; ++i) {
      x[static_cast<Eigen::Index>(cairn::uniform_index(rng, support))] +=
          1 + static_cast<int>(cairn::uniform_index(rng, 4));
    }
    place.push_back(cairn::to_sparse_histogram(x));
  }
  return place;
}

cairn::EdcmPlaceModel fitted(std::size_t W, cairn::EdcmPlaceOptions options,
                             const std::vector<cairn::SparseHistogram>& place) {
  cairn::EdcmPlaceModel model(W, options);
  for (const auto& h : place) model.add(h);
  return model;
}

struct Moments {
  double mean = 0, sd = 0;
};

Moments moments(const std::vector<double>& v) {
  double mean = 0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

}  // namespace

TEST_CASE("EdcmPlaceModel::sample_surprise equals surprise(sample()) bit for bit", "[expected]") {
  const auto place = make_place(5, 500, 80, 9, 40);
  struct Case {
    cairn::EdcmPlaceOptions options;
    const char* name;
  };
  const std::vector<Case> cases{
      {{}, "prior-posterior"},
      {{.pseudo_count = 0.05}, "prior-posterior, pseudo-count"},
      {{.direction = cairn::SurpriseDirection::posterior_prior, .pseudo_count = 0.05}, "posterior-prior"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const auto model = fitted(500, c.options, place);
    REQUIRE(model.boundary() == cairn::EdcmBoundary::none);
    for (std::uint64_t i = 0; i < 300; ++i) {
      cairn::Rng a = cairn::Rng::stream(17, i);
      cairn::Rng b = a;
      const double fused = model.sample_surprise(a);
      const double built = model.surprise(model.sample(b));
      CHECK(fused == built);
    }
  }
  // The edges: every histogram one distinct word (s = 0), no word repeated (s = ∞).
  cairn::EdcmPlaceModel single(6);
  single.add((Eigen::VectorXi(6) << 3, 0, 0, 0, 0, 0).finished());
  single.add((Eigen::VectorXi(6) << 0, 5, 0, 0, 0, 0).finished());
  REQUIRE(single.boundary() == cairn::EdcmBoundary::single_word);
  cairn::EdcmPlaceModel tokens(6);
  tokens.add((Eigen::VectorXi(6) << 1, 1, 0, 1, 0, 0).finished());
  tokens.add((Eigen::VectorXi(6) << 0, 1, 1, 0, 0, 1).finished());
  REQUIRE(tokens.boundary() == cairn::EdcmBoundary::no_repeats);
  for (const auto* model : {&single, &tokens}) {
    for (std::uint64_t i = 0; i < 50; ++i) {
      cairn::Rng a = cairn::Rng::stream(3, i);
      cairn::Rng b = a;
      const double fused = model->sample_surprise(a);
      const auto h = model->sample(b);
      CHECK(fused == model->surprise(h));
      if (model == &single) CHECK(h.nonzeros() == 1);  // at s = ∞ fresh draws may still pick the same word
    }
  }
}

TEST_CASE("expected_surprise: fused and sample-then-score agree exactly, for any thread count", "[expected]") {
  const auto model = fitted(300, {.pseudo_count = 0.1}, make_place(8, 300, 120, 14, 60));
  const cairn::ExpectedSurpriseOptions fused{.samples = 41, .seed = 2, .threads = 1};
  auto built = fused;
  built.method = cairn::ExpectedSurpriseMethod::sample_then_score;
  const double reference = cairn::expected_surprise(model, built, 5);
  for (const int threads : {1, 2, 3, 0}) {
    auto f = fused;
    f.threads = threads;
    auto b = built;
    b.threads = threads;
    CHECK(cairn::expected_surprise(model, f, 5) == reference);
    CHECK(cairn::expected_surprise(model, b, 5) == reference);
  }
  static_assert(cairn::SampleSurpriseModel<cairn::EdcmPlaceModel>);
}

TEST_CASE("EdcmPlaceModel::sample: the DCM's per-word mean and variance", "[expected]") {
  // Var(x_w) = n π_w (1 − π_w) (n + s)/(1 + s) under DCM(β = s·π) for histograms of length n.
  cairn::EdcmPlaceModel place(6);
  place.add((Eigen::VectorXi(6) << 4, 2, 0, 1, 0, 3).finished());
  place.add((Eigen::VectorXi(6) << 0, 3, 3, 2, 0, 2).finished());
  place.add((Eigen::VectorXi(6) << 5, 0, 1, 1, 1, 2).finished());
  const Eigen::VectorXd pi = place.model().word_shares;
  const double s = place.concentration();
  REQUIRE(std::isfinite(s));
  const double n = 10;  // every histogram of the place has length 10
  cairn::Rng rng(77);
  const int draws = 60000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(6), squares = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < draws; ++i) {
    const auto h = place.sample(rng);
    REQUIRE(h.total_count() == 10);
    for (const auto& e : h.entries()) {
      const auto x = static_cast<double>(e.count);
      sum[static_cast<Eigen::Index>(e.word)] += x;
      squares[static_cast<Eigen::Index>(e.word)] += x * x;
    }
  }
  for (Eigen::Index w = 0; w < 6; ++w) {
    INFO("word " << w);
    const double mean = sum[w] / draws;
    const double variance = squares[w] / draws - mean * mean;
    const double expected_variance = n * pi[w] * (1 - pi[w]) * (n + s) / (1 + s);
    CHECK(mean == Approx(n * pi[w]).margin(4 * std::sqrt(expected_variance / draws) + 1e-12));
    CHECK(variance == Approx(expected_variance).epsilon(0.04).margin(1e-12));
  }
}

TEST_CASE("EdcmPlaceModel sampling agrees with an independent Polya urn (DcmSampler) in distribution", "[expected]") {
  // The same DCM(β) with lengths drawn uniformly from the place's: the fused scores of the model's urn against the
  // surprises of DcmSampler's sequential urn. Means of the surprise and of the number of distinct words within
  // 4.5 standard errors of their difference.
  const auto place = make_place(31, 2000, 400, 12, 120);
  for (const double eps : {0.0, 0.02}) {
    INFO("pseudo-count " << eps);
    const auto model = fitted(2000, {.pseudo_count = eps}, place);
    const Eigen::VectorXd beta = model.model().beta();
    const cairn::DcmSampler reference(beta);
    const int draws = 6000;
    std::vector<double> ours, theirs, ours_distinct, theirs_distinct;
    for (int i = 0; i < draws; ++i) {
      cairn::Rng a = cairn::Rng::stream(100, static_cast<std::uint64_t>(i));
      cairn::Rng b = a;
      ours.push_back(model.sample_surprise(a));
      ours_distinct.push_back(static_cast<double>(model.sample(b).nonzeros()));
      cairn::Rng r = cairn::Rng::stream(200, static_cast<std::uint64_t>(i));
      const std::size_t n = place[static_cast<std::size_t>(cairn::uniform_index(r, place.size()))].total_count();
      const auto h = reference.sample(n, r);
      theirs.push_back(model.surprise(h));
      theirs_distinct.push_back(static_cast<double>(h.nonzeros()));
    }
    const auto check = [&](const std::vector<double>& x, const std::vector<double>& y) {
      const Moments a = moments(x), b = moments(y);
      const double se = std::sqrt((a.sd * a.sd + b.sd * b.sd) / draws);
      INFO("ours " << a.mean << " ± " << a.sd << ", DcmSampler " << b.mean << " ± " << b.sd);
      CHECK(std::fabs(a.mean - b.mean) <= 4.5 * se);
      CHECK(a.sd == Approx(b.sd).epsilon(0.1));
    };
    check(ours, theirs);
    check(ours_distinct, theirs_distinct);
  }
}

TEST_CASE("EdcmPlaceModel: a cleared and refilled place samples and scores as a fresh one", "[expected]") {
  const auto first = make_place(12, 400, 150, 7, 30);
  const auto second = make_place(13, 400, 150, 5, 30);
  auto reused = fitted(400, {.pseudo_count = 0.01}, first);
  reused.clear();
  for (const auto& h : second) reused.add(h);
  const auto fresh = fitted(400, {.pseudo_count = 0.01}, second);
  for (std::size_t w = 0; w < 400; ++w) CHECK(reused.document_frequency(w) == fresh.document_frequency(w));
  CHECK(reused.concentration() == fresh.concentration());
  for (std::uint64_t i = 0; i < 100; ++i) {
    cairn::Rng a = cairn::Rng::stream(9, i);
    cairn::Rng b = a;
    CHECK(reused.sample_surprise(a) == fresh.sample_surprise(b));
    CHECK(reused.surprise(first[i % first.size()]) == fresh.surprise(first[i % first.size()]));
  }
}
