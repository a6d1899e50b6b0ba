// Concurrent readers: a fitted DensityMstClusterer, a DensityTree and ROC results (a RocCurve, a bootstrap
// ConfidenceInterval) are read from 7 threads at once through the core thread pool — every reader calling the const
// API — and every reader gets what a single-threaded read gets. Under ThreadSanitizer (scripts/sanitize.sh) these
// are the tests that would report a data race in a const member (a cache filled lazily, a shared scratch buffer).
#include <cairn/cluster.hpp>
#include <cairn/core/parallel.hpp>
#include <cairn/roc.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include "support/catch.hpp"
#include "threads_support.hpp"

namespace {

constexpr int readers = 7;
constexpr std::size_t reads = 28;  // blocks: each reader takes several

struct PredictionKey {
  std::size_t label, parent;
  double density, edge_length;
  bool densest, long_edge, new_cluster;
  bool operator==(const PredictionKey&) const = default;
};

PredictionKey key(const cairn::DensityMstPrediction& p) {
  return {p.label, p.parent, p.density, p.edge_length, p.densest, p.long_edge, p.new_cluster};
}

}  // namespace

TEST_CASE("threads: a fitted DensityMstClusterer is safe to read from several threads", "[threads][readers]") {
  const Eigen::MatrixXd x = threads_test::blobs(41, 800, 3, 4);
  const Eigen::MatrixXd query_rows = threads_test::blobs(42, 100, 3, 4);
  std::vector<std::array<double, 3> > queries;
  for (Eigen::Index q = 0; q < query_rows.rows(); ++q)
    queries.push_back({query_rows(q, 0), query_rows(q, 1), query_rows(q, 2)});
  cairn::DensityMstClusterer<> clusterer(cairn::DensityMstParameters::paper());
  clusterer.fit(x);
  const auto& fitted = clusterer;  // only the const API from here on
  std::vector<PredictionKey> expected;
  for (const auto& q : queries) expected.push_back(key(fitted.predict(q)));
  const std::vector<std::size_t> labels = fitted.clustering().labels;

  std::vector<std::vector<PredictionKey> > got(reads);
  std::vector<std::size_t> label_sums(reads);
  cairn::parallel_for(
      reads,
      [&](std::size_t r) {
        // each block predicts every query (starting at a different one) and reads the clustering and the tree
        const std::size_t n = queries.size();
        got[r].resize(n);
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t q = (k + r * 7) % n;
          got[r][q] = key(fitted.predict(queries[q]));
        }
        label_sums[r] =
            std::accumulate(fitted.clustering().labels.begin(), fitted.clustering().labels.end(), fitted.tree().size());
      },
      readers);
  const std::size_t label_sum = std::accumulate(labels.begin(), labels.end(), fitted.tree().size());
  for (std::size_t r = 0; r < reads; ++r) {
    INFO("read " << r);
    CHECK(got[r] == expected);
    CHECK(label_sums[r] == label_sum);
  }
}

TEST_CASE("threads: a DensityTree is safe to read (and prune) from several threads", "[threads][readers]") {
  const Eigen::MatrixXd x = threads_test::blobs(43, 1500, 4, 5);
  const cairn::DensityTree tree(x);
  const auto parameters = cairn::DensityMstParameters::paper();
  const cairn::DensityMstClustering expected = cairn::prune(tree, parameters);
  std::vector<cairn::DensityMstClustering> got(reads);
  std::vector<std::size_t> denser_counts(reads);
  cairn::parallel_for(
      reads,
      [&](std::size_t r) {
        got[r] = cairn::prune(tree, parameters);
        std::size_t count = 0;
        for (std::size_t i = 0; i < tree.size(); ++i) count += tree.root() != i && tree.denser(tree.parent[i], i);
        denser_counts[r] = count;
      },
      readers);
  for (std::size_t r = 0; r < reads; ++r) {
    INFO("read " << r);
    CHECK(got[r].labels == expected.labels);
    CHECK(got[r].cut_pass == expected.cut_pass);
    CHECK(got[r].cluster_count == expected.cluster_count);
    CHECK(denser_counts[r] == tree.size() - 1);  // every parent is denser than its child
  }
}

TEST_CASE("threads: a RocCurve and a bootstrap interval are safe to read from several threads", "[threads][readers]") {
  cairn::Rng rng(44);
  std::vector<double> scores;
  std::vector<int> labels;
  for (int i = 0; i < 3000; ++i) {
    const int label = cairn::uniform01(rng) < 0.4 ? 1 : 0;
    labels.push_back(label);
    scores.push_back(std::round((cairn::standard_normal(rng) + label) * 20) / 20);
  }
  const cairn::RocCurve curve = cairn::roc_curve(scores, labels);
  const cairn::ConfidenceInterval ci =
      cairn::bootstrap_auc_ci(scores, labels, {.replicates = 200, .seed = 5, .threads = {readers}});
  struct Reading {
    double auc, partial, best, youden, replicate_mean, lower;
    bool operator==(const Reading&) const = default;
  };
  const auto read = [&] {
    return Reading{cairn::auc(curve),
                   cairn::partial_auc(curve, {.max_fall_out = 0.2}).standardized,
                   cairn::best_threshold(curve).threshold,
                   cairn::youden_threshold(curve).threshold,
                   std::accumulate(ci.replicate_auc.begin(), ci.replicate_auc.end(), 0.0),
                   ci.lower};
  };
  const Reading expected = read();
  std::vector<Reading> got(reads);
  cairn::parallel_for(
      reads, [&](std::size_t r) { got[r] = read(); }, readers);
  for (std::size_t r = 0; r < reads; ++r) CHECK(got[r] == expected);
}
