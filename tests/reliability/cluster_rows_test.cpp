// Rows of docs/reliability.md for the clustering functions (density tree, density-MST pruning and clusterer,
// k-means, DBSCAN, agglomerative, choose_k): each TEST_CASE is named by its row id and asserts the documented
// outcome (cmake/check_reliability.cmake checks that rows and tests match).
#include <cairn/cluster.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// Six points in two clumps of three, in the plane.
Eigen::MatrixXd six_points() {
  Eigen::MatrixXd x(6, 2);
  x << 0.0, 0.0, 0.1, 0.0, 0.0, 0.1, 5.0, 5.0, 5.1, 5.0, 5.0, 5.1;
  return x;
}

Eigen::MatrixXd with(Eigen::MatrixXd x, Eigen::Index i, Eigen::Index k, double v) {
  x(i, k) = v;
  return x;
}

Eigen::MatrixXd identical_points(Eigen::Index n) { return Eigen::MatrixXd::Constant(n, 2, 3.0); }

// Coordinates near ±1e200: their squared distances overflow double.
Eigen::MatrixXd huge_points() {
  Eigen::MatrixXd x(3, 2);
  x << 1e200, 0.0, -1e200, 0.0, 0.0, 1e200;
  return x;
}

Eigen::MatrixXf huge_float_points() {
  Eigen::MatrixXf x(3, 2);
  x << 1e20f, 0.0f, -1e20f, 0.0f, 0.0f, 1e20f;
  return x;
}

}  // namespace

// ---- DensityTree --------------------------------------------------------------------------------------------

// input: no points (0 × 2 matrix)
TEST_CASE("lib.cluster.DensityTree.empty: a tree of no points throws", "[reliability][cluster]") {
  CHECK(outcome([] { cairn::DensityTree tree(Eigen::MatrixXd(0, 2)); }) ==
        "invalid_input: cairn::DensityTree: points.size() = 0: needs at least 1 point");
}

// input: one point
// outcome: one root: parent `no_parent`, edge length 0, density +∞ (InverseSum of an empty sum)
TEST_CASE("lib.cluster.DensityTree.one_point: a tree of one point is its root", "[reliability][cluster]") {
  const cairn::DensityTree tree(Eigen::MatrixXd::Zero(1, 2));
  REQUIRE(tree.size() == 1);
  CHECK(tree.parent[0] == cairn::DensityTree::no_parent);
  CHECK(tree.edge_length[0] == 0.0);
  CHECK(tree.density[0] == infinity);
}

// input: five identical points
// outcome: a star: point 0 is the root (density ties go to the lower index) and every other point's parent, edge
// lengths 0, densities +∞
TEST_CASE("lib.cluster.DensityTree.identical: a tree of identical points is a star of zero edges",
          "[reliability][cluster]") {
  const cairn::DensityTree tree(identical_points(5));
  CHECK(tree.parent[0] == cairn::DensityTree::no_parent);
  for (std::size_t i = 1; i < 5; ++i) {
    CHECK(tree.parent[i] == 0);
    CHECK(tree.edge_length[i] == 0.0);
  }
  CHECK(tree.density[4] == infinity);
}

// input: a NaN coordinate
TEST_CASE("lib.cluster.DensityTree.nan: a NaN coordinate is named", "[reliability][cluster]") {
  CHECK(outcome([] { cairn::DensityTree tree(with(six_points(), 2, 1, not_a_number)); }) ==
        "invalid_input: cairn::DensityTree: points[2][1] = nan: must be finite");
}

// input: a +∞ coordinate
TEST_CASE("lib.cluster.DensityTree.inf: an infinite coordinate is named", "[reliability][cluster]") {
  CHECK(outcome([] { cairn::DensityTree tree(with(six_points(), 4, 0, infinity)); }) ==
        "invalid_input: cairn::DensityTree: points[4][0] = inf: must be finite");
}

