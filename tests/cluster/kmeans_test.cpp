// cairn::kmeans against scikit-learn 1.2.1 (tests/fixtures/kmeans, scripts/fixtures/kmeans_sklearn.py), against a
// brute-force Lloyd oracle written here from the documented rules, on hand cases (ties, duplicates, k = 1, k = n,
// an empty cluster), for every thread count, every copy of the assignment kernel, user point types and metrics,
// and bad input.
#include <cairn/cluster/kmeans.hpp>
#include <cairn/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/kernel_isas.hpp"
#include "support/messages.hpp"

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using cairn::testing::invalid_input_message;

// ---- the copies of the kernel ---------------------------------------------------------------------

const std::vector<cairn::detail::kernel_isa>& kmeans_kernel_isas() {
  static const auto tested = cairn::testing::kernel_isas_under_test("k-means");
  return tested;
}

#define KMEANS_FOR_EACH_KERNEL() CAIRN_TEST_FOR_EACH_KERNEL_ISA(kmeans_kernel_isas())

/// Forces the generic path: a lambda is not cairn::Euclidean.
const auto generic_euclidean = [](const auto& a, const auto& b) { return cairn::Euclidean{}(a, b); };

// ---- data -----------------------------------------------------------------------------------------

Matrix read_matrix(const std::string& name) {
  std::ifstream in(std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/kmeans/" + name);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  Matrix m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return m;
}

struct SklearnRun {
  std::string name, algorithm;
  double tol = 0;
  std::size_t max_iter = 0;
  bool weighted = false;
  double inertia = 0;
  std::size_t n_iter = 0;
  std::vector<std::size_t> labels;
  std::vector<double> centres;
};

std::vector<SklearnRun> sklearn_runs() {
  std::ifstream in(std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/kmeans/kmeans.txt");
  REQUIRE(in.good());
  std::vector<SklearnRun> runs;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ';');) f.push_back(cell);
    REQUIRE(f.size() == 9);
    SklearnRun r;
    r.name = f[0];
    r.algorithm = f[1];
    r.tol = std::stod(f[2]);
    r.max_iter = std::stoul(f[3]);
    r.weighted = f[4] == "1";
    r.inertia = std::stod(f[5]);
    r.n_iter = std::stoul(f[6]);
    std::stringstream labels(f[7]);
    for (std::size_t v; labels >> v;) r.labels.push_back(v);
    std::stringstream centres(f[8]);
    for (double v; centres >> v;) r.centres.push_back(v);
    runs.push_back(r);
  }
  return runs;
}

Matrix random_points(std::uint64_t seed, std::size_t n, std::size_t d, std::size_t blobs = 4) {
  cairn::Rng rng(seed);
  Matrix centre(static_cast<Eigen::Index>(blobs), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < centre.size(); ++i) centre.data()[i] = cairn::uniform_real(rng, -4.0, 4.0);
  Matrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const auto b = static_cast<Eigen::Index>(cairn::uniform_index(rng, blobs));
    for (Eigen::Index j = 0; j < x.cols(); ++j) x(i, j) = centre(b, j) + cairn::standard_normal(rng);
  }
  return x;
}

Matrix first_rows_as_centres(const Matrix& x, std::size_t k, std::size_t step = 1) {
  Matrix c(static_cast<Eigen::Index>(k), x.cols());
  for (std::size_t i = 0; i < k; ++i) c.row(static_cast<Eigen::Index>(i)) = x.row(static_cast<Eigen::Index>(i * step));
  return c;
}

// ---- the oracle -----------------------------------------------------------------------------------

