// DensityMstClusterer::predict (a new point linked to its nearest denser training point, as the density tree of
// Mundhenk et al. 2004 links its own points) against a brute-force placement, on every kind of point set and query:
// training points come back with their own label, far points are flagged, user types go through their metric.
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace predict_test {
struct Probe {  // a user point registered by its members
  float x, y, z;
  int id;
};
struct Sample {  // a user point adapted by ADL functions, with a run-time dimension
  std::vector<double> values;
};
inline std::size_t cairn_dimension(const Sample& s) { return s.values.size(); }
inline double cairn_coordinate(const Sample& s, std::size_t k) { return s.values[k]; }
}  // namespace predict_test

CAIRN_REGISTER_POINT(predict_test::Probe, float, x, y, z)

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// These tests pin the paper's rules and density (eq. 1.1): they name them, whatever the defaults are.
constexpr auto rules = cairn::DensityMstSelection::rules;
constexpr auto inverse_sum = cairn::DensityKind::inverse_sum;
using PaperClusterer = cairn::DensityMstClusterer<cairn::Euclidean, cairn::InverseSum>;

// The 1-D set of density_mst_test.cpp: x = 0, 1, 2, 10, 11, 12 → clusters {0,1,2} (label 0), {10,11,12} (label 1).
const std::vector<double> line{0, 1, 2, 10, 11, 12};
const cairn::DensityMstParameters line_parameters{.C1 = 1,
                                                  .K1 = 0,
                                                  .L1 = inf,
                                                  .C2 = 1,
                                                  .K2 = 0,
                                                  .L2 = inf,
                                                  .min_members = 0,
                                                  .density = inverse_sum,
                                                  .selection = rules};

Eigen::Map<const Eigen::MatrixXd> line_points() { return {line.data(), 6, 1}; }

std::vector<std::array<double, 3>> quarter_points(std::uint64_t seed, std::size_t n) {
  cairn::Rng rng(seed);
  std::vector<std::array<double, 3>> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double offset = (i % 3 == 0) ? 40.0 : 0.0;  // two groups
    for (auto& c : points[i]) c = offset + static_cast<double>(cairn::uniform_index(rng, 41)) / 4.0;
  }
  return points;
}

struct Blob {  // a user type that is not a point: only a distance knows it
  double where;
  int tag;
};

/// Whether clusterer.predict(q) compiles (the clusterer rejects queries it cannot measure at compile time).
template <class Clusterer, class Q>
concept can_predict = requires(const Clusterer& c, const Q& q) {
  c.predict(q);
};

}  // namespace