// input: coordinates near ±1e200 (double: squared distances overflow)
TEST_CASE("lib.cluster.DensityTree.overflow_double: coordinates near 1e200 throw instead of inf edges",
          "[reliability][cluster]") {
  CHECK(
      outcome([] { cairn::DensityTree tree(huge_points()); }) ==
      "invalid_input: cairn::DensityTree: points[0][0] = 9.9999999999999997e+199: magnitude must be at most 2.74e+153 "
      "for 3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: float coordinates near ±1e20
TEST_CASE("lib.cluster.DensityTree.overflow_float: float coordinates near 1e20 throw", "[reliability][cluster]") {
  CHECK(outcome([] { cairn::DensityTree tree(huge_float_points()); }) ==
        "invalid_input: cairn::DensityTree: points[0][0] = 1.00000002e+20: magnitude must be at most 3.77e+18 for 3 "
        "points of 2 coordinates (squared distances would overflow float); scale the coordinates down");
}

// input: coordinates of 1e150 (squares finite) under cairn::Euclidean
// outcome: a finite tree: edge lengths finite, densities finite and > 0
TEST_CASE("lib.cluster.DensityTree.large_finite: coordinates of 1e150 still give a finite tree",
          "[reliability][cluster]") {
  const cairn::DensityTree tree(six_points() * 1e150);
  for (std::size_t i = 0; i < tree.size(); ++i) {
    CHECK(std::isfinite(tree.edge_length[i]));
    CHECK(std::isfinite(tree.density[i]));
    CHECK(tree.density[i] > 0.0);
  }
}

// input: thread count −1
TEST_CASE("lib.cluster.DensityTree.threads_negative: a thread count of -1 throws", "[reliability][cluster]") {
  CHECK(outcome([] { cairn::DensityTree tree(six_points(), cairn::Euclidean{}, cairn::InverseSum{}, {{-1}}); }) ==
        "invalid_input: cairn::DensityTree: options.threads.count = -1: must be >= 0");
}

// input: thread count 10⁶
// outcome: capped at the hardware's threads: the one-thread tree, bit for bit
TEST_CASE("lib.cluster.DensityTree.threads_million: 10^6 threads give the one-thread tree", "[reliability][cluster]") {
  const cairn::DensityTree one(six_points(), cairn::Euclidean{}, cairn::InverseSum{}, {{1}});
  const cairn::DensityTree many(six_points(), cairn::Euclidean{}, cairn::InverseSum{}, {{1'000'000}});
  CHECK(many.parent == one.parent);
  CHECK(many.edge_length == one.edge_length);
  CHECK(many.density == one.density);
}

// input: 1000 points under a memory limit of 1 kB
TEST_CASE("lib.cluster.DensityTree.over_memory_limit: a tree larger than the memory limit throws limit_exceeded",
          "[reliability][cluster]") {
  const cairn::testing::MemoryLimit limit(1000);
  CHECK(outcome([] { cairn::DensityTree tree(Eigen::MatrixXd::Random(1000, 2)); }) ==
        "limit_exceeded: cairn::DensityTree: density tree of 48.0 kB exceeds the memory limit of 1.0 kB");
}

// ---- prune / DensityMstClusterer ----------------------------------------------------------------------------

// input: a default-constructed (empty) tree
TEST_CASE("lib.cluster.prune.empty_tree: pruning an empty tree throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::prune(cairn::DensityTree{}, cairn::DensityMstParameters{}); }) ==
        "invalid_input: cairn::prune: tree: is empty (no nodes)");
}

// input: parameters with C1 = NaN
TEST_CASE("lib.cluster.prune.nan_parameter: a NaN parameter is named", "[reliability][cluster]") {
  cairn::DensityMstParameters p;
  p.C1 = not_a_number;
  const cairn::DensityTree tree(six_points());
  CHECK(outcome([&] { (void)cairn::prune(tree, p); }) ==
        "invalid_input: cairn::prune: parameters.C1 = nan: must be finite");
}

// input: passes = 0
TEST_CASE("lib.cluster.prune.zero_passes: zero pruning passes throw", "[reliability][cluster]") {
  cairn::DensityMstParameters p;
  p.passes = 0;
  const cairn::DensityTree tree(six_points());
  CHECK(outcome([&] { (void)cairn::prune(tree, p); }) ==
        "invalid_input: cairn::prune: parameters.passes = 0: must be >= 1");
}

// input: min_members = −1
TEST_CASE("lib.cluster.prune.negative_min_members: a negative minimum cluster size throws", "[reliability][cluster]") {
  cairn::DensityMstParameters p;
  p.min_members = -1.0;
  const cairn::DensityTree tree(six_points());
  CHECK(outcome([&] { (void)cairn::prune(tree, p); }) ==
        "invalid_input: cairn::prune: parameters.min_members = -1: must be finite and >= 0");
}

// input: one point
// outcome: one cluster holding the point
TEST_CASE("lib.cluster.prune.one_point: pruning a one-point tree gives one cluster", "[reliability][cluster]") {
  const auto clustering = cairn::prune(cairn::DensityTree(Eigen::MatrixXd::Zero(1, 2)), cairn::DensityMstParameters{});
  CHECK(clustering.cluster_count == 1);
  CHECK(clustering.labels.size() == 1);
}

// input: six identical points
// outcome: one cluster (every edge has length 0: nothing to cut)
TEST_CASE("lib.cluster.prune.identical: identical points form one cluster", "[reliability][cluster]") {
  const auto clustering = cairn::prune(cairn::DensityTree(identical_points(6)), cairn::DensityMstParameters{});
  CHECK(clustering.cluster_count == 1);
}

// entry: `DensityMstClusterer::fit`
// input: coordinates near ±1e200
TEST_CASE("lib.cluster.DensityMstClusterer.fit_overflow: fit near 1e200 names fit, not a field",
          "[reliability][cluster]") {
  cairn::DensityMstClusterer<> clusterer;
  CHECK(outcome([&] { (void)clusterer.fit(huge_points()); }) ==
        "invalid_input: cairn::DensityMstClusterer::fit: points[0][0] = 9.9999999999999997e+199: magnitude must be at "
        "most 2.74e+153 for 3 points of 2 coordinates (squared distances would overflow double); scale the coordinates "
        "down");
}

// entry: `DensityMstClusterer::fit`
// input: no points
TEST_CASE("lib.cluster.DensityMstClusterer.fit_empty: fit on no points throws", "[reliability][cluster]") {
  cairn::DensityMstClusterer<> clusterer;
  CHECK(outcome([&] { (void)clusterer.fit(Eigen::MatrixXd(0, 2)); }) ==
        "invalid_input: cairn::DensityMstClusterer::fit: points.size() = 0: needs at least 1 point");
}

// entry: `DensityMstClusterer::predict`
// input: before fit
TEST_CASE("lib.cluster.DensityMstClusterer.predict_unfitted: predict before fit throws", "[reliability][cluster]") {
  const cairn::DensityMstClusterer<> clusterer;
  CHECK(outcome([&] {
          (void)clusterer.predict(std::vector<double>{0.0, 0.0});
        }) == "invalid_input: cairn::DensityMstClusterer::predict: this: fit() has not been called");
}

// entry: `DensityMstClusterer::predict`
// input: a query of 3 coordinates after fitting 2
TEST_CASE("lib.cluster.DensityMstClusterer.predict_dimension: a query of the wrong dimension throws",
          "[reliability][cluster]") {
  cairn::DensityMstClusterer<> clusterer;
  (void)clusterer.fit(six_points());
  CHECK(outcome([&] {
          (void)clusterer.predict(std::vector<double>{0.0, 0.0, 0.0});
        }) ==
        "invalid_input: cairn::DensityMstClusterer::predict: point dimension = 3: must equal the training dimension 2");
}

// entry: `DensityMstClusterer::predict`
// input: a NaN query coordinate
TEST_CASE("lib.cluster.DensityMstClusterer.predict_nan: a NaN query coordinate throws", "[reliability][cluster]") {
  cairn::DensityMstClusterer<> clusterer;
  (void)clusterer.fit(six_points());
  CHECK(outcome([&] {
          (void)clusterer.predict(std::vector<double>{not_a_number, 0.0});
        }) == "invalid_input: cairn::DensityMstClusterer::predict: point[0] = nan: must be finite");
}

// ---- kmeans ---------------------------------------------------------------------------------------------------

// input: no points
TEST_CASE("lib.cluster.kmeans.empty: k-means of no points throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(Eigen::MatrixXd(0, 2), 1); }) ==
        "invalid_input: cairn::kmeans: points.size() = 0: needs at least 1 point");
}

