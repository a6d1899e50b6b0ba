// Agglomerative clustering against SciPy 1.10.1's linkage and fcluster (scripts/fixtures/linkage_scipy.py) on every
// kernel copy and every input route; single linkage against a brute-force minimum spanning tree; the chain
// linkages against a naive O(n³) agglomeration; hand cases, thread counts, user types and metrics, bad input.
#include <cairn/cluster/agglomerative.hpp>
#include <cairn/core.hpp>

#include <Eigen/Core>
#include <algorithm>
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

using Labels = std::vector<cairn::cluster_label>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const std::vector<cairn::detail::kernel_isa>& linkage_kernel_isas() {
  static const auto tested = cairn::testing::kernel_isas_under_test("linkage");
  return tested;
}

#define FOR_EACH_LINKAGE_KERNEL() CAIRN_TEST_FOR_EACH_KERNEL_ISA(linkage_kernel_isas())

struct WrappedEuclidean {
  template <class A, class B>
  double operator()(const A& a, const B& b) const {
    return cairn::Euclidean{}(a, b);
  }
};

struct Fixture {
  RowMatrix points;
  std::vector<cairn::Dendrogram::Merge> merges;
  double threshold = 0;
  Labels at_threshold;
  std::size_t clusters = 0;
  Labels into_clusters;
};

std::vector<double> split(const std::string& line) {
  std::vector<double> row;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) row.push_back(std::stod(field));
  return row;
}

Labels zero_based(const std::vector<double>& row) {
  Labels out;
  for (const double v : row) out.push_back(static_cast<std::size_t>(v) - 1);
  return out;
}

Fixture read_fixture(const std::string& name) {
  std::ifstream in(std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/linkage/" + name + ".csv");
  REQUIRE(in.good());
  Fixture f;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("points,", 0) == 0) {
      const auto header = split(line.substr(7));
      const auto n = static_cast<Eigen::Index>(header[0]), d = static_cast<Eigen::Index>(header[1]);
      f.points.resize(n, d);
      for (Eigen::Index i = 0; i < n; ++i) {
        std::getline(in, line);
        const auto row = split(line);
        for (Eigen::Index k = 0; k < d; ++k) f.points(i, k) = row[static_cast<std::size_t>(k)];
      }
    } else if (line == "linkage") {
      for (Eigen::Index r = 0; r + 1 < f.points.rows(); ++r) {
        std::getline(in, line);
        const auto row = split(line);
        f.merges.push_back({static_cast<std::size_t>(row[0]), static_cast<std::size_t>(row[1]), row[2],
                            static_cast<std::size_t>(row[3])});
      }
    } else if (line.rfind("distance,", 0) == 0) {
      f.threshold = std::stod(line.substr(9));
      std::getline(in, line);
      f.at_threshold = zero_based(split(line));
    } else if (line.rfind("maxclust,", 0) == 0) {
      f.clusters = static_cast<std::size_t>(std::stoul(line.substr(9)));
      std::getline(in, line);
      f.into_clusters = zero_based(split(line));
    }
  }
  return f;
}

/// Same ids and sizes; heights within rel. `tolerance` (0: bit for bit).
void check_same(const cairn::Dendrogram& got, const std::vector<cairn::Dendrogram::Merge>& expected, double tolerance) {
  REQUIRE(got.merges.size() == expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) {
    INFO("merge " << r);
    CHECK(got.merges[r].a == expected[r].a);
    CHECK(got.merges[r].b == expected[r].b);
    CHECK(got.merges[r].size == expected[r].size);
    if (tolerance == 0) {
      CHECK(got.merges[r].height == expected[r].height);
    } else {
      CHECK(std::abs(got.merges[r].height - expected[r].height) <= tolerance * std::max(1.0, expected[r].height));
    }
  }
}

Eigen::MatrixXd square_distances(const RowMatrix& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      m(i, j) = cairn::Euclidean{}(cairn::points(x).point(static_cast<std::size_t>(i)),
                                   cairn::points(x).point(static_cast<std::size_t>(j)));
    }
  }
  return m;
}

