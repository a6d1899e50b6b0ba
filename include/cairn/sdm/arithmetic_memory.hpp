// The arithmetic sparse distributed memory of Mendes, Crisóstomo & Coimbra (2008, "Robot navigation using a sparse
// distributed memory"; 2009, "Assessing a sparse distributed memory using different encoding methods"): hard
// locations with byte-vector addresses, activation by L1 (sum of absolute differences) within a radius, stored
// values that each write moves towards the data by a learning rate, and reads that average the active locations.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ranges>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/sdm/memory.hpp"

namespace cairn {

/// An arithmetic memory's parameters (an aggregate). Values are bytes: every address and data value lies in
/// [0, 255].
struct ArithmeticSdmParameters {
  std::size_t address_values = 0;  ///< n >= 1 values per address
  std::size_t data_values = 0;     ///< values per stored datum; 0 = address_values (auto-associative use)
  std::size_t locations = 10000;   ///< M >= 1 hard locations
  std::size_t radius = 0;          ///< a location is active iff L1(address, location) <= radius (<= 255·n)
  double learning_rate = 1.0;      ///< α in (0, 1]: a write moves a stored value by α·(data − stored)
  std::uint64_t seed = 0;          ///< seeds the uniform random addresses
};

/// A read of the arithmetic memory: the mean of the stored values over the active locations that hold data.
struct ArithmeticSdmRead {
  std::vector<double> means;  ///< per data value, the mean over the `written` locations (0 when written = 0)
  std::vector<int> values;    ///< means rounded to the nearest integer (halves away from zero), in [0, 255]
  std::size_t active = 0;     ///< locations the address activated
  std::size_t written = 0;    ///< of those, the ones written at least once (the mean is over these)
};

/// An iterated read x_{s+1} = read(x_s).values of the arithmetic memory, from the cue x_0 (RecallStop as for the
/// binary memory; no_active: an address activated no location that was ever written).
struct ArithmeticRecallResult {
  std::vector<int> values;  ///< the last read's values (all 0 when it stopped at no_active)
  std::size_t steps = 0;    ///< reads made
  RecallStop stop = RecallStop::step_limit;
  std::size_t cycle_length = 0;  ///< for RecallStop::cycle: the period
  std::size_t min_active = 0;    ///< fewest active locations over the reads
  double mean_active = 0;        ///< mean active locations over the reads
  [[nodiscard]] bool converged() const noexcept { return stop == RecallStop::fixed_point; }
};

namespace detail {

struct ArithmeticSdmAccess;

inline constexpr std::size_t arithmetic_sdm_block = 2048;  // locations per parallel block of the scan

/// Sum of |a_i − b_i| over n bytes. Written so that GCC and Clang vectorise it (unsigned byte differences
/// through max − min, widened to 32 bits per lane).
inline std::uint32_t l1_distance_bytes(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) noexcept {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t hi = a[i] > b[i] ? a[i] : b[i];
    const std::uint8_t lo = a[i] > b[i] ? b[i] : a[i];
    sum += static_cast<std::uint32_t>(hi - lo);
  }
  return sum;
}

/// Checks that every value of `values` is finite and in [0, 255]; copies them as doubles.
template <class R>
std::vector<double> checked_byte_values(const char* function, const std::string& argument, const R& values,
                                        const char* width_name, std::size_t expected) {
  using T = std::ranges::range_value_t<R>;
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>,
                "arithmetic SDM values must be a range of integers or floating-point numbers");
  const auto n = static_cast<std::size_t>(std::ranges::size(values));
  if (n != expected) {
    throw_invalid(function, argument + ".size()", n,
                  std::string("must equal ") + width_name + " = " + std::to_string(expected));
  }
  std::vector<double> out;
  out.reserve(n);
  std::size_t i = 0;
  for (const auto raw : values) {
    const std::string name = argument + "[" + std::to_string(i) + "]";
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(raw)) throw_invalid(function, name, raw, "must be finite");
      if (raw < 0 || raw > 255) throw_invalid(function, name, raw, "must be in [0, 255]");
    } else if constexpr (std::is_signed_v<T>) {
      if (raw < 0 || raw > 255) throw_invalid(function, name, raw, "must be in [0, 255]");
    } else {
      if (raw > 255U) throw_invalid(function, name, raw, "must be in [0, 255]");
    }
    out.push_back(static_cast<double>(raw));
    ++i;
  }
  return out;
}

}  // namespace detail