/// Lloyd's iterations as docs/kmeans.md states them, written plainly (every pair every time, double).
cairn::KMeansResult oracle(const Matrix& x, Matrix centres, std::size_t max_iterations, double tol,
                           const std::vector<double>& w = {}) {
  const auto n = static_cast<std::size_t>(x.rows());
  const auto d = static_cast<std::size_t>(x.cols());
  const auto k = static_cast<std::size_t>(centres.rows());
  auto weight = [&](std::size_t i) { return w.empty() ? 1.0 : w[i]; };
  double absolute_tol = 0.0;
  if (tol > 0) {
    for (std::size_t j = 0; j < d; ++j) {
      const double mean = x.col(static_cast<Eigen::Index>(j)).mean();
      absolute_tol += (x.col(static_cast<Eigen::Index>(j)).array() - mean).square().sum() / static_cast<double>(n);
    }
    absolute_tol = tol * absolute_tol / static_cast<double>(d);
  }
  auto sq = [&](std::size_t i, const Matrix& c, std::size_t j) {
    return (x.row(static_cast<Eigen::Index>(i)) - c.row(static_cast<Eigen::Index>(j))).squaredNorm();
  };
  std::vector<std::size_t> labels(n, cairn::noise_label);
  auto assign = [&](const Matrix& c) {
    std::size_t changed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t best = 0;
      double least = sq(i, c, 0);
      for (std::size_t j = 1; j < k; ++j) {
        const double v = sq(i, c, j);
        if (v < least) {
          least = v;
          best = j;
        }
      }
      changed += labels[i] != best;
      labels[i] = best;
    }
    return changed;
  };
  cairn::KMeansResult result;
  bool strict = false;
  for (std::size_t it = 0; it < max_iterations; ++it) {
    const std::size_t changed = assign(centres);
    Matrix sums = Matrix::Zero(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(d));
    std::vector<double> mass(k, 0.0);
    std::vector<std::size_t> members(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      sums.row(static_cast<Eigen::Index>(labels[i])) += weight(i) * x.row(static_cast<Eigen::Index>(i));
      mass[labels[i]] += weight(i);
      if (weight(i) > 0) ++members[labels[i]];
    }
    // Empty clusters: farthest points from their own centre first (ties to the lower index), never a cluster's last.
    std::vector<std::size_t> order;
    std::vector<double> own(n);
    for (std::size_t i = 0; i < n; ++i) {
      own[i] = sq(i, centres, labels[i]);
      if (weight(i) > 0) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return own[a] > own[b]; });
    std::size_t next = 0;
    for (std::size_t e = 0; e < k; ++e) {
      if (mass[e] > 0) continue;
      while (next < order.size() && members[labels[order[next]]] < 2) ++next;
      if (next == order.size()) break;
      const std::size_t i = order[next++];
      --members[labels[i]];
      ++members[e];
      sums.row(static_cast<Eigen::Index>(labels[i])) -= weight(i) * x.row(static_cast<Eigen::Index>(i));
      mass[labels[i]] -= weight(i);
      sums.row(static_cast<Eigen::Index>(e)) = weight(i) * x.row(static_cast<Eigen::Index>(i));
      mass[e] = weight(i);
    }
    Matrix moved = centres;
    for (std::size_t c = 0; c < k; ++c)
      if (mass[c] > 0) moved.row(static_cast<Eigen::Index>(c)) = sums.row(static_cast<Eigen::Index>(c)) / mass[c];
    const double shift = (moved - centres).squaredNorm();
    centres = moved;
    result.iterations = it + 1;
    if (it > 0 && changed == 0) {
      strict = true;
      result.converged = true;
      break;
    }
    if (shift <= absolute_tol) {
      result.converged = true;
      break;
    }
  }
  if (!strict) assign(centres);
  result.labels = labels;
  result.centres = centres;
  for (std::size_t i = 0; i < n; ++i) result.inertia += weight(i) * sq(i, centres, labels[i]);
  return result;
}

void check_same(const cairn::KMeansResult& got, const cairn::KMeansResult& want, double rel = 1e-9) {
  CHECK(got.labels == want.labels);
  CHECK(got.iterations == want.iterations);
  CHECK(got.converged == want.converged);
  CHECK(got.inertia == Approx(want.inertia).epsilon(rel));
  REQUIRE(got.centres.rows() == want.centres.rows());
  CHECK((got.centres - want.centres).cwiseAbs().maxCoeff() <= rel * (1.0 + want.centres.cwiseAbs().maxCoeff()));
}

}  // namespace

