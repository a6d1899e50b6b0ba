// REINFORCE learning for a network of Bernoulli semilinear units: Williams' (1992) rule
// Δw_ij = α (r − b)(y_i − p_i) x_j with the reinforcement-comparison baseline b = r̄, and the variant of Peng & Bhanu
// (1998, eq. 7) Δw_ij = α (r − r̄)(y_i − ȳ_i) x_j − δ w_ij with traces r̄, ȳ. See docs/reinforce.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/reinforce/detail/unit_kernels.hpp"
#include "cairn/reinforce/network.hpp"

namespace cairn {

/// The eligibility of weight w_ij.
enum class ReinforceRule {
  /// Williams (1992): (y_i − p_i), p_i the unit's probability for this pass. With any baseline that does not depend
  /// on the current reward (here b = r̄(t−1)) the expected update is α ∇_W E{r | W}.
  williams,
  /// Peng & Bhanu (1998, eq. 7): (y_i − ȳ_i(t−1)), ȳ_i the trace of the unit's past outputs. Biased: the expected
  /// update is α ∇_W E{r | W} + α E{(r − r̄)(p_i − ȳ_i) x_j} (docs/reinforce.md).
  trace_eligibility,
};

/// Parameters of the update. Defaults: Williams' rule, α = 0.1, γ = 0.9, no weight decay. Peng & Bhanu's (1998, §5.1)
/// runs: {.rule = ReinforceRule::trace_eligibility, .learning_rate = 0.2 (local networks; 0.1 global),
/// .trace_decay = 0.85, .weight_decay = 0.005}.
struct ReinforceOptions {
  ReinforceRule rule = ReinforceRule::williams;
  /// α > 0, finite.
  double learning_rate = 0.1;
  /// γ in [0, 1): r̄(t) = γ r̄(t−1) + (1 − γ) r(t), and ȳ_i likewise.
  double trace_decay = 0.9;
  /// δ in [0, 1): each weight and bias also moves by −δ w_ij (Peng & Bhanu's sustained exploration).
  double weight_decay = 0.0;
  /// r̄(0), in [0, 1] (Peng & Bhanu: 0).
  double initial_reward_trace = 0.0;
  /// ȳ_i(0) of every unit, in [0, 1] (0: the same start as r̄, Peng & Bhanu give none).
  double initial_output_trace = 0.0;
};

/// A network with its learning state: each unit, hidden or output, is its own REINFORCE learner whose x_j are its
/// own inputs (a hidden unit's: the network inputs; an output unit's: the hidden outputs y_h, and the inputs with
/// input_to_output), all driven by the one reward r sent to every unit.
///
/// Use: `double r = learner.step(x, engine, reward)` samples, asks `reward(outputs)` and updates; or call
/// `sample` into your own NetworkActivity, compute r, then `update(activity, r)`. Evaluate with `greedy(x)`.
/// Not thread-safe for concurrent use of one learner (step and update change it); distinct learners are
/// independent, and the const members may be called concurrently.
class ReinforceLearner {
 public:
  /// Throws cairn::invalid_input for an option out of its range (naming it).
  explicit ReinforceLearner(BernoulliNetwork network, ReinforceOptions options = {})
      : network_(std::move(network)), options_(options), activity_(network_.shape()) {
    constexpr const char* function = "cairn::ReinforceLearner";
    detail::require(std::isfinite(options.learning_rate) && options.learning_rate > 0.0, function,
                    "options.learning_rate", options.learning_rate, "must be finite and > 0");
    detail::require(options.trace_decay >= 0.0 && options.trace_decay < 1.0, function, "options.trace_decay",
                    options.trace_decay, "must be in [0, 1)");
    detail::require(options.weight_decay >= 0.0 && options.weight_decay < 1.0, function, "options.weight_decay",
                    options.weight_decay, "must be in [0, 1)");
    detail::require(options.initial_reward_trace >= 0.0 && options.initial_reward_trace <= 1.0, function,
                    "options.initial_reward_trace", options.initial_reward_trace, "must be in [0, 1]");
    detail::require(options.initial_output_trace >= 0.0 && options.initial_output_trace <= 1.0, function,
                    "options.initial_output_trace", options.initial_output_trace, "must be in [0, 1]");
    reset_traces();
  }

