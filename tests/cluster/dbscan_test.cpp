// DBSCAN against oracles: ε-neighbourhoods by brute force, labels by a literal transcription of scikit-learn
// 1.2.1's depth-first expansion (dbscan_inner) over those neighbourhoods, every copy of the kernels forced in turn;
// fixtures from scikit-learn 1.2.1 (scripts/fixtures/dbscan_sklearn.py); hand cases; thread counts; user point
// types and metrics; precomputed matrices; bad input with the library's messages.
#include <cairn/cluster/dbscan.hpp>
#include <cairn/core.hpp>

#include <Eigen/Core>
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

using cairn::noise_label;
using Labels = std::vector<cairn::cluster_label>;

// ---- the copies of the kernels ----------------------------------------------------------------------

const std::vector<cairn::detail::kernel_isa>& dbscan_kernel_isas() {
  static const auto tested = cairn::testing::kernel_isas_under_test("dbscan");
  return tested;
}

#define FOR_EACH_DBSCAN_KERNEL() CAIRN_TEST_FOR_EACH_KERNEL_ISA(dbscan_kernel_isas())

// ---- data and oracles -----------------------------------------------------------------------------

/// n integer points in [0, range)^d (exact squared distances in float and double), seeded, as a row-major matrix.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> integer_points(std::uint64_t seed, std::size_t n,
                                                                                 std::size_t d, std::uint64_t range) {
  cairn::Rng rng(seed);
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(static_cast<Eigen::Index>(n),
                                                                      static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) = static_cast<T>(cairn::uniform_index(rng, range));
  }
  return x;
}

/// Brute-force neighbourhoods: j with Σ (x_i − x_j)² ≤ ε² in double (exact for small integers), ascending.
template <class M>
std::vector<std::vector<std::size_t>> brute_neighbourhoods(const M& x, double epsilon) {
  const auto n = static_cast<std::size_t>(x.rows());
  std::vector<std::vector<std::size_t>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      double s = 0;
      for (Eigen::Index k = 0; k < x.cols(); ++k) {
        const double diff = static_cast<double>(x(static_cast<Eigen::Index>(i), k)) -
                            static_cast<double>(x(static_cast<Eigen::Index>(j), k));
        s += diff * diff;
      }
      if (std::sqrt(s) <= epsilon) out[i].push_back(j);
    }
  }
  return out;
}

/// scikit-learn 1.2.1's dbscan_inner, transcribed: the outer loop over points in index order, a depth-first
/// expansion with an explicit stack from every unlabelled core point, border points labelled but not expanded.
Labels sklearn_labels(const std::vector<std::vector<std::size_t>>& neighbourhoods, std::size_t min_points) {
  const std::size_t n = neighbourhoods.size();
  std::vector<bool> core(n);
  for (std::size_t i = 0; i < n; ++i) core[i] = neighbourhoods[i].size() >= min_points;
  Labels labels(n, noise_label);
  std::size_t label = 0;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (labels[start] != noise_label || !core[start]) continue;
    std::size_t i = start;
    for (;;) {
      if (labels[i] == noise_label) {
        labels[i] = label;
        if (core[i]) {
          for (const std::size_t v : neighbourhoods[i]) {
            if (labels[v] == noise_label) stack.push_back(v);
          }
        }
      }
      if (stack.empty()) break;
      i = stack.back();
      stack.pop_back();
    }
    ++label;
  }
  return labels;
}

std::vector<std::vector<std::size_t>> as_lists(const cairn::EpsilonNeighbourhoods& nb) {
  std::vector<std::vector<std::size_t>> out(nb.size());
  for (std::size_t i = 0; i < nb.size(); ++i) out[i].assign(nb.of(i).begin(), nb.of(i).end());
  return out;
}

/// A metric the fast path does not recognise (the generic path), same values as cairn::Euclidean.
struct WrappedEuclidean {
  template <class A, class B>
  double operator()(const A& a, const B& b) const {
    return cairn::Euclidean{}(a, b);
  }
};

}  // namespace