TEST_CASE("predict on the hand-computed 1-D set", "[density_mst][predict]") {
  PaperClusterer clusterer(line_parameters);
  clusterer.fit(line_points());
  SECTION("training points return their own label, parent and density") {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto p = clusterer.predict(std::array<double, 1>{line[i]});
      CHECK(p.label == clusterer.clustering().labels[i]);
      CHECK(p.parent == i);
      CHECK(p.edge_length == 0.0);
      CHECK(p.density == clusterer.tree().density[i]);
      CHECK_FALSE(p.new_cluster);
    }
  }
  SECTION("a point between the groups: ρ = 1/(5+4+3+5+6+7) = 1/30 ties the densest, so all ρ_j < 1/30 except 2, 10") {
    // x = 5: Σ|5 − x_j| = 5+4+3+5+6+7 = 30 → ρ = 1/30 = ρ_2 = ρ_3: denser candidates (ρ_j ≥ ρ(x)) are 2 and 3
    // (index 3 is the point 10), at distances 3 and 5 → parent 2.
    const auto p = clusterer.predict(Eigen::Matrix<double, 1, 1>(5.0));
    CHECK(p.density == 1.0 / 30.0);
    CHECK(p.parent == 2);
    CHECK(p.edge_length == 3.0);
    CHECK(p.label == 0);
    CHECK_FALSE(p.densest);
  }
  SECTION("a point at 6: Σ = 6+5+4+4+5+6 = 30 → parents 2 (distance 4) and 3 (distance 4): lower index") {
    const auto p = clusterer.predict(std::vector<double>{6.0});
    CHECK(p.parent == 2);
    CHECK(p.edge_length == 4.0);
  }
  SECTION("a far point: ρ = 1/564, parent 12 (index 5) at 88; pass 2 statistics of {10,11,12}: μ_l = 1, σ_l = 0") {
    const auto p = clusterer.predict(std::array<double, 1>{100.0});
    CHECK(p.density == 1.0 / 564.0);
    CHECK(p.parent == 5);
    CHECK(p.edge_length == 88.0);
    CHECK(p.label == 1);
    CHECK(p.long_edge);  // 88 − 1 > 1·0
    // Size threshold of that component: max(0, μ_D + 0·σ_D) = μ_D = (3+2+1)/3 = 2 > 1: a single point is no cluster.
    CHECK(clusterer.clustering().clusters[1].size_threshold == 2.0);
    CHECK_FALSE(p.new_cluster);
  }
  SECTION("a far point with a finite L2 starts a new cluster") {
    auto q = line_parameters;
    q.L2 = 50;
    clusterer.re_prune(q);
    CHECK(clusterer.clustering().cluster_count == 2);
    CHECK(clusterer.predict(std::array<double, 1>{100.0}).new_cluster);
    CHECK_FALSE(clusterer.predict(std::array<double, 1>{13.0}).new_cluster);
  }
  SECTION("a far point with a small size threshold starts a new cluster") {
    auto q = line_parameters;
    q.K2 = -2;  // μ_D − 2σ_D = 2 − 2·0.816 = 0.37 ≤ 1
    clusterer.re_prune(q);
    CHECK(clusterer.predict(std::array<double, 1>{100.0}).new_cluster);
  }
  SECTION("a size threshold of exactly 1: a single point is enough (s = 1 >= 1), and 1.5 is not") {
    auto q = line_parameters;
    q.K2 = -1000;  // μ_D − 1000·σ_D < 0, so the threshold is max(min_members, …) = min_members
    q.min_members = 1;
    clusterer.re_prune(q);
    REQUIRE(clusterer.clustering().cluster_count == 2);
    CHECK(clusterer.clustering().clusters[1].size_threshold == 1.0);
    const auto far = clusterer.predict(std::array<double, 1>{100.0});
    CHECK(far.long_edge);
    CHECK(far.new_cluster);
    CHECK_FALSE(clusterer.predict(std::array<double, 1>{12.0}).new_cluster);  // no edge (l = 0)
    q.min_members = 1.5;
    clusterer.re_prune(q);
    CHECK(clusterer.clustering().clusters[1].size_threshold == 1.5);
    CHECK(clusterer.predict(std::array<double, 1>{100.0}).long_edge);
    CHECK_FALSE(clusterer.predict(std::array<double, 1>{100.0}).new_cluster);
  }
  SECTION("bad queries") {
    CHECK_THROWS_WITH(clusterer.predict(std::array<double, 2>{1, 2}), Catch::Contains("predict") &&
                                                                          Catch::Contains("point dimension = 2") &&
                                                                          Catch::Contains("training dimension 1"));
    CHECK_THROWS_WITH(clusterer.predict(std::array<double, 1>{std::numeric_limits<double>::quiet_NaN()}),
                      Catch::Contains("point[0] = nan: must be finite"));
    // A query without coordinates does not compile for a clusterer that keeps coordinates.
    static_assert(!can_predict<decltype(clusterer), Blob>);
  }
}