std::vector<double> condensed_of(const Eigen::MatrixXd& m) {
  std::vector<double> c;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < m.cols(); ++j) c.push_back(m(i, j));
  }
  return c;
}

}  // namespace

TEST_CASE("agglomerative: SciPy 1.10.1 fixtures, every route and kernel copy", "[agglomerative]") {
  const std::string data = GENERATE("blobs_3d", "uniform_8d", "line_1d", "ties_2d");
  const cairn::Linkage linkage =
      GENERATE(cairn::Linkage::single, cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward);
  const std::string name = data + "_" + std::string(cairn::linkage_name(linkage));
  INFO(name);
  const Fixture f = read_fixture(name);
  const bool ties = data == "ties_2d";
  // Distances by the kernels (fused multiply-adds on some copies) may differ from SciPy's pdist in the last bit;
  // integer coordinates are exact everywhere.
  const double tolerance = ties ? 0.0 : 1e-13;
  // The chain on the full n × n matrix (the default at these sizes) and on the condensed one.
  const std::size_t full_matrix_points = GENERATE(std::size_t{16384}, std::size_t{0});
  INFO("full_matrix_points = " << full_matrix_points);
  const cairn::AgglomerativeOptions options{linkage, {}, full_matrix_points};
  FOR_EACH_LINKAGE_KERNEL();
  const auto fast = cairn::agglomerative(f.points, options);
  check_same(fast, f.merges, tolerance);
  const auto generic = cairn::agglomerative(f.points, options, WrappedEuclidean{});
  check_same(generic, f.merges, tolerance);
  const Eigen::MatrixXd m = square_distances(f.points);
  check_same(cairn::agglomerative_precomputed(m, options), f.merges, tolerance);
  check_same(cairn::agglomerative_condensed(condensed_of(m), options), f.merges, tolerance);
  const RowMatrix as_float = f.points.cast<float>().cast<double>();
  if (ties) {
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xf = f.points.cast<float>();
    check_same(cairn::agglomerative(xf, options), f.merges, 0.0);
  }
  CHECK(cairn::cut_at_height(fast, f.threshold) == f.at_threshold);
  if (!ties) CHECK(cairn::cut_into_clusters(fast, f.clusters) == f.into_clusters);
  const auto z = fast.linkage_matrix();
  CHECK(z.rows() == static_cast<Eigen::Index>(f.merges.size()));
  CHECK(z(0, 2) == fast.merges[0].height);
}

namespace {

/// Kruskal on the full matrix: the n − 1 MST edge lengths, ascending.
std::vector<double> brute_mst_heights(const Eigen::MatrixXd& m) {
  const auto n = static_cast<std::size_t>(m.rows());
  struct Edge {
    double w;
    std::size_t i, j;
  };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      edges.push_back({m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), i, j});
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.w < b.w; });
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  const auto find = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<double> out;
  for (const Edge& e : edges) {
    const std::size_t a = find(e.i), b = find(e.j);
    if (a == b) continue;
    parent[a] = b;
    out.push_back(e.w);
  }
  return out;
}

