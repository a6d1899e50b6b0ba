// Test helpers for the REINFORCE networks: every outcome of a small network enumerated with its probability and
// the derivative of that probability with respect to every weight, computed from the Bernoulli factors.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <cairn/reinforce/network.hpp>

namespace cairn::testing {

/// One joint outcome (hidden bits, output bits) of a pass on a fixed input.
struct NetworkOutcome {
  std::vector<std::uint8_t> units;  // y of every unit, hidden first
  double probability = 0.0;         // P(outcome | W, x)
  std::vector<double> gradient;     // ∂P/∂w for every weight, in weights() order
};

/// Every one of the 2^(H+O) outcomes of `network` on x. P is the product of one Bernoulli factor per unit,
/// f_u = p_u or 1 − p_u, and ∂P/∂w_uj = (∂f_u/∂w_uj) Π_{v≠u} f_v with ∂f_u/∂w_uj = ±p_u(1 − p_u) z_uj (z_u the unit's
/// inputs, 1 for the bias): the product rule on the factors, written without the REINFORCE eligibility.
inline std::vector<NetworkOutcome> enumerate_outcomes(const BernoulliNetwork& network, const std::vector<double>& x) {
  const NetworkShape& shape = network.shape();
  const std::size_t units = network.unit_count();
  std::vector<NetworkOutcome> outcomes;
  for (std::size_t code = 0; code < (std::size_t{1} << units); ++code) {
    NetworkOutcome o;
    o.units.resize(units);
    for (std::size_t u = 0; u < units; ++u) o.units[u] = static_cast<std::uint8_t>((code >> u) & 1U);
    std::vector<double> factor(units), slope(units);
    std::vector<std::vector<double>> inputs(units);
    for (std::size_t u = 0; u < units; ++u) {
      std::vector<double>& z = inputs[u];
      if (u < shape.hidden) {
        z = x;
      } else {
        for (std::size_t h = 0; h < shape.hidden; ++h) z.push_back(static_cast<double>(o.units[h]));
        if (shape.input_to_output) z.insert(z.end(), x.begin(), x.end());
      }
      z.push_back(1.0);
      const auto w = network.unit_weights(u);
      double s = 0.0;
      for (std::size_t j = 0; j < z.size(); ++j) s += w[j] * z[j];
      const double p = 1.0 / (1.0 + std::exp(-s));
      factor[u] = o.units[u] != 0 ? p : 1.0 - p;
      slope[u] = (o.units[u] != 0 ? 1.0 : -1.0) * p * (1.0 - p);
    }
    o.probability = 1.0;
    for (double f : factor) o.probability *= f;
    o.gradient.assign(network.weight_count(), 0.0);
    for (std::size_t u = 0; u < units; ++u) {
      double others = 1.0;
      for (std::size_t v = 0; v < units; ++v) {
        if (v != u) others *= factor[v];
      }
      const std::size_t offset = network.unit_offset(u);
      for (std::size_t j = 0; j < inputs[u].size(); ++j) o.gradient[offset + j] = slope[u] * inputs[u][j] * others;
    }
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

}  // namespace cairn::testing