// ---- scikit-learn -----------------------------------------------------------------------------------

TEST_CASE("kmeans from given centres equals scikit-learn 1.2.1 KMeans (lloyd and elkan) on its fixtures",
          "[kmeans][fixture]") {
  const auto runs = sklearn_runs();
  REQUIRE(runs.size() == 40);
  KMEANS_FOR_EACH_KERNEL();
  const auto algorithm =
      GENERATE(cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly, cairn::KMeansAlgorithm::elkan);
  for (const auto& run : runs) {
    INFO(run.name << " " << run.algorithm << " tol " << run.tol << " max_iter " << run.max_iter);
    const Matrix x = read_matrix(run.name + "_points.csv");
    const Matrix init = read_matrix(run.name + "_init.csv");
    std::vector<double> w;
    if (run.weighted) {
      const Matrix wm = read_matrix(run.name + "_weights.csv");
      w.assign(wm.data(), wm.data() + wm.size());
    }
    cairn::KMeansOptions options{
        .max_iterations = run.max_iter, .tolerance = run.tol, .algorithm = algorithm, .weights = w};
    const auto result = cairn::kmeans(x, init, options);
    CHECK(result.labels == run.labels);
    CHECK(result.iterations == run.n_iter);
    CHECK(result.inertia == Approx(run.inertia).epsilon(1e-9));
    double worst = 0.0;
    for (std::size_t e = 0; e < run.centres.size(); ++e) {
      worst = std::max(worst, std::fabs(result.centres.data()[e] - run.centres[e]) / (1.0 + std::fabs(run.centres[e])));
    }
    CHECK(worst <= 1e-9);
  }
}

// ---- the oracle -------------------------------------------------------------------------------------

TEST_CASE("kmeans equals the brute-force Lloyd oracle: fast and generic paths, both algorithms", "[kmeans][oracle]") {
  KMEANS_FOR_EACH_KERNEL();
  const auto algorithm =
      GENERATE(cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly, cairn::KMeansAlgorithm::elkan);
  for (const auto& [seed, n, d, k] : std::vector<std::array<std::size_t, 4>>{
           {1, 50, 2, 3}, {2, 300, 5, 8}, {3, 1000, 16, 16}, {4, 2500, 3, 20}, {5, 700, 33, 5}}) {
    INFO("seed " << seed << " n " << n << " d " << d << " k " << k);
    const Matrix x = random_points(seed, n, d, 6);
    const Matrix init = first_rows_as_centres(x, k, 2);
    const cairn::KMeansOptions options{.max_iterations = 100, .tolerance = 0.0, .algorithm = algorithm};
    // The oracles once per data set, not once per kernel and algorithm.
    static std::vector<std::pair<cairn::KMeansResult, cairn::KMeansResult>> oracles;
    if (oracles.size() < seed) oracles.emplace_back(oracle(x, init, 100, 0.0), oracle(x, init, 300, 1e-3));
    const auto& [want, want_tolerant] = oracles[seed - 1];
    check_same(cairn::kmeans(x, init, options), want);
    if (kernel_isa_under_test == kmeans_kernel_isas().front())
      check_same(cairn::kmeans(x, init, options, generic_euclidean), want);
    const auto tolerant = cairn::KMeansOptions{.tolerance = 1e-3, .algorithm = algorithm};
    check_same(cairn::kmeans(x, init, tolerant), want_tolerant);
  }
}