// input: k = 0
TEST_CASE("lib.cluster.kmeans.k_zero: k = 0 throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(six_points(), 0); }) ==
        "invalid_input: cairn::kmeans: k = 0: must be at least 1");
}

// input: k = 7 for 6 points
TEST_CASE("lib.cluster.kmeans.k_above_n: more clusters than points throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(six_points(), 7); }) ==
        "invalid_input: cairn::kmeans: k = 7: must not exceed points.size() = 6");
}

// input: one point, k = 1
// outcome: the point is its own centre, inertia 0
TEST_CASE("lib.cluster.kmeans.one_point: k-means of one point is that point", "[reliability][cluster]") {
  Eigen::MatrixXd x(1, 2);
  x << 2.0, 3.0;
  const auto result = cairn::kmeans(x, 1);
  CHECK(result.labels == std::vector<cairn::cluster_label>{0});
  CHECK(result.inertia == 0.0);
  CHECK(result.centres(0, 0) == 2.0);
  CHECK(result.centres(0, 1) == 3.0);
}

// input: six identical points, k = 3
// outcome: inertia 0; every point labelled with one centre (the duplicates cannot seed distinct centres)
TEST_CASE("lib.cluster.kmeans.identical: identical points give inertia 0", "[reliability][cluster]") {
  const auto result = cairn::kmeans(identical_points(6), 3);
  CHECK(result.inertia == 0.0);
  for (const auto label : result.labels) CHECK(label == result.labels[0]);
}

