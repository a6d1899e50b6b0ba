// Rows of docs/reliability.md for the vocabulary module (feature store, set distances, set classes, vocabulary
// building, word assignment, class accuracy, the vocabulary file): each TEST_CASE is named by its row id and asserts
// the documented outcome.
#include <cairn/vocab.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// A store of three tracked sets of two 2-dimensional descriptors each.
cairn::FeatureStore<float> three_sets() {
  cairn::FeatureStore<float> store(2);
  for (int s = 0; s < 3; ++s) {
    Eigen::MatrixXf x(2, 2);
    x << static_cast<float>(s), 0.0f, static_cast<float>(s), 1.0f;
    (void)store.add_set(x, std::vector<double>{0.1, 0.2});
  }
  return store;
}

}  // namespace

// entry: `FeatureStore` (constructor)
// input: dimension 0
TEST_CASE("lib.vocab.FeatureStore.zero_dimension: a store of 0-dimensional descriptors throws",
          "[reliability][vocab]") {
  CHECK(outcome([] { cairn::FeatureStore<float> store(0); }) ==
        "invalid_input: cairn::FeatureStore: dimension = 0: must be at least 1");
}

// entry: `FeatureStore::add_set`
// input: an empty set
TEST_CASE("lib.vocab.FeatureStore.empty_set: adding an empty set throws", "[reliability][vocab]") {
  cairn::FeatureStore<float> store(2);
  CHECK(outcome([&] { (void)store.add_set(Eigen::MatrixXf(0, 2), std::vector<double>{}); }) ==
        "invalid_input: cairn::FeatureStore::add_set: descriptors: a tracked set must have at least one feature");
}

// entry: `FeatureStore::add_set`
// input: 2 descriptors, 1 altitude
TEST_CASE("lib.vocab.FeatureStore.theta_size: altitudes of another size throw", "[reliability][vocab]") {
  cairn::FeatureStore<float> store(2);
  CHECK(outcome([&] { (void)store.add_set(Eigen::MatrixXf::Zero(2, 2), std::vector<double>{0.1}); }) ==
        "invalid_input: cairn::FeatureStore::add_set: theta.size() = 1: must equal descriptors.size() = 2");
}

// entry: `FeatureStore::add_set`
// input: descriptors of dimension 3 for a store of 2
TEST_CASE("lib.vocab.FeatureStore.dimension: descriptors of another dimension throw", "[reliability][vocab]") {
  cairn::FeatureStore<float> store(2);
  CHECK(outcome([&] {
          (void)store.add_set(Eigen::MatrixXf::Zero(2, 3), std::vector<double>{0.1, 0.2});
        }) ==
        "invalid_input: cairn::FeatureStore::add_set: descriptors dimension = 3: must equal the store's dimension 2");
}

// entry: `FeatureStore::add_set`
// input: a NaN altitude
TEST_CASE("lib.vocab.FeatureStore.nan_theta: a NaN altitude throws", "[reliability][vocab]") {
  cairn::FeatureStore<float> store(2);
  CHECK(outcome([&] {
          (void)store.add_set(Eigen::MatrixXf::Zero(2, 2), std::vector<double>{0.1, not_a_number});
        }) == "invalid_input: cairn::FeatureStore::add_set: theta[1] = nan: must be finite");
}

// input: an empty store
TEST_CASE("lib.vocab.set_distance_matrix.empty: distances of an empty store throw", "[reliability][vocab]") {
  const cairn::FeatureStore<float> store(2);
  CHECK(outcome([&] { (void)cairn::set_distance_matrix(store); }) ==
        "invalid_input: cairn::set_distance_matrix: store: has no tracked sets");
}

// input: thread count −1
TEST_CASE("lib.vocab.set_distance_matrix.threads_negative: a thread count of -1 throws", "[reliability][vocab]") {
  cairn::SetDistanceOptions options;
  options.threads.count = -1;
  CHECK(outcome([&] { (void)cairn::set_distance_matrix(three_sets(), options); }) ==
        "invalid_input: cairn::set_distance_matrix: options.threads.count = -1: must be >= 0");
}

// input: three sets under a memory limit of 100 bytes
TEST_CASE("lib.vocab.set_distance_matrix.over_memory_limit: a matrix past the memory limit throws limit_exceeded",
          "[reliability][vocab]") {
  const auto store = three_sets();
  const cairn::testing::MemoryLimit limit(100);
  CHECK(outcome([&] { (void)cairn::set_distance_matrix(store); }) ==
        "limit_exceeded: cairn::set_distance_matrix: set distance matrix of 144 bytes exceeds the memory limit of 100 "
        "bytes");
}

