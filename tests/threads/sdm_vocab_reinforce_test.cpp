// Bit-identical results for 1, 2, 3 and 7 threads: the sparse distributed memories (binary: write, activate,
// activate_many, read_many, distances; arithmetic: write, read, distances), the vocabulary's set-distance matrix,
// set classes, per-class k-means words and word assignment, and REINFORCE's local learner and case-based baseline.
#include <cairn/reinforce.hpp>
#include <cairn/sdm.hpp>
#include <cairn/vocab.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <tuple>
#include <vector>

#include "support/catch.hpp"
#include "threads_support.hpp"

using threads_test::for_each_count;

namespace {

cairn::FeatureStore<float> random_store(std::size_t sets, std::size_t max_size, std::size_t d, std::uint64_t seed) {
  cairn::Rng rng(seed);
  cairn::FeatureStore<float> store(d);
  for (std::size_t s = 0; s < sets; ++s) {
    const std::size_t n = 1 + cairn::uniform_index(rng, max_size);
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(static_cast<Eigen::Index>(n),
                                                                            static_cast<Eigen::Index>(d));
    std::vector<double> theta(n);
    const double centre = static_cast<double>(s % 4);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < d; ++k) {
        x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
            static_cast<float>(centre + 0.3 * cairn::uniform01(rng));
      }
      theta[i] = cairn::uniform01(rng) * std::numbers::pi / 2;
    }
    store.add_set(x, theta);
  }
  return store;
}

std::vector<int> random_bytes(cairn::Rng& rng, std::size_t n) {
  std::vector<int> v(n);
  for (auto& b : v) b = static_cast<int>(cairn::uniform_index(rng, 256));
  return v;
}

}  // namespace

TEST_CASE("threads: binary SDM write, activate, activate_many, read_many and distances", "[threads][sdm]") {
  cairn::SdmParameters p;
  p.address_bits = 500;
  p.locations = 10000;
  p.radius = 225;
  p.seed = 11;
  const auto run = [&](int t) {
    cairn::SparseDistributedMemory<> memory(p);
    cairn::Rng rng(4);
    std::vector<std::vector<std::size_t> > written;
    for (int i = 0; i < 12; ++i) {
      const auto a = cairn::BitVector::random(500, rng);
      const auto d = cairn::BitVector::random(500, rng);
      written.push_back(memory.write(a, d, cairn::Threads{t}).locations);
    }
    std::vector<cairn::BitVector> cues;
    for (int c = 0; c < 9; ++c) cues.push_back(cairn::BitVector::random(500, rng));
    const auto active = memory.activate_many(cues, cairn::Threads{t});
    const auto reads = memory.read_many(cues, cairn::Threads{t});
    std::vector<std::vector<std::size_t> > active_locations;
    std::vector<std::vector<double> > sums;
    for (const auto& a : active) active_locations.push_back(a.locations);
    for (const auto& r : reads) sums.push_back(r.sums);
    const auto counters = memory.counters();
    return std::tuple{written, active_locations, sums, memory.distances(cues[0], cairn::Threads{t}),
                      std::vector<std::int8_t>(counters.begin(), counters.end())};
  };
  for_each_count(run, [](const auto& a, const auto& b) {
    CHECK(std::get<0>(a) == std::get<0>(b));
    CHECK(std::get<1>(a) == std::get<1>(b));
    CHECK(std::get<2>(a) == std::get<2>(b));
    CHECK(std::get<3>(a) == std::get<3>(b));
    CHECK(std::get<4>(a) == std::get<4>(b));
  });
}

TEST_CASE("threads: arithmetic SDM write, read and distances", "[threads][sdm]") {
  const cairn::ArithmeticSdmParameters p{
      .address_values = 20, .data_values = 7, .locations = 12000, .radius = 1300, .learning_rate = 0.4, .seed = 77};
  const auto run = [&](int t) {
    cairn::ArithmeticSparseDistributedMemory memory(p);
    cairn::Rng rng(8);
    std::vector<std::vector<std::size_t> > written;
    for (int item = 0; item < 30; ++item) {
      const auto a = random_bytes(rng, 20);
      const auto d = random_bytes(rng, 7);
      written.push_back(memory.write(a, d, cairn::Threads{t}).locations);
    }
    std::vector<std::vector<double> > means;
    std::vector<std::vector<std::uint32_t> > distances;
    for (int trial = 0; trial < 5; ++trial) {
      const auto cue = random_bytes(rng, 20);
      means.push_back(memory.read(cue, cairn::Threads{t}).means);
      distances.push_back(memory.distances(cue, cairn::Threads{t}));
    }
    std::vector<float> stored;
    for (std::size_t i = 0; i < p.locations; ++i) {
      const auto v = memory.stored_values(i);
      stored.insert(stored.end(), v.begin(), v.end());
    }
    return std::tuple{written, means, distances, stored};
  };
  for_each_count(run, [](const auto& a, const auto& b) {
    CHECK(std::get<0>(a) == std::get<0>(b));
    CHECK(std::get<1>(a) == std::get<1>(b));
    CHECK(std::get<2>(a) == std::get<2>(b));
    CHECK(std::get<3>(a) == std::get<3>(b));
  });
}