/// The arithmetic SDM over M hard locations with n-byte addresses and d stored values each (see
/// docs/sdm_encoders.md). Vocabulary as SparseDistributedMemory: activate, write, read, distances, SdmActiveSet.
///
/// - Activation: location i is active for address a iff Σ_j |a_j − h_ij| <= radius (L1 distance of bytes).
/// - Write (Mendes et al.'s update, with the learning rate as an option): for every active location and value j,
///     s_ij ← x_j                           on the location's first write,
///     s_ij ← s_ij + α (x_j − s_ij)         afterwards,
///   so α = 1 keeps the latest datum, and k writes of the same x from a written s leave x − (1 − α)^k (x − s).
///   A location never written holds no value and is left out of reads (rather than pulling means towards 0).
/// - Read: per value, the mean of s_ij over the active written locations, added in ascending location order
///   (identical for any thread count); `values` rounds it.
/// Addresses are byte vectors (uniform random from the seed, or placed); stored values are float.
/// Thread safety: const members may run concurrently; write() needs exclusive access. Operations taking
/// `Threads` split their work over the core thread pool; results are identical for any thread count.
class ArithmeticSparseDistributedMemory {
 public:
  /// M hard locations at uniform random byte addresses (seed `parameters.seed`), none written.
  /// Cost: O(M·n) time, M·(n + 4d + 4) bytes. Throws cairn::invalid_input for n = 0, M = 0 (or >= 2^32),
  /// radius > 255·n, a learning rate that is NaN or outside (0, 1].
  explicit ArithmeticSparseDistributedMemory(const ArithmeticSdmParameters& parameters)
      : parameters_(checked(parameters)) {
    allocate();
    const std::size_t n = parameters_.address_values;
    parallel_for(block_count(parameters_.locations, detail::arithmetic_sdm_block), [&](std::size_t b) {
      Rng rng = Rng::stream(parameters_.seed, b);
      const std::size_t first = b * detail::arithmetic_sdm_block;
      const std::size_t last = std::min(parameters_.locations, first + detail::arithmetic_sdm_block);
      for (std::size_t i = first; i < last; ++i) {
        std::uint8_t* row = addresses_.data() + i * n;
        std::uint64_t word = 0;
        for (std::size_t j = 0; j < n; ++j) {
          if (j % 8 == 0) word = rng();
          row[j] = static_cast<std::uint8_t>(word & 0xffU);
          word >>= 8;
        }
      }
    });
  }

  /// Hard locations placed at the given byte addresses (M = addresses.size(); parameters.locations must be 0 or
  /// M). Each address: a sized range of n integers or reals in [0, 255] (reals are rounded to the nearest byte).
  /// Throws cairn::invalid_input as the constructor, and for an address of the wrong width or with a bad value.
  template <std::ranges::sized_range Addresses>
  [[nodiscard]] static ArithmeticSparseDistributedMemory from_addresses(ArithmeticSdmParameters parameters,
                                                                        const Addresses& addresses) {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory::from_addresses";
    const auto m = static_cast<std::size_t>(std::ranges::size(addresses));
    if (parameters.locations != 0 && parameters.locations != m) {
      detail::throw_invalid(fn, "addresses.size()", m,
                            "must equal parameters.locations = " + std::to_string(parameters.locations) +
                                " (or set parameters.locations = 0)");
    }
    parameters.locations = m;
    ArithmeticSparseDistributedMemory memory(parameters, placed_tag{});
    std::size_t i = 0;
    for (const auto& address : addresses) {
      const std::string name = "addresses[" + std::to_string(i) + "]";
      const auto values =
          detail::checked_byte_values(fn, name, address, "address_values", memory.parameters_.address_values);
      for (std::size_t j = 0; j < values.size(); ++j) {
        memory.addresses_[i * memory.parameters_.address_values + j] =
            static_cast<std::uint8_t>(std::lround(values[j]));
      }
      ++i;
    }
    return memory;
  }