TEST_CASE("predict: the densest query links to its nearest training point", "[density_mst][predict]") {
  // x = −1, 1 (two points): ρ = 1/2 each. Query 0: Σ = 2 → ρ = 1/2 ties both: denser (ρ_j ≥ ρ) → both; nearest
  // at equal distance → index 0. Query 0.5 with x = −1, 1, 3: ρ_j = 1/6, 1/4, 1/6; ρ(0.5) = 1/(1.5+0.5+2.5) = 1/4.5
  // < 1/4: parent 1. Query at 1 with x = −1, 1, 3 is a training point.
  const std::vector<double> three{-1, 1, 3};
  PaperClusterer clusterer(cairn::DensityMstParameters::paper());
  clusterer.fit(Eigen::Map<const Eigen::MatrixXd>(three.data(), 3, 1));
  CHECK(clusterer.predict(std::array<double, 1>{0.5}).parent == 1);
  CHECK_FALSE(clusterer.predict(std::array<double, 1>{0.5}).densest);
  // Query 0.9: Σ = 1.9 + 0.1 + 2.1 = 4.1 → ρ = 1/4.1 < 1/4: parent 1. Query 1.0 exact: the training point itself.
  CHECK(clusterer.predict(std::array<double, 1>{1.0}).parent == 1);
  // A query denser than every training point: x = 0, 0.5, 10, 10.5 → Σ_j: 21, 20, 20, 21; query 5.25: Σ = 20 → tie
  // with the densest (ρ_j ≥ ρ): parents 1 (distance 4.75) or 2 (4.75) → lower index 1.
  const std::vector<double> four{0, 0.5, 10, 10.5};
  clusterer.fit(Eigen::Map<const Eigen::MatrixXd>(four.data(), 4, 1));
  const auto tie = clusterer.predict(std::array<double, 1>{5.25});
  CHECK(tie.parent == 1);
  CHECK_FALSE(tie.densest);
  // sum_inverse: ρ_0 = 2 + 1/10 + 1/10.5 = 2.195, ρ_1 = 2 + 1/9.5 + 1/10 = 2.205 (the maximum). The midpoint of 0
  // and 0.5 has Σ 1/δ = 4 + 4 + 1/9.75 + 1/10.25 = 8.2: denser than every training point.
  cairn::DensityMstClusterer inverse({.density = cairn::DensityKind::sum_inverse}, cairn::Euclidean{},
                                     cairn::SumInverse{});
  inverse.fit(Eigen::Map<const Eigen::MatrixXd>(four.data(), 4, 1));
  const auto top = inverse.predict(std::array<double, 1>{0.25});
  CHECK(top.densest);
  CHECK(top.parent == 0);  // nearest training points 0 and 1 at 0.25: lower index
  CHECK(top.edge_length == 0.25);
  CHECK(top.density == Approx(8 + 1 / 9.75 + 1 / 10.25));
}

using PointSetTypes =
    std::tuple<Eigen::MatrixXd, Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>, Eigen::MatrixXf,
               std::vector<std::array<double, 3>>, std::vector<Eigen::Vector3f>>;

TEMPLATE_LIST_TEST_CASE("predict returns each training point's label for every point-set type",
                        "[density_mst][predict]", PointSetTypes) {
  const auto reference = quarter_points(11, 60);
  TestType points;
  if constexpr (std::is_base_of_v<Eigen::DenseBase<TestType>, TestType>) {
    points.resize(60, 3);
    for (Eigen::Index i = 0; i < 60; ++i)
      for (Eigen::Index k = 0; k < 3; ++k)
        points(i, k) =
            static_cast<typename TestType::Scalar>(reference[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)]);
  } else {
    for (const auto& r : reference) {
      using Point = typename TestType::value_type;
      using Slot = std::conditional_t<std::is_base_of_v<Eigen::DenseBase<Point>, Point>, Eigen::Index, std::size_t>;
      Point p;
      for (std::size_t k = 0; k < 3; ++k) p[static_cast<Slot>(k)] = static_cast<std::decay_t<decltype(p[0])>>(r[k]);
      points.push_back(p);
    }
  }
  PaperClusterer clusterer({.C1 = 2.0, .K1 = 0.0, .min_members = 3, .density = inverse_sum, .selection = rules});
  const auto& c = clusterer.fit(points);
  CHECK(c.cluster_count >= 2);  // the two groups, 40 apart, at least
  REQUIRE(c.clusters[0].centroid.size() == 3);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const auto& r = reference[i];
    const auto p = [&] {
      if constexpr (std::is_base_of_v<Eigen::DenseBase<TestType>, TestType>) {
        return clusterer.predict(std::array<double, 3>{r[0], r[1], r[2]});
      } else {
        return clusterer.predict(points[i]);
      }
    }();
    INFO("point " << i);
    CHECK(p.label == c.labels[i]);
    CHECK(p.edge_length == 0.0);
    CHECK(c.labels[p.parent] == c.labels[i]);
  }
}