TEST_CASE("threads: vocabulary set distances, set classes, words and assignment", "[threads][vocab]") {
  const auto store = random_store(60, 25, 16, 5);
  const auto matrix = [&](int t) {
    cairn::SetDistanceOptions options;
    options.threads.count = t;
    return cairn::set_distance_matrix(store, options);
  };
  for_each_count(matrix, [](const auto& a, const auto& b) { CHECK(threads_test::same_matrix(a, b)); });
  const Eigen::MatrixXd distances = matrix(1);
  for (const auto clustering : {cairn::SetClustering::dbscan, cairn::SetClustering::agglomerative}) {
    for_each_count(
        [&](int t) {
          cairn::SetClassOptions options;
          options.clustering = clustering;
          options.epsilon = 0.5;
          options.threshold = 0.5;
          options.threads.count = t;
          return cairn::classify_sets(distances, options);
        },
        [](const cairn::SetClasses& a, const cairn::SetClasses& b) {
          CHECK(a.class_of_set == b.class_of_set);
          CHECK(a.class_count == b.class_count);
        });
  }
  cairn::SetClassOptions class_options;
  class_options.epsilon = 0.5;
  const auto classes = cairn::classify_sets(distances, class_options);
  const auto vocabulary = [&](int t) {
    cairn::VocabularyOptions options;
    options.words = 40;
    options.kmeans.seed = 3;
    options.kmeans.threads.count = t;
    return cairn::build_vocabulary(store, classes, options);
  };
  for_each_count(vocabulary, [](const auto& a, const auto& b) {
    CHECK(threads_test::same_matrix(a.words, b.words));
    CHECK(a.theta == b.theta);
    CHECK(a.word_class == b.word_class);
  });
  const auto words = vocabulary(1);
  for_each_count(
      [&](int t) {
        cairn::AssignmentOptions options;
        options.threads.count = t;
        return cairn::assign_words(words, store, options);
      },
      [](const auto& a, const auto& b) {
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
          REQUIRE(a[i].word == b[i].word);
          REQUIRE(a[i].nearest == b[i].nearest);
          REQUIRE(a[i].distance == b[i].distance);
        }
      });
}

TEST_CASE("threads: REINFORCE local learner and case-based baseline", "[threads][reinforce]") {
  const Eigen::MatrixXd x = threads_test::blobs(9, 90, 3, 3);
  std::vector<std::size_t> blob(static_cast<std::size_t>(x.rows()));
  for (std::size_t i = 0; i < blob.size(); ++i) blob[i] = i % 3;
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("p", 2, 0.0, 1.0)});
  const double target[3] = {3.0, 0.0, 2.0};
  const cairn::RewardFunction reward = [&](std::size_t i, std::span<const double> q) {
    return std::max(0.0, 1.0 - 0.3 * std::fabs(q[0] - target[blob[i]]));
  };
  for_each_count(
      [&](int t) {
        cairn::LocalLearnerOptions options;
        options.partition = {.components = 2, .k_min = 2, .k_max = 5, .restarts = 3};
        options.sweeps = 15;
        options.seed = 7;
        options.threads = {t};
        return cairn::train_local_networks(x, codec, reward, options);
      },
      [](const cairn::LocalModel& a, const cairn::LocalModel& b) {
        REQUIRE(a.region_count() == b.region_count());
        CHECK(a.centres == b.centres);
        for (std::size_t k = 0; k < a.region_count(); ++k) {
          CHECK(a.regions[k].samples == b.regions[k].samples);
          CHECK(a.regions[k].mean_reward == b.regions[k].mean_reward);
          const auto wa = a.networks[k].weights(), wb = b.networks[k].weights();
          CHECK(std::vector<double>(wa.begin(), wa.end()) == std::vector<double>(wb.begin(), wb.end()));
        }
      });
  for_each_count(
      [&](int t) {
        return cairn::train_case_based(x, codec, reward,
                                       {.partition = {.components = 2, .k_max = 5}, .seed = 2, .threads = {t}});
      },
      [](const cairn::CaseBasedModel& a, const cairn::CaseBasedModel& b) {
        CHECK(a.cases == b.cases);
        REQUIRE(a.best.size() == b.best.size());
        for (std::size_t k = 0; k < a.best.size(); ++k) {
          CHECK(a.best[k].indices == b.best[k].indices);
          CHECK(a.best[k].reward == b.best[k].reward);
        }
      });
}