TEST_CASE("kmeans with sample weights equals the weighted oracle; integer weights equal repeated points",
          "[kmeans][weights]") {
  const Matrix x = random_points(11, 400, 3, 5);
  const Matrix init = first_rows_as_centres(x, 5);
  std::vector<double> w(400);
  cairn::Rng rng(3);
  for (auto& v : w) v = static_cast<double>(cairn::uniform_index(rng, 4));  // 0 … 3, zeros included
  const auto algorithm =
      GENERATE(cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly, cairn::KMeansAlgorithm::elkan);
  const auto result = cairn::kmeans(x, init, {.tolerance = 0.0, .algorithm = algorithm, .weights = w});
  check_same(result, oracle(x, init, 300, 0.0, w));
  // The same points repeated w_i times.
  std::vector<Eigen::Index> rows;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int r = 0; r < static_cast<int>(w[i]); ++r) rows.push_back(static_cast<Eigen::Index>(i));
  Matrix repeated(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t r = 0; r < rows.size(); ++r) repeated.row(static_cast<Eigen::Index>(r)) = x.row(rows[r]);
  const auto plain = cairn::kmeans(repeated, init, {.tolerance = 0.0, .algorithm = algorithm});
  CHECK(plain.inertia == Approx(result.inertia).epsilon(1e-12));
  CHECK((plain.centres - result.centres).cwiseAbs().maxCoeff() < 1e-12);
}

// ---- hand cases -------------------------------------------------------------------------------------

TEST_CASE("kmeans hand cases: two groups, k = 1, k = n, ties, duplicates, an empty cluster", "[kmeans][hand]") {
  const Matrix x{{0.0, 0.0}, {0.0, 1.0}, {10.0, 0.0}, {10.0, 1.0}};
  SECTION("two groups from two centres") {
    const Matrix init{{0.0, 0.0}, {10.0, 0.0}};
    const auto r = cairn::kmeans(x, init);
    CHECK(r.labels == std::vector<std::size_t>{0, 0, 1, 1});
    CHECK(r.centres(0, 1) == 0.5);
    CHECK(r.centres(1, 0) == 10.0);
    CHECK(r.inertia == 1.0);  // four points at distance 0.5
    CHECK(r.iterations == 2);
    CHECK(r.converged);
  }
  SECTION("k = 1: the mean, inertia the total scatter") {
    const auto r = cairn::kmeans(x, 1);
    CHECK(r.labels == std::vector<std::size_t>(4, 0));
    CHECK(r.centres(0, 0) == 5.0);
    CHECK(r.centres(0, 1) == 0.5);
    CHECK(r.inertia == 4 * 25.25);
  }
  SECTION("k = n: every point its own centre, inertia 0") {
    const auto r = cairn::kmeans(x, 4, {.restarts = 3});
    std::vector<std::size_t> sorted = r.labels;
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted == std::vector<std::size_t>{0, 1, 2, 3});
    CHECK(r.inertia == 0.0);
  }
  SECTION("a point equidistant from two centres goes to the lower centre index") {
    const Matrix line{{-1.0}, {0.0}, {1.0}};
    const Matrix init{{-1.0}, {1.0}};
    const auto r = cairn::kmeans(line, init, {.max_iterations = 1});
    CHECK(r.labels == std::vector<std::size_t>{0, 0, 1});
    const Matrix swapped{{1.0}, {-1.0}};
    CHECK(cairn::kmeans(line, swapped, {.max_iterations = 1}).labels == std::vector<std::size_t>{1, 0, 0});
  }
  SECTION("duplicate points and more clusters than distinct points") {
    const Matrix dup{{1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}};
    const auto r = cairn::kmeans(dup, 3, {.seed = 5});
    CHECK(r.inertia == 0.0);
    CHECK(r.labels[0] == r.labels[1]);
    CHECK(r.labels[1] == r.labels[2]);
    CHECK(r.labels[3] != r.labels[0]);
  }
  SECTION("an empty cluster takes the point farthest from its centre") {
    const Matrix line{{0.0}, {1.0}, {2.0}, {9.0}};
    const Matrix init{{1.0}, {100.0}};
    // First assignment: all to centre 0 (mean 3); centre 1 is empty and takes the point farthest from centre 0
    // at x = 1, which is x = 9 (distance 8).
    const auto r = cairn::kmeans(line, init, {.max_iterations = 1});
    CHECK(r.centres(1, 0) == 9.0);
    CHECK(r.centres(0, 0) == 1.0);
    CHECK(r.labels == std::vector<std::size_t>{0, 0, 0, 1});
    CHECK_FALSE(r.converged);
  }
}

