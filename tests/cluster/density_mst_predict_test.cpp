// DensityMstClusterer::predict (DESIGN §3.1 item 8) against a brute-force placement, on every kind of point set:
// training points come back with their own label, far points are flagged, user types go through their metric.
#include <cairn/cluster.hpp>
#include <cairn/core.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The 1-D set of density_mst_test.cpp: x = 0, 1, 2, 10, 11, 12 → clusters {0,1,2} (label 0), {10,11,12} (label 1).
const std::vector<double> line{0, 1, 2, 10, 11, 12};
const cairn::DensityMstParameters line_parameters{
    .C1 = 1, .K1 = 0, .L1 = inf, .C2 = 1, .K2 = 0, .L2 = inf, .min_members = 0};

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

}  // namespace

TEST_CASE("predict on the hand-computed 1-D set", "[density_mst][predict]") {
  cairn::DensityMstClusterer clusterer(line_parameters);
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
  SECTION("bad queries") {
    CHECK_THROWS_WITH(clusterer.predict(std::array<double, 2>{1, 2}), Catch::Contains("predict") &&
                                                                          Catch::Contains("point dimension = 2") &&
                                                                          Catch::Contains("training dimension 1"));
    CHECK_THROWS_WITH(clusterer.predict(std::array<double, 1>{std::numeric_limits<double>::quiet_NaN()}),
                      Catch::Contains("point[0] = nan: must be finite"));
    CHECK_THROWS_WITH(clusterer.predict(Blob{1.0, 2}), Catch::Contains("has no coordinates"));
  }
}

TEST_CASE("predict: the densest query links to its nearest training point", "[density_mst][predict]") {
  // x = −1, 1 (two points): ρ = 1/2 each. Query 0: Σ = 2 → ρ = 1/2 ties both: denser (ρ_j ≥ ρ) → both; nearest
  // at equal distance → index 0. Query 0.5 with x = −1, 1, 3: ρ_j = 1/6, 1/4, 1/6; ρ(0.5) = 1/(1.5+0.5+2.5) = 1/4.5
  // < 1/4: parent 1. Query at 1 with x = −1, 1, 3 is a training point.
  const std::vector<double> three{-1, 1, 3};
  cairn::DensityMstClusterer clusterer;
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
  cairn::DensityMstClusterer inverse({.density = cairn::DensityKind::sum_inverse});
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
      typename TestType::value_type p;
      for (std::size_t k = 0; k < 3; ++k)
        p[static_cast<Eigen::Index>(k)] = static_cast<std::decay_t<decltype(p[0])>>(r[k]);
      points.push_back(p);
    }
  }
  cairn::DensityMstClusterer clusterer({.C1 = 2.0, .K1 = 0.0, .min_members = 3});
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
  cairn::DensityMstClusterer clusterer(line_parameters);
  const auto& c = clusterer.fit(blobs, distance);
  CHECK(c.labels == std::vector<std::size_t>{0, 0, 0, 1, 1, 1});
  CHECK(c.clusters[0].centroid.empty());  // no coordinates
  const auto p = clusterer.predict(Blob{100.0, -1});
  CHECK(p.parent == 5);
  CHECK(p.edge_length == 88.0);
  CHECK(p.label == 1);
  CHECK(clusterer.predict(Blob{1.0, 0}).label == 0);
  CHECK_THROWS_WITH(clusterer.predict(std::array<double, 1>{1.0}),
                    Catch::Contains("must have the training point type"));
}

TEST_CASE("predict agrees with a brute-force placement on random data", "[density_mst][predict]") {
  const auto points = quarter_points(23, 80);
  cairn::DensityMstClusterer clusterer({.C1 = 1.5, .K1 = 0.0, .L2 = 6.0, .min_members = 3});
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
