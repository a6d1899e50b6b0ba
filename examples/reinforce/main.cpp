// A small network of Bernoulli units learns which parameter setting suits which input, from a reward alone.
// Two kinds of "image" (dark: brightness ≈ 0.2, bright: ≈ 0.8, with noise) need different smoothing windows: the
// best index is 6 for dark images and 1 for bright ones. A 3-bit parameter group decodes the network's outputs to
// a window 1 + 2i; the reward is exp(−(i − best)² / 2), all the learner ever sees. Williams' REINFORCE (1992) with a
// reinforcement-comparison baseline; then the greedy choice for each kind is printed.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include <cairn/core/random.hpp>
#include <cairn/reinforce.hpp>

int main() {
  // Gray-coded, so that neighbouring windows are one output bit apart (binary numerals have "Hamming cliffs": 5 and
  // 6 differ in two bits, and a learner that settled on 5 sees no single flip that helps).
  cairn::ParameterGroup window = cairn::ParameterGroup::linear("window", 3, 1.0, 2.0);  // 1, 3, …, 15
  window.code = cairn::IndexCode::gray;
  const cairn::ParameterCodec codec({window});
  cairn::BernoulliNetwork network(cairn::NetworkShape{.inputs = 2, .hidden = 4, .outputs = 3, .input_to_output = true});
  cairn::Rng rng(2026);
  network.randomize(rng, 0.1);
  std::printf("network %zu -> %zu -> %zu: %zu weights (%zu effective, counted as Peng & Bhanu 1998)\n",
              network.shape().inputs, network.shape().hidden, network.shape().outputs, network.weight_count(),
              network.effective_weight_count());
  cairn::ReinforceLearner learner(network, {.rule = cairn::ReinforceRule::williams, .learning_rate = 0.2});

  // An image's features: brightness and a constant 1 (so that the hidden units can shift their thresholds freely).
  auto image = [&](bool dark) {
    return std::vector<double>{(dark ? 0.2 : 0.8) + cairn::uniform_real(rng, -0.1, 0.1), 1.0};
  };
  auto best_index = [](bool dark) { return dark ? 6 : 1; };

  double recent = 0.0;
  const int steps = 6000;
  for (int t = 1; t <= steps; ++t) {
    const bool dark = cairn::uniform01(rng) < 0.5;
    const double r = learner.step(image(dark), rng, [&](std::span<const std::uint8_t> bits) {
      const auto i = static_cast<double>(codec.index(bits, 0));
      const double miss = i - best_index(dark);
      return std::exp(-0.5 * miss * miss);
    });
    recent += r;
    if (t % 1500 == 0) {
      std::printf("steps %5d: mean reward of the last 1500 = %.3f\n", t, recent / 1500.0);
      recent = 0.0;
    }
  }

  int correct = 0;
  for (const bool dark : {true, false}) {
    const auto bits = learner.greedy(image(dark));
    const auto i = codec.index(bits, 0);
    std::printf("%s image: greedy window %g (index %zu, best %d)\n", dark ? "dark  " : "bright", codec.value(0, i), i,
                best_index(dark));
    correct += static_cast<int>(i) == best_index(dark) ? 1 : 0;
  }
  return correct == 2 ? EXIT_SUCCESS : EXIT_FAILURE;
}
