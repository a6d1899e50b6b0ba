// Networks of Bernoulli semilinear units (Williams 1992, "Simple statistical gradient-following algorithms for
// connectionist reinforcement learning", Machine Learning 8): p_i = σ(Σ_j w_ij x_j + b_i), y_i ~ Bernoulli(p_i),
// in layers inputs → hidden → outputs as in Peng & Bhanu (1998, Fig. 6). See docs/reinforce.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/random.hpp"
#include "cairn/reinforce/detail/unit_kernels.hpp"

namespace cairn {

/// Which units feed which. Inputs feed the hidden units; the hidden units feed the outputs; `input_to_output`
/// adds links from the inputs straight to the outputs. With `hidden = 0` and `input_to_output = true` the network
/// is one layer of output units on the inputs; with `inputs = 0` and `hidden = 0` every unit has only its bias
/// (a bandit). Defaults: Peng & Bhanu's (1998) local network, 4 inputs → 3 hidden → 20 outputs, outputs fed by the
/// hidden units only (their global one is {.hidden = 8}).
struct NetworkShape {
  std::size_t inputs = 4;
  std::size_t hidden = 3;
  std::size_t outputs = 20;
  bool input_to_output = false;

  /// Number of links into one output unit (hidden units, plus the inputs when input_to_output).
  [[nodiscard]] constexpr std::size_t output_fan_in() const noexcept { return hidden + (input_to_output ? inputs : 0); }
  friend constexpr bool operator==(const NetworkShape&, const NetworkShape&) = default;
};

/// One pass through a network: the inputs it saw, every unit's probability p_i and its 0/1 output y_i.
/// Filled by BernoulliNetwork::sample / greedy / forward and read by ReinforceLearner::update. Construct it once
/// for a shape and reuse it: a pass into an activity of the right shape does not allocate.
struct NetworkActivity {
  std::vector<double> input;               // x, inputs values
  std::vector<double> hidden_probability;  // p of each hidden unit
  std::vector<std::uint8_t> hidden;        // y of each hidden unit (0 or 1)
  std::vector<double> output_probability;  // p of each output unit
  std::vector<std::uint8_t> output;        // y of each output unit (0 or 1)

  NetworkActivity() = default;
  explicit NetworkActivity(const NetworkShape& shape)
      : input(shape.inputs, 0.0),
        hidden_probability(shape.hidden, 0.5),
        hidden(shape.hidden, 0),
        output_probability(shape.outputs, 0.5),
        output(shape.outputs, 0) {}

  /// True when every vector has the size `shape` asks for.
  [[nodiscard]] bool fits(const NetworkShape& shape) const noexcept {
    return input.size() == shape.inputs && hidden_probability.size() == shape.hidden && hidden.size() == shape.hidden &&
           output_probability.size() == shape.outputs && output.size() == shape.outputs;
  }
};

/// A layered network of Bernoulli semilinear units (one hidden layer, configurable feeds).
///
/// Weights are stored contiguously, one row per unit, hidden units first, then output units:
///  - hidden unit h (unit number h, 0 <= h < H): row [w_h,0 … w_h,I−1, b_h] of I + 1 numbers;
///  - output unit k (unit number H + k): row [w from hidden 0 … H−1, w from inputs 0 … I−1 (only with
///    input_to_output), b_k] of output_fan_in() + 1 numbers.
/// `weights()` is the whole array, `unit_weights(u)` one row and `unit_offset(u)` where it starts.
///
/// A const network may be used from several threads at once (sample needs one engine and one activity per thread).
class BernoulliNetwork {
 public:
  /// Every weight and bias zero: p = ½ for every unit. Throws cairn::invalid_input when outputs = 0, or when the
  /// inputs feed no unit (inputs > 0, hidden = 0 and not input_to_output).
  explicit BernoulliNetwork(NetworkShape shape = {}) : shape_(shape) {
    constexpr const char* function = "cairn::BernoulliNetwork";
    detail::require(shape.outputs >= 1, function, "shape.outputs", shape.outputs, "must be >= 1");
    if (shape.inputs > 0 && shape.hidden == 0 && !shape.input_to_output) {
      detail::throw_invalid(function, "shape.input_to_output", false,
                            "the inputs would feed no unit: with hidden = 0 the outputs must read the inputs");
    }
    output_offset_ = shape.hidden * (shape.inputs + 1);
    weights_.assign(output_offset_ + shape.outputs * (shape.output_fan_in() + 1), 0.0);
  }

  [[nodiscard]] const NetworkShape& shape() const noexcept { return shape_; }
  /// Number of units: hidden + outputs.
  [[nodiscard]] std::size_t unit_count() const noexcept { return shape_.hidden + shape_.outputs; }

  /// Every stored weight and bias: H·(I + 1) + O·(output_fan_in() + 1). 4 → 3 → 20: 15 + 80 = 95.
  [[nodiscard]] std::size_t weight_count() const noexcept { return weights_.size(); }