  [[nodiscard]] const ArithmeticSdmParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] std::size_t address_values() const noexcept { return parameters_.address_values; }
  [[nodiscard]] std::size_t data_values() const noexcept { return parameters_.data_values; }
  [[nodiscard]] std::size_t locations() const noexcept { return parameters_.locations; }
  /// Number of write() calls so far (items stored).
  [[nodiscard]] std::uint64_t writes() const noexcept { return writes_; }
  /// All addresses, M·n bytes (location i's at [i·n, i·n + n)).
  [[nodiscard]] std::span<const std::uint8_t> addresses() const noexcept { return addresses_; }
  /// Location i's stored values (d floats; meaningful only when write_count(i) > 0).
  [[nodiscard]] std::span<const float> stored_values(std::size_t i) const {
    check_location("cairn::ArithmeticSparseDistributedMemory::stored_values", i);
    return {values_.data() + i * parameters_.data_values, parameters_.data_values};
  }
  /// How many writes reached location i.
  [[nodiscard]] std::uint32_t write_count(std::size_t i) const {
    check_location("cairn::ArithmeticSparseDistributedMemory::write_count", i);
    return write_counts_[i];
  }

  /// The L1 distance of `address` to every hard location (out.size() = M). O(M·n).
  /// Throws cairn::invalid_input for an address of the wrong width or with a value that is not finite or outside
  /// [0, 255] (reals are rounded to the nearest byte).
  template <std::ranges::sized_range R>
  [[nodiscard]] std::vector<std::uint32_t> distances(const R& address, Threads threads = {}) const {
    const std::vector<std::uint8_t> a = checked_address("cairn::ArithmeticSparseDistributedMemory::distances", address);
    std::vector<std::uint32_t> out(parameters_.locations);
    const std::size_t n = parameters_.address_values;
    parallel_for(
        block_count(parameters_.locations, detail::arithmetic_sdm_block),
        [&](std::size_t b) {
          const std::size_t first = b * detail::arithmetic_sdm_block;
          const std::size_t last = std::min(parameters_.locations, first + detail::arithmetic_sdm_block);
          for (std::size_t i = first; i < last; ++i) {
            out[i] = detail::l1_distance_bytes(addresses_.data() + i * n, a.data(), n);
          }
        },
        threads.count);
    return out;
  }

  /// The locations within L1 distance `radius` of `address`, ascending by index, with their distances.
  /// One scan of the M addresses, O(M·n), in blocks on the thread pool (the result does not depend on the thread
  /// count). Throws as distances().
  template <std::ranges::sized_range R>
  [[nodiscard]] SdmActiveSet activate(const R& address, Threads threads = {}) const {
    const std::vector<std::uint8_t> a = checked_address("cairn::ArithmeticSparseDistributedMemory::activate", address);
    return activate_bytes(a, threads);
  }

  /// Writes `data` (d values in [0, 255], finite) at `address` (the update above). Returns the activation.
  /// Cost: the activation plus O(active·d). Throws cairn::invalid_input for widths that differ from n (address)
  /// or d (data), and for values that are not finite or outside [0, 255]. Thread safety: exclusive access.
  template <std::ranges::sized_range R, std::ranges::sized_range D>
  SdmActiveSet write(const R& address, const D& data, Threads threads = {}) {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory::write";
    const std::vector<std::uint8_t> a = checked_address(fn, address);
    const std::vector<double> x = detail::checked_byte_values(fn, "data", data, "data_values", parameters_.data_values);
    SdmActiveSet active = activate_bytes(a, threads);
    write_values(active, x, threads);
    return active;
  }

  /// Writes `data` to the given active set (from activate(), possibly of another address). Throws as write(), and
  /// for a location index >= M.
  template <std::ranges::sized_range D>
  void write(const SdmActiveSet& active, const D& data, Threads threads = {}) {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory::write";
    const std::vector<double> x = detail::checked_byte_values(fn, "data", data, "data_values", parameters_.data_values);
    write_values(active, x, threads);
  }

  /// Reads at `address`: the mean of the active written locations' stored values (see the class comment).
  /// Cost: the activation plus O(active·d). Throws as activate().
  template <std::ranges::sized_range R>
  [[nodiscard]] ArithmeticSdmRead read(const R& address, Threads threads = {}) const {
    const std::vector<std::uint8_t> a = checked_address("cairn::ArithmeticSparseDistributedMemory::read", address);
    return read(activate_bytes(a, threads), threads);
  }

  /// Reads the given active set. Throws cairn::invalid_input for a location index >= M.
  [[nodiscard]] ArithmeticSdmRead read(const SdmActiveSet& active, Threads threads = {}) const {
    for (const auto i : active.locations) check_location("cairn::ArithmeticSparseDistributedMemory::read", i);
    std::vector<std::size_t> written;
    written.reserve(active.size());
    for (const auto i : active.locations) {
      if (write_counts_[i] > 0) written.push_back(i);
    }
    ArithmeticSdmRead out;
    out.active = active.size();
    out.written = written.size();
    const std::size_t d = parameters_.data_values;
    out.means.assign(d, 0.0);
    out.values.assign(d, 0);
    if (written.empty()) return out;
    constexpr std::size_t chunk = 256;
    const double scale = 1.0 / static_cast<double>(written.size());
    parallel_for(
        block_count(d, chunk),
        [&](std::size_t c) {
          const std::size_t lo = c * chunk;
          const std::size_t hi = std::min(d, lo + chunk);
          double acc[chunk] = {};
          for (const auto i : written) {
            const float* row = values_.data() + i * d;
            for (std::size_t j = lo; j < hi; ++j) acc[j - lo] += static_cast<double>(row[j]);
          }
          for (std::size_t j = lo; j < hi; ++j) {
            out.means[j] = acc[j - lo] * scale;
            out.values[j] = static_cast<int>(std::clamp(std::lround(out.means[j]), 0L, 255L));
          }
        },
        threads.count);
    return out;
  }

  /// Auto-associative recall: x_{s+1} = read(x_s).values from x_0 = cue (rounded to bytes), until a fixed point
  /// (x_{s+1} = x_s), a cycle (x_{s+1} equals an earlier x), an address that activates no written location, or
  /// max_steps reads. Needs data_values = address_values. Cost: up to max_steps reads. Throws
  /// cairn::invalid_input when data_values ≠ address_values, max_steps = 0, or for a cue as activate().
  template <std::ranges::sized_range R>
  [[nodiscard]] ArithmeticRecallResult recall(const R& cue, const RecallOptions& options = {},
                                              Threads threads = {}) const {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory::recall";
    if (parameters_.data_values != parameters_.address_values) {
      detail::throw_invalid(
          fn, "data_values", parameters_.data_values,
          "must equal address_values = " + std::to_string(parameters_.address_values) + " for iterated reads");
    }
    if (options.max_steps == 0) detail::throw_invalid(fn, "options.max_steps", options.max_steps, "must be >= 1");
    const std::vector<std::uint8_t> a = checked_address(fn, cue);
    ArithmeticRecallResult out;
    out.values = detail::iterate_reads(
        std::vector<int>(a.begin(), a.end()), options.max_steps,
        [&](const std::vector<int>& x) {
          const std::vector<std::uint8_t> bytes(x.begin(), x.end());
          ArithmeticSdmRead r = read(activate_bytes(bytes, threads), threads);
          return std::tuple<std::vector<int>, std::size_t, bool>{std::move(r.values), r.active, r.written != 0};
        },
        out);
    return out;
  }

 private:
  friend struct detail::ArithmeticSdmAccess;
  struct placed_tag {};

  ArithmeticSparseDistributedMemory(const ArithmeticSdmParameters& parameters, placed_tag)
      : parameters_(checked(parameters)) {
    allocate();
  }

  static ArithmeticSdmParameters checked(ArithmeticSdmParameters p) {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory";
    if (p.address_values == 0) detail::throw_invalid(fn, "parameters.address_values", p.address_values, "must be >= 1");
    if (p.data_values == 0) p.data_values = p.address_values;
    if (p.locations == 0) detail::throw_invalid(fn, "parameters.locations", p.locations, "must be >= 1");
    if (p.locations > std::numeric_limits<std::uint32_t>::max()) {
      detail::throw_invalid(fn, "parameters.locations", p.locations, "must be < 2^32");
    }
    if (p.address_values > (std::numeric_limits<std::uint32_t>::max() / 255)) {
      detail::throw_invalid(fn, "parameters.address_values", p.address_values, "must be < 2^32 / 255");
    }
    if (p.radius > 255 * p.address_values) {
      detail::throw_invalid(fn, "parameters.radius", p.radius,
                            "must be <= 255 · address_values = " + std::to_string(255 * p.address_values));
    }
    if (!(p.learning_rate > 0.0 && p.learning_rate <= 1.0)) {
      detail::throw_invalid(fn, "parameters.learning_rate", p.learning_rate, "must be in (0, 1]");
    }
    return p;
  }

  void allocate() {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory";
    // M·n address bytes, M·d float values and M write counts, checked before anything is allocated.
    detail::require_memory_of(fn, "hard-location addresses", {parameters_.locations, parameters_.address_values, 1});
    detail::require_memory_of(fn, "stored values", {parameters_.locations, parameters_.data_values, sizeof(float)});
    addresses_.assign(parameters_.locations * parameters_.address_values, 0);
    values_.assign(parameters_.locations * parameters_.data_values, 0.0F);
    write_counts_.assign(parameters_.locations, 0);
  }

  template <class R>
  std::vector<std::uint8_t> checked_address(const char* fn, const R& address) const {
    const std::vector<double> v =
        detail::checked_byte_values(fn, "address", address, "address_values", parameters_.address_values);
    std::vector<std::uint8_t> a(v.size());
    for (std::size_t j = 0; j < v.size(); ++j) a[j] = static_cast<std::uint8_t>(std::lround(v[j]));
    return a;
  }

  SdmActiveSet activate_bytes(const std::vector<std::uint8_t>& a, Threads threads) const {
    const std::size_t blocks = block_count(parameters_.locations, detail::arithmetic_sdm_block);
    std::vector<SdmActiveSet> parts(blocks);
    const std::size_t n = parameters_.address_values;
    const auto r = static_cast<std::uint32_t>(parameters_.radius);
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t first = b * detail::arithmetic_sdm_block;
          const std::size_t last = std::min(parameters_.locations, first + detail::arithmetic_sdm_block);
          for (std::size_t i = first; i < last; ++i) {
            const std::uint32_t dist = detail::l1_distance_bytes(addresses_.data() + i * n, a.data(), n);
            if (dist <= r) {
              parts[b].locations.push_back(i);
              parts[b].distances.push_back(dist);
            }
          }
        },
        threads.count);
    return detail::concatenate_active_sets(parts);
  }

  void write_values(const SdmActiveSet& active, const std::vector<double>& x, Threads threads) {
    constexpr const char* fn = "cairn::ArithmeticSparseDistributedMemory::write";
    for (std::size_t k = 0; k < active.size(); ++k) {
      check_location(fn, active.locations[k]);
      if (k > 0 && active.locations[k] <= active.locations[k - 1]) {
        detail::throw_invalid(fn, "active.locations[" + std::to_string(k) + "]", active.locations[k],
                              "must be > the previous location (ascending, no repeats)");
      }
    }
    const std::size_t d = parameters_.data_values;
    const auto alpha = static_cast<float>(parameters_.learning_rate);
    std::vector<float> target(x.begin(), x.end());
    constexpr std::size_t chunk = 64;
    parallel_for(
        block_count(active.size(), chunk),
        [&](std::size_t c) {
          const std::size_t last = std::min(active.size(), (c + 1) * chunk);
          for (std::size_t k = c * chunk; k < last; ++k) {
            const std::size_t i = active.locations[k];
            float* row = values_.data() + i * d;
            if (write_counts_[i] == 0) {
              std::copy(target.begin(), target.end(), row);
            } else {
              for (std::size_t j = 0; j < d; ++j) row[j] += alpha * (target[j] - row[j]);
            }
            if (write_counts_[i] < std::numeric_limits<std::uint32_t>::max()) ++write_counts_[i];
          }
        },
        threads.count);
    ++writes_;
  }

  void check_location(const char* fn, std::size_t i) const {
    if (i >= parameters_.locations) {
      detail::throw_invalid(fn, "location", i, "must be < locations = " + std::to_string(parameters_.locations));
    }
  }

  ArithmeticSdmParameters parameters_;
  std::vector<std::uint8_t> addresses_;
  std::vector<float> values_;
  std::vector<std::uint32_t> write_counts_;
  std::uint64_t writes_ = 0;
};

}  // namespace cairn