/// Naive agglomeration: at every step the closest pair of live clusters (least (a, b) on ties) by the linkage's
/// definition on the original distances (not by Lance–Williams updates): min, max, mean of member distances;
/// Ward's by the increase in within-cluster sum of squares, sqrt(2·Δ). O(n³)+; returns the heights in order.
std::vector<double> naive_heights(const RowMatrix& x, cairn::Linkage linkage) {
  const auto n = static_cast<std::size_t>(x.rows());
  std::vector<std::vector<std::size_t>> members(n);
  for (std::size_t i = 0; i < n; ++i) members[i] = {i};
  const Eigen::MatrixXd m = square_distances(x);
  const auto cluster_distance = [&](const std::vector<std::size_t>& p, const std::vector<std::size_t>& q) {
    if (linkage == cairn::Linkage::ward) {
      Eigen::RowVectorXd cp = Eigen::RowVectorXd::Zero(x.cols()), cq = cp;
      for (const auto i : p) cp += x.row(static_cast<Eigen::Index>(i));
      for (const auto i : q) cq += x.row(static_cast<Eigen::Index>(i));
      cp /= static_cast<double>(p.size());
      cq /= static_cast<double>(q.size());
      const double np = static_cast<double>(p.size()), nq = static_cast<double>(q.size());
      return std::sqrt(2.0 * np * nq / (np + nq)) * (cp - cq).norm();
    }
    double best = linkage == cairn::Linkage::single ? std::numeric_limits<double>::infinity() : 0.0;
    double sum = 0;
    for (const auto i : p) {
      for (const auto j : q) {
        const double v = m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        if (linkage == cairn::Linkage::single) best = std::min(best, v);
        if (linkage == cairn::Linkage::complete) best = std::max(best, v);
        sum += v;
      }
    }
    return linkage == cairn::Linkage::average ? sum / static_cast<double>(p.size() * q.size()) : best;
  };
  std::vector<double> heights;
  while (members.size() > 1) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t ba = 0, bb = 1;
    for (std::size_t a = 0; a < members.size(); ++a) {
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const double v = cluster_distance(members[a], members[b]);
        if (v < best) {
          best = v;
          ba = a;
          bb = b;
        }
      }
    }
    heights.push_back(best);
    members[ba].insert(members[ba].end(), members[bb].begin(), members[bb].end());
    members.erase(members.begin() + static_cast<std::ptrdiff_t>(bb));
  }
  std::sort(heights.begin(), heights.end());
  return heights;
}

RowMatrix random_points(std::uint64_t seed, std::size_t n, std::size_t d) {
  cairn::Rng rng(seed);
  RowMatrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) = cairn::normal(rng, static_cast<double>(i % 3) * 2.0, 1.0);
  }
  return x;
}

std::vector<double> heights_of(const cairn::Dendrogram& d) {
  std::vector<double> h;
  for (const auto& m : d.merges) h.push_back(m.height);
  return h;
}

}  // namespace

TEST_CASE("agglomerative: single linkage heights are the brute-force MST's", "[agglomerative]") {
  FOR_EACH_LINKAGE_KERNEL();
  const std::size_t d = GENERATE(1, 3, 16, 17);
  const std::size_t n = GENERATE(2, 17, 150);
  INFO("n = " << n << ", d = " << d);
  const RowMatrix x = random_points(1000 + n + d, n, d);
  const auto expected = brute_mst_heights(square_distances(x));
  const auto generic = heights_of(cairn::agglomerative(x, {cairn::Linkage::single, {}}, WrappedEuclidean{}));
  CHECK(generic == expected);  // the same distances, bit for bit
  const auto fast = heights_of(cairn::agglomerative(x, {cairn::Linkage::single, {}}));
  REQUIRE(fast.size() == expected.size());
  for (std::size_t r = 0; r < fast.size(); ++r) CHECK(std::abs(fast[r] - expected[r]) <= 1e-14 * expected[r]);
  // Integer coordinates: exact on every copy.
  RowMatrix xi = (x * 3.0).array().round().matrix();
  CHECK(heights_of(cairn::agglomerative(xi, {cairn::Linkage::single, {}})) == brute_mst_heights(square_distances(xi)));
}

TEST_CASE("agglomerative: the chain linkages against a naive agglomeration", "[agglomerative]") {
  const cairn::Linkage linkage = GENERATE(cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward);
  const std::size_t n = GENERATE(2, 3, 40);
  INFO(std::string(cairn::linkage_name(linkage)) << ", n = " << n);
  const RowMatrix x = random_points(77 + n, n, 4);
  const auto expected = naive_heights(x, linkage);
  const auto got = heights_of(cairn::agglomerative(x, {linkage, {}}));
  REQUIRE(got.size() == expected.size());
  for (std::size_t r = 0; r < got.size(); ++r)
    CHECK(std::abs(got[r] - expected[r]) <= 1e-12 * std::max(1.0, expected[r]));
  CHECK(heights_of(cairn::agglomerative(x, {linkage, {}, 0})) == got);
}