  /// The effective number of weights in Peng & Bhanu's (1998, §5.1) count: the output units are independent
  /// learners that share the hidden layer, so the count is that of the sub-network producing one output bit, the
  /// hidden layer plus one output unit: I·H input weights + output_fan_in() weights into the output unit + H + 1
  /// biases. 4 → 3 → 20: 4·3 + 3 + 4 = 19; 4 → 8 → 20: 4·8 + 8 + 9 = 49 (the paper's figures).
  [[nodiscard]] std::size_t effective_weight_count() const noexcept {
    return output_offset_ + shape_.output_fan_in() + 1;
  }

  /// All weights, in the row layout above.
  [[nodiscard]] std::span<double> weights() noexcept { return weights_; }
  [[nodiscard]] std::span<const double> weights() const noexcept { return weights_; }

  /// Start of unit u's row in weights() (u < unit_count(); not checked).
  [[nodiscard]] std::size_t unit_offset(std::size_t unit) const noexcept {
    return unit < shape_.hidden ? unit * (shape_.inputs + 1)
                                : output_offset_ + (unit - shape_.hidden) * (shape_.output_fan_in() + 1);
  }
  /// Number of links into unit u (its row holds that many weights and then the bias).
  [[nodiscard]] std::size_t unit_fan_in(std::size_t unit) const noexcept {
    return unit < shape_.hidden ? shape_.inputs : shape_.output_fan_in();
  }
  /// Unit u's row: its fan-in weights, then its bias. Throws cairn::invalid_input when u >= unit_count().
  [[nodiscard]] std::span<double> unit_weights(std::size_t unit) {
    check_unit(unit);
    return std::span<double>(weights_).subspan(unit_offset(unit), unit_fan_in(unit) + 1);
  }
  [[nodiscard]] std::span<const double> unit_weights(std::size_t unit) const {
    check_unit(unit);
    return std::span<const double>(weights_).subspan(unit_offset(unit), unit_fan_in(unit) + 1);
  }

  /// Sets every weight and bias uniformly in [−scale, scale) from `engine`. O(weight_count()).
  /// Throws cairn::invalid_input unless scale is finite and >= 0.
  template <std::uniform_random_bit_generator Engine>
  void randomize(Engine& engine, double scale) {
    detail::require(std::isfinite(scale) && scale >= 0.0, "cairn::BernoulliNetwork::randomize", "scale", scale,
                    "must be finite and >= 0");
    for (double& w : weights_) w = uniform_real(engine, -scale, scale);
  }