  [[nodiscard]] const BernoulliNetwork& network() const noexcept { return network_; }
  /// The network, to set or read weights (its shape is fixed).
  [[nodiscard]] BernoulliNetwork& network() noexcept { return network_; }
  [[nodiscard]] const NetworkShape& shape() const noexcept { return network_.shape(); }
  [[nodiscard]] const ReinforceOptions& options() const noexcept { return options_; }

  /// r̄(t), the trace of the rewards so far: the baseline of the next update.
  [[nodiscard]] double reward_trace() const noexcept { return reward_trace_; }
  /// ȳ_u(t) of every unit (hidden units, then outputs): the trace of its past outputs.
  [[nodiscard]] std::span<const double> output_traces() const noexcept { return output_trace_; }
  /// Number of updates so far (t).
  [[nodiscard]] std::size_t updates() const noexcept { return updates_; }
  /// Traces back to their initial values (options.initial_*_trace) and t to 0; the weights stay.
  void reset_traces() {
    reward_trace_ = options_.initial_reward_trace;
    output_trace_.assign(network_.unit_count(), options_.initial_output_trace);
    eligibility_.assign(network_.unit_count(), 0.0);
    updates_ = 0;
  }

  /// Samples the network (BernoulliNetwork::sample). Const: does not change the learner.
  template <class Input, std::uniform_random_bit_generator Engine>
  void sample(const Input& x, Engine& engine, NetworkActivity& activity) const {
    network_.sample(x, engine, activity);
  }
  /// The greedy (p > ½ at every unit) output bits for x (BernoulliNetwork::greedy).
  template <class Input>
  [[nodiscard]] std::vector<std::uint8_t> greedy(const Input& x) const {
    return network_.greedy(x);
  }
  template <class Input>
  void greedy(const Input& x, NetworkActivity& activity) const {
    network_.greedy(x, activity);
  }

  /// Applies the rule to every weight for the pass `activity` (from this network) and reward r, then advances the
  /// traces: w_ij += α (r − r̄(t−1)) e_i x_j − δ w_ij (biases with x_j = 1), e_i = y_i − p_i (williams) or
  /// y_i − ȳ_i(t−1) (trace_eligibility); then r̄ and every ȳ_i move by their traces. O(weight_count()), no
  /// allocation. Throws cairn::invalid_input unless r is in [0, 1] (NaN rejected), or when activity does not
  /// fit the network's shape.
  void update(const NetworkActivity& activity, double reward) {
    check_reward("cairn::ReinforceLearner::update", reward);
    if (!activity.fits(network_.shape())) {
      detail::throw_invalid("cairn::ReinforceLearner::update", "activity", "does not fit the network's shape");
    }
    apply(activity, reward);
  }

  /// One learning step: samples the network on x (one engine draw per unit), calls `reward(outputs)` with the
  /// output bits as std::span<const std::uint8_t> (valid during the call only) for r in [0, 1], applies update,
  /// and returns r. No allocation besides what `reward` does. Throws cairn::invalid_input for x of the wrong size
  /// or non-finite, or for r outside [0, 1] or NaN ("cairn::ReinforceLearner::step: reward = 1.5: must be in
  /// [0, 1]"); the network is then unchanged.
  template <class Input, std::uniform_random_bit_generator Engine, class Reward>
  double step(const Input& x, Engine& engine, Reward&& reward) {
    network_.sample(x, engine, activity_);
    const double r = static_cast<double>(reward(std::span<const std::uint8_t>(activity_.output)));
    check_reward("cairn::ReinforceLearner::step", r);
    apply(activity_, r);
    return r;
  }