TEST_CASE("agglomerative: the full-matrix and condensed chains give the same dendrogram, bit for bit",
          "[agglomerative]") {
  FOR_EACH_LINKAGE_KERNEL();
  const cairn::Linkage linkage = GENERATE(cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward);
  const std::size_t n = GENERATE(17, 200, 333);
  INFO(std::string(cairn::linkage_name(linkage)) << ", n = " << n);
  const RowMatrix x = random_points(5 + n, n, 7);
  // Integer points in a small range: many exact ties between distances, so the tie rules are compared too.
  const RowMatrix tied = (x * 1.5).array().round().matrix();
  for (const RowMatrix* data : {&x, &tied}) {
    const auto square = cairn::agglomerative(*data, {linkage, {}});
    const auto condensed = cairn::agglomerative(*data, {linkage, {}, 0});
    REQUIRE(square.merges.size() == condensed.merges.size());
    for (std::size_t r = 0; r < square.merges.size(); ++r) {
      CHECK(square.merges[r].a == condensed.merges[r].a);
      CHECK(square.merges[r].b == condensed.merges[r].b);
      CHECK(square.merges[r].height == condensed.merges[r].height);
      CHECK(square.merges[r].size == condensed.merges[r].size);
    }
    CHECK(heights_of(cairn::agglomerative(*data, {linkage, {2}})) == heights_of(square));
  }
}

TEST_CASE("agglomerative: hand cases", "[agglomerative]") {
  SECTION("n = 1: no merges, one cluster") {
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(1, 2, 3.0);
    const auto d = cairn::agglomerative(x);
    CHECK(d.points == 1);
    CHECK(d.merges.empty());
    CHECK(cairn::cut_at_height(d, 0.0) == Labels{0});
    CHECK(cairn::cut_into_clusters(d, 1) == Labels{0});
    CHECK(cairn::agglomerative_precomputed(Eigen::MatrixXd::Zero(1, 1)).merges.empty());
  }
  SECTION("a line 0, 1, 3, 7, 15: SciPy's linkage and fcluster by hand") {
    Eigen::MatrixXd x(5, 1);
    x << 0, 1, 3, 7, 15;
    const auto d = cairn::agglomerative(x, {cairn::Linkage::single, {}});
    // scipy: [[0 1 1 2] [2 5 2 3] [3 6 4 4] [4 7 8 5]]
    REQUIRE(d.merges.size() == 4);
    CHECK((d.merges[0].a == 0 && d.merges[0].b == 1 && d.merges[0].height == 1 && d.merges[0].size == 2));
    CHECK((d.merges[1].a == 2 && d.merges[1].b == 5 && d.merges[1].height == 2 && d.merges[1].size == 3));
    CHECK((d.merges[2].a == 3 && d.merges[2].b == 6 && d.merges[2].height == 4 && d.merges[2].size == 4));
    CHECK((d.merges[3].a == 4 && d.merges[3].b == 7 && d.merges[3].height == 8 && d.merges[3].size == 5));
    CHECK(cairn::cut_into_clusters(d, 3) == Labels{0, 0, 0, 1, 2});
    CHECK(cairn::cut_into_clusters(d, 5) == Labels{0, 1, 2, 3, 4});
    CHECK(cairn::cut_into_clusters(d, 1) == Labels{0, 0, 0, 0, 0});
    CHECK(cairn::cut_at_height(d, 2.0) == Labels{0, 0, 0, 1, 2});
    CHECK(cairn::cut_at_height(d, 1.999) == Labels{0, 0, 1, 2, 3});
    CHECK(cairn::cut_at_height(d, -1.0) == Labels{0, 1, 2, 3, 4});
    // complete: {0,1} at 1, {0,1,2} at 3, {3} + {0,1,2} at 7, then 15.
    const auto c = cairn::agglomerative(x, {cairn::Linkage::complete, {}});
    CHECK(heights_of(c) == std::vector<double>{1, 3, 7, 15});
    // average: (2 + 3)/2 = 2.5? d({0,1}, 3) = (3 + 2)/2 = 2.5; then d({0,1,2}, 7) = (7 + 6 + 4)/3.
    const auto a = cairn::agglomerative(x, {cairn::Linkage::average, {}});
    CHECK(heights_of(a) == std::vector<double>{1, 2.5, 17.0 / 3.0, (15.0 + 14 + 12 + 8) / 4});
  }
  SECTION("duplicate points merge at height 0, lower index first") {
    Eigen::MatrixXd x(4, 2);
    x << 1, 1, 5, 5, 1, 1, 5, 5;
    for (const auto l :
         {cairn::Linkage::single, cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward}) {
      const auto d = cairn::agglomerative(x, {l, {}});
      INFO(std::string(cairn::linkage_name(l)));
      CHECK((d.merges[0].a == 0 && d.merges[0].b == 2 && d.merges[0].height == 0));
      CHECK((d.merges[1].a == 1 && d.merges[1].b == 3 && d.merges[1].height == 0));
      CHECK((d.merges[2].a == 4 && d.merges[2].b == 5));
      CHECK(cairn::cut_into_clusters(d, 2) == Labels{0, 1, 0, 1});
    }
  }
}

