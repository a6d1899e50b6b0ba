// Within/between scatter and the Calinski–Harabasz index (Calinski & Harabasz 1974): hand-computed values, the
// decomposition total = within + between against a direct sum, and bad input.
#include <cairn/measure.hpp>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "cairn/core/random.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

TEST_CASE("cluster_scatter and calinski_harabasz: two 1-D clusters by hand", "[measure][scatter]") {
  // Centres 1 and 11, mean 6: tr(W) = 1 + 1 + 1 + 1 = 4, tr(B) = 2·5² + 2·5² = 100, CH = (100 / 1) / (4 / 2) = 50.
  const std::vector<std::array<double, 1>> points{{0.0}, {2.0}, {10.0}, {12.0}};
  const std::vector<int> labels{4, 4, -1, -1};
  const auto s = cairn::cluster_scatter(points, labels);
  CHECK(s.within == 4.0);
  CHECK(s.between == 100.0);
  CHECK(s.clusters == 2);
  CHECK(s.points == 4);
  CHECK(s.labels == std::vector<std::int64_t>{-1, 4});
  CHECK(s.sizes == std::vector<std::size_t>{2, 2});
  CHECK(s.centres[0][0] == 11.0);
  CHECK(s.centres[1][0] == 1.0);
  CHECK(cairn::calinski_harabasz(points, labels) == 50.0);
}

TEST_CASE("cluster_scatter: within + between is the total scatter (random 3-D points, 4 clusters)",
          "[measure][scatter]") {
  cairn::Rng rng(7);
  Eigen::MatrixXd x(60, 3);
  std::vector<std::size_t> labels(60);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    labels[static_cast<std::size_t>(i)] = static_cast<std::size_t>(i % 4);
    for (Eigen::Index k = 0; k < 3; ++k) x(i, k) = cairn::standard_normal(rng) + 3.0 * static_cast<double>(i % 4);
  }
  const auto s = cairn::cluster_scatter(x, labels);
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const double total = (x.rowwise() - mean).squaredNorm();
  CHECK(s.within + s.between == Approx(total).epsilon(1e-12));
  // The written-out formula, brute force over clusters.
  double within = 0.0;
  for (std::size_t c = 0; c < 4; ++c) {
    Eigen::RowVectorXd centre = Eigen::RowVectorXd::Zero(3);
    double count = 0.0;
    for (std::size_t i = 0; i < 60; ++i) {
      if (labels[i] == c) {
        centre += x.row(static_cast<Eigen::Index>(i));
        count += 1.0;
      }
    }
    centre /= count;
    for (std::size_t i = 0; i < 60; ++i) {
      if (labels[i] == c) within += (x.row(static_cast<Eigen::Index>(i)) - centre).squaredNorm();
    }
  }
  CHECK(s.within == Approx(within).epsilon(1e-12));
  CHECK(cairn::calinski_harabasz(s) == Approx((s.between / 3.0) / (within / 56.0)).epsilon(1e-12));
}

TEST_CASE("calinski_harabasz: zero within-cluster scatter is 1, as scikit-learn", "[measure][scatter]") {
  const std::vector<std::array<double, 2>> points{{0.0, 0.0}, {0.0, 0.0}, {5.0, 1.0}, {5.0, 1.0}};
  const std::vector<int> labels{0, 0, 1, 1};
  CHECK(cairn::calinski_harabasz(points, labels) == 1.0);
}

TEST_CASE("cluster_scatter and calinski_harabasz: bad input is rejected with the argument named",
          "[measure][scatter][bad-input]") {
  const std::vector<std::array<double, 1>> points{{0.0}, {1.0}, {2.0}};
  CHECK_THROWS_WITH(cairn::cluster_scatter(points, std::vector<int>{0, 1}),
                    "cairn::cluster_scatter: labels.size() = 2: must equal points.size() = 3");
  CHECK_THROWS_WITH(cairn::calinski_harabasz(points, std::vector<int>{0, 0, 0}),
                    "cairn::calinski_harabasz: clusters = 1: must be in [2, points - 1] = [2, 2]");
  CHECK_THROWS_WITH(cairn::calinski_harabasz(points, std::vector<int>{0, 1, 2}),
                    "cairn::calinski_harabasz: clusters = 3: must be in [2, points - 1] = [2, 2]");
  const std::vector<std::array<double, 1>> bad{{0.0}, {std::nan("")}, {2.0}};
  CHECK_THROWS_AS(cairn::cluster_scatter(bad, std::vector<int>{0, 1, 1}), cairn::invalid_input);
}
