// Rows of docs/reliability.md for the REINFORCE module (networks, the learner, the parameter codec, local and
// global training, the parameter search): each TEST_CASE is named by its row id and asserts the documented outcome.
#include <cairn/reinforce.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "reliability/rows.hpp"
#include "support/catch.hpp"

using cairn::testing::outcome;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

cairn::ParameterCodec one_group() { return cairn::ParameterCodec({cairn::ParameterGroup::linear("g", 2, 0.0, 1.0)}); }

Eigen::MatrixXd features(Eigen::Index n) {
  Eigen::MatrixXd x(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i, 0) = static_cast<double>(i % 3);
    x(i, 1) = static_cast<double>(i) * 0.5;
  }
  return x;
}

double constant_reward(std::size_t, std::span<const double>) { return 0.5; }

}  // namespace

// entry: `BernoulliNetwork` (constructor)
// input: outputs = 0
TEST_CASE("lib.reinforce.BernoulliNetwork.zero_outputs: a network of no outputs throws", "[reliability][reinforce]") {
  CHECK(outcome([] {
          cairn::BernoulliNetwork net(cairn::NetworkShape{4, 3, 0, false});
        }) == "invalid_input: cairn::BernoulliNetwork: shape.outputs = 0: must be >= 1");
}

// entry: `BernoulliNetwork` (constructor)
// input: inputs but no hidden units and no input-to-output links
TEST_CASE("lib.reinforce.BernoulliNetwork.unconnected: inputs that feed no unit throw", "[reliability][reinforce]") {
  CHECK(outcome([] {
          cairn::BernoulliNetwork net(cairn::NetworkShape{4, 0, 2, false});
        }) ==
        "invalid_input: cairn::BernoulliNetwork: shape.input_to_output = false: the inputs would feed no unit: with "
        "hidden = 0 the outputs must read the inputs");
}

// entry: `ReinforceLearner` (constructor)
// input: learning rate 0
TEST_CASE("lib.reinforce.ReinforceLearner.zero_rate: a learning rate of 0 throws", "[reliability][reinforce]") {
  cairn::ReinforceOptions options;
  options.learning_rate = 0.0;
  CHECK(outcome([&] { cairn::ReinforceLearner learner(cairn::BernoulliNetwork{}, options); }) ==
        "invalid_input: cairn::ReinforceLearner: options.learning_rate = 0: must be finite and > 0");
}

// entry: `ReinforceLearner` (constructor)
// input: trace decay 1
TEST_CASE("lib.reinforce.ReinforceLearner.trace_decay_one: a trace decay of 1 throws", "[reliability][reinforce]") {
  cairn::ReinforceOptions options;
  options.trace_decay = 1.0;
  CHECK(outcome([&] { cairn::ReinforceLearner learner(cairn::BernoulliNetwork{}, options); }) ==
        "invalid_input: cairn::ReinforceLearner: options.trace_decay = 1: must be in [0, 1)");
}

// entry: `ReinforceLearner::update`
// input: reward NaN
TEST_CASE("lib.reinforce.ReinforceLearner.nan_reward: a NaN reward throws", "[reliability][reinforce]") {
  cairn::ReinforceLearner learner(cairn::BernoulliNetwork{});
  const cairn::NetworkActivity activity(learner.network().shape());
  CHECK(outcome([&] { learner.update(activity, not_a_number); }) ==
        "invalid_input: cairn::ReinforceLearner::update: reward = nan: must be in [0, 1]");
}

// entry: `ReinforceLearner::update`
// input: reward 1.5
TEST_CASE("lib.reinforce.ReinforceLearner.reward_above_one: a reward above 1 throws", "[reliability][reinforce]") {
  cairn::ReinforceLearner learner(cairn::BernoulliNetwork{});
  const cairn::NetworkActivity activity(learner.network().shape());
  CHECK(outcome([&] { learner.update(activity, 1.5); }) ==
        "invalid_input: cairn::ReinforceLearner::update: reward = 1.5: must be in [0, 1]");
}

// entry: `ParameterCodec` (constructor)
// input: no groups
TEST_CASE("lib.reinforce.ParameterCodec.no_groups: a codec of no groups throws", "[reliability][reinforce]") {
  CHECK(outcome([] { cairn::ParameterCodec codec(std::vector<cairn::ParameterGroup>{}); }) ==
        "invalid_input: cairn::ParameterCodec: groups: must not be empty");
}

// entry: `ParameterCodec` (constructor)
// input: a group of 31 bits
TEST_CASE("lib.reinforce.ParameterCodec.wide_group: a group of 31 bits throws", "[reliability][reinforce]") {
  CHECK(outcome([] { cairn::ParameterCodec codec({cairn::ParameterGroup::linear("g", 31, 0.0, 1.0)}); }) ==
        "invalid_input: cairn::ParameterCodec: groups[0].bits = 31: must be in [1, 30]");
}