TEST_CASE("predict with a user type and a user distance", "[density_mst][predict]") {
  std::vector<Blob> blobs;
  for (int i = 0; i < 6; ++i) blobs.push_back({line[static_cast<std::size_t>(i)], i});
  const auto distance = [](const Blob& a, const Blob& b) { return std::abs(a.where - b.where); };
  // The item type is a template argument: the clusterer keeps the Blobs and measures queries against them.
  cairn::DensityMstClusterer<decltype(distance), cairn::InverseSum, Blob> clusterer(line_parameters, distance);
  const auto& c = clusterer.fit(blobs);
  CHECK(c.labels == std::vector<std::size_t>{0, 0, 0, 1, 1, 1});
  CHECK(c.clusters[0].centroid.empty());  // no coordinates
  const auto p = clusterer.predict(Blob{100.0, -1});
  CHECK(p.parent == 5);
  CHECK(p.edge_length == 88.0);
  CHECK(p.label == 1);
  CHECK(clusterer.predict(Blob{1.0, 0}).label == 0);
  // Queries the distance cannot measure against a Blob do not compile.
  static_assert(!can_predict<decltype(clusterer), std::array<double, 1>>);
  static_assert(can_predict<decltype(clusterer), Blob>);
}

TEST_CASE("predict agrees with a brute-force placement on random data", "[density_mst][predict]") {
  const auto points = quarter_points(23, 80);
  PaperClusterer clusterer(
      {.C1 = 1.5, .K1 = 0.0, .L2 = 6.0, .min_members = 3, .density = inverse_sum, .selection = rules});
  const auto& c = clusterer.fit(points);
  const auto& tree = clusterer.tree();
  cairn::Rng rng(99);
  for (int q = 0; q < 40; ++q) {
    std::array<double, 3> x{};
    for (auto& v : x) v = cairn::uniform_real(rng, -5.0, 55.0);
    // Brute force: ρ(x) = 1/Σ_j δ, parent = nearest j with ρ_j ≥ ρ(x) (x ranks after every equal-density j).
    double sum = 0;
    for (const auto& p : points) sum += cairn::Euclidean{}(x, p);
    const double rho = 1.0 / sum;
    std::size_t parent = cairn::DensityTree::no_parent;
    double best = inf;
    for (std::size_t j = 0; j < points.size(); ++j) {
      const double dist = cairn::Euclidean{}(x, points[j]);
      if (tree.density[j] >= rho && dist < best) {
        best = dist;
        parent = j;
      }
    }
    const auto p = clusterer.predict(x);
    INFO("query " << q);
    CHECK(p.density == rho);
    if (parent == cairn::DensityTree::no_parent) {
      CHECK(p.densest);
    } else {
      CHECK(p.parent == parent);
      CHECK(p.edge_length == best);
      CHECK(p.label == c.labels[parent]);
      const auto& s = c.clusters[p.label];
      CHECK(p.new_cluster ==
            (best > s.hard_length || (best - s.length_mean > s.soft_length * s.length_sd && 1.0 >= s.size_threshold)));
    }
  }
}

