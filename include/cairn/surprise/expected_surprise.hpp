// Expected surprise (Ranganathan & Dellaert, "Bayesian surprise and landmark detection", eq. 2): the mean surprise of
// N measurements sampled from the current place model, a Monte Carlo estimate of E_z[S(z)] that serves as the
// landmark threshold. Seeded per sample, summed in a fixed order: the same value for any number of threads.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/surprise/place_model.hpp"

namespace cairn {

/// A place model that can score a sample without building it: `m.sample_surprise(rng)` (const, thread-safe) returns
/// m.surprise(m.sample(rng′)) for a copy rng′ of the engine (EdcmPlaceModel::sample_surprise).
template <class M>
concept SampleSurpriseModel = PlaceModel<M> && requires(const M& cm, Rng& rng) {
  { cm.sample_surprise(rng) } -> std::convertible_to<double>;
};

/// How expected_surprise scores its N samples. Both give the same value (to rounding; bit for bit for
/// EdcmPlaceModel): `fused` is only faster.
enum class ExpectedSurpriseMethod {
  fused,              ///< model.sample_surprise(engine) when the model has it (SampleSurpriseModel), else as below
  sample_then_score,  ///< model.surprise(model.sample(engine)): build each sample, then score it
};

/// Options of expected_surprise.
struct ExpectedSurpriseOptions {
  std::size_t samples = 100;  ///< N, measurements drawn from the place model
  std::uint64_t seed = 0;     ///< sample i of stream t uses Rng::stream(Rng::stream(seed, t)(), i)
  int threads = 0;            ///< 0 = all hardware threads; the result does not depend on it
  ExpectedSurpriseMethod method = ExpectedSurpriseMethod::fused;  ///< how each sample is scored
};

/// (1/N) Σ_i model.surprise(z_i) with z_i = model.sample(engine_i), engine_i = Rng::stream(Rng::stream(seed, stream)(),
/// i): independent of the thread count, and of everything but (model, N, seed, stream) — the landmark detector passes
/// the step index as `stream`, so each step draws fresh samples. Samples run in blocks of 4 on the core thread pool;
/// the per-block sums are added in block order. With ExpectedSurpriseMethod::fused and a SampleSurpriseModel each
/// sample is scored by model.sample_surprise(engine_i), which equals model.surprise(model.sample(engine_i)).
/// Cost: N · (sample + surprise), spread over the threads (EdcmPlaceModel, fused: N · O(n + fresh draws + D + Newton
/// steps · distinct lengths)). Thread safety: calls only const members of the model.
/// Throws cairn::invalid_input for samples = 0 or an empty place, and what the model's members throw.
template <PlaceModel M>
double expected_surprise(const M& model, const ExpectedSurpriseOptions& options = {}, std::uint64_t stream = 0) {
  constexpr std::string_view function = "cairn::expected_surprise";
  if (options.samples == 0) detail::throw_invalid(function, "options.samples", options.samples, "must be >= 1");
  if (model.size() == 0) {
    detail::throw_invalid(function, "model.size()", 0, "must be >= 1: the place holds no measurement to sample from");
  }
  constexpr std::size_t block = 4;
  const std::uint64_t mix = Rng::stream(options.seed, stream)();
  const std::size_t blocks = block_count(options.samples, block);
  const double total = parallel_reduce(
      blocks, 0.0,
      [&](std::size_t b) {
        double sum = 0;
        const std::size_t end = std::min(options.samples, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i) {
          Rng engine = Rng::stream(mix, i);
          if constexpr (SampleSurpriseModel<M>) {
            if (options.method == ExpectedSurpriseMethod::fused) {
              sum += static_cast<double>(model.sample_surprise(engine));
              continue;
            }
          }
          const auto z = model.sample(engine);
          sum += static_cast<double>(model.surprise(z));
        }
        return sum;
      },
      [](double a, double b) { return a + b; }, options.threads);
  return total / static_cast<double>(options.samples);
}

}  // namespace cairn
