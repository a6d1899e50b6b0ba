// REINFORCE updates: Williams' rule unbiased by exact enumeration (E{ΔW} = α ∇_W E{r} to 1e-12 on a 3 → 2 → 2
// network with a tabulated reward, with and without input-to-output links) and by a seeded Monte-Carlo run of
// 4·10⁵ trials (within 4 standard errors); Peng & Bhanu's trace-eligibility variant measured biased by exactly
// its predicted bias; a one-unit bandit learns the better arm; rewards and options validated.
#include <cairn/reinforce/update.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <cairn/core/random.hpp>

#include "reinforce/reinforce_test_support.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using cairn::BernoulliNetwork;
using cairn::NetworkActivity;
using cairn::NetworkShape;
using cairn::ReinforceLearner;
using cairn::ReinforceOptions;
using cairn::ReinforceRule;

// The tabulated reward of the two output bits: r(y0, y1), index y0 + 2·y1.
constexpr std::array<double, 4> kReward = {0.15, 0.9, 0.4, 0.65};

double reward_of(std::span<const std::uint8_t> y) { return kReward[std::size_t{y[0]} + 2 * std::size_t{y[1]}]; }

BernoulliNetwork small_network(bool input_to_output, std::uint64_t seed) {
  BernoulliNetwork net(NetworkShape{.inputs = 3, .hidden = 2, .outputs = 2, .input_to_output = input_to_output});
  cairn::Rng rng(seed);
  net.randomize(rng, 1.2);
  return net;
}

const std::vector<double> kInput = {0.3, -0.8, 1.2};

// The output bits of an enumerated outcome (units are hidden first).
std::span<const std::uint8_t> outputs_of(const cairn::testing::NetworkOutcome& o, const NetworkShape& shape) {
  return std::span<const std::uint8_t>(o.units).subspan(shape.hidden, shape.outputs);
}

// ΔW of one update of `learner` for a forced outcome: the weights after minus before (the learner is copied).
std::vector<double> update_for(const ReinforceLearner& learner, const std::vector<std::uint8_t>& units) {
  ReinforceLearner copy = learner;
  NetworkActivity activity(copy.shape());
  copy.network().forward(kInput, activity, [&](std::size_t u, double) { return units[u] != 0; });
  copy.update(activity, reward_of(activity.output));
  std::vector<double> delta(copy.network().weight_count());
  for (std::size_t i = 0; i < delta.size(); ++i)
    delta[i] = copy.network().weights()[i] - learner.network().weights()[i];
  return delta;
}

// α ∇_W E{r | W} by enumeration: Σ_outcomes r(outcome) ∂P(outcome)/∂W.
std::vector<double> scaled_gradient(const BernoulliNetwork& net, double alpha) {
  std::vector<double> g(net.weight_count(), 0.0);
  for (const auto& o : cairn::testing::enumerate_outcomes(net, kInput)) {
    const double r = reward_of(outputs_of(o, net.shape()));
    for (std::size_t i = 0; i < g.size(); ++i) g[i] += alpha * r * o.gradient[i];
  }
  return g;
}

double expected_reward(const BernoulliNetwork& net) {
  double e = 0.0;
  for (const auto& o : cairn::testing::enumerate_outcomes(net, kInput))
    e += o.probability * reward_of(outputs_of(o, net.shape()));
  return e;
}

