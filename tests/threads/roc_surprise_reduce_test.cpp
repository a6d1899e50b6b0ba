// Bit-identical results for 1, 2, 3 and 7 threads: the stratified ROC bootstrap (unweighted and weighted), the
// expected surprise (both scoring methods) and the landmark detector, FastICA (symmetric and deflation), and the
// synthetic scene generator.
#include <cairn/datasets.hpp>
#include <cairn/reduce.hpp>
#include <cairn/roc.hpp>
#include <cairn/surprise.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

#include "support/catch.hpp"
#include "threads_support.hpp"

using threads_test::for_each_count;

namespace {

struct RocData {
  std::vector<double> scores, weights;
  std::vector<int> labels;
};

/// n samples, positives shifted by `shift`, scores rounded to 0.1 so that there are ties, weights in [0.5, 1.5).
RocData roc_data(std::uint64_t seed, std::size_t n, double shift) {
  cairn::Rng rng(seed);
  RocData d;
  for (std::size_t i = 0; i < n; ++i) {
    const int label = cairn::uniform01(rng) < 0.3 ? 1 : 0;
    d.labels.push_back(label);
    d.scores.push_back(std::round((cairn::standard_normal(rng) + shift * label) * 10) / 10);
    d.weights.push_back(0.5 + cairn::uniform01(rng));
  }
  return d;
}

std::vector<cairn::SparseHistogram> route(std::uint64_t seed, std::size_t W, std::size_t steps) {
  cairn::Rng rng(seed);
  std::vector<cairn::SparseHistogram> out;
  for (std::size_t d = 0; d < steps; ++d) {
    Eigen::VectorXi x = Eigen::VectorXi::Zero(static_cast<Eigen::Index>(W));
    const std::size_t offset = (d / 8) * 15;  // a new place every 8 steps: other words
    for (std::size_t i = 0; i < 30; ++i) {
      x[static_cast<Eigen::Index>((offset + cairn::uniform_index(rng, 40)) % W)] +=
          1 + static_cast<int>(cairn::uniform_index(rng, 3));
    }
    out.push_back(cairn::to_sparse_histogram(x));
  }
  return out;
}

}  // namespace

TEST_CASE("threads: bootstrap_auc_ci, unweighted and weighted", "[threads][roc][bootstrap]") {
  const RocData d = roc_data(61, 400, 0.8);
  const auto same = [](const cairn::ConfidenceInterval& a, const cairn::ConfidenceInterval& b) {
    CHECK(a.replicate_auc == b.replicate_auc);
    CHECK(a.lower == b.lower);
    CHECK(a.upper == b.upper);
    CHECK(a.standard_error == b.standard_error);
  };
  for_each_count(
      [&](int t) {
        return cairn::bootstrap_auc_ci(d.scores, d.labels, {.replicates = 301, .seed = 17, .threads = {t}});
      },
      same);
  for_each_count(
      [&](int t) {
        return cairn::bootstrap_auc_ci(d.scores, d.labels, d.weights, {.replicates = 301, .seed = 17, .threads = {t}});
      },
      same);
}

TEST_CASE("threads: expected_surprise (fused, sample then score) and detect_landmarks", "[threads][surprise]") {
  const auto measurements = route(7, 120, 40);
  cairn::EdcmPlaceModel model(120);
  for (std::size_t d = 0; d < 8; ++d) model.add(measurements[d]);
  for (const auto method : {cairn::ExpectedSurpriseMethod::fused, cairn::ExpectedSurpriseMethod::sample_then_score}) {
    for_each_count(
        [&](int t) {
          return cairn::expected_surprise(model, {.samples = 61, .seed = 3, .threads = t, .method = method}, 5);
        },
        [](double a, double b) { CHECK(a == b); });
  }
  for_each_count(
      [&](int t) {
        return cairn::detect_landmarks(cairn::EdcmPlaceModel(120), measurements,
                                       {.samples = 24, .seed = 8, .threads = t});
      },
      [](const cairn::LandmarkSeries& a, const cairn::LandmarkSeries& b) {
        CHECK(a.landmarks == b.landmarks);
        REQUIRE(a.steps.size() == b.steps.size());
        for (std::size_t i = 0; i < a.steps.size(); ++i) {
          const auto same = [](double u, double v) { return (std::isnan(u) && std::isnan(v)) || u == v; };
          CHECK(same(a.steps[i].expected, b.steps[i].expected));
          CHECK(same(a.steps[i].surprise, b.steps[i].surprise));
          CHECK(same(a.steps[i].smoothed, b.steps[i].smoothed));
        }
      });
}

TEST_CASE("threads: fit_fastica, symmetric and deflation", "[threads][reduce]") {
  // Four non-Gaussian sources (uniform, Laplace-like, square wave, sawtooth) mixed into 5 dimensions.
  cairn::Rng rng(21);
  const Eigen::Index n = 5000;
  Eigen::MatrixXd s(n, 4);
  for (Eigen::Index i = 0; i < n; ++i) {
    s(i, 0) = cairn::uniform01(rng) - 0.5;
    s(i, 1) = std::log(cairn::uniform01(rng) + 1e-12) * (cairn::uniform01(rng) < 0.5 ? -1 : 1);
    s(i, 2) = (i / 37) % 2 == 0 ? 1.0 : -1.0;
    s(i, 3) = static_cast<double>(i % 101) / 101.0 + 0.1 * cairn::standard_normal(rng);
  }
  Eigen::MatrixXd a(4, 5);
  for (Eigen::Index r = 0; r < 4; ++r)
    for (Eigen::Index c = 0; c < 5; ++c) a(r, c) = cairn::standard_normal(rng);
  const Eigen::MatrixXd x = s * a;
  for (const auto algorithm : {cairn::IcaAlgorithm::symmetric, cairn::IcaAlgorithm::deflation}) {
    INFO("algorithm " << static_cast<int>(algorithm));
    for_each_count(
        [&](int t) {
          return cairn::fit_fastica(x, {.components = 3, .algorithm = algorithm, .seed = 9, .threads = {t}});
        },
        [](const cairn::FastIca& p, const cairn::FastIca& q) {
          CHECK(p.iterations == q.iterations);
          CHECK(threads_test::same_matrix(p.components, q.components));
          CHECK(threads_test::same_matrix(p.unmixing, q.unmixing));
        });
  }
}

TEST_CASE("threads: generate_scenes", "[threads][datasets]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  for_each_count(
      [&](int t) {
        cairn::SceneOptions options;
        options.spatial = true;
        options.threads = cairn::Threads{t};
        return cairn::generate_scenes(catalogue, 13, options, 77);
      },
      [](const auto& a, const auto& b) {
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
          CHECK(threads_test::same_matrix(a[i].points, b[i].points));
          CHECK(a[i].labels == b[i].labels);
        }
      });
}