TEST_CASE("kmeans++ seeding: seeded, deterministic, restarts keep the least inertia", "[kmeans][init]") {
  const Matrix x = random_points(21, 600, 4, 6);
  const auto a = cairn::kmeans(x, 6, {.seed = 9});
  const auto b = cairn::kmeans(x, 6, {.seed = 9});
  CHECK(a.labels == b.labels);
  CHECK(a.inertia == b.inertia);
  const auto many = cairn::kmeans(x, 6, {.restarts = 6, .seed = 9});
  CHECK(many.inertia <= a.inertia);
  double least = std::numeric_limits<double>::infinity();
  for (std::uint64_t r = 0; r < 6; ++r) {
    // Each restart alone: the same stream as restart r of the multi-restart call.
    cairn::Rng rng = cairn::Rng::stream(9, r);
    const auto& view = cairn::points(x);
    cairn::detail::EuclideanKMeansSpace<double> space(view.data(), view.point_stride(), 600, 4,
                                                      cairn::detail::active_kernel_isa());
    const auto start = cairn::detail::kmeans_plus_plus(space, 6, nullptr, rng, 0);
    for (Eigen::Index c = 0; c < start.rows(); ++c) {  // every seed is a data point, and no point is chosen twice
      std::size_t matches = 0;
      for (Eigen::Index i = 0; i < x.rows(); ++i) matches += x.row(i) == start.row(c);
      CHECK(matches == 1);
      for (Eigen::Index e = 0; e < c; ++e) CHECK(start.row(e) != start.row(c));
    }
    least = std::min(least, cairn::kmeans(x, start).inertia);
  }
  CHECK(many.inertia == least);
}

TEST_CASE("kmeans elkan gives Lloyd's result bit for bit: low and high k, ties, duplicates, empty clusters, float",
          "[kmeans][elkan]") {
  KMEANS_FOR_EACH_KERNEL();
  // (seed, n, d, k, blobs): few centres on clustered data, many centres (most bounds prune centre by centre), many
  // more centres than blobs (near ties between centres), and integer points (exact ties, duplicates).
  for (const auto& [seed, n, d, k, blobs] : std::vector<std::array<std::size_t, 5>>{
           {61, 3000, 8, 4, 4}, {62, 3000, 8, 64, 20}, {63, 2000, 3, 40, 3}, {64, 1500, 2, 25, 5}}) {
    INFO("seed " << seed << " n " << n << " d " << d << " k " << k);
    Matrix x = random_points(seed, n, d, blobs);
    if (seed == 64) x = (x * 1.5).array().round().matrix();  // a small integer grid: ties and duplicates
    const Matrix init = first_rows_as_centres(x, k, 3);
    for (const double tolerance : {0.0, 1e-4}) {
      const cairn::KMeansOptions lloyd{.tolerance = tolerance, .algorithm = cairn::KMeansAlgorithm::lloyd};
      cairn::KMeansOptions elkan = lloyd;
      elkan.algorithm = cairn::KMeansAlgorithm::elkan;
      const auto want = cairn::kmeans(x, init, lloyd);
      const auto got = cairn::kmeans(x, init, elkan);
      CHECK(got.algorithm == cairn::KMeansAlgorithm::elkan);
      CHECK(got.labels == want.labels);
      CHECK(got.centres == want.centres);
      CHECK(got.inertia == want.inertia);
      CHECK(got.iterations == want.iterations);
      CHECK(got.converged == want.converged);
      const FloatMatrix xf = x.cast<float>();
      const auto want_f = cairn::kmeans(xf, init, lloyd);
      const auto got_f = cairn::kmeans(xf, init, elkan);
      CHECK(got_f.labels == want_f.labels);
      CHECK(got_f.centres == want_f.centres);
      CHECK(got_f.iterations == want_f.iterations);
    }
  }
  // Centres that start on top of each other and far away: empty clusters are refilled, and their moves feed the
  // bounds.
  const Matrix x = random_points(65, 800, 4, 3);
  Matrix init = first_rows_as_centres(x, 12);
  for (Eigen::Index c = 6; c < 12; ++c) init.row(c) = init.row(0);
  init.row(11).setConstant(1e3);
  const auto want = cairn::kmeans(x, init, {.tolerance = 0.0, .algorithm = cairn::KMeansAlgorithm::lloyd});
  const auto got = cairn::kmeans(x, init, {.tolerance = 0.0, .algorithm = cairn::KMeansAlgorithm::elkan});
  CHECK(got.labels == want.labels);
  CHECK(got.centres == want.centres);
  CHECK(got.iterations == want.iterations);
  // Any metric but Euclidean runs Lloyd.
  CHECK(cairn::kmeans(x, init, {.algorithm = cairn::KMeansAlgorithm::elkan}, cairn::L1{}).algorithm ==
        cairn::KMeansAlgorithm::lloyd);
}