TEST_CASE("agglomerative: the result does not depend on the thread count", "[agglomerative]") {
  const cairn::Linkage linkage =
      GENERATE(cairn::Linkage::single, cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward);
  const RowMatrix x = random_points(5, 700, 6);
  const auto one = cairn::agglomerative(x, {linkage, cairn::Threads{1}});
  const auto two = cairn::agglomerative(x, {linkage, cairn::Threads{2}});
  const auto generic_one = cairn::agglomerative(x, {linkage, cairn::Threads{1}}, WrappedEuclidean{});
  const auto generic_two = cairn::agglomerative(x, {linkage, cairn::Threads{2}}, WrappedEuclidean{});
  check_same(two, one.merges, 0.0);
  check_same(generic_two, generic_one.merges, 0.0);
}

namespace {
struct City {
  std::string name;
  double latitude, longitude;
};
/// A user metric: great-circle distance in radians (haversine).
struct GreatCircle {
  double operator()(const City& a, const City& b) const {
    const double to_rad = 3.14159265358979323846 / 180.0;
    const double dlat = (b.latitude - a.latitude) * to_rad, dlon = (b.longitude - a.longitude) * to_rad;
    const double h = std::pow(std::sin(dlat / 2), 2) +
                     std::cos(a.latitude * to_rad) * std::cos(b.latitude * to_rad) * std::pow(std::sin(dlon / 2), 2);
    return 2 * std::asin(std::sqrt(h));
  }
};
}  // namespace

TEST_CASE("agglomerative: a user point type and metric equal the precomputed route", "[agglomerative]") {
  const std::vector<City> cities{{"Paris", 48.86, 2.35},   {"Lyon", 45.76, 4.84},    {"Berlin", 52.52, 13.40},
                                 {"Hamburg", 53.55, 9.99}, {"Madrid", 40.42, -3.70}, {"Lisbon", 38.72, -9.14},
                                 {"Rome", 41.90, 12.50},   {"Milan", 45.46, 9.19}};
  Eigen::MatrixXd m(8, 8);
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = 0; j < 8; ++j) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          i == j ? 0.0 : GreatCircle{}(cities[std::min(i, j)], cities[std::max(i, j)]);
    }
  }
  for (const auto l : {cairn::Linkage::single, cairn::Linkage::complete, cairn::Linkage::average}) {
    const auto by_metric = cairn::agglomerative(cities, {l, {}}, GreatCircle{});
    check_same(by_metric, cairn::agglomerative_precomputed(m, {l, {}}).merges, 0.0);
    // Berlin–Hamburg (about 255 km) is the closest pair, then Lyon–Milan (about 335 km).
    CHECK((by_metric.merges[0].a == 2 && by_metric.merges[0].b == 3));
    CHECK((by_metric.merges[1].a == 1 && by_metric.merges[1].b == 7));
    const auto labels = cairn::cut_into_clusters(by_metric, 6);
    CHECK(labels[2] == labels[3]);
    CHECK(labels[1] == labels[7]);
  }
}