// input: a NaN coordinate
TEST_CASE("lib.cluster.kmeans.nan: a NaN coordinate is named", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(with(six_points(), 5, 1, not_a_number), 2); }) ==
        "invalid_input: cairn::kmeans: points[5][1] = nan: must be finite");
}

// input: coordinates near ±1e200
TEST_CASE("lib.cluster.kmeans.overflow: coordinates near 1e200 throw instead of a NaN inertia",
          "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(huge_points(), 2); }) ==
        "invalid_input: cairn::kmeans: points[0][0] = 9.9999999999999997e+199: magnitude must be at most 2.74e+153 for "
        "3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: max_iterations = 0
TEST_CASE("lib.cluster.kmeans.zero_iterations: max_iterations = 0 throws", "[reliability][cluster]") {
  cairn::KMeansOptions options;
  options.max_iterations = 0;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.max_iterations = 0: must be at least 1");
}

// input: restarts = 0
TEST_CASE("lib.cluster.kmeans.zero_restarts: restarts = 0 throws", "[reliability][cluster]") {
  cairn::KMeansOptions options;
  options.restarts = 0;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.restarts = 0: must be at least 1");
}

// input: tolerance −1
TEST_CASE("lib.cluster.kmeans.negative_tolerance: a negative tolerance throws", "[reliability][cluster]") {
  cairn::KMeansOptions options;
  options.tolerance = -1.0;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.tolerance = -1: must be finite and >= 0");
}

// input: 3 weights for 6 points
TEST_CASE("lib.cluster.kmeans.weights_size: weights of the wrong size throw", "[reliability][cluster]") {
  const std::vector<double> w{1.0, 1.0, 1.0};
  cairn::KMeansOptions options;
  options.weights = w;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.weights.size() = 3: must equal points.size() = 6");
}

// input: all weights 0
TEST_CASE("lib.cluster.kmeans.weights_zero: all-zero weights throw", "[reliability][cluster]") {
  const std::vector<double> w(6, 0.0);
  cairn::KMeansOptions options;
  options.weights = w;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.weights: must not all be 0");
}

// input: thread count −1
TEST_CASE("lib.cluster.kmeans.threads_negative: a thread count of -1 throws", "[reliability][cluster]") {
  cairn::KMeansOptions options;
  options.threads.count = -1;
  CHECK(outcome([&] { (void)cairn::kmeans(six_points(), 2, options); }) ==
        "invalid_input: cairn::kmeans: options.threads = -1: must be >= 0");
}

// input: thread count 10⁶
// outcome: the one-thread result, bit for bit
TEST_CASE("lib.cluster.kmeans.threads_million: 10^6 threads give the one-thread result", "[reliability][cluster]") {
  cairn::KMeansOptions options;
  options.threads.count = 1;
  const auto one = cairn::kmeans(six_points(), 2, options);
  options.threads.count = 1'000'000;
  const auto many = cairn::kmeans(six_points(), 2, options);
  CHECK(many.labels == one.labels);
  CHECK(many.inertia == one.inertia);
}

// entry: `kmeans(points, initial_centres)`
// input: initial centres of 3 columns for 2-dimensional points
TEST_CASE("lib.cluster.kmeans.centres_dimension: initial centres of the wrong dimension throw",
          "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans(six_points(), Eigen::MatrixXd::Zero(2, 3)); }) ==
        "invalid_input: cairn::kmeans: initial_centres.cols() = 3: must equal the points' dimension 2");
}