 private:
  static void check_reward(const char* function, double reward) {
    if (!(reward >= 0.0 && reward <= 1.0)) detail::throw_invalid(function, "reward", reward, "must be in [0, 1]");
  }

  void apply(const NetworkActivity& activity, double reward) noexcept {
    const NetworkShape& shape = network_.shape();
    const std::size_t n_in = shape.inputs;
    const std::size_t n_hidden = shape.hidden;
    const std::size_t n_out = shape.outputs;
    const std::size_t fan_in = shape.output_fan_in();
    const bool williams = options_.rule == ReinforceRule::williams;
    const double factor = options_.learning_rate * (reward - reward_trace_);
    const double keep = 1.0 - options_.weight_decay;
    const double* x = activity.input.data();
    double* w = network_.weights().data();
    double* trace = output_trace_.data();
    // g_u = α (r − r̄) e_u for every unit first (e_u = y_u − p_u, or y_u − ȳ_u), into the learner's scratch.
    double* g = eligibility_.data();
    const double* p_hidden = williams ? activity.hidden_probability.data() : trace;
    const double* p_output = williams ? activity.output_probability.data() : trace + n_hidden;
    for (std::size_t h = 0; h < n_hidden; ++h) {
      g[h] = factor * (static_cast<double>(activity.hidden[h] != 0) - p_hidden[h]);
    }
    for (std::size_t k = 0; k < n_out; ++k) {
      g[n_hidden + k] = factor * (static_cast<double>(activity.output[k] != 0) - p_output[k]);
    }
    // Each row: w_j = (1 − δ) w_j + g_u z_j over the unit's inputs z, the bias's z being 1.
    detail::with_fixed_size(n_in, [&](auto n_fixed) {
      detail::with_unit_inputs(
          n_fixed, [x](std::size_t j) { return x[j]; },
          [&](auto n, auto z) {
            double* row = w;
            for (std::size_t h = 0; h < n_hidden; ++h, row += n + 1) {
              const double gh = g[h];
              for (std::size_t j = 0; j < n + 1; ++j) row[j] = keep * row[j] + gh * z(j);
            }
          });
    });
    w += n_hidden * (n_in + 1);
    const bool direct = shape.input_to_output;
    const std::uint8_t* y_hidden = activity.hidden.data();
    detail::with_fixed_size(n_hidden, [&](auto n_fixed) {
      detail::with_unit_inputs(
          n_fixed, [y_hidden](std::size_t h) { return y_hidden[h] != 0; },
          [&](auto n, auto z) {
            double* row = w;
            for (std::size_t k = 0; k < n_out; ++k, row += fan_in + 1) {
              const double gk = g[n_hidden + k];
              if (direct) {
                for (std::size_t h = 0; h < n; ++h) row[h] = keep * row[h] + gk * z(h);
                for (std::size_t j = 0; j < n_in; ++j) row[n + j] = keep * row[n + j] + gk * x[j];
                row[fan_in] = keep * row[fan_in] + gk;
              } else {
                for (std::size_t h = 0; h < n + 1; ++h) row[h] = keep * row[h] + gk * z(h);
              }
            }
          });
    });
    const double gamma = options_.trace_decay;
    reward_trace_ = gamma * reward_trace_ + (1.0 - gamma) * reward;
    for (std::size_t h = 0; h < n_hidden; ++h) {
      trace[h] = gamma * trace[h] + (1.0 - gamma) * static_cast<double>(activity.hidden[h] != 0);
    }
    for (std::size_t k = 0; k < shape.outputs; ++k) {
      trace[n_hidden + k] = gamma * trace[n_hidden + k] + (1.0 - gamma) * static_cast<double>(activity.output[k] != 0);
    }
    ++updates_;
  }

  BernoulliNetwork network_;
  ReinforceOptions options_;
  NetworkActivity activity_;
  double reward_trace_ = 0.0;
  std::vector<double> output_trace_;
  std::vector<double> eligibility_;  // scratch of apply: α (r − r̄) e_u per unit
  std::size_t updates_ = 0;
};

}  // namespace cairn
