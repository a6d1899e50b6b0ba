// Bernoulli networks: the weight counts (Peng & Bhanu's 19 and 49 effective weights), the row layout, a pass
// against hand-computed probabilities, greedy evaluation, seeded sampling with the right frequencies, Eigen and
// span inputs, and bad input.
#include <cairn/reinforce/network.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include <cairn/core/random.hpp>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::BernoulliNetwork;
using cairn::NetworkActivity;
using cairn::NetworkShape;

TEST_CASE("weight counts: every stored weight, and the paper's effective count", "[reinforce][network]") {
  const BernoulliNetwork local(NetworkShape{});  // 4 → 3 → 20, outputs fed by the hidden units only
  CHECK(local.shape() == NetworkShape{.inputs = 4, .hidden = 3, .outputs = 20, .input_to_output = false});
  CHECK(local.weight_count() == 3 * 5 + 20 * 4);
  CHECK(local.effective_weight_count() == 19);  // 4·3 + 3 + 4 (Peng & Bhanu 1998, §5.1)
  const BernoulliNetwork global(NetworkShape{.hidden = 8});
  CHECK(global.weight_count() == 8 * 5 + 20 * 9);
  CHECK(global.effective_weight_count() == 49);  // 4·8 + 8 + 9
  const BernoulliNetwork direct(NetworkShape{.input_to_output = true});
  CHECK(direct.weight_count() == 3 * 5 + 20 * 8);
  CHECK(direct.effective_weight_count() == 15 + 8);
  const BernoulliNetwork bandit(NetworkShape{.inputs = 0, .hidden = 0, .outputs = 1});
  CHECK(bandit.weight_count() == 1);
  CHECK(bandit.effective_weight_count() == 1);
  const BernoulliNetwork single_layer(NetworkShape{.inputs = 4, .hidden = 0, .outputs = 3, .input_to_output = true});
  CHECK(single_layer.weight_count() == 15);
  CHECK(single_layer.effective_weight_count() == 5);
}

TEST_CASE("row layout: hidden rows then output rows, bias last", "[reinforce][network]") {
  BernoulliNetwork net(NetworkShape{.inputs = 2, .hidden = 3, .outputs = 2, .input_to_output = true});
  REQUIRE(net.unit_count() == 5);
  CHECK(net.unit_offset(0) == 0);
  CHECK(net.unit_offset(2) == 6);
  CHECK(net.unit_offset(3) == 9);
  CHECK(net.unit_offset(4) == 15);
  CHECK(net.unit_fan_in(1) == 2);
  CHECK(net.unit_fan_in(3) == 5);
  CHECK(net.unit_weights(4).size() == 6);
  net.unit_weights(3)[5] = 7.0;
  CHECK(net.weights()[14] == 7.0);
  for (double w : net.weights()) CHECK((w == 0.0 || w == 7.0));
}