TEST_CASE("kmeans results do not depend on the thread count", "[kmeans][threads]") {
  const Matrix x = random_points(31, 5000, 8, 10);
  const auto algorithm =
      GENERATE(cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly, cairn::KMeansAlgorithm::elkan);
  const auto one = cairn::kmeans(x, 10, {.restarts = 2, .algorithm = algorithm, .seed = 4, .threads = {1}});
  for (int t : {2, 3, 0}) {
    const auto many = cairn::kmeans(x, 10, {.restarts = 2, .algorithm = algorithm, .seed = 4, .threads = {t}});
    CHECK(many.labels == one.labels);
    CHECK(many.inertia == one.inertia);
    CHECK(many.centres == one.centres);
    CHECK(many.iterations == one.iterations);
  }
}

TEST_CASE("kmeans on float data: the float kernel agrees with the double oracle", "[kmeans][float]") {
  KMEANS_FOR_EACH_KERNEL();
  const Matrix x = random_points(41, 2000, 6, 5);
  const FloatMatrix xf = x.cast<float>();
  const Matrix back = xf.cast<double>();
  const Matrix init = first_rows_as_centres(back, 5);
  const auto algorithm =
      GENERATE(cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly, cairn::KMeansAlgorithm::elkan);
  const auto r = cairn::kmeans(xf, init, {.tolerance = 0.0, .algorithm = algorithm});
  const auto want = oracle(back, init, 300, 0.0);
  CHECK(r.labels == want.labels);
  CHECK(r.inertia == Approx(want.inertia).epsilon(1e-5));
  const auto lloyd = cairn::kmeans(xf, init, {.tolerance = 0.0, .algorithm = cairn::KMeansAlgorithm::lloyd});
  CHECK(r.labels == lloyd.labels);
  CHECK(r.inertia == lloyd.inertia);
}

// ---- point types and metrics ------------------------------------------------------------------------

namespace kmeans_test {
struct Sample {
  double u, v, w;
};
}  // namespace kmeans_test
CAIRN_REGISTER_POINT(kmeans_test::Sample, double, u, v, w)