TEST_CASE("dbscan: neighbourhoods and labels equal the brute-force oracle on every kernel copy", "[dbscan]") {
  FOR_EACH_DBSCAN_KERNEL();
  struct Case {
    std::size_t n, d;
    std::uint64_t range;
    double epsilon;
    std::size_t min_points;
  };
  // ε = 5 and 3 hit integer distances exactly (3-4-5, 0-0-3): the "≤" boundary is exercised.
  const Case c = GENERATE(Case{300, 2, 60, 3.0, 4}, Case{257, 3, 20, 2.0, 5}, Case{200, 5, 6, 3.0, 6},
                          Case{190, 16, 3, 3.0, 8}, Case{33, 17, 3, 5.0, 3}, Case{1, 4, 3, 1.0, 1});
  INFO("n = " << c.n << ", d = " << c.d << ", eps = " << c.epsilon << ", min_points = " << c.min_points);
  const auto xd = integer_points<double>(42 + c.n, c.n, c.d, c.range);
  const auto expected_nb = brute_neighbourhoods(xd, c.epsilon);
  const Labels expected = sklearn_labels(expected_nb, c.min_points);
  const cairn::DbscanOptions options{c.epsilon, c.min_points, {}};
  SECTION("double, fast path") {
    CHECK(as_lists(cairn::epsilon_neighbourhoods(xd, c.epsilon)) == expected_nb);
    CHECK(cairn::dbscan(xd, options).labels == expected);
  }
  SECTION("float, fast path") {
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xf = xd.cast<float>();
    CHECK(as_lists(cairn::epsilon_neighbourhoods(xf, c.epsilon)) == expected_nb);
    CHECK(cairn::dbscan(xf, options).labels == expected);
  }
  SECTION("blocked kernel at low dimension (the grid bypassed)") {
    const auto pairs = cairn::detail::run_range_pairs<double>(cairn::detail::active_kernel_isa(), cairn::points(xd),
                                                              cairn::detail::squared_limit(c.epsilon), 1);
    CHECK(as_lists(cairn::detail::neighbourhoods_from_pairs(c.n, pairs)) == expected_nb);
  }
  SECTION("squared Euclidean with ε²") {
    CHECK(cairn::dbscan(xd, {c.epsilon * c.epsilon, c.min_points, {}}, cairn::SquaredEuclidean{}).labels == expected);
  }
  SECTION("generic path") { CHECK(cairn::dbscan(xd, options, WrappedEuclidean{}).labels == expected); }
  SECTION("column-major storage and an expression") {
    const Eigen::MatrixXd col = xd;
    CHECK(cairn::dbscan(col, options).labels == expected);
    CHECK(cairn::dbscan(col * 1.0, options).labels == expected);
  }
}

TEST_CASE("dbscan: the projection sweep skips only pairs beyond epsilon (pairs exactly at the bound kept)",
          "[dbscan]") {
  FOR_EACH_DBSCAN_KERNEL();
  // Integer points strung along a long diagonal (the sweep direction), neighbours along it exactly ε = 5 apart
  // (3-4-5 steps), so projections of neighbour pairs differ by about ε and most panels lie beyond reach.
  const std::size_t d = GENERATE(4, 9, 16);
  const std::size_t n = 600;
  cairn::Rng rng(2024 + d);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(static_cast<Eigen::Index>(n),
                                                                           static_cast<Eigen::Index>(d));
  for (std::size_t i = 0; i < n; ++i) {
    const auto step = static_cast<double>(i / 2);  // two points per step: duplicates and near-duplicates too
    for (std::size_t k = 0; k < d; ++k) {
      double v = k == 0 ? 3.0 * step : k == 1 ? 4.0 * step : 0.0;
      if (i % 2 == 1 && k == 2) v += static_cast<double>(cairn::uniform_index(rng, 2));
      x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = v;
    }
  }
  const double epsilon = 5.0;
  const auto order = cairn::detail::projection_order(cairn::points(x), cairn::detail::squared_limit(epsilon),
                                                     std::numeric_limits<double>::epsilon());
  REQUIRE(std::isfinite(order.reach));
  CHECK(order.key.back() - order.key.front() > 20.0 * order.reach);  // the sweep prunes here
  const auto expected_nb = brute_neighbourhoods(x, epsilon);
  CHECK(as_lists(cairn::epsilon_neighbourhoods(x, epsilon)) == expected_nb);
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xf = x.cast<float>();
  CHECK(as_lists(cairn::epsilon_neighbourhoods(xf, epsilon)) == expected_nb);
  CHECK(cairn::dbscan(x, {epsilon, 3, {}}).labels == sklearn_labels(expected_nb, 3));
  CHECK(cairn::dbscan(x, {epsilon, 3, {2}}).labels == sklearn_labels(expected_nb, 3));
}