// E{ΔW | W} by enumerating every (hidden, output) outcome.
std::vector<double> expected_update(const ReinforceLearner& learner) {
  std::vector<double> mean(learner.network().weight_count(), 0.0);
  for (const auto& o : cairn::testing::enumerate_outcomes(learner.network(), kInput)) {
    const auto delta = update_for(learner, o.units);
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += o.probability * delta[i];
  }
  return mean;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST_CASE("the enumerated outcomes are a distribution and their derivative matches central differences",
          "[reinforce][update]") {
  for (bool direct : {false, true}) {
    const BernoulliNetwork net = small_network(direct, 11);
    double total = 0.0;
    for (const auto& o : cairn::testing::enumerate_outcomes(net, kInput)) total += o.probability;
    CHECK(total == Approx(1.0).margin(1e-14));
    // The analytic gradient of E{r} against central differences of the enumerated E{r} (h = 1e-5: error ~1e-10).
    const auto g = scaled_gradient(net, 1.0);
    for (std::size_t i = 0; i < net.weight_count(); ++i) {
      BernoulliNetwork plus = net, minus = net;
      plus.weights()[i] += 1e-5;
      minus.weights()[i] -= 1e-5;
      const double fd = (expected_reward(plus) - expected_reward(minus)) / 2e-5;
      INFO("direct links " << direct << ", weight " << i);
      CHECK(g[i] == Approx(fd).margin(1e-9));
    }
  }
}

TEST_CASE("Williams' rule is unbiased: E{dW} = alpha grad E{r} by exact enumeration, for any baseline",
          "[reinforce][update]") {
  for (bool direct : {false, true}) {
    for (double baseline : {0.0, 0.37, 1.0}) {
      const double alpha = 0.25;
      ReinforceLearner learner(small_network(direct, 5), {.learning_rate = alpha, .initial_reward_trace = baseline});
      const auto expected = expected_update(learner);
      const auto gradient = scaled_gradient(learner.network(), alpha);
      INFO("direct links " << direct << ", baseline " << baseline);
      CHECK(max_abs_difference(expected, gradient) < 1e-12);
      // A weight that does not move would make the comparison empty: the gradient is far from zero.
      CHECK(*std::max_element(gradient.begin(), gradient.end()) > 1e-3);
    }
  }
}

TEST_CASE("Williams' rule: the mean of 4e5 seeded sampled updates is within 4 standard errors of alpha grad E{r}",
          "[reinforce][update]") {
  const double alpha = 0.2;
  const std::uint64_t seed = 20260918;
  const ReinforceLearner learner(small_network(true, 3), {.learning_rate = alpha, .initial_reward_trace = 0.5});
  const auto gradient = scaled_gradient(learner.network(), alpha);
  const std::size_t n_weights = learner.network().weight_count();
  std::vector<double> sum(n_weights, 0.0), sum_squares(n_weights, 0.0);
  ReinforceLearner trial = learner;
  NetworkActivity activity(learner.shape());
  cairn::Rng rng(seed);
  const std::size_t trials = 400000;
  for (std::size_t t = 0; t < trials; ++t) {
    trial = learner;  // same weights and traces every trial; copy-assignment reuses the storage
    trial.sample(kInput, rng, activity);
    trial.update(activity, reward_of(activity.output));
    for (std::size_t i = 0; i < n_weights; ++i) {
      const double d = trial.network().weights()[i] - learner.network().weights()[i];
      sum[i] += d;
      sum_squares[i] += d * d;
    }
  }
  const double n = static_cast<double>(trials);
  for (std::size_t i = 0; i < n_weights; ++i) {
    const double mean = sum[i] / n;
    const double variance = (sum_squares[i] - n * mean * mean) / (n - 1.0);
    const double standard_error = std::sqrt(variance / n);
    INFO("seed " << seed << ", weight " << i << ": mean " << mean << ", alpha grad " << gradient[i] << ", SE "
                 << standard_error);
    CHECK(standard_error > 0.0);
    CHECK(std::abs(mean - gradient[i]) <= 4.0 * standard_error);
  }
}

TEST_CASE("Peng & Bhanu's trace-eligibility rule is biased by alpha E{(r - rbar)(p - ybar) x} - delta w",
          "[reinforce][update]") {
  // E{(r − r̄)(y − ȳ) x} = E{(r − r̄)(y − p) x} + E{(r − r̄)(p − ȳ) x}: the first term is the unbiased gradient
  // (r̄ does not depend on this step's reward), the second is not zero unless every ȳ equals its unit's current
  // p wherever that unit's input is not zero, and weight decay adds −δ w. The test predicts that bias by its own
  // enumeration and finds it exactly, and clearly away from zero.
  for (bool direct : {false, true}) {
    const double alpha = 0.2, delta = 0.005;
    ReinforceLearner learner(
        small_network(direct, 9),
        {.rule = ReinforceRule::trace_eligibility, .learning_rate = alpha, .trace_decay = 0.85, .weight_decay = delta});
    cairn::Rng rng(77);
    for (int t = 0; t < 6; ++t) learner.step(kInput, rng, reward_of);  // traces away from their start
    REQUIRE(learner.updates() == 6);
    const BernoulliNetwork& net = learner.network();
    const double reward_trace = learner.reward_trace();
    const auto traces = learner.output_traces();

    std::vector<double> predicted_bias(net.weight_count(), 0.0);
    for (std::size_t i = 0; i < predicted_bias.size(); ++i) predicted_bias[i] = -delta * net.weights()[i];
    for (const auto& o : cairn::testing::enumerate_outcomes(net, kInput)) {
      const double r = reward_of(outputs_of(o, net.shape()));
      NetworkActivity a(net.shape());
      net.forward(kInput, a, [&](std::size_t u, double) { return o.units[u] != 0; });
      for (std::size_t u = 0; u < net.unit_count(); ++u) {
        const bool hidden = u < net.shape().hidden;
        const double p = hidden ? a.hidden_probability[u] : a.output_probability[u - net.shape().hidden];
        std::vector<double> z;
        if (hidden) {
          z = kInput;
        } else {
          for (auto h : a.hidden) z.push_back(h);
          if (direct) z.insert(z.end(), kInput.begin(), kInput.end());
        }
        z.push_back(1.0);
        for (std::size_t j = 0; j < z.size(); ++j) {
          predicted_bias[net.unit_offset(u) + j] += o.probability * alpha * (r - reward_trace) * (p - traces[u]) * z[j];
        }
      }
    }
    const auto expected = expected_update(learner);
    const auto gradient = scaled_gradient(net, alpha);
    std::vector<double> bias(expected.size());
    for (std::size_t i = 0; i < bias.size(); ++i) bias[i] = expected[i] - gradient[i];
    INFO("direct links " << direct);
    CHECK(max_abs_difference(bias, predicted_bias) < 1e-12);
    double largest = 0.0;
    for (double b : bias) largest = std::max(largest, std::abs(b));
    CHECK(largest > 1e-2);
  }
}

TEST_CASE("a one-unit bandit learns the better arm with either rule", "[reinforce][update]") {
  // No inputs, no hidden units: p = σ(b). Pulling arm 1 (y = 1) pays 1 with probability `pay1`, arm 0 with `pay0`.
  for (ReinforceRule rule : {ReinforceRule::williams, ReinforceRule::trace_eligibility}) {
    for (bool arm_one_better : {true, false}) {
      const double pay1 = arm_one_better ? 0.75 : 0.35, pay0 = arm_one_better ? 0.35 : 0.75;
      ReinforceLearner learner(BernoulliNetwork({.inputs = 0, .hidden = 0, .outputs = 1}),
                               {.rule = rule, .learning_rate = 0.2, .trace_decay = 0.9});
      cairn::Rng environment(2), policy(3);
      const std::vector<double> none;
      for (int t = 0; t < 4000; ++t) {
        learner.step(none, policy, [&](std::span<const std::uint8_t> y) {
          return cairn::uniform01(environment) < (y[0] != 0 ? pay1 : pay0) ? 1.0 : 0.0;
        });
      }
      NetworkActivity a(learner.shape());
      learner.greedy(none, a);
      const double p = a.output_probability[0];
      INFO("rule " << static_cast<int>(rule) << ", arm one better " << arm_one_better << ": p(arm 1) = " << p);
      CHECK(learner.greedy(none)[0] == (arm_one_better ? 1 : 0));
      CHECK((arm_one_better ? p : 1.0 - p) > 0.95);
    }
  }
}

TEST_CASE("an update follows the formula on a hand-checked pass", "[reinforce][update]") {
  // 1 input → 1 hidden → 1 output with input links; weights set by hand, outcome forced: h = 1, y = 0.
  BernoulliNetwork net({.inputs = 1, .hidden = 1, .outputs = 1, .input_to_output = true});
  auto w = net.weights();  // [w_h,x, b_h, w_o,h, w_o,x, b_o]
  w[0] = 0.5, w[1] = -0.2, w[2] = 0.3, w[3] = -0.4, w[4] = 0.1;
  const double x = 2.0;
  const double ph = 1.0 / (1.0 + std::exp(-(0.5 * x - 0.2)));
  const double po = 1.0 / (1.0 + std::exp(-(0.3 - 0.4 * x + 0.1)));
  const double alpha = 0.5, rbar0 = 0.25, r = 0.75, delta = 0.01, gamma = 0.8;
  {
    ReinforceLearner l(
        net, {.learning_rate = alpha, .trace_decay = gamma, .weight_decay = delta, .initial_reward_trace = rbar0});
    NetworkActivity a(l.shape());
    l.network().forward(std::vector<double>{x}, a, [](std::size_t u, double) { return u == 0; });
    CHECK(a.hidden_probability[0] == Approx(ph).epsilon(1e-15));
    CHECK(a.output_probability[0] == Approx(po).epsilon(1e-15));
    l.update(a, r);
    const double gh = alpha * (r - rbar0) * (1.0 - ph), go = alpha * (r - rbar0) * (0.0 - po);
    const auto v = l.network().weights();
    CHECK(v[0] == Approx((1 - delta) * 0.5 + gh * x).epsilon(1e-15));
    CHECK(v[1] == Approx((1 - delta) * -0.2 + gh).epsilon(1e-15));
    CHECK(v[2] == Approx((1 - delta) * 0.3 + go * 1.0).epsilon(1e-15));
    CHECK(v[3] == Approx((1 - delta) * -0.4 + go * x).epsilon(1e-15));
    CHECK(v[4] == Approx((1 - delta) * 0.1 + go).epsilon(1e-15));
    CHECK(l.reward_trace() == Approx(gamma * rbar0 + (1 - gamma) * r).epsilon(1e-15));
    CHECK(l.output_traces()[0] == Approx(1 - gamma).epsilon(1e-15));
    CHECK(l.output_traces()[1] == 0.0);
    CHECK(l.updates() == 1);
  }
  {
    // The trace rule uses ȳ(t−1) = 0.5 (its initial value) in place of p.
    ReinforceLearner l(net, {.rule = ReinforceRule::trace_eligibility,
                             .learning_rate = alpha,
                             .trace_decay = gamma,
                             .initial_reward_trace = rbar0,
                             .initial_output_trace = 0.5});
    NetworkActivity a(l.shape());
    l.network().forward(std::vector<double>{x}, a, [](std::size_t u, double) { return u == 0; });
    l.update(a, r);
    const double gh = alpha * (r - rbar0) * (1.0 - 0.5), go = alpha * (r - rbar0) * (0.0 - 0.5);
    const auto v = l.network().weights();
    CHECK(v[0] == Approx(0.5 + gh * x).epsilon(1e-15));
    CHECK(v[3] == Approx(-0.4 + go * x).epsilon(1e-15));
    CHECK(l.output_traces()[0] == Approx(gamma * 0.5 + (1 - gamma)).epsilon(1e-15));
    CHECK(l.output_traces()[1] == Approx(gamma * 0.5).epsilon(1e-15));
    l.reset_traces();
    CHECK(l.reward_trace() == rbar0);
    CHECK(l.output_traces()[1] == 0.5);
    CHECK(l.updates() == 0);
  }
}

TEST_CASE("a step is seeded: the same seeds give the same weights", "[reinforce][update]") {
  auto run = [](std::uint64_t seed) {
    ReinforceLearner l(
        BernoulliNetwork(NetworkShape{}),
        {.rule = ReinforceRule::trace_eligibility, .learning_rate = 0.2, .trace_decay = 0.85, .weight_decay = 0.005});
    cairn::Rng rng(seed);
    const std::vector<double> x = {0.1, 0.9, 0.4, 0.6};
    for (int t = 0; t < 200; ++t) {
      l.step(x, rng, [](std::span<const std::uint8_t> y) { return (y[0] + y[7] + y[19]) / 3.0; });
    }
    return std::vector<double>(l.network().weights().begin(), l.network().weights().end());
  };
  CHECK(run(4) == run(4));
  CHECK(run(4) != run(5));
}

TEST_CASE("rewards outside [0, 1] or NaN, and bad options, are rejected naming the value", "[reinforce][update]") {
  using cairn::testing::invalid_input_message;
  ReinforceLearner learner(BernoulliNetwork(NetworkShape{}));
  const auto before = std::vector<double>(learner.network().weights().begin(), learner.network().weights().end());
  const std::vector<double> x = {0.1, 0.2, 0.3, 0.4};
  cairn::Rng rng(1);
  CHECK(invalid_input_message([&] { learner.step(x, rng, [](auto) { return 1.5; }); }) ==
        "cairn::ReinforceLearner::step: reward = 1.5: must be in [0, 1]");
  CHECK(invalid_input_message([&] { learner.step(x, rng, [](auto) { return -0.25; }); }) ==
        "cairn::ReinforceLearner::step: reward = -0.25: must be in [0, 1]");
  CHECK(invalid_input_message([&] {
          learner.step(x, rng, [](auto) { return std::numeric_limits<double>::quiet_NaN(); });
        }) == "cairn::ReinforceLearner::step: reward = nan: must be in [0, 1]");
  CHECK(std::vector<double>(learner.network().weights().begin(), learner.network().weights().end()) == before);
  CHECK(learner.updates() == 0);

  NetworkActivity a(learner.shape());
  learner.sample(x, rng, a);
  CHECK(invalid_input_message([&] { learner.update(a, 2.0); }) ==
        "cairn::ReinforceLearner::update: reward = 2: must be in [0, 1]");
  NetworkActivity wrong(NetworkShape{.hidden = 8});
  CHECK(invalid_input_message([&] { learner.update(wrong, 0.5); }) ==
        "cairn::ReinforceLearner::update: activity: does not fit the network's shape");
  CHECK(invalid_input_message([&] {
          learner.step(std::vector<double>{0.1, 0.2}, rng, [](auto) { return 0.5; });
        }) == "cairn::BernoulliNetwork::sample: x.size() = 2: must equal inputs = 4");
  learner.update(a, 1.0);  // the bounds themselves are fine
  learner.update(a, 0.0);

  const BernoulliNetwork net(NetworkShape{});
  CHECK(invalid_input_message([&] { (void)ReinforceLearner(net, {.learning_rate = 0.0}); }) ==
        "cairn::ReinforceLearner: options.learning_rate = 0: must be finite and > 0");
  CHECK(invalid_input_message([&] { (void)ReinforceLearner(net, {.trace_decay = 1.0}); }) ==
        "cairn::ReinforceLearner: options.trace_decay = 1: must be in [0, 1)");
  CHECK(invalid_input_message([&] { (void)ReinforceLearner(net, {.weight_decay = -0.5}); }) ==
        "cairn::ReinforceLearner: options.weight_decay = -0.5: must be in [0, 1)");
  CHECK(invalid_input_message([&] { (void)ReinforceLearner(net, {.initial_reward_trace = 2.0}); }) ==
        "cairn::ReinforceLearner: options.initial_reward_trace = 2: must be in [0, 1]");
  CHECK(invalid_input_message([&] {
          (void)ReinforceLearner(net, {.initial_output_trace = std::numeric_limits<double>::quiet_NaN()});
        }) == "cairn::ReinforceLearner: options.initial_output_trace = nan: must be in [0, 1]");
}