// input: a 2 × 3 matrix
TEST_CASE("lib.vocab.classify_sets.not_square: a non-square distance matrix throws", "[reliability][vocab]") {
  CHECK(outcome([] { (void)cairn::classify_sets(Eigen::MatrixXd::Zero(2, 3)); }) ==
        "invalid_input: cairn::symmetrise: distances.cols() = 3: must equal distances.rows() = 2");
}

// input: ε = −1
TEST_CASE("lib.vocab.classify_sets.negative_epsilon: a negative epsilon throws", "[reliability][vocab]") {
  cairn::SetClassOptions options;
  options.epsilon = -1.0;
  CHECK(outcome([&] { (void)cairn::classify_sets(Eigen::MatrixXd::Zero(3, 3), options); }) ==
        "invalid_input: cairn::classify_sets: options.epsilon = -1: must be finite and >= 0");
}

// input: K = 0 words
TEST_CASE("lib.vocab.build_vocabulary.zero_words: a vocabulary of 0 words throws", "[reliability][vocab]") {
  const auto store = three_sets();
  const auto classes = cairn::classify_sets(cairn::set_distance_matrix(store));
  cairn::VocabularyOptions options;
  options.words = 0;
  CHECK(outcome([&] { (void)cairn::build_vocabulary(store, classes, options); }) ==
        "invalid_input: cairn::build_vocabulary: options.words = 0: must be at least 1");
}

// input: classes of 2 sets for a store of 3
TEST_CASE("lib.vocab.build_vocabulary.classes_size: classes of another size than the store throw",
          "[reliability][vocab]") {
  const auto store = three_sets();
  const auto classes = cairn::classify_sets(Eigen::MatrixXd::Zero(2, 2));
  CHECK(outcome([&] { (void)cairn::build_vocabulary(store, classes); }) ==
        "invalid_input: cairn::build_vocabulary: classes.class_of_set.size() = 2: must equal store sets.size() = 3");
}

// input: descriptors of dimension 3 for a vocabulary of 2
TEST_CASE("lib.vocab.assign_words.dimension: descriptors of another dimension throw", "[reliability][vocab]") {
  const auto store = three_sets();
  const auto vocabulary = cairn::build_kmeans_vocabulary(store);
  CHECK(outcome([&] {
          (void)cairn::assign_words(vocabulary, Eigen::MatrixXf::Zero(1, 3), std::vector<double>{0.0});
        }) == "invalid_input: cairn::assign_words: descriptors dimension = 3: must equal the vocabulary's dimension 2");
}

// input: match threshold −1
TEST_CASE("lib.vocab.assign_words.negative_threshold: a negative match threshold throws", "[reliability][vocab]") {
  const auto store = three_sets();
  const auto vocabulary = cairn::build_kmeans_vocabulary(store);
  cairn::AssignmentOptions options;
  options.match_threshold = -1.0;
  CHECK(outcome([&] {
          (void)cairn::assign_words(vocabulary, Eigen::MatrixXf::Zero(1, 2), std::vector<double>{0.0}, options);
        }) == "invalid_input: cairn::assign_words: options.match_threshold = -1: must be >= 0 (or +inf)");
}

// input: no descriptors
// outcome: no assignments (an empty vector)
TEST_CASE("lib.vocab.assign_words.empty: assigning no descriptors returns nothing", "[reliability][vocab]") {
  const auto store = three_sets();
  const auto vocabulary = cairn::build_kmeans_vocabulary(store);
  CHECK(cairn::assign_words(vocabulary, Eigen::MatrixXf(0, 2), std::vector<double>{}).empty());
}

// input: no features
TEST_CASE("lib.vocab.class_accuracy.empty: accuracy of no features throws", "[reliability][vocab]") {
  CHECK(outcome([] { (void)cairn::class_accuracy({}, {}); }) ==
        "invalid_input: cairn::class_accuracy: truth: must not be empty");
}

// input: a noise label in the truth
TEST_CASE("lib.vocab.class_accuracy.noise_truth: a noise label among the true classes throws", "[reliability][vocab]") {
  const std::vector<cairn::cluster_label> truth{0, cairn::noise_label};
  const std::vector<cairn::cluster_label> predicted{0, 1};
  CHECK(outcome([&] { (void)cairn::class_accuracy(truth, predicted); }) ==
        "invalid_input: cairn::class_accuracy: truth[1] = noise_label: every item needs a label here");
}

// input: an empty stream
TEST_CASE("lib.vocab.load_vocabulary.empty: loading an empty stream throws", "[reliability][vocab]") {
  std::istringstream in(std::string{});
  CHECK(outcome([&] { (void)cairn::load_vocabulary<float>(in); }) ==
        "invalid_input: cairn::load_vocabulary: stream: truncated: the header section ends after 0 of 64 bytes (at "
        "byte 0)");
}