TEST_CASE("dbscan: real-valued data, fast path against the generic path and the oracle", "[dbscan]") {
  FOR_EACH_DBSCAN_KERNEL();
  const std::size_t d = GENERATE(2, 8, 16);
  cairn::Rng rng(7 + d);
  const std::size_t n = 400;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(n, d);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double centre = static_cast<double>(i % 4) * 8.0;
    for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) = cairn::normal(rng, centre, 1.0);
  }
  const double epsilon = d == 2 ? 0.45 : d == 8 ? 2.6 : 4.2;
  const auto nb = brute_neighbourhoods(x, epsilon);
  // No pair within 1e-9 of ε: then rounding differences (fused or not) cannot move a pair across it.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double dij = (x.row(static_cast<Eigen::Index>(i)) - x.row(static_cast<Eigen::Index>(j))).norm();
      REQUIRE(std::abs(dij - epsilon) > 1e-9);
    }
  }
  const auto fast = cairn::dbscan(x, {epsilon, 5, {}});
  const auto generic = cairn::dbscan(x, {epsilon, 5, {}}, WrappedEuclidean{});
  CHECK(fast.labels == sklearn_labels(nb, 5));
  CHECK(fast.labels == generic.labels);
  CHECK(fast.clusters >= 2);
  INFO("clusters " << fast.clusters << " noise " << fast.noise);
  CHECK(fast.noise > 0);
}

TEST_CASE("dbscan: the border rule is scikit-learn's (lowest-numbered cluster among core neighbours)", "[dbscan]") {
  // On a line, ε = 1, min_points 4: cluster 0 = {0, 1, 2, 7, 9} around 13 … 14.5 (least core index 0), cluster 1 =
  // {3, 4, 5, 8} around 10 … 11. Point 6 at 12 has 3 neighbours (5, 6, 7): a border point of both clusters. Its
  // first core neighbour by index is 5 (cluster 1), but scikit-learn 1.2.1 expands cluster 0 first and gives it 0
  // (checked with scikit-learn: labels [0 0 0 1 1 1 0 0 1 0]).
  Eigen::MatrixXd y(10, 1);
  y << 14.0, 14.5, 13.6, 10, 10.5, 11, 12, 13.0, 10.25, 14.2;
  const auto r = cairn::dbscan(y, {1.0, 4, {}});
  CHECK(r.labels == Labels{0, 0, 0, 1, 1, 1, 0, 0, 1, 0});
  CHECK(r.core == std::vector<std::uint8_t>{1, 1, 1, 1, 1, 1, 0, 1, 1, 1});
  CHECK(r.labels == sklearn_labels(brute_neighbourhoods(y, 1.0), 4));
  // Renumbered so that the cluster at 10 … 11 holds index 0: the border point follows the numbering.
  Eigen::MatrixXd z(10, 1);
  z << 10.0, 14.5, 13.6, 14.0, 10.5, 11, 12, 13.0, 10.25, 14.2;
  const auto s = cairn::dbscan(z, {1.0, 4, {}});
  CHECK(s.labels[6] == 0);
  CHECK(s.labels[7] == 1);
}