  /// A pass through the network in which `choose(unit, p)` decides each unit's 0/1 output from its probability
  /// (units in order: hidden, then output). sample and greedy are forward with a random and a p > ½ choice;
  /// a test can force any outcome. `x`: any Eigen vector expression (or std::span<const double>) of shape().inputs
  /// finite values; `activity` is resized when it does not fit the shape (it then allocates once).
  /// O(weight_count()). Throws cairn::invalid_input for x of the wrong size or with a non-finite value.
  template <class Derived, class Choose>
  void forward(const Eigen::MatrixBase<Derived>& x, NetworkActivity& activity, Choose&& choose) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::forward");
    run(activity, choose);
  }
  template <class Choose>
  void forward(std::span<const double> x, NetworkActivity& activity, Choose&& choose) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::forward");
    run(activity, choose);
  }

  /// Samples every unit: y_i = 1 with probability p_i, from one uniform01(engine) draw per unit, hidden units
  /// first. The same engine state gives the same pass. O(weight_count()); no allocation when `activity` fits.
  /// Throws cairn::invalid_input for x of the wrong size or with a non-finite value.
  template <class Derived, std::uniform_random_bit_generator Engine>
  void sample(const Eigen::MatrixBase<Derived>& x, Engine& engine, NetworkActivity& activity) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::sample");
    run(activity, [&engine](std::size_t, double p) { return uniform01(engine) < p; });
  }
  template <std::uniform_random_bit_generator Engine>
  void sample(std::span<const double> x, Engine& engine, NetworkActivity& activity) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::sample");
    run(activity, [&engine](std::size_t, double p) { return uniform01(engine) < p; });
  }

  /// Deterministic evaluation: every unit, hidden ones included, outputs 1 exactly when p > ½ (its net input is
  /// > 0), so the hidden layer passes its most likely pattern on. Probabilities are filled as in sample.
  /// O(weight_count()). Throws cairn::invalid_input for x of the wrong size or with a non-finite value.
  template <class Derived>
  void greedy(const Eigen::MatrixBase<Derived>& x, NetworkActivity& activity) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::greedy");
    run(activity, [](std::size_t, double p) { return p > 0.5; });
  }
  void greedy(std::span<const double> x, NetworkActivity& activity) const {
    copy_input(x, activity, "cairn::BernoulliNetwork::greedy");
    run(activity, [](std::size_t, double p) { return p > 0.5; });
  }
  /// The greedy output bits for x (allocates the result).
  template <class Derived>
  [[nodiscard]] std::vector<std::uint8_t> greedy(const Eigen::MatrixBase<Derived>& x) const {
    NetworkActivity activity(shape_);
    greedy(x, activity);
    return activity.output;
  }
  [[nodiscard]] std::vector<std::uint8_t> greedy(std::span<const double> x) const {
    NetworkActivity activity(shape_);
    greedy(x, activity);
    return activity.output;
  }

 private:
  void check_unit(std::size_t unit) const {
    if (unit >= unit_count()) {
      detail::throw_invalid("cairn::BernoulliNetwork::unit_weights", "unit", unit,
                            "must be < unit_count() = " + std::to_string(unit_count()));
    }
  }

  void fit(NetworkActivity& activity) const {
    if (!activity.fits(shape_)) activity = NetworkActivity(shape_);
  }

  template <class Derived>
  void copy_input(const Eigen::MatrixBase<Derived>& x, NetworkActivity& activity, const char* function) const {
    const auto n = static_cast<std::size_t>(x.size());
    if (n != shape_.inputs) {
      detail::throw_invalid(function, "x.size()", n, "must equal inputs = " + std::to_string(shape_.inputs));
    }
    fit(activity);
    for (std::size_t j = 0; j < n; ++j) {
      const double v = static_cast<double>(x(static_cast<Eigen::Index>(j)));
      if (!std::isfinite(v)) detail::throw_invalid(function, "x[" + std::to_string(j) + "]", v, "must be finite");
      activity.input[j] = v;
    }
  }

  void copy_input(std::span<const double> x, NetworkActivity& activity, const char* function) const {
    if (x.size() != shape_.inputs) {
      detail::throw_invalid(function, "x.size()", x.size(), "must equal inputs = " + std::to_string(shape_.inputs));
    }
    fit(activity);
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!std::isfinite(x[j])) detail::throw_invalid(function, "x[" + std::to_string(j) + "]", x[j], "must be finite");
      activity.input[j] = x[j];
    }
  }

  // Net inputs of a layer first, then its logistic (one vectorised loop), then the choices in unit order.
  template <class Choose>
  void run(NetworkActivity& activity, Choose&& choose) const {
    const std::size_t n_in = shape_.inputs;
    const std::size_t n_hidden = shape_.hidden;
    const std::size_t n_out = shape_.outputs;
    const double* x = activity.input.data();
    const double* w = weights_.data();
    double* hidden_p = activity.hidden_probability.data();
    detail::with_fixed_size(n_in, [&](auto n_fixed) {
      detail::with_unit_inputs(
          n_fixed, [x](std::size_t j) { return x[j]; },
          [&](auto n, auto z) {
            const double* row = w;
            for (std::size_t h = 0; h < n_hidden; ++h, row += n + 1) {
              double s = 0.0;
              for (std::size_t j = 0; j < n + 1; ++j) s += row[j] * z(j);  // weights, then the bias
              hidden_p[h] = s;
            }
          });
    });
    detail::logistic_in_place(hidden_p, n_hidden);
    for (std::size_t h = 0; h < n_hidden; ++h) activity.hidden[h] = choose(h, hidden_p[h]) ? 1 : 0;

    w += n_hidden * (n_in + 1);
    const std::size_t fan_in = shape_.output_fan_in();
    const bool direct = shape_.input_to_output;
    const std::uint8_t* y_hidden = activity.hidden.data();
    double* output_p = activity.output_probability.data();
    // The hidden outputs enter as 0/1 doubles (multiplied, not branched on: no unpredictable branches).
    detail::with_fixed_size(n_hidden, [&](auto n_fixed) {
      detail::with_unit_inputs(
          n_fixed, [y_hidden](std::size_t h) { return y_hidden[h] != 0; },
          [&](auto n, auto z) {
            const double* row = w;
            for (std::size_t k = 0; k < n_out; ++k, row += fan_in + 1) {
              double s = 0.0;
              if (direct) {
                for (std::size_t h = 0; h < n; ++h) s += row[h] * z(h);
                for (std::size_t j = 0; j < n_in; ++j) s += row[n + j] * x[j];
                s += row[fan_in];
              } else {
                for (std::size_t h = 0; h < n + 1; ++h) s += row[h] * z(h);  // weights, then the bias
              }
              output_p[k] = s;
            }
          });
    });
    detail::logistic_in_place(output_p, n_out);
    for (std::size_t k = 0; k < n_out; ++k) activity.output[k] = choose(n_hidden + k, output_p[k]) ? 1 : 0;
  }

  NetworkShape shape_;
  std::size_t output_offset_ = 0;
  std::vector<double> weights_;
};

}  // namespace cairn