TEST_CASE("agglomerative: bad input", "[agglomerative]") {
  using cairn::testing::invalid_input_message;
  Eigen::MatrixXd x(3, 2);
  x << 0, 0, 1, 1, 2, 2;
  const auto d = cairn::agglomerative(x);
  CHECK(invalid_input_message([&] { cairn::cut_into_clusters(d, 0); }) ==
        "cairn::cut_into_clusters: clusters = 0: must be in 1 ... 3 (the number of points)");
  CHECK(invalid_input_message([&] { cairn::cut_into_clusters(d, 4); }) ==
        "cairn::cut_into_clusters: clusters = 4: must be in 1 ... 3 (the number of points)");
  CHECK(invalid_input_message([&] { cairn::cut_at_height(d, std::nan("")); }) ==
        "cairn::cut_at_height: threshold = nan: must not be NaN");
  cairn::Dendrogram broken = d;
  broken.merges.pop_back();
  CHECK(invalid_input_message([&] { cairn::cut_at_height(broken, 1.0); }) ==
        "cairn::cut_at_height: dendrogram.merges.size() = 1: must equal dendrogram.points - 1 = 2");
  Eigen::MatrixXd bad = x;
  bad(2, 0) = -std::numeric_limits<double>::infinity();
  CHECK(invalid_input_message([&] { cairn::agglomerative(bad); }) ==
        "cairn::agglomerative: points[2][0] = -inf: must be finite");
  CHECK(invalid_input_message([&] {
          cairn::agglomerative(x, {cairn::Linkage::ward, cairn::Threads{-2}});
        }) == "cairn::agglomerative: options.threads.count = -2: must be >= 0");
  CHECK(invalid_input_message([&] { cairn::agglomerative_precomputed(Eigen::MatrixXd::Zero(2, 3)); }) ==
        "cairn::agglomerative_precomputed: distances.cols() = 3: must equal distances.rows() = 2 (a square matrix)");
  Eigen::MatrixXd asym = Eigen::MatrixXd::Zero(3, 3);
  asym(0, 2) = 1;
  CHECK(invalid_input_message([&] { cairn::agglomerative_precomputed(asym); }) ==
        "cairn::agglomerative_precomputed: distances(0, 2) = 1: must equal distances(2, 0) = 0 (a symmetric matrix)");
  CHECK(
      invalid_input_message([&] {
        cairn::agglomerative_condensed(std::vector<double>{1, 1, 1, 1});
      }) ==
      "cairn::agglomerative_condensed: condensed.size() = 4: must be n(n - 1)/2 for some n (SciPy's condensed layout)");
  CHECK(invalid_input_message([&] {
          cairn::agglomerative_condensed(std::vector<double>{1, std::nan(""), 1});
        }) == "cairn::agglomerative_condensed: condensed[1] = nan: must be finite");
  const auto nan_metric = [](const auto&, const auto&) { return std::nan(""); };
  CHECK(invalid_input_message([&] { cairn::agglomerative(x, {}, nan_metric); }) ==
        "cairn::agglomerative: metric(points[0], points[1]) = nan: a distance must be finite and >= 0");
  CHECK(invalid_input_message([] { cairn::parse_linkage("median"); }) ==
        "cairn::parse_linkage: name = median: must be one of single, complete, average, ward");
}

