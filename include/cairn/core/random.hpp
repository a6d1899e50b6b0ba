// Seeded, portable randomness: every random choice in cairn takes a seed or an engine.
// xoshiro256** (Blackman & Vigna) seeded through splitmix64, and distributions written here so that a seed
// gives the same numbers with any standard library, on any platform and for any thread count.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

#include "cairn/core/detail/int128.hpp"

namespace cairn {

/// splitmix64 step: a good 64-bit mixer, used to expand seeds and to derive independent streams.
constexpr std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// xoshiro256** engine. Satisfies std::uniform_random_bit_generator, so it works with <random> too,
/// but cairn's own draws use the portable helpers below.
class Rng {
 public:
  using result_type = std::uint64_t;

  constexpr explicit Rng(std::uint64_t seed = 0) noexcept { reseed(seed); }

  /// Stream `stream` of seed `seed`: independent of every other stream, the same whatever thread runs it.
  /// Parallel code gives each work item (replicate, block) its own stream so results do not depend on scheduling.
  [[nodiscard]] static constexpr Rng stream(std::uint64_t seed, std::uint64_t stream) noexcept {
    std::uint64_t mix = seed;
    std::uint64_t a = splitmix64(mix);
    std::uint64_t s = stream ^ 0xd1b54a32d192ed03ULL;
    std::uint64_t b = splitmix64(s);
    return Rng(a ^ std::rotl(b, 17));
  }

  constexpr void reseed(std::uint64_t seed) noexcept {
    std::uint64_t x = seed;
    for (auto& word : state_) word = splitmix64(x);
  }

  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

  constexpr result_type operator()() noexcept {
    const std::uint64_t result = std::rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }

 private:
  std::uint64_t state_[4]{};
};

/// Uniform double in [0, 1) with 53 random bits.
template <class Engine>
double uniform01(Engine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// Uniform double in [lo, hi).
template <class Engine>
double uniform_real(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniform01(engine);
}

/// Uniform integer in [0, n), n > 0, without modulo bias (Lemire's multiply-and-reject).
template <class Engine>
std::uint64_t uniform_index(Engine& engine, std::uint64_t n) {
  detail::uint128 m = static_cast<detail::uint128>(engine()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<detail::uint128>(engine()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

/// Standard normal deviate (Marsaglia's polar method; one value per call, the pair's second is discarded
/// so that the engine's state alone determines the sequence).
template <class Engine>
double standard_normal(Engine& engine) {
  for (;;) {
    const double u = 2.0 * uniform01(engine) - 1.0;
    const double v = 2.0 * uniform01(engine) - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

/// Normal deviate with mean `mean` and standard deviation `sd`.
template <class Engine>
double normal(Engine& engine, double mean, double sd) {
  return mean + sd * standard_normal(engine);
}

/// Fisher–Yates shuffle of a random-access range, portable across standard libraries.
template <class RandomIt, class Engine>
void shuffle(RandomIt first, RandomIt last, Engine& engine) {
  const auto n = static_cast<std::uint64_t>(last - first);
  for (std::uint64_t i = n; i > 1; --i) {
    const auto j = uniform_index(engine, i);
    std::swap(first[static_cast<std::ptrdiff_t>(i - 1)], first[static_cast<std::ptrdiff_t>(j)]);
  }
}

}  // namespace cairn