// input: no centres
TEST_CASE("lib.cluster.kmeans_predict.no_centres: predicting against no centres throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::kmeans_predict(six_points(), Eigen::MatrixXd(0, 2)); }) ==
        "invalid_input: cairn::kmeans_predict: centres: must have at least one row");
}

// input: coordinates near ±1e200
TEST_CASE("lib.cluster.kmeans_predict.overflow: coordinates near 1e200 throw", "[reliability][cluster]") {
  CHECK(
      outcome([] { (void)cairn::kmeans_predict(huge_points(), Eigen::MatrixXd::Zero(1, 2)); }) ==
      "invalid_input: cairn::kmeans_predict: points[0][0] = 9.9999999999999997e+199: magnitude must be at most "
      "2.74e+153 for 3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// ---- DBSCAN ---------------------------------------------------------------------------------------------------

// input: no points
TEST_CASE("lib.cluster.dbscan.empty: DBSCAN of no points throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::dbscan(Eigen::MatrixXd(0, 2)); }) ==
        "invalid_input: cairn::dbscan: points.size() = 0: needs at least 1 point");
}

// input: one point, min_points 1
// outcome: one cluster of one core point
TEST_CASE("lib.cluster.dbscan.one_point: one point with min_points 1 is a cluster", "[reliability][cluster]") {
  const auto result = cairn::dbscan(Eigen::MatrixXd::Zero(1, 2), cairn::DbscanOptions{0.5, 1});
  CHECK(result.clusters == 1);
  CHECK(result.noise == 0);
}

// input: six identical points, min_points 5
// outcome: one cluster, every point core
TEST_CASE("lib.cluster.dbscan.identical: identical points form one cluster", "[reliability][cluster]") {
  const auto result = cairn::dbscan(identical_points(6), cairn::DbscanOptions{0.5, 5});
  CHECK(result.clusters == 1);
  CHECK(result.core_points == 6);
}

// input: ε = −1
TEST_CASE("lib.cluster.dbscan.negative_epsilon: a negative radius throws", "[reliability][cluster]") {
  CHECK(outcome([] {
          (void)cairn::dbscan(six_points(), cairn::DbscanOptions{-1.0, 5});
        }) == "invalid_input: cairn::dbscan: options.epsilon = -1: must be finite and >= 0");
}

// input: ε = NaN
TEST_CASE("lib.cluster.dbscan.nan_epsilon: a NaN radius throws", "[reliability][cluster]") {
  CHECK(outcome([] {
          (void)cairn::dbscan(six_points(), cairn::DbscanOptions{not_a_number, 5});
        }) == "invalid_input: cairn::dbscan: options.epsilon = nan: must be finite and >= 0");
}

// input: min_points = 0
TEST_CASE("lib.cluster.dbscan.zero_min_points: min_points = 0 throws", "[reliability][cluster]") {
  CHECK(outcome([] {
          (void)cairn::dbscan(six_points(), cairn::DbscanOptions{0.5, 0});
        }) == "invalid_input: cairn::dbscan: options.min_points = 0: must be >= 1");
}

// input: a −∞ coordinate
TEST_CASE("lib.cluster.dbscan.inf: an infinite coordinate is named", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::dbscan(with(six_points(), 0, 0, -infinity)); }) ==
        "invalid_input: cairn::dbscan: points[0][0] = -inf: must be finite");
}

// input: coordinates near ±1e200
TEST_CASE("lib.cluster.dbscan.overflow: coordinates near 1e200 throw", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::dbscan(huge_points()); }) ==
        "invalid_input: cairn::dbscan: points[0][0] = 9.9999999999999997e+199: magnitude must be at most 2.74e+153 for "
        "3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: a 2 × 3 matrix
TEST_CASE("lib.cluster.dbscan_precomputed.not_square: a non-square distance matrix throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::dbscan_precomputed(Eigen::MatrixXd::Zero(2, 3)); }) ==
        "invalid_input: cairn::dbscan_precomputed: distances.cols() = 3: must equal distances.rows() = 2 (a square "
        "matrix)");
}

// input: an asymmetric matrix
TEST_CASE("lib.cluster.dbscan_precomputed.asymmetric: an asymmetric distance matrix throws", "[reliability][cluster]") {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 3);
  d(0, 1) = 1.0;
  d(1, 0) = 2.0;
  CHECK(outcome([&] { (void)cairn::dbscan_precomputed(d); }) ==
        "invalid_input: cairn::dbscan_precomputed: distances(0, 1) = 1: must equal distances(1, 0) = 2 (a symmetric "
        "matrix)");
}

