// Bit-identical results for 1, 2, 3 and 7 threads: the density tree (fast and generic paths), the density-MST
// clusterer's fit, the training scenes, the parameter evaluation and the training search, DBSCAN and its
// ε-neighbourhoods, k-means (Lloyd and Hamerly) and kmeans_predict, agglomerative clustering (every linkage),
// choose_k and the silhouette.
#include <cairn/cluster.hpp>
#include <cairn/measure.hpp>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "support/catch.hpp"
#include "threads_support.hpp"

using threads_test::for_each_count;

namespace {

void same_tree(const cairn::DensityTree& a, const cairn::DensityTree& b) {
  CHECK(a.density == b.density);
  CHECK(a.order == b.order);
  CHECK(a.rank == b.rank);
  CHECK(a.parent == b.parent);
  CHECK(a.edge_length == b.edge_length);
  CHECK(a.subtree_size == b.subtree_size);
}

/// Euclidean through a lambda-like type: the density tree's generic path (one metric call per pair).
struct WrappedEuclidean {
  template <class A, class B>
  double operator()(const A& a, const B& b) const {
    return cairn::Euclidean{}(a, b);
  }
};

bool same_parameters(const cairn::DensityMstParameters& a, const cairn::DensityMstParameters& b) {
  return a.C1 == b.C1 && a.K1 == b.K1 && a.L1 == b.L1 && a.C2 == b.C2 && a.K2 == b.K2 && a.L2 == b.L2 &&
         a.min_members == b.min_members && a.passes == b.passes && a.density == b.density;
}

/// `count` scenes of 1 … 4 blobs of `per_blob` points in 2-d.
struct Scenes {
  std::vector<Eigen::MatrixXd> points;
  std::vector<std::size_t> counts;
};
Scenes scenes(std::size_t count, std::size_t per_blob, std::uint64_t seed) {
  Scenes out;
  for (std::size_t s = 0; s < count; ++s) {
    auto rng = cairn::Rng::stream(seed, s);
    const std::size_t k = 1 + s % 4;
    Eigen::MatrixXd x(static_cast<Eigen::Index>(k * per_blob), 2);
    for (std::size_t b = 0; b < k; ++b) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(b) / 4.0;
      for (std::size_t i = 0; i < per_blob; ++i) {
        const auto row = static_cast<Eigen::Index>(b * per_blob + i);
        x(row, 0) = 12.0 * std::cos(angle) + 4.0 * cairn::standard_normal(rng) * 0.5;
        x(row, 1) = 12.0 * std::sin(angle) + 4.0 * cairn::standard_normal(rng) * 0.5;
      }
    }
    out.points.push_back(std::move(x));
    out.counts.push_back(k);
  }
  return out;
}

}  // namespace

TEST_CASE("threads: DensityTree, fast and generic paths", "[threads][density_tree]") {
  // n²·d = 1100² · 16 is above 2²⁴, where the fast path starts using several threads.
  const Eigen::MatrixXd x = threads_test::blobs(31, 1100, 16, 6);
  for_each_count([&](int t) { return cairn::DensityTree(x, cairn::Euclidean{}, cairn::InverseSum{}, {{t}}); },
                 same_tree);
  const Eigen::MatrixXf xf = x.cast<float>();
  for_each_count([&](int t) { return cairn::DensityTree(xf, cairn::Euclidean{}, cairn::SumInverse{}, {{t}}); },
                 same_tree);
  const Eigen::MatrixXd small = x.topRows(300);
  for_each_count([&](int t) { return cairn::DensityTree(small, WrappedEuclidean{}, cairn::InverseSum{}, {{t}}); },
                 same_tree);
}

TEST_CASE("threads: DensityMstClusterer::fit", "[threads][density_mst]") {
  const Eigen::MatrixXd x = threads_test::blobs(32, 1100, 14, 5);
  for_each_count(
      [&](int t) {
        cairn::DensityMstClusterer<> clusterer(cairn::DensityMstParameters::paper());
        clusterer.fit(x, {{t}});
        return clusterer;
      },
      [](const auto& a, const auto& b) {
        same_tree(a.tree(), b.tree());
        CHECK(a.clustering().labels == b.clustering().labels);
        CHECK(a.clustering().cut_pass == b.clustering().cut_pass);
      });
}

TEST_CASE("threads: density-MST training scenes, parameter evaluation and training", "[threads][train]") {
  const Scenes data = scenes(8, 60, 21);
  const auto build = [&](int t) {
    return cairn::make_density_mst_training_scenes(data.points, data.counts, cairn::DensityKind::inverse_sum,
                                                   cairn::Euclidean{}, cairn::Threads{t});
  };
  for_each_count(build, [](const auto& a, const auto& b) {
    REQUIRE(a.size() == b.size());
    for (std::size_t s = 0; s < a.size(); ++s) same_tree(a.trees()[s], b.trees()[s]);
  });
  const auto training = build(1);
  for_each_count(
      [&](int t) {
        return cairn::evaluate_density_mst_parameters(training, cairn::DensityMstParameters::paper(),
                                                      cairn::Threads{t});
      },
      [](const auto& a, const auto& b) {
        CHECK(a.clusters_found == b.clusters_found);
        CHECK(a.mean_count_error == b.mean_count_error);
      });
  for_each_count(
      [&](int t) {
        cairn::DensityMstTrainingOptions options;
        options.seed = 42;
        options.max_evaluations = 80;
        options.initial_samples = 12;
        options.target_error = -1.0;  // run the whole budget
        options.block_nodes = 64;     // several blocks of scenes per evaluation
        options.threads = cairn::Threads{t};
        return cairn::train_density_mst(training, options);
      },
      [](const auto& a, const auto& b) {
        CHECK(same_parameters(a.parameters, b.parameters));
        CHECK(a.training_error == b.training_error);
        CHECK(a.evaluations == b.evaluations);
        CHECK(a.training.clusters_found == b.training.clusters_found);
      });
}