TEST_CASE("kmeans on user point types, ranges, column-major matrices and a user metric", "[kmeans][types]") {
  const Matrix x = random_points(51, 300, 3, 4);
  const Matrix init = first_rows_as_centres(x, 4, 3);
  const auto want = oracle(x, init, 300, 0.0);
  std::vector<kmeans_test::Sample> samples;
  std::vector<std::array<double, 3>> arrays;
  std::vector<std::vector<double>> vectors;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    samples.push_back({x(i, 0), x(i, 1), x(i, 2)});
    arrays.push_back({x(i, 0), x(i, 1), x(i, 2)});
    vectors.push_back({x(i, 0), x(i, 1), x(i, 2)});
  }
  const Eigen::MatrixXd column_major = x;
  const cairn::KMeansOptions options{.tolerance = 0.0};
  check_same(cairn::kmeans(samples, init, options), want);
  check_same(cairn::kmeans(arrays, init, options), want);
  check_same(cairn::kmeans(vectors, init, options), want);
  check_same(cairn::kmeans(column_major, init, options), want);
  // A user metric: L1. Assignment by L1, centres still means, inertia Σ δ².
  const auto l1 = cairn::kmeans(x, init, {.tolerance = 0.0}, cairn::L1{});
  CHECK(l1.algorithm == cairn::KMeansAlgorithm::lloyd);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const std::size_t a = l1.labels[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < 4; ++c) {
      CHECK((x.row(i) - l1.centres.row(static_cast<Eigen::Index>(a))).lpNorm<1>() <=
            (x.row(i) - l1.centres.row(c)).lpNorm<1>());
    }
  }
  double inertia = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double v =
        (x.row(i) - l1.centres.row(static_cast<Eigen::Index>(l1.labels[static_cast<std::size_t>(i)]))).lpNorm<1>();
    inertia += v * v;
  }
  CHECK(l1.inertia == Approx(inertia).epsilon(1e-12));
}

TEST_CASE("kmeans_predict reproduces the labels and assigns new points", "[kmeans][predict]") {
  KMEANS_FOR_EACH_KERNEL();
  const Matrix x = random_points(61, 800, 5, 4);
  const auto r = cairn::kmeans(x, 4, {.seed = 2});
  CHECK(cairn::kmeans_predict(x, r) == r.labels);
  CHECK(cairn::kmeans_predict(x, r.centres, generic_euclidean) == r.labels);
  const Matrix fresh = random_points(62, 50, 5, 4);
  const auto labels = cairn::kmeans_predict(fresh, r);
  for (Eigen::Index i = 0; i < fresh.rows(); ++i) {
    const std::size_t a = labels[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < 4; ++c)
      CHECK((fresh.row(i) - r.centres.row(static_cast<Eigen::Index>(a))).squaredNorm() <=
            (fresh.row(i) - r.centres.row(c)).squaredNorm());
  }
}

// ---- bad input --------------------------------------------------------------------------------------

TEST_CASE("kmeans rejects bad input with the library's messages", "[kmeans][errors]") {
  const Matrix x{{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}};
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 0); }) == "cairn::kmeans: k = 0: must be at least 1");
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 4); }) ==
        "cairn::kmeans: k = 4: must not exceed points.size() = 3");
  Matrix bad = x;
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { cairn::kmeans(bad, 2); }) == "cairn::kmeans: points[1][1] = nan: must be finite");
  bad(1, 1) = std::numeric_limits<double>::infinity();
  CHECK(invalid_input_message([&] { cairn::kmeans(bad, 2); }) == "cairn::kmeans: points[1][1] = inf: must be finite");
  const Matrix none(0, 2);
  CHECK(invalid_input_message([&] { cairn::kmeans(none, 1); }) ==
        "cairn::kmeans: points.size() = 0: needs at least 1 point");
  const std::vector<double> short_weights{1.0, 2.0};
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.weights = short_weights}); }) ==
        "cairn::kmeans: options.weights.size() = 2: must equal points.size() = 3");
  const std::vector<double> negative{1.0, -2.0, 1.0};
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.weights = negative}); }) ==
        "cairn::kmeans: options.weights[1] = -2: must be finite and >= 0");
  const std::vector<double> zeros{0.0, 0.0, 0.0};
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.weights = zeros}); }) ==
        "cairn::kmeans: options.weights: must not all be 0");
  const Matrix wrong_dimension{{0.0, 0.0, 0.0}};
  CHECK(invalid_input_message([&] { cairn::kmeans(x, wrong_dimension); }) ==
        "cairn::kmeans: initial_centres.cols() = 3: must equal the points' dimension 2");
  const Matrix too_many = Matrix::Zero(4, 2);
  CHECK(invalid_input_message([&] { cairn::kmeans(x, too_many); }) ==
        "cairn::kmeans: initial_centres.rows() = 4: must not exceed points.size() = 3");
  Matrix nan_centre = Matrix::Zero(1, 2);
  nan_centre(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { cairn::kmeans(x, nan_centre); }) ==
        "cairn::kmeans: initial_centres(0, 1) = nan: must be finite");
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.max_iterations = 0}); }) ==
        "cairn::kmeans: options.max_iterations = 0: must be at least 1");
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.tolerance = -1.0}); }) ==
        "cairn::kmeans: options.tolerance = -1: must be finite and >= 0");
  CHECK(invalid_input_message([&] { cairn::kmeans(x, 2, {.restarts = 0}); }) ==
        "cairn::kmeans: options.restarts = 0: must be at least 1");
  CHECK(invalid_input_message([&] { cairn::kmeans_predict(x, wrong_dimension); }) ==
        "cairn::kmeans_predict: centres.cols() = 3: must equal the points' dimension 2");
}