TEST_CASE("predict takes any point type of the fitted dimension", "[density_mst][predict]") {
  const auto points = quarter_points(31, 45);
  PaperClusterer clusterer({.C1 = 1.5, .K1 = 0.0, .min_members = 3, .density = inverse_sum, .selection = rules});
  clusterer.fit(points);
  // Coordinates that are exact in float, so every spelling of the query is the same point.
  const std::array<double, 3> x{12.25, 3.5, 40.75};
  const auto reference = clusterer.predict(x);
  const std::vector<double> as_vector{x[0], x[1], x[2]};
  const double as_c_array[3] = {x[0], x[1], x[2]};
  const auto same = [&](const cairn::DensityMstPrediction& p) {
    CHECK(p.parent == reference.parent);
    CHECK(p.label == reference.label);
    CHECK(p.density == reference.density);
    CHECK(p.edge_length == reference.edge_length);
    CHECK(p.densest == reference.densest);
    CHECK(p.new_cluster == reference.new_cluster);
  };
  same(clusterer.predict(Eigen::Vector3d(x[0], x[1], x[2])));
  same(clusterer.predict(Eigen::VectorXd(Eigen::Vector3d(x[0], x[1], x[2]))));
  same(clusterer.predict(Eigen::RowVector3f(12.25f, 3.5f, 40.75f)));
  same(clusterer.predict(std::array<float, 3>{12.25f, 3.5f, 40.75f}));
  same(clusterer.predict(as_vector));
  same(clusterer.predict(std::span<const double>(as_vector)));
  same(clusterer.predict(std::span<const double, 3>(as_c_array)));
  same(clusterer.predict(as_c_array));
  same(clusterer.predict(predict_test::Probe{12.25f, 3.5f, 40.75f, 7}));
  same(clusterer.predict(predict_test::Sample{as_vector}));
  // Integer coordinates are points too: the same placement as the equal double coordinates.
  const auto integral = clusterer.predict(std::array<int, 3>{12, 3, 41});
  const auto real = clusterer.predict(std::array<double, 3>{12, 3, 41});
  CHECK(integral.parent == real.parent);
  CHECK(integral.density == real.density);

  SECTION("a wrong dimension names the argument and both dimensions") {
    const std::vector<double> two{1, 2};
    const std::string expected =
        "cairn::DensityMstClusterer::predict: point dimension = 2: must equal the training dimension 3";
    CHECK(cairn::testing::invalid_input_message([&] { (void)clusterer.predict(std::span<const double>(two)); }) ==
          expected);
    CHECK(cairn::testing::invalid_input_message([&] { (void)clusterer.predict(predict_test::Sample{two}); }) ==
          expected);
    CHECK(cairn::testing::invalid_input_message([&] { (void)clusterer.predict(Eigen::Vector4d::Zero().eval()); }) ==
          "cairn::DensityMstClusterer::predict: point dimension = 4: must equal the training dimension 3");
  }
  SECTION("a non-finite coordinate names its index and value") {
    std::vector<double> bad = as_vector;
    bad[1] = std::numeric_limits<double>::infinity();
    CHECK(cairn::testing::invalid_input_message([&] { (void)clusterer.predict(std::span<const double>(bad)); }) ==
          "cairn::DensityMstClusterer::predict: point[1] = inf: must be finite");
    CHECK_THROWS_WITH(clusterer.predict(predict_test::Probe{0.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), 0}),
                      Catch::Contains("point[2] = nan: must be finite"));
  }
  static_assert(!can_predict<decltype(clusterer), Blob>);
  static_assert(!can_predict<decltype(clusterer), std::vector<std::string>>);
}

TEST_CASE("fit keeps its own copy: fit on a temporary is safe and later changes to the input do not matter",
          "[density_mst][predict][ownership]") {
  const auto reference_points = quarter_points(41, 60);
  const auto matrix = [&] {
    Eigen::MatrixXd m(60, 3);
    for (Eigen::Index i = 0; i < 60; ++i)
      for (Eigen::Index k = 0; k < 3; ++k)
        m(i, k) = reference_points[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
    return m;
  };
  const cairn::DensityMstParameters p{
      .C1 = 1.5, .K1 = 0.0, .min_members = 3, .density = inverse_sum, .selection = rules};
  const std::vector<std::array<double, 3>> queries{{1, 2, 3}, {45, 45, 45}, {20, 20, 20}, {8.25, 0.5, 9.75}};

  PaperClusterer named(p);
  Eigen::MatrixXd x = matrix();
  named.fit(x);
  std::vector<cairn::DensityMstPrediction> before;
  for (const auto& q : queries) before.push_back(named.predict(q));
  const auto centroids = named.clustering().clusters[0].centroid;

  SECTION("a temporary matrix") {
    PaperClusterer temporary(p);
    temporary.fit(matrix());                  // the matrix is destroyed at the end of this statement
    std::vector<double> churn(60 * 3, -1e9);  // reuse the freed memory, if the allocator likes to
    CHECK(churn.size() == 180);
    CHECK(temporary.clustering().labels == named.clustering().labels);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const auto got = temporary.predict(queries[q]);
      CHECK(got.parent == before[q].parent);
      CHECK(got.density == before[q].density);
      CHECK(got.edge_length == before[q].edge_length);
    }
  }
  SECTION("the input overwritten after fit: predictions and re-pruned centroids come from the copy") {
    x.setConstant(1e6);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const auto got = named.predict(queries[q]);
      CHECK(got.parent == before[q].parent);
      CHECK(got.density == before[q].density);
    }
    named.re_prune(p);
    CHECK(named.clustering().clusters[0].centroid == centroids);
  }
  SECTION("a failed fit leaves the previous fit in place") {
    Eigen::MatrixXd bad = matrix();
    bad(5, 2) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(named.fit(bad), Catch::Contains("cairn::DensityMstClusterer::fit: points[5][2] = nan"));
    CHECK(named.fitted());
    CHECK(named.tree().size() == 60);
    CHECK(named.predict(queries[0]).parent == before[0].parent);
  }
}