TEST_CASE("threads: DBSCAN and epsilon_neighbourhoods", "[threads][dbscan]") {
  const Eigen::MatrixXd x = threads_test::blobs(33, 1500, 3, 8);
  for_each_count(
      [&](int t) {
        return cairn::dbscan(x, {1.0, 6, cairn::Threads{t}});
      },
      [](const auto& a, const auto& b) {
        CHECK(a.labels == b.labels);
        CHECK(a.core == b.core);
        CHECK(a.neighbours == b.neighbours);
      });
  for_each_count(
      [&](int t) {
        return cairn::dbscan(x, {1.0, 6, cairn::Threads{t}}, WrappedEuclidean{});
      },
      [](const auto& a, const auto& b) { CHECK(a.labels == b.labels); });
  for_each_count([&](int t) { return cairn::epsilon_neighbourhoods(x, 1.0, cairn::Euclidean{}, cairn::Threads{t}); },
                 [](const auto& a, const auto& b) {
                   CHECK(a.offset == b.offset);
                   CHECK(a.index == b.index);
                 });
}

TEST_CASE("threads: k-means (Lloyd, Hamerly), kmeans_predict and choose_k", "[threads][kmeans]") {
  const Eigen::MatrixXd x = threads_test::blobs(34, 2000, 8, 10);
  for (const auto algorithm : {cairn::KMeansAlgorithm::lloyd, cairn::KMeansAlgorithm::hamerly}) {
    INFO("algorithm " << static_cast<int>(algorithm));
    for_each_count(
        [&](int t) { return cairn::kmeans(x, 10, {.restarts = 2, .algorithm = algorithm, .seed = 4, .threads = {t}}); },
        [](const auto& a, const auto& b) {
          CHECK(a.labels == b.labels);
          CHECK(threads_test::same_matrix(a.centres, b.centres));
          CHECK(a.inertia == b.inertia);
          CHECK(a.iterations == b.iterations);
        });
  }
  const auto clustering = cairn::kmeans(x, 10, {.seed = 4, .threads = {1}});
  for_each_count([&](int t) { return cairn::kmeans_predict(x, clustering, cairn::Euclidean{}, cairn::Threads{t}); },
                 [](const auto& a, const auto& b) { CHECK(a == b); });
  const Eigen::MatrixXd y = x.topRows(600);
  for_each_count(
      [&](int t) { return cairn::choose_k(y, {.k_min = 2, .k_max = 5, .kmeans = {.seed = 2, .threads = {t}}}); },
      [](const auto& a, const auto& b) {
        CHECK(a.chosen_k == b.chosen_k);
        REQUIRE(a.scores.size() == b.scores.size());
        for (std::size_t i = 0; i < a.scores.size(); ++i) {
          CHECK(a.scores[i].inertia == b.scores[i].inertia);
          CHECK(a.scores[i].silhouette == b.scores[i].silhouette);
          CHECK(a.scores[i].calinski_harabasz == b.scores[i].calinski_harabasz);
        }
      });
}

TEST_CASE("threads: agglomerative clustering, every linkage", "[threads][agglomerative]") {
  const Eigen::MatrixXd x = threads_test::blobs(35, 500, 6, 7);
  for (const auto linkage :
       {cairn::Linkage::single, cairn::Linkage::complete, cairn::Linkage::average, cairn::Linkage::ward}) {
    INFO("linkage " << static_cast<int>(linkage));
    const auto same = [](const cairn::Dendrogram& a, const cairn::Dendrogram& b) {
      REQUIRE(a.merges.size() == b.merges.size());
      for (std::size_t r = 0; r < a.merges.size(); ++r) {
        REQUIRE(a.merges[r].a == b.merges[r].a);
        REQUIRE(a.merges[r].b == b.merges[r].b);
        REQUIRE(a.merges[r].height == b.merges[r].height);
      }
    };
    for_each_count([&](int t) { return cairn::agglomerative(x, {linkage, cairn::Threads{t}}); }, same);
    for_each_count(
        [&](int t) {
          return cairn::agglomerative(x, {linkage, cairn::Threads{t}}, WrappedEuclidean{});
        },
        same);
  }
}

TEST_CASE("threads: silhouette_samples, fast and generic paths", "[threads][silhouette]") {
  const Eigen::MatrixXd x = threads_test::blobs(36, 800, 5, 4);
  std::vector<long> labels(static_cast<std::size_t>(x.rows()));
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<long>(i % 4);
  for_each_count([&](int t) { return cairn::silhouette_samples(x, labels, cairn::Euclidean{}, cairn::Threads{t}); },
                 [](const auto& a, const auto& b) { CHECK(a == b); });
  for_each_count([&](int t) { return cairn::silhouette_samples(x, labels, WrappedEuclidean{}, cairn::Threads{t}); },
                 [](const auto& a, const auto& b) { CHECK(a == b); });
}