// ---- the kernel itself ------------------------------------------------------------------------------

TEST_CASE("squared_distances_to_centres: every copy against a plain loop, partial panels and odd row counts",
          "[kmeans][kernel]") {
  KMEANS_FOR_EACH_KERNEL();
  cairn::Rng rng(71);
  for (const auto& shape : std::vector<std::array<std::size_t, 3>>{
           {1, 1, 1}, {3, 2, 5}, {17, 7, 16}, {37, 16, 33}, {64, 3, 48}, {9, 40, 17}}) {
    const std::size_t rows = shape[0], d = shape[1], k = shape[2];
    INFO("rows " << rows << " d " << d << " k " << k);
    std::vector<double> x(rows * d), c(k * d);
    // Integers: every squared distance is exact in double, so each copy must match the loop bit for bit.
    for (auto& v : x) v = static_cast<double>(cairn::uniform_index(rng, 21)) - 10.0;
    for (auto& v : c) v = static_cast<double>(cairn::uniform_index(rng, 21)) - 10.0;
    const auto packed =
        cairn::detail::pack_centres<double>(k, d, [&](std::size_t i, std::size_t j) { return c[i * d + j]; });
    const std::size_t panels = cairn::block_count(k, cairn::detail::centre_lanes);
    std::vector<const double*> row(rows);
    for (std::size_t r = 0; r < rows; ++r) row[r] = x.data() + r * d;
    for (std::size_t p0 = 0; p0 < panels; ++p0) {
      const std::size_t stride = (panels - p0) * cairn::detail::centre_lanes;
      std::vector<double> out(rows * stride, -1.0);
      cairn::detail::squared_distances_to_centres<double>(kernel_isa_under_test, row.data(), rows, d, packed.data(), p0,
                                                          panels, out.data(), stride);
      for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t j = p0 * cairn::detail::centre_lanes; j < k; ++j) {
          double want = 0;
          for (std::size_t e = 0; e < d; ++e) want += (c[j * d + e] - x[r * d + e]) * (c[j * d + e] - x[r * d + e]);
          CHECK(out[r * stride + j - p0 * cairn::detail::centre_lanes] == want);
        }
      }
    }
    // float: the same integers, exact in float too.
    std::vector<float> xf(x.begin(), x.end());
    const auto packed_f =
        cairn::detail::pack_centres<float>(k, d, [&](std::size_t i, std::size_t j) { return c[i * d + j]; });
    std::vector<const float*> row_f(rows);
    for (std::size_t r = 0; r < rows; ++r) row_f[r] = xf.data() + r * d;
    const std::size_t stride = panels * cairn::detail::centre_lanes;
    std::vector<float> out_f(rows * stride);
    cairn::detail::squared_distances_to_centres<float>(kernel_isa_under_test, row_f.data(), rows, d, packed_f.data(), 0,
                                                       panels, out_f.data(), stride);
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t j = 0; j < k; ++j) {
        double want = 0;
        for (std::size_t e = 0; e < d; ++e) want += (c[j * d + e] - x[r * d + e]) * (c[j * d + e] - x[r * d + e]);
        CHECK(static_cast<double>(out_f[r * stride + j]) == want);
      }
    }
  }
}