TEST_CASE("dbscan: hand cases", "[dbscan]") {
  SECTION("n = 1") {
    Eigen::MatrixXd x(1, 3);
    x << 1, 2, 3;
    CHECK(cairn::dbscan(x, {0.5, 1, {}}).labels == Labels{0});
    const auto r = cairn::dbscan(x, {0.5, 2, {}});
    CHECK(r.labels == Labels{noise_label});
    CHECK(r.noise == 1);
    CHECK(r.clusters == 0);
  }
  SECTION("all points noise") {
    const auto x = integer_points<double>(3, 50, 2, 1000);
    const auto r = cairn::dbscan(x, {0.5, 2, {}});
    CHECK(r.clusters == 0);
    CHECK(r.noise == 50);
    CHECK(r.core_points == 0);
  }
  SECTION("ε = 0: only duplicates are neighbours") {
    Eigen::MatrixXd x(6, 2);
    x << 0, 0, 1, 1, 0, 0, 2, 2, 1, 1, 0, 0;
    const auto r = cairn::dbscan(x, {0.0, 2, {}});
    CHECK(r.labels == Labels{0, 1, 0, noise_label, 1, 0});
    CHECK(r.neighbours == std::vector<std::size_t>{3, 2, 3, 1, 2, 3});
    Eigen::MatrixXd x16 = Eigen::MatrixXd::Zero(6, 16);
    x16.leftCols(2) = x;
    CHECK(cairn::dbscan(x16, {0.0, 2, {}}).labels == r.labels);
  }
  SECTION("duplicate points and ties at exactly ε") {
    Eigen::MatrixXd x(5, 2);
    x << 0, 0, 0, 0, 3, 4, 3, 4, 6, 8;  // |p0 p2| = 5, |p2 p4| = 5
    const auto r = cairn::dbscan(x, {5.0, 4, {}});
    // p0: {0,1,2,3} core; p2: {0,1,2,3,4} core; p4: {2,3,4} border.
    CHECK(r.labels == Labels{0, 0, 0, 0, 0});
    CHECK(r.core == std::vector<std::uint8_t>{1, 1, 1, 1, 0});
    const auto below = cairn::dbscan(x, {std::nextafter(5.0, 0.0), 2, {}});
    CHECK(below.labels == Labels{0, 0, 1, 1, noise_label});
  }
  SECTION("min_points 1: every point is a core point") {
    const auto x = integer_points<double>(5, 40, 2, 100);
    const auto r = cairn::dbscan(x, {0.5, 1, {}});
    CHECK(r.core_points == 40);
    CHECK(r.noise == 0);
  }
}

TEST_CASE("dbscan: the result does not depend on the thread count", "[dbscan]") {
  const std::size_t d = GENERATE(2, 16);
  // Eight Gaussian blobs (centres in [0, 40)^d, sd 1) and 10 % uniform noise, in float.
  cairn::Rng rng(99 + d);
  const std::size_t n = 3000;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(n, d);
  Eigen::MatrixXd centres(8, d);
  for (Eigen::Index c = 0; c < 8; ++c) {
    for (Eigen::Index k = 0; k < centres.cols(); ++k) centres(c, k) = cairn::uniform_real(rng, 0, 40);
  }
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const bool noise = cairn::uniform01(rng) < 0.1;
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      x(i, k) =
          static_cast<float>(noise ? cairn::uniform_real(rng, 0, 40) : cairn::normal(rng, centres(i % 8, k), 1.0));
    }
  }
  const double epsilon = d == 2 ? 0.4 : 4.0;
  const auto one = cairn::dbscan(x, {epsilon, 6, cairn::Threads{1}});
  const auto two = cairn::dbscan(x, {epsilon, 6, cairn::Threads{2}});
  const auto all = cairn::dbscan(x, {epsilon, 6, cairn::Threads{0}});
  CHECK(one.labels == two.labels);
  CHECK(one.labels == all.labels);
  INFO("clusters " << one.clusters << ", noise " << one.noise);
  CHECK(one.clusters > 1);
  CHECK(one.noise > 0);
  const auto n1 = cairn::epsilon_neighbourhoods(x, epsilon, cairn::Euclidean{}, cairn::Threads{1});
  const auto n2 = cairn::epsilon_neighbourhoods(x, epsilon, cairn::Euclidean{}, cairn::Threads{2});
  CHECK(n1.index == n2.index);
}