TEST_CASE("the clusterer's metric and density policy: user kernels and metrics through the template",
          "[density_mst][predict][policy]") {
  const auto points = quarter_points(53, 50);
  const cairn::DensityMstParameters p{
      .C1 = 1.5, .K1 = 0.0, .min_members = 3, .density = inverse_sum, .selection = rules};
  cairn::Rng rng(5);
  std::vector<std::array<double, 3>> queries(12);
  for (auto& q : queries)
    for (auto& v : q) v = cairn::uniform_real(rng, -5.0, 55.0);
  queries.push_back(points[7]);  // a training point

  // Brute force for a policy and a metric: ρ(x) = finish(Σ_j contribution(δ(x, x_j))), parent = the nearest j with
  // ρ_j ≥ ρ(x) (lower index on ties); a coincident query takes the training point's own density.
  const auto check_against_brute_force = [&](const auto& clusterer, const auto& metric, const auto& policy) {
    const auto& tree = clusterer.tree();
    for (std::size_t q = 0; q < queries.size(); ++q) {
      INFO("query " << q);
      double sum = 0;
      std::size_t coincident = cairn::DensityTree::no_parent;
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double dist = metric(queries[q], points[j]);
        if (dist == 0.0 && coincident == cairn::DensityTree::no_parent) coincident = j;
        sum += policy.contribution(dist);
      }
      const double rho = coincident != cairn::DensityTree::no_parent ? tree.density[coincident] : policy.finish(sum);
      std::size_t parent = cairn::DensityTree::no_parent;
      double best = inf;
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double dist = metric(queries[q], points[j]);
        if (tree.density[j] >= rho && dist < best) {
          best = dist;
          parent = j;
        }
      }
      const auto got = clusterer.predict(queries[q]);
      CHECK(got.density == rho);
      if (parent != cairn::DensityTree::no_parent) {
        CHECK(got.parent == parent);
        CHECK(got.edge_length == best);
        CHECK_FALSE(got.densest);
      } else {
        CHECK(got.densest);
      }
    }
  };

  SECTION("a Gaussian kernel, given as a policy object") {
    const cairn::GaussianKernel kernel{.bandwidth = 4.0};
    cairn::DensityMstClusterer clusterer(p, cairn::Euclidean{}, kernel);
    static_assert(
        std::is_same_v<decltype(clusterer), cairn::DensityMstClusterer<cairn::Euclidean, cairn::GaussianKernel>>);
    clusterer.fit(points);
    CHECK(clusterer.density_policy().bandwidth == 4.0);
    const cairn::DensityTree direct(points, cairn::Euclidean{}, kernel);
    CHECK(clusterer.tree().density == direct.density);
    CHECK(clusterer.tree().parent == direct.parent);
    CHECK(clusterer.clustering().labels == cairn::prune(direct, p).labels);
    check_against_brute_force(clusterer, cairn::Euclidean{}, kernel);
  }
  SECTION("a user kernel with state: neighbours within a radius, plus a tie breaker") {
    struct WithinRadius {
      double radius = 1.0;
      [[nodiscard]] double contribution(double distance) const noexcept {
        return distance <= radius ? 1.0 : 1e-3 / (1.0 + distance);
      }
      [[nodiscard]] static double finish(double sum) noexcept { return sum; }
    };
    static_assert(cairn::DensityPolicy<WithinRadius>);
    cairn::DensityMstClusterer clusterer(p, cairn::Euclidean{}, WithinRadius{3.0});
    clusterer.fit(points);
    const cairn::DensityTree direct(points, cairn::Euclidean{}, WithinRadius{3.0});
    CHECK(clusterer.tree().density == direct.density);
    CHECK(clusterer.tree().parent == direct.parent);
    check_against_brute_force(clusterer, cairn::Euclidean{}, WithinRadius{3.0});
  }
  SECTION("another metric (L1) with the authors' density") {
    cairn::DensityMstClusterer clusterer(
        {.C1 = 1.5, .K1 = 0.0, .min_members = 3, .density = cairn::DensityKind::sum_inverse, .selection = rules},
        cairn::L1{}, cairn::SumInverse{});
    clusterer.fit(points);
    const cairn::DensityTree direct(points, cairn::L1{}, cairn::SumInverse{});
    CHECK(clusterer.tree().density == direct.density);
    CHECK(clusterer.tree().parent == direct.parent);
    check_against_brute_force(clusterer, cairn::L1{}, cairn::SumInverse{});
  }
  SECTION("parameters that name another density than the policy are rejected") {
    const cairn::DensityMstParameters sum_inverse{.density = cairn::DensityKind::sum_inverse};
    CHECK(cairn::testing::invalid_input_message([&] { PaperClusterer c(sum_inverse); }) ==
          "cairn::DensityMstClusterer: parameters.density = sum_inverse: differs from the clusterer's density policy "
          "inverse_sum: give the clusterer the policy the parameters name (cairn::visit_density)");
    CHECK_THROWS_WITH(
        cairn::DensityMstClusterer(cairn::DensityMstParameters::paper(), cairn::Euclidean{}, cairn::SumInverse{}),
        Catch::Contains("parameters.density = inverse_sum") && Catch::Contains("policy sum_inverse"));
    // A user kernel is not one of the named densities: parameters.density is not used.
    CHECK_NOTHROW(cairn::DensityMstClusterer(sum_inverse, cairn::Euclidean{}, cairn::GaussianKernel{}));
    // visit_density gives the policy the parameters name.
    const auto labels = cairn::visit_density(sum_inverse.density, [&](auto density) {
      cairn::DensityMstClusterer c(sum_inverse, cairn::Euclidean{}, density);
      static_assert(std::is_same_v<typename decltype(c)::density_type, decltype(density)>);
      return c.fit(points).labels;
    });
    CHECK(labels ==
          cairn::prune(cairn::DensityTree(points, cairn::Euclidean{}, cairn::SumInverse{}), sum_inverse).labels);
  }
}