// input: 4 entries (not n(n − 1)/2 for any n)
TEST_CASE("lib.cluster.dbscan_condensed.bad_length: a condensed vector of 4 entries throws", "[reliability][cluster]") {
  const std::vector<double> d{1.0, 1.0, 1.0, 1.0};
  CHECK(outcome([&] { (void)cairn::dbscan_condensed(d); }) ==
        "invalid_input: cairn::dbscan_condensed: condensed.size() = 4: must be n(n - 1)/2 for some n (SciPy's "
        "condensed layout)");
}

// input: a negative entry
TEST_CASE("lib.cluster.dbscan_condensed.negative: a negative distance throws", "[reliability][cluster]") {
  const std::vector<double> d{1.0, -1.0, 1.0};
  CHECK(outcome([&] { (void)cairn::dbscan_condensed(d); }) ==
        "invalid_input: cairn::dbscan_condensed: condensed[1] = -1: must be >= 0");
}

// ---- agglomerative --------------------------------------------------------------------------------------------

// input: no points
TEST_CASE("lib.cluster.agglomerative.empty: agglomerative clustering of no points throws", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::agglomerative(Eigen::MatrixXd(0, 2)); }) ==
        "invalid_input: cairn::agglomerative: points.size() = 0: needs at least 1 point");
}

// input: one point
// outcome: a dendrogram of 1 point and no merges
TEST_CASE("lib.cluster.agglomerative.one_point: one point gives a dendrogram without merges",
          "[reliability][cluster]") {
  const auto d = cairn::agglomerative(Eigen::MatrixXd::Zero(1, 2));
  CHECK(d.points == 1);
  CHECK(d.merges.empty());
}

// input: five identical points, Ward linkage
// outcome: four merges, every height 0
TEST_CASE("lib.cluster.agglomerative.identical: identical points merge at height 0", "[reliability][cluster]") {
  cairn::AgglomerativeOptions options;
  options.linkage = cairn::Linkage::ward;
  const auto d = cairn::agglomerative(identical_points(5), options);
  REQUIRE(d.merges.size() == 4);
  for (const auto& m : d.merges) CHECK(m.height == 0.0);
}