namespace {
struct Landmark {
  std::string name;
  double x, y;
};
/// A user metric on a user type: Chebyshev (L∞) distance.
struct Chebyshev {
  double operator()(const Landmark& a, const Landmark& b) const {
    return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
  }
};
}  // namespace

TEST_CASE("dbscan: user point types and a user metric", "[dbscan]") {
  std::vector<Landmark> marks{{"a", 0, 0}, {"b", 0.9, 0.9}, {"c", 1.8, 0}, {"d", 5, 5}, {"e", 5.5, 5}, {"f", 9, 9}};
  const auto r = cairn::dbscan(marks, {1.0, 2, {}}, Chebyshev{});
  CHECK(r.labels == Labels{0, 0, 0, 1, 1, noise_label});
  // The same through a precomputed matrix and a condensed vector.
  Eigen::MatrixXd m(6, 6);
  std::vector<double> condensed;
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = Chebyshev{}(marks[i], marks[j]);
    for (std::size_t j = i + 1; j < 6; ++j) condensed.push_back(Chebyshev{}(marks[i], marks[j]));
  }
  CHECK(cairn::dbscan_precomputed(m, {1.0, 2, {}}).labels == r.labels);
  CHECK(cairn::dbscan_condensed(condensed, {1.0, 2, {}}).labels == r.labels);
  const Eigen::MatrixXf mf = m.cast<float>();
  CHECK(cairn::dbscan_precomputed(mf, {1.0, 2, {}}).labels == r.labels);
}

TEST_CASE("dbscan: precomputed distances equal the point path", "[dbscan]") {
  const auto x = integer_points<double>(11, 120, 3, 12);
  Eigen::MatrixXd m(120, 120);
  for (Eigen::Index i = 0; i < 120; ++i) {
    for (Eigen::Index j = 0; j < 120; ++j) m(i, j) = (x.row(i) - x.row(j)).norm();
  }
  CHECK(cairn::dbscan_precomputed(m, {2.0, 5, {}}).labels == cairn::dbscan(x, {2.0, 5, {}}).labels);
}

namespace {

/// Rows of a fixture CSV (comment lines starting with '#' skipped).
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("dbscan: scikit-learn 1.2.1 fixtures", "[dbscan]") {
  // scripts/fixtures/dbscan_sklearn.py: each file holds eps, min_samples on its first data row, then rows of
  // coordinates followed by scikit-learn's label (−1 noise) and core flag.
  const std::string name = GENERATE("blobs_2d", "blobs_16d", "anisotropic_3d", "ties_2d");
  INFO(name);
  const auto rows = read_csv(std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/dbscan/" + name + ".csv");
  REQUIRE(rows.size() >= 2);
  const double epsilon = rows[0][0];
  const auto min_points = static_cast<std::size_t>(rows[0][1]);
  const std::size_t n = rows.size() - 1;
  const std::size_t d = rows[1].size() - 2;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(n, d);
  Labels expected(n);
  std::vector<std::uint8_t> core(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < d; ++k) x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i + 1][k];
    const double label = rows[i + 1][d];
    expected[i] = label < 0 ? noise_label : static_cast<std::size_t>(label);
    core[i] = static_cast<std::uint8_t>(rows[i + 1][d + 1]);
  }
  FOR_EACH_DBSCAN_KERNEL();
  const auto r = cairn::dbscan(x, {epsilon, min_points, {}});
  CHECK(r.labels == expected);
  CHECK(r.core == core);
  CHECK(cairn::dbscan(x, {epsilon, min_points, {}}, WrappedEuclidean{}).labels == expected);
}