TEST_CASE("agglomerative: the full-matrix chain's kernels equal the scalar copy on every kernel copy",
          "[agglomerative]") {
  using cairn::detail::kernel_isa;
  constexpr double inf = std::numeric_limits<double>::infinity();
  cairn::Rng rng(4242);
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{33}, std::size_t{100}}) {
    std::vector<double> values(count), penalty(count);
    for (std::size_t t = 0; t < count; ++t) {
      values[t] = static_cast<double>(cairn::uniform_index(rng, 5));  // many ties
      penalty[t] = cairn::uniform_index(rng, 3) == 0 ? inf : 0.0;
    }
    if (count > 0) values[count - 1] = 0.0;  // the least value also at the end
    double least_scalar = 0.0;
    const std::size_t at_scalar = cairn::detail::run_first_minimum_penalised(kernel_isa::scalar, values.data(),
                                                                             penalty.data(), count, least_scalar);
    std::vector<double> roots(values.begin(), values.end());
    for (auto& v : roots) v = v * 1.37 + 0.11;
    std::vector<double> roots_scalar = roots;
    cairn::detail::run_sqrt_in_place(kernel_isa::scalar, roots_scalar.data(), count);
    for (std::size_t t = 0; t < count; ++t) CHECK(roots_scalar[t] == std::sqrt(roots[t]));
    for (const kernel_isa isa : linkage_kernel_isas()) {
      INFO("isa " << cairn::detail::kernel_isa_name(isa) << ", count " << count);
      double least = 0.0;
      CHECK(cairn::detail::run_first_minimum_penalised(isa, values.data(), penalty.data(), count, least) == at_scalar);
      CHECK(least == least_scalar);
      std::vector<double> r = roots;
      cairn::detail::run_sqrt_in_place(isa, r.data(), count);
      CHECK(r == roots_scalar);
    }
  }
}

TEST_CASE("agglomerative: the full-matrix chain's lazily completed rows give the eager condensed chain's merges",
          "[agglomerative]") {
  // The full-matrix chain does not mirror a rewritten row into its column; rows are completed from the rows
  // rewritten since, when scanned, merged or carried through a compaction. Against the condensed chain (which
  // writes every entry when it changes) on the same distances: long runs between scans of a row, several
  // compactions (n = 1500 halves to 93 live clusters), and data made of ties: integer points in a small box, exact
  // duplicates, and evenly spaced points on a line (every neighbour distance equal, long chains).
  using cairn::detail::LinkageUpdate;
  const LinkageUpdate rule = GENERATE(LinkageUpdate::complete, LinkageUpdate::average, LinkageUpdate::ward);
  const int shape = GENERATE(0, 1, 2);
  INFO("rule " << static_cast<int>(rule) << ", data " << shape);
  const std::size_t n = 1500;
  RowMatrix x;
  if (shape == 0) {
    x = (random_points(99, n, 3) * 2.0).array().round().matrix();  // a 3-D box of integers: many equal distances
  } else if (shape == 1) {
    const RowMatrix base = random_points(7, n / 3, 5);
    x.resize(static_cast<Eigen::Index>(n), 5);
    for (Eigen::Index i = 0; i < x.rows(); ++i) x.row(i) = base.row(i % base.rows());  // each point three times
  } else {
    x.resize(static_cast<Eigen::Index>(n), 1);
    for (Eigen::Index i = 0; i < x.rows(); ++i) x(i, 0) = static_cast<double>((i * 7) % x.rows());  // 0 … n−1
  }
  const auto isa = cairn::detail::active_kernel_isa();
  const Eigen::MatrixXd m = square_distances(x);
  auto square = cairn::detail::square_from(
      n, [&](std::size_t i, std::size_t j) { return m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)); },
      1);
  cairn::detail::CondensedMatrix condensed(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      condensed[cairn::detail::condensed_index(n, i, j)] =
          m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
  const auto lazy = cairn::detail::nn_chain_square(square, rule, isa);
  const auto eager = cairn::detail::nn_chain(condensed, n, rule, isa);
  REQUIRE(lazy.height.size() == n - 1);
  std::size_t differences = 0;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    if (lazy.a[r] != eager.a[r] || lazy.b[r] != eager.b[r] || lazy.height[r] != eager.height[r]) ++differences;
  }
  CHECK(differences == 0);
}