TEST_CASE("a pass computes p = logistic(w.x + b) per unit from the hidden outputs", "[reinforce][network]") {
  BernoulliNetwork net(NetworkShape{.inputs = 2, .hidden = 2, .outputs = 2});
  auto w = net.weights();
  const std::vector<double> values = {0.5,   -1.0, 0.25,   // hidden 0: w·x + b
                                      -0.75, 0.5,  0.1,    // hidden 1
                                      1.5,   -2.0, 0.3,    // output 0: from hidden 0, hidden 1, bias
                                      -0.5,  0.8,  -0.2};  // output 1
  std::copy(values.begin(), values.end(), w.begin());
  const std::vector<double> x = {0.8, 0.3};
  NetworkActivity a(net.shape());
  // Force h = (1, 0); the outputs' probabilities then follow from hidden 0 only.
  net.forward(x, a, [](std::size_t u, double) { return u == 0 || u == 3; });
  auto sigma = [](double s) { return 1.0 / (1.0 + std::exp(-s)); };
  CHECK(a.input == x);
  CHECK(a.hidden_probability[0] == Approx(sigma(0.5 * 0.8 - 1.0 * 0.3 + 0.25)).epsilon(1e-15));
  CHECK(a.hidden_probability[1] == Approx(sigma(-0.75 * 0.8 + 0.5 * 0.3 + 0.1)).epsilon(1e-15));
  CHECK(a.hidden == std::vector<std::uint8_t>{1, 0});
  CHECK(a.output_probability[0] == Approx(sigma(1.5 + 0.3)).epsilon(1e-15));
  CHECK(a.output_probability[1] == Approx(sigma(-0.5 - 0.2)).epsilon(1e-15));
  CHECK(a.output == std::vector<std::uint8_t>{0, 1});

  // Greedy: hidden s = (0.35, −0.35) → h = (1, 0); outputs s = (1.8, −0.7) → y = (1, 0).
  net.greedy(x, a);
  CHECK(a.hidden == std::vector<std::uint8_t>{1, 0});
  CHECK(a.output == std::vector<std::uint8_t>{1, 0});
  CHECK(net.greedy(x) == std::vector<std::uint8_t>{1, 0});
  // The same input as an Eigen vector, a row of a matrix and a mapped array: the same answer.
  Eigen::Vector2d v(0.8, 0.3);
  CHECK(net.greedy(v) == std::vector<std::uint8_t>{1, 0});
  Eigen::MatrixXd m(2, 2);
  m << 0.8, 0.3, 9.0, 9.0;
  CHECK(net.greedy(m.row(0)) == std::vector<std::uint8_t>{1, 0});
  // p exactly ½ (net input 0) is not > ½: greedy gives 0.
  BernoulliNetwork zero(NetworkShape{.inputs = 2, .hidden = 2, .outputs = 2});
  CHECK(zero.greedy(x) == std::vector<std::uint8_t>{0, 0});
}

TEST_CASE("sampling is seeded and has the units' frequencies", "[reinforce][network]") {
  BernoulliNetwork net(NetworkShape{.inputs = 1, .hidden = 1, .outputs = 1, .input_to_output = true});
  auto w = net.weights();  // hidden: [w, b]; output: [from hidden, from x, b]
  w[0] = 1.0, w[1] = -0.3, w[2] = 2.0, w[3] = -1.0, w[4] = -0.5;
  const std::vector<double> x = {0.9};
  const double ph = 1.0 / (1.0 + std::exp(-(0.9 - 0.3)));
  const double po1 = 1.0 / (1.0 + std::exp(-(2.0 - 0.9 - 0.5))), po0 = 1.0 / (1.0 + std::exp(-(-0.9 - 0.5)));
  const double p_output = ph * po1 + (1 - ph) * po0;
  const std::uint64_t seed = 42;
  cairn::Rng rng(seed), again(seed);
  NetworkActivity a(net.shape()), b(net.shape());
  const int n = 200000;
  int hidden_ones = 0, output_ones = 0;
  for (int t = 0; t < n; ++t) {
    net.sample(x, rng, a);
    net.sample(x, again, b);
    REQUIRE(a.hidden == b.hidden);
    REQUIRE(a.output == b.output);
    hidden_ones += a.hidden[0];
    output_ones += a.output[0];
  }
  INFO("seed " << seed);
  const double se_h = std::sqrt(ph * (1 - ph) / n), se_o = std::sqrt(p_output * (1 - p_output) / n);
  CHECK(std::abs(hidden_ones / double(n) - ph) < 4 * se_h);
  CHECK(std::abs(output_ones / double(n) - p_output) < 4 * se_o);
}

TEST_CASE("randomize is seeded and within the scale", "[reinforce][network]") {
  BernoulliNetwork a(NetworkShape{}), b(NetworkShape{});
  cairn::Rng r1(8), r2(8);
  a.randomize(r1, 0.5);
  b.randomize(r2, 0.5);
  CHECK(std::vector<double>(a.weights().begin(), a.weights().end()) ==
        std::vector<double>(b.weights().begin(), b.weights().end()));
  for (double w : a.weights()) CHECK((w >= -0.5 && w < 0.5));
}

TEST_CASE("an activity of another shape is resized by a pass", "[reinforce][network]") {
  const BernoulliNetwork net(NetworkShape{});
  NetworkActivity a;
  CHECK_FALSE(a.fits(net.shape()));
  net.greedy(std::vector<double>{0.1, 0.2, 0.3, 0.4}, a);
  CHECK(a.fits(net.shape()));
  CHECK(a.output.size() == 20);
}