// entry: `ParameterCodec` (constructor)
// input: a linear group whose step is NaN
TEST_CASE("lib.reinforce.ParameterCodec.nan_step: a NaN step throws", "[reliability][reinforce]") {
  CHECK(outcome([] { cairn::ParameterCodec codec({cairn::ParameterGroup::linear("g", 2, 0.0, not_a_number)}); }) ==
        "invalid_input: cairn::ParameterCodec: groups[0].step = nan: must be finite");
}

// entry: `ParameterCodec` (constructor)
// input: groups of 2 bits for 1 output
TEST_CASE("lib.reinforce.ParameterCodec.too_few_outputs: groups needing more bits than outputs throw",
          "[reliability][reinforce]") {
  CHECK(outcome([] { cairn::ParameterCodec codec({cairn::ParameterGroup::linear("g", 2, 0.0, 1.0)}, 1); }) ==
        "invalid_input: cairn::ParameterCodec: outputs = 1: the groups need 2 bits, more than the outputs");
}

// input: 2 samples (no PCA; the default K range 2 … 8 needs more)
TEST_CASE("lib.reinforce.train_local_networks.two_samples: two samples cannot be partitioned",
          "[reliability][reinforce]") {
  cairn::LocalLearnerOptions options;
  options.partition.components = 0;
  CHECK(outcome([&] { (void)cairn::train_local_networks(features(2), one_group(), constant_reward, options); }) ==
        "invalid_input: cairn::train_local_networks: options.partition.k_max = 8: must be at most the number of "
        "samples - 1 = 1");
}

// input: a NaN feature
TEST_CASE("lib.reinforce.train_local_networks.nan: a NaN feature throws", "[reliability][reinforce]") {
  Eigen::MatrixXd x = features(10);
  x(4, 1) = not_a_number;
  CHECK(outcome([&] { (void)cairn::train_local_networks(x, one_group(), constant_reward); }) ==
        "invalid_input: cairn::train_local_networks: features[4][1] = nan: must be finite");
}

// input: sweeps = 0
TEST_CASE("lib.reinforce.train_local_networks.zero_sweeps: zero sweeps throw", "[reliability][reinforce]") {
  cairn::LocalLearnerOptions options;
  options.partition.components = 0;
  options.sweeps = 0;
  CHECK(outcome([&] { (void)cairn::train_local_networks(features(10), one_group(), constant_reward, options); }) ==
        "invalid_input: cairn::train_local_networks: options.sweeps = 0: must be at least 1");
}

// input: a reward callback returning 2
TEST_CASE("lib.reinforce.train_local_networks.bad_reward: a reward of 2 names the sample", "[reliability][reinforce]") {
  cairn::LocalLearnerOptions options;
  options.partition.components = 0;
  options.partition.k_max = 2;
  options.threads.count = 1;
  CHECK(outcome([&] {
          (void)cairn::train_local_networks(
              features(10), one_group(), [](std::size_t, std::span<const double>) { return 2.0; }, options);
        }) == "invalid_input: cairn::train_local_networks: reward(sample 1) = 2: must be in [0, 1]");
}

// input: features near ±1e200, no PCA, not standardised
TEST_CASE("lib.reinforce.train_local_networks.overflow: features near 1e200 throw", "[reliability][reinforce]") {
  cairn::LocalLearnerOptions options;
  options.partition.components = 0;
  options.partition.standardize = false;
  options.partition.k_max = 2;
  CHECK(
      outcome(
          [&] { (void)cairn::train_local_networks(features(10) * 1e200, one_group(), constant_reward, options); }) ==
      "invalid_input: cairn::train_local_networks: features[1][0] = 9.9999999999999997e+199: magnitude must be at most "
      "1.5e+153 for 10 points of 2 coordinates (squared distances would overflow double); scale the coordinates down");
}

// input: an empty reward callback
TEST_CASE("lib.reinforce.train_global_network.no_reward: an empty reward callback throws", "[reliability][reinforce]") {
  CHECK(outcome([] { (void)cairn::train_global_network(features(10), one_group(), cairn::RewardFunction{}); }) ==
        "invalid_input: cairn::train_global_network: reward: must not be empty");
}

// input: random_draws = 0 for a codec too large to search exhaustively
TEST_CASE("lib.reinforce.search_parameters.zero_draws: zero random draws throw", "[reliability][reinforce]") {
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("g", 20, 0.0, 1.0)});
  cairn::ParameterSearchOptions options;
  options.random_draws = 0;
  CHECK(outcome([&] {
          (void)cairn::search_parameters(
              codec, [](std::span<const double>) { return 0.5; }, options);
        }) ==
        "invalid_input: cairn::search_parameters: options.random_draws = 0: must be at least 1 when the search is not "
        "exhaustive");
}