TEST_CASE("a clusterer that keeps point items: Hamming distance on bit strings", "[density_mst][predict][policy]") {
  using Bits = std::array<std::uint64_t, 1>;
  // Two groups of bit strings: near 0 (a few low bits set) and near all-ones (a few low bits cleared).
  std::vector<Bits> items;
  for (std::uint64_t i = 0; i < 8; ++i) items.push_back({i});
  for (std::uint64_t i = 0; i < 8; ++i) items.push_back({~i});
  cairn::DensityMstClusterer<cairn::Hamming, cairn::InverseSum, Bits> clusterer(
      {.C1 = 1, .K1 = 0, .min_members = 0, .passes = 1, .density = inverse_sum, .selection = rules}, cairn::Hamming{});
  const auto& c = clusterer.fit(items);
  REQUIRE(c.cluster_count == 2);
  for (std::size_t i = 1; i < 8; ++i) CHECK(c.labels[i] == c.labels[0]);
  for (std::size_t i = 9; i < 16; ++i) CHECK(c.labels[i] == c.labels[8]);
  CHECK(c.labels[0] != c.labels[8]);
  REQUIRE(c.clusters[0].centroid.size() == 1);  // the items are points: centroids are filled
  // Brute force: a query with 3 low bits set, ρ = 1/Σ popcount(q ^ x_j), parent = nearest denser.
  const Bits q{0b111000};
  const auto p = clusterer.predict(q);
  CHECK(c.labels[p.parent] == c.labels[0]);
  CHECK(p.edge_length == static_cast<double>(cairn::Hamming::bits(q, items[p.parent])));
  CHECK_THROWS_WITH(clusterer.predict(std::vector<std::uint64_t>{1, 2}),
                    Catch::Contains("point dimension = 2: must equal the training dimension 1"));
  static_assert(!can_predict<decltype(clusterer), std::array<double, 1>>);  // Hamming needs 64-bit words
}