TEST_CASE("bad shapes and inputs are rejected naming the value", "[reinforce][network]") {
  using cairn::testing::invalid_input_message;
  CHECK(invalid_input_message([] { (void)BernoulliNetwork(NetworkShape{.outputs = 0}); }) ==
        "cairn::BernoulliNetwork: shape.outputs = 0: must be >= 1");
  CHECK(invalid_input_message([] { (void)BernoulliNetwork(NetworkShape{.inputs = 4, .hidden = 0}); }) ==
        "cairn::BernoulliNetwork: shape.input_to_output = false: the inputs would feed no unit: with hidden = 0 "
        "the outputs must read the inputs");
  BernoulliNetwork net(NetworkShape{});
  NetworkActivity a(net.shape());
  cairn::Rng rng(1);
  CHECK(invalid_input_message([&] {
          net.sample(std::vector<double>{1, 2, 3}, rng, a);
        }) == "cairn::BernoulliNetwork::sample: x.size() = 3: must equal inputs = 4");
  CHECK(invalid_input_message([&] { net.sample(Eigen::VectorXd::Zero(5), rng, a); }) ==
        "cairn::BernoulliNetwork::sample: x.size() = 5: must equal inputs = 4");
  CHECK(invalid_input_message([&] { (void)net.greedy(std::vector<double>{}); }) ==
        "cairn::BernoulliNetwork::greedy: x.size() = 0: must equal inputs = 4");
  CHECK(invalid_input_message([&] {
          net.greedy(std::vector<double>{0, std::numeric_limits<double>::quiet_NaN(), 0, 0}, a);
        }) == "cairn::BernoulliNetwork::greedy: x[1] = nan: must be finite");
  CHECK(invalid_input_message([&] {
          net.forward(Eigen::Vector4d(0, 0, std::numeric_limits<double>::infinity(), 0), a,
                      [](std::size_t, double) { return true; });
        }) == "cairn::BernoulliNetwork::forward: x[2] = inf: must be finite");
  CHECK(invalid_input_message([&] { (void)net.unit_weights(23); }) ==
        "cairn::BernoulliNetwork::unit_weights: unit = 23: must be < unit_count() = 23");
  CHECK(invalid_input_message([&] { net.randomize(rng, -1.0); }) ==
        "cairn::BernoulliNetwork::randomize: scale = -1: must be finite and >= 0");
}

TEST_CASE("the logistic kernel agrees with 1 / (1 + std::exp(-s)) to a few ulp, and saturates safely",
          "[reinforce][network]") {
  double worst = 0.0;
  for (int i = -80000; i <= 80000; ++i) {
    const double s = i * 1e-3 + 1e-4;  // [−80, 80], off the grid of integers
    const double reference = 1.0 / (1.0 + std::exp(-s));
    const double p = cairn::detail::logistic(s);
    worst = std::max(worst, std::abs(p - reference) / reference);
  }
  INFO("largest relative difference " << worst);
  CHECK(worst < 8 * std::numeric_limits<double>::epsilon());
  CHECK(cairn::detail::logistic(0.0) == 0.5);
  CHECK(cairn::detail::logistic(-0.0) == 0.5);
  CHECK(cairn::detail::logistic(800.0) == 1.0);
  CHECK(cairn::detail::logistic(1e300) == 1.0);
  const double tiny = cairn::detail::logistic(-1e300);
  CHECK(tiny > 0.0);
  CHECK(tiny < 1e-300);
  CHECK(cairn::detail::logistic(-700.0) == Approx(std::exp(-700.0)).epsilon(1e-14));
  // A whole layer at once (the vectorised loop) gives the same values as one at a time.
  std::vector<double> layer = {-3.0, -0.5, 0.0, 0.25, 2.0, 7.5, -40.0, 13.0, 1e-9};
  std::vector<double> expected;
  for (double s : layer) expected.push_back(cairn::detail::logistic(s));
  cairn::detail::logistic_in_place(layer.data(), layer.size());
  CHECK(layer == expected);
}