TEST_CASE("dbscan: bad input", "[dbscan]") {
  using cairn::testing::invalid_input_message;
  Eigen::MatrixXd x(3, 2);
  x << 0, 0, 1, 1, 2, 2;
  CHECK(invalid_input_message([&] {
          cairn::dbscan(x, {-1.0, 2, {}});
        }) == "cairn::dbscan: options.epsilon = -1: must be finite and >= 0");
  CHECK(invalid_input_message([&] {
          cairn::dbscan(x, {std::nan(""), 2, {}});
        }) == "cairn::dbscan: options.epsilon = nan: must be finite and >= 0");
  CHECK(invalid_input_message([&] {
          cairn::dbscan(x, {1.0, 0, {}});
        }) == "cairn::dbscan: options.min_points = 0: must be >= 1");
  CHECK(invalid_input_message([&] {
          cairn::dbscan(x, {1.0, 2, cairn::Threads{-1}});
        }) == "cairn::dbscan: options.threads.count = -1: must be >= 0");
  Eigen::MatrixXd bad = x;
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] {
          cairn::dbscan(bad, {1.0, 2, {}});
        }) == "cairn::dbscan: points[1][1] = nan: must be finite");
  bad(1, 1) = std::numeric_limits<double>::infinity();
  CHECK(invalid_input_message([&] {
          cairn::dbscan(bad, {1.0, 2, {}});
        }) == "cairn::dbscan: points[1][1] = inf: must be finite");
  CHECK(invalid_input_message([&] {
          cairn::dbscan(Eigen::MatrixXd(0, 2), {1.0, 2, {}});
        }) == "cairn::dbscan: points.size() = 0: needs at least 1 point");
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 3);
  m(0, 1) = m(1, 0) = 1;
  CHECK(invalid_input_message([&] { cairn::dbscan_precomputed(Eigen::MatrixXd::Zero(3, 2), {}); }) ==
        "cairn::dbscan_precomputed: distances.cols() = 2: must equal distances.rows() = 3 (a square matrix)");
  Eigen::MatrixXd asym = m;
  asym(0, 1) = 2;
  CHECK(invalid_input_message([&] { cairn::dbscan_precomputed(asym, {}); }) ==
        "cairn::dbscan_precomputed: distances(0, 1) = 2: must equal distances(1, 0) = 1 (a symmetric matrix)");
  Eigen::MatrixXd negative = m;
  negative(0, 2) = negative(2, 0) = -1;
  CHECK(invalid_input_message([&] { cairn::dbscan_precomputed(negative, {}); }) ==
        "cairn::dbscan_precomputed: distances(2, 0) = -1: must be >= 0");
  Eigen::MatrixXd diagonal = m;
  diagonal(2, 2) = 0.5;
  CHECK(invalid_input_message([&] { cairn::dbscan_precomputed(diagonal, {}); }) ==
        "cairn::dbscan_precomputed: distances(2, 2) = 0.5: the diagonal must be 0");
  Eigen::MatrixXd nan_entry = m;
  nan_entry(1, 2) = nan_entry(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] { cairn::dbscan_precomputed(nan_entry, {}); }) ==
        "cairn::dbscan_precomputed: distances(2, 1) = nan: must be finite");
  CHECK(invalid_input_message([&] {
          cairn::dbscan_condensed(std::vector<double>{1, 2}, {});
        }) ==
        "cairn::dbscan_condensed: condensed.size() = 2: must be n(n - 1)/2 for some n (SciPy's condensed layout)");
  CHECK(invalid_input_message([&] {
          cairn::dbscan_condensed(std::vector<double>{1, -2, 3}, {});
        }) == "cairn::dbscan_condensed: condensed[1] = -2: must be >= 0");
  const auto negative_metric = [](const auto&, const auto&) { return -1.0; };
  CHECK(invalid_input_message([&] {
          cairn::dbscan(x, {1.0, 2, {}}, negative_metric);
        }) == "cairn::dbscan: metric(points[0], points[1]) = -1: a distance must be >= 0 and not NaN");
}
