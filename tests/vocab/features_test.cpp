// The feature store: sets as views over one store, every kind of input (Eigen rows, ranges of std::array, a user
// point type, binary descriptors), grouping by set labels in the order of first appearance, and bad input.
#include <cairn/vocab/features.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {
struct Surf {  // a user descriptor type, registered as a cairn point
  std::array<float, 3> values;
};
}  // namespace
CAIRN_REGISTER_POINT_ARRAY(Surf, values)

using cairn::testing::invalid_input_message;

TEST_CASE("feature store: sets are views into one store", "[vocab][features]") {
  cairn::FeatureStore<float> store(3);
  Eigen::MatrixXd first(2, 3);
  first << 1, 2, 3, 4, 5, 6;
  CHECK(store.add_set(first, std::vector<double>{0.1, 0.2}) == 0);
  const std::vector<Surf> second{{{7, 8, 9}}};
  CHECK(store.add_set(second, std::array<float, 1>{0.5f}) == 1);
  CHECK(store.add_feature(Surf{{10, 11, 12}}, 0.7, false) == 3);  // appended to set 1
  CHECK(store.add_feature(std::array<double, 3>{13, 14, 15}, 0.9, true) == 4);
  CHECK(store.size() == 5);
  CHECK(store.set_count() == 3);
  CHECK(std::vector<std::size_t>(store.offsets().begin(), store.offsets().end()) ==
        std::vector<std::size_t>{0, 2, 4, 5});
  const auto s1 = store.set(1);
  CHECK(s1.first == 2);
  CHECK(s1.size == 2);
  CHECK(s1.descriptors.size() == 2);
  CHECK(s1.descriptors.coordinate(1, 2) == 12.0f);
  CHECK(s1.descriptors.data() == store.descriptor_data(2));  // no copy
  CHECK(s1.theta.data() == store.theta().data() + 2);
  CHECK(s1.theta[1] == 0.7);
  CHECK(store.descriptor(4)[0] == 13.0f);
  CHECK(store.set_of(0) == 0);
  CHECK(store.set_of(1) == 0);
  CHECK(store.set_of(3) == 1);
  CHECK(store.set_of(4) == 2);
  CHECK(store.source_row(3) == 3);
  CHECK(store.descriptors().size() == 5);
}

TEST_CASE("feature store: grouped by set labels in the order of first appearance", "[vocab][features]") {
  Eigen::MatrixXf x(5, 2);
  x << 0, 0, 1, 1, 2, 2, 3, 3, 4, 4;
  const std::vector<double> theta{0.0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<long> labels{7, 3, 7, 9, 3};
  const auto store = cairn::FeatureStore<float>::grouped(x, theta, labels);
  CHECK(store.set_count() == 3);
  CHECK(std::vector<std::size_t>(store.offsets().begin(), store.offsets().end()) ==
        std::vector<std::size_t>{0, 2, 4, 5});
  // set 0 (label 7): rows 0, 2; set 1 (label 3): rows 1, 4; set 2 (label 9): row 3
  const std::size_t rows[5] = {0, 2, 1, 4, 3};
  for (std::size_t f = 0; f < 5; ++f) {
    CHECK(store.source_row(f) == rows[f]);
    CHECK(store.descriptor(f)[0] == static_cast<float>(rows[f]));
    CHECK(store.theta(f) == theta[rows[f]]);
  }
}

TEST_CASE("feature store: binary descriptors", "[vocab][features]") {
  cairn::FeatureStore<std::uint64_t> store(4);  // 256-bit descriptors (ORB)
  const std::vector<std::array<std::uint64_t, 4>> d{{1, 2, 3, 4}, {~0ULL, 0, 0, 1}};
  store.add_set(d, std::vector<double>{0.0, 1.0});
  CHECK(store.descriptor(1)[0] == ~0ULL);
  static_assert(std::is_same_v<cairn::default_descriptor_metric<std::uint64_t>, cairn::Hamming>);
  static_assert(std::is_same_v<cairn::default_descriptor_metric<float>, cairn::Euclidean>);
  CHECK(cairn::Hamming{}(store.descriptor(0), store.descriptor(1)) == 64 - 1 + 1 + 2 + 2);
}

TEST_CASE("feature store: bad input", "[vocab][features]") {
  CHECK(invalid_input_message([] { cairn::FeatureStore<float> s(0); }) ==
        "cairn::FeatureStore: dimension = 0: must be at least 1");
  cairn::FeatureStore<float> store(2);
  const Eigen::MatrixXf empty(0, 2);
  CHECK(invalid_input_message([&] { store.add_set(empty, std::vector<double>{}); }) ==
        "cairn::FeatureStore::add_set: descriptors: a tracked set must have at least one feature");
  const Eigen::MatrixXf three = Eigen::MatrixXf::Zero(1, 3);
  CHECK(invalid_input_message([&] { store.add_set(three, std::vector<double>{0}); }) ==
        "cairn::FeatureStore::add_set: descriptors dimension = 3: must equal the store's dimension 2");
  const Eigen::MatrixXf two = Eigen::MatrixXf::Zero(2, 2);
  CHECK(invalid_input_message([&] {
          store.add_set(two, std::vector<double>{0, std::nan("")});
        }) == "cairn::FeatureStore::add_set: theta[1] = nan: must be finite");
  CHECK(invalid_input_message([&] { store.add_set(two, std::vector<double>{0}); }) ==
        "cairn::FeatureStore::add_set: theta.size() = 1: must equal descriptors.size() = 2");
  Eigen::MatrixXf bad = Eigen::MatrixXf::Zero(1, 2);
  bad(0, 1) = std::nanf("");
  CHECK(invalid_input_message([&] { store.add_set(bad, std::vector<double>{0}); }) ==
        "cairn::FeatureStore::add_set: descriptors[0][1] = nan: must be finite");
  CHECK(invalid_input_message([&] {
          store.add_feature(std::array<float, 2>{0, 0}, 0.0, false);
        }) == "cairn::FeatureStore::add_feature: new_set = false: the store has no set to append to");
  CHECK(invalid_input_message([&] {
          store.add_feature(std::array<float, 3>{0, 0, 0}, 0.0, true);
        }) == "cairn::FeatureStore::add_feature: descriptor dimension = 3: must equal the store's dimension 2");
  CHECK(invalid_input_message([&] {
          store.add_feature(std::array<float, 2>{0, 0}, std::nan(""), true);
        }) == "cairn::FeatureStore::add_feature: theta = nan: must be finite");
  // ranges of descriptors of different lengths
  const std::vector<std::vector<float>> ragged{{0, 0}, {0, 0, 0}};
  CHECK(invalid_input_message([&] {
          store.add_set(ragged, std::vector<double>{0, 0});
        }) == "cairn::FeatureStore::add_set: descriptors[1] dimension = 3: must equal the first point's dimension 2");
  CHECK(store.size() == 0);  // nothing was added by the failed calls
}