// input: coordinates near ±1e200, Ward linkage
TEST_CASE("lib.cluster.agglomerative.overflow: coordinates near 1e200 throw instead of inf heights",
          "[reliability][cluster]") {
  cairn::AgglomerativeOptions options;
  options.linkage = cairn::Linkage::ward;
  CHECK(
      outcome([&] { (void)cairn::agglomerative(huge_points(), options); }) ==
      "invalid_input: cairn::agglomerative: points[0][0] = 9.9999999999999997e+199: magnitude must be at most "
      "2.74e+153 for 3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: a NaN coordinate
TEST_CASE("lib.cluster.agglomerative.nan: a NaN coordinate is named", "[reliability][cluster]") {
  CHECK(outcome([] { (void)cairn::agglomerative(with(six_points(), 3, 0, not_a_number)); }) ==
        "invalid_input: cairn::agglomerative: points[3][0] = nan: must be finite");
}

// input: 1000 points, average linkage, memory limit 1 MB (the matrix is 8 MB)
TEST_CASE("lib.cluster.agglomerative.over_memory_limit: a matrix past the limit throws limit_exceeded",
          "[reliability][cluster]") {
  const cairn::testing::MemoryLimit limit(1'000'000);
  cairn::AgglomerativeOptions options;
  options.linkage = cairn::Linkage::average;
  CHECK(outcome([&] { (void)cairn::agglomerative(Eigen::MatrixXd::Random(1000, 2), options); }) ==
        "limit_exceeded: cairn::agglomerative: distance matrix of 8.0 MB exceeds the memory limit of 1.0 MB");
}

// input: thread count −1
TEST_CASE("lib.cluster.agglomerative.threads_negative: a thread count of -1 throws", "[reliability][cluster]") {
  cairn::AgglomerativeOptions options;
  options.threads.count = -1;
  CHECK(outcome([&] { (void)cairn::agglomerative(six_points(), options); }) ==
        "invalid_input: cairn::agglomerative: options.threads.count = -1: must be >= 0");
}

// input: a matrix with a non-zero diagonal
TEST_CASE("lib.cluster.agglomerative_precomputed.diagonal: a non-zero diagonal throws", "[reliability][cluster]") {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 3);
  d(1, 1) = 1.0;
  CHECK(outcome([&] { (void)cairn::agglomerative_precomputed(d); }) ==
        "invalid_input: cairn::agglomerative_precomputed: distances(1, 1) = 1: the diagonal must be 0");
}

// input: a NaN entry
TEST_CASE("lib.cluster.agglomerative_condensed.nan: a NaN distance throws", "[reliability][cluster]") {
  const std::vector<double> d{1.0, not_a_number, 1.0};
  CHECK(outcome([&] { (void)cairn::agglomerative_condensed(d); }) ==
        "invalid_input: cairn::agglomerative_condensed: condensed[1] = nan: must be finite");
}

// input: threshold NaN
TEST_CASE("lib.cluster.cut_at_height.nan: cutting at a NaN height throws", "[reliability][cluster]") {
  const auto d = cairn::agglomerative(six_points());
  CHECK(outcome([&] { (void)cairn::cut_at_height(d, not_a_number); }) ==
        "invalid_input: cairn::cut_at_height: threshold = nan: must not be NaN");
}

// input: 0 clusters
TEST_CASE("lib.cluster.cut_into_clusters.zero: cutting into 0 clusters throws", "[reliability][cluster]") {
  const auto d = cairn::agglomerative(six_points());
  CHECK(outcome([&] { (void)cairn::cut_into_clusters(d, 0); }) ==
        "invalid_input: cairn::cut_into_clusters: clusters = 0: must be in 1 ... 6 (the number of points)");
}

// input: 7 clusters of 6 points
TEST_CASE("lib.cluster.cut_into_clusters.above_n: cutting into more clusters than points throws",
          "[reliability][cluster]") {
  const auto d = cairn::agglomerative(six_points());
  CHECK(outcome([&] { (void)cairn::cut_into_clusters(d, 7); }) ==
        "invalid_input: cairn::cut_into_clusters: clusters = 7: must be in 1 ... 6 (the number of points)");
}

// ---- choose_k -------------------------------------------------------------------------------------------------

// input: k_min = 1
TEST_CASE("lib.cluster.choose_k.k_min_one: k_min = 1 throws", "[reliability][cluster]") {
  cairn::ChooseKOptions options;
  options.k_min = 1;
  options.k_max = 3;
  CHECK(outcome([&] { (void)cairn::choose_k(six_points(), options); }) ==
        "invalid_input: cairn::choose_k: options.k_min = 1: must be at least 2");
}

// input: k_max = 6 for 6 points
TEST_CASE("lib.cluster.choose_k.k_max_n: k_max = n throws", "[reliability][cluster]") {
  cairn::ChooseKOptions options;
  options.k_max = 6;
  CHECK(outcome([&] { (void)cairn::choose_k(six_points(), options); }) ==
        "invalid_input: cairn::choose_k: options.k_max = 6: must be at most points.size() - 1 = 5");
}

// input: k_max < k_min
TEST_CASE("lib.cluster.choose_k.reversed: k_max below k_min throws", "[reliability][cluster]") {
  cairn::ChooseKOptions options;
  options.k_min = 4;
  options.k_max = 3;
  CHECK(outcome([&] { (void)cairn::choose_k(six_points(), options); }) ==
        "invalid_input: cairn::choose_k: options.k_max = 3: must be at least options.k_min = 4");
}

// input: coordinates near ±1e200
TEST_CASE("lib.cluster.choose_k.overflow: coordinates near 1e200 throw", "[reliability][cluster]") {
  cairn::ChooseKOptions options;
  options.k_max = 2;
  CHECK(outcome([&] { (void)cairn::choose_k(huge_points(), options); }) ==
        "invalid_input: cairn::choose_k: points[0][0] = 9.9999999999999997e+199: magnitude must be at most 2.74e+153 "
        "for 3 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: six identical points, K = 2 … 3
// outcome: `chosen_k` = 2; the indices NaN for every K (k-means finds one distinct cluster)
TEST_CASE("lib.cluster.choose_k.identical: identical points give NaN indices", "[reliability][cluster]") {
  cairn::ChooseKOptions options;
  options.k_max = 3;
  const auto result = cairn::choose_k(identical_points(6), options);
  CHECK(result.chosen_k == 2);
  for (const auto& score : result.scores) {
    CHECK(std::isnan(score.calinski_harabasz));
    CHECK(std::isnan(score.silhouette));
  }
}
