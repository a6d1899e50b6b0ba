// Kanerva's (1988) sparse distributed memory: M hard locations with N-bit addresses and one counter per data bit;
// a write adds ±1 to the counters of the locations near the address, a read sums them and thresholds at zero.
// Activation by Hamming radius (Kanerva), the k nearest locations, or Jaeckel's (1989) selected-coordinate design.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/core/detail/hamming.hpp"
#include "cairn/core/detail/huge_pages.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/limits.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/sdm/bits.hpp"

namespace cairn {

/// How an address selects hard locations.
enum class SdmActivation : int {
  radius = 0,                ///< every location within Hamming distance `radius` (Kanerva 1988)
  nearest = 1,               ///< the `nearest` locations closest in Hamming distance (ties: lower index first)
  selected_coordinates = 2,  ///< Jaeckel (1989): a location is active iff the address agrees with the location's
                             ///< address on each of its `selected_coordinates` randomly chosen coordinates
};

/// The counter types a memory may use: int8 (saturating at ±127, the default), int16 (±32767), int32
/// (±2147483647), float (the averaging write, values in [−1, 1]).
template <class T>
concept SdmCounter = std::same_as<T, std::int8_t> || std::same_as<T, std::int16_t> || std::same_as<T, std::int32_t> ||
    std::same_as<T, float>;

/// A memory's parameters (an aggregate; the defaults are Kanerva's N = 1000, r = 451 with a small M).
struct SdmParameters {
  std::size_t address_bits = 1000;  ///< N ≥ 1
  std::size_t data_bits = 0;        ///< width of the stored words; 0 = address_bits (auto-associative use)
  std::size_t locations = 10000;    ///< M ≥ 1 hard locations
  SdmActivation activation = SdmActivation::radius;
  std::size_t radius = 451;              ///< r ≤ N, for SdmActivation::radius
  std::size_t nearest = 0;               ///< k, 1 ≤ k ≤ M, for SdmActivation::nearest
  std::size_t selected_coordinates = 0;  ///< 1 ≤ k ≤ N, for SdmActivation::selected_coordinates (p = 2^−k)
  double averaging_rate = 0.1;           ///< α in (0, 1], float counters only: c ← c + α (±1 − c)
  std::uint64_t seed = 0;                ///< seeds the random addresses (and Jaeckel's coordinates)
};

/// The locations an address activates, ascending by index, with their Hamming distances to the address (for the
/// selected-coordinate design, the distance over the location's selected coordinates, always 0).
struct SdmActiveSet {
  std::vector<std::size_t> locations;
  std::vector<std::uint32_t> distances;
  [[nodiscard]] std::size_t size() const noexcept { return locations.size(); }
  [[nodiscard]] bool empty() const noexcept { return locations.empty(); }
};

/// A read: bit b = 1 iff sums[b] > 0 (a sum of exactly 0, e.g. no active location, reads 0); `active` locations.
struct SdmRead {
  BitVector bits;
  std::vector<double> sums;  ///< per data bit, the sum of the active locations' counters (exact for integers)
  std::size_t active = 0;
};

/// Why an iterated read stopped.
enum class RecallStop : int {
  fixed_point = 0,  ///< the read equals its address
  cycle = 1,        ///< the read equals an earlier read (cycle_length > 1 steps ago)
  step_limit = 2,   ///< max_steps reads without a fixed point or a cycle
  no_active = 3,    ///< an address activated no location
};

struct RecallOptions {
  std::size_t max_steps = 10;  ///< ≥ 1 reads
};

/// An iterated read x_{s+1} = read(x_s) from the cue x_0.
struct RecallResult {
  BitVector bits;         ///< the last read
  std::size_t steps = 0;  ///< reads made
  RecallStop stop = RecallStop::step_limit;
  std::size_t cycle_length = 0;  ///< for RecallStop::cycle: the period
  std::size_t min_active = 0;    ///< fewest active locations over the reads
  double mean_active = 0;        ///< mean active locations over the reads
  [[nodiscard]] bool converged() const noexcept { return stop == RecallStop::fixed_point; }
};

namespace detail {
struct SdmAccess;

inline constexpr std::size_t sdm_scan_block = 4096;
/// activate_many: bytes of addresses tested against every cue before the next ones are read (fits the L2 cache).
inline constexpr std::size_t sdm_batch_bytes = std::size_t{64} << 10;

/// Aligned storage plus the transparent-huge-page hint: the M·N/8 bytes of addresses are scanned front to back on
/// every access, and 2 MiB pages spare the scan a TLB miss every 4 KiB. Arrays of huge_page_min_bytes or more start
/// on a 2 MiB boundary (every page of them can be a huge page), smaller ones on a 64-byte cache line (so a row of
/// 16 words is two whole lines).
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  constexpr HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)
  static constexpr std::align_val_t alignment(std::size_t bytes) noexcept {
    return std::align_val_t{bytes >= huge_page_min_bytes ? huge_page_bytes : std::size_t{64}};
  }
  [[nodiscard]] T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    void* p = ::operator new(bytes, alignment(bytes));
    advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, alignment(n * sizeof(T))); }
  template <class U>
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator<U>&) noexcept {
    return true;
  }
};

template <class T>
using sdm_vector = std::vector<T, HugePageAllocator<T>>;  // locations per parallel block (and distance buffer)

/// The per-block active sets of a parallel scan, joined in block order (so ascending locations when the blocks
/// are ascending ranges of locations): the same set for any thread count.
inline SdmActiveSet concatenate_active_sets(const std::vector<SdmActiveSet>& parts) {
  SdmActiveSet out;
  std::size_t total = 0;
  for (const auto& p : parts) total += p.size();
  out.locations.reserve(total);
  out.distances.reserve(total);
  for (const auto& p : parts) {
    out.locations.insert(out.locations.end(), p.locations.begin(), p.locations.end());
    out.distances.insert(out.distances.end(), p.distances.begin(), p.distances.end());
  }
  return out;
}

/// The iterated read both memories' recall() runs: x_{s+1} = read(x_s).value from x_0 = cue until a read finds
/// nothing (no_active), x_{s+1} = x_s (fixed_point), x_{s+1} equals an earlier x (cycle) or max_steps reads.
/// `read(x)` returns {value, active locations, whether it found data}. Fills every field of `out` (a
/// RecallResult-like struct) but the last value, which it returns.
template <class Value, class Read, class Result>
Value iterate_reads(const Value& cue, std::size_t max_steps, Read&& read, Result& out) {
  std::vector<Value> history{cue};
  out.min_active = std::numeric_limits<std::size_t>::max();
  double active_total = 0;
  Value x = cue;
  Value last{};
  for (std::size_t s = 0; s < max_steps; ++s) {
    auto [next, active, found] = read(x);
    ++out.steps;
    out.min_active = std::min(out.min_active, active);
    active_total += static_cast<double>(active);
    last = next;
    if (!found) {
      out.stop = RecallStop::no_active;
      break;
    }
    if (next == x) {
      out.stop = RecallStop::fixed_point;
      break;
    }
    const auto seen = std::find(history.begin(), history.end(), next);
    if (seen != history.end()) {
      out.stop = RecallStop::cycle;
      out.cycle_length = static_cast<std::size_t>(history.end() - seen);
      break;
    }
    history.push_back(next);
    x = std::move(next);
    out.stop = RecallStop::step_limit;
  }
  out.mean_active = active_total / static_cast<double>(out.steps);
  return last;
}

}  // namespace detail

/// Kanerva's sparse distributed memory over M hard locations (see docs/sdm.md).
///
/// Layout: location i's address is words [i·W, i·W + W) of addresses() (W = bit_words(N), BitVector layout);
/// its counters are [i·D, i·D + D) of counters() (D = data_bits). Integer counters saturate at ±max (int8: ±127:
/// −128 is never used, so the range is symmetric) and never wrap; float counters take the averaging write.
/// Thread safety: const members may run concurrently; write() needs exclusive access. Operations taking
/// `Threads` split their work over the core thread pool; results are identical for any thread count.
template <SdmCounter Counter = std::int8_t>
class SparseDistributedMemory {
 public:
  using counter_type = Counter;
  static constexpr bool averaging = std::is_floating_point_v<Counter>;

  /// M hard locations at uniform random addresses (seed `parameters.seed`), all counters 0.
  /// Cost: O(M·N/64) time, M·(N/8 + D·sizeof(Counter)) bytes. Throws cairn::invalid_input for N = 0, M = 0,
  /// radius > N, nearest = 0 or > M, selected_coordinates = 0 or > N, α outside (0, 1].
  explicit SparseDistributedMemory(const SdmParameters& parameters) : parameters_(checked(parameters)) {
    allocate();
    const std::size_t blocks = block_count(parameters_.locations, detail::sdm_scan_block);
    parallel_for(blocks, [&](std::size_t b) {
      Rng rng = Rng::stream(parameters_.seed, b);
      const std::size_t first = b * detail::sdm_scan_block;
      const std::size_t last = std::min(parameters_.locations, first + detail::sdm_scan_block);
      for (std::size_t i = first; i < last; ++i) {
        std::uint64_t* row = addresses_.data() + i * words_;
        for (std::size_t w = 0; w < words_; ++w) row[w] = rng();
        clear_row_padding(row);
      }
    });
    choose_coordinates();
  }

  /// Hard locations placed at the given addresses (M = addresses.size(); parameters.locations must be 0 or M).
  /// Throws cairn::invalid_input as the constructor, and for an address of the wrong width.
  [[nodiscard]] static SparseDistributedMemory from_addresses(SdmParameters parameters,
                                                              std::span<const BitVector> addresses) {
    constexpr const char* fn = "cairn::SparseDistributedMemory::from_addresses";
    if (parameters.locations != 0 && parameters.locations != addresses.size()) {
      detail::throw_invalid(fn, "addresses.size()", addresses.size(),
                            "must equal parameters.locations = " + std::to_string(parameters.locations) +
                                " (or set parameters.locations = 0)");
    }
    parameters.locations = addresses.size();
    SparseDistributedMemory memory(parameters, placed_tag{});
    for (std::size_t i = 0; i < addresses.size(); ++i) {
      memory.check_width(fn, "addresses[" + std::to_string(i) + "]", addresses[i], memory.parameters_.address_bits);
      std::copy(addresses[i].words().begin(), addresses[i].words().end(),
                memory.addresses_.begin() + static_cast<std::ptrdiff_t>(i * memory.words_));
    }
    memory.choose_coordinates();
    return memory;
  }

  /// Hard locations placed from data: M addresses drawn without replacement from `sample` (seeded). Throws
  /// cairn::invalid_input as the constructor, when sample.size() < M, or for an address of the wrong width.
  [[nodiscard]] static SparseDistributedMemory from_sample(const SdmParameters& parameters,
                                                           std::span<const BitVector> sample) {
    if (sample.size() < parameters.locations) {
      detail::throw_invalid("cairn::SparseDistributedMemory::from_sample", "sample.size()", sample.size(),
                            "must be >= parameters.locations = " + std::to_string(parameters.locations));
    }
    std::vector<std::size_t> order(sample.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    Rng rng(parameters.seed ^ 0x5a3d1e0f2c4b6a79ULL);
    for (std::size_t i = 0; i < parameters.locations; ++i) {  // partial Fisher–Yates
      std::swap(order[i], order[i + static_cast<std::size_t>(uniform_index(rng, order.size() - i))]);
    }
    std::vector<BitVector> chosen;
    chosen.reserve(parameters.locations);
    for (std::size_t i = 0; i < parameters.locations; ++i) chosen.push_back(sample[order[i]]);
    return from_addresses(parameters, chosen);
  }

  [[nodiscard]] const SdmParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] std::size_t address_bits() const noexcept { return parameters_.address_bits; }
  [[nodiscard]] std::size_t data_bits() const noexcept { return parameters_.data_bits; }
  [[nodiscard]] std::size_t locations() const noexcept { return parameters_.locations; }
  /// Number of write() calls so far (items stored).
  [[nodiscard]] std::uint64_t writes() const noexcept { return writes_; }

  /// All addresses, M·W words (layout above).
  [[nodiscard]] std::span<const std::uint64_t> addresses() const noexcept { return addresses_; }
  /// Location i's address.
  [[nodiscard]] BitVector address(std::size_t i) const {
    check_location("cairn::SparseDistributedMemory::address", i);
    return BitVector::from_words(parameters_.address_bits,
                                 std::span<const std::uint64_t>(addresses_.data() + i * words_, words_));
  }
  /// All counters, M·D values (layout above).
  [[nodiscard]] std::span<const Counter> counters() const noexcept { return counters_; }
  /// Location i's D counters.
  [[nodiscard]] std::span<const Counter> counters(std::size_t i) const {
    check_location("cairn::SparseDistributedMemory::counters", i);
    return std::span<const Counter>(counters_.data() + i * parameters_.data_bits, parameters_.data_bits);
  }
  /// Jaeckel's selected coordinates, M·k indices (location i's at [i·k, i·k + k)); empty for other activations.
  [[nodiscard]] std::span<const std::uint32_t> selected_coordinates() const noexcept { return coordinates_; }

  /// Counters at their type's limit (±max for integers; |c| ≥ 1 − 2⁻²⁴ never happens for float: always 0).
  [[nodiscard]] std::size_t saturated_counters() const noexcept {
    if constexpr (averaging) {
      return 0;
    } else {
      constexpr Counter top = std::numeric_limits<Counter>::max();
      return static_cast<std::size_t>(std::count_if(
          counters_.begin(), counters_.end(), [](Counter c) { return c == top || c == static_cast<Counter>(-top); }));
    }
  }

  /// The Hamming distance of `address` to every hard location (out.size() = M). Cost: O(M·N/64), a single pass
  /// over the addresses. Throws cairn::invalid_input for an address of the wrong width.
  [[nodiscard]] std::vector<std::uint32_t> distances(const BitVector& address, Threads threads = {}) const {
    check_width("cairn::SparseDistributedMemory::distances", "address", address, parameters_.address_bits);
    std::vector<std::uint32_t> out(parameters_.locations);
    const detail::hamming_kernel kernel = detail::hamming_kernel_for(detail::active_kernel_isa());
    parallel_for(
        block_count(parameters_.locations, detail::sdm_scan_block),
        [&](std::size_t b) {
          const std::size_t first = b * detail::sdm_scan_block;
          const std::size_t count = std::min(detail::sdm_scan_block, parameters_.locations - first);
          detail::hamming_rows(kernel, addresses_.data() + first * words_, words_, address.words().data(), count,
                               out.data() + first);
        },
        threads.count);
    return out;
  }

  /// The locations `address` activates (by the memory's activation rule), ascending by index. Cost: one scan of
  /// the M addresses, O(M·N/64), for radius and nearest (plus O(M) selection for nearest); O(M·k) for the
  /// selected-coordinate design. Throws cairn::invalid_input for an address of the wrong width.
  [[nodiscard]] SdmActiveSet activate(const BitVector& address, Threads threads = {}) const {
    constexpr const char* fn = "cairn::SparseDistributedMemory::activate";
    check_width(fn, "address", address, parameters_.address_bits);
    const std::size_t blocks = block_count(parameters_.locations, detail::sdm_scan_block);
    std::vector<SdmActiveSet> parts(blocks);
    if (parameters_.activation == SdmActivation::radius) {
      const detail::hamming_kernel kernel = detail::hamming_kernel_for(detail::active_kernel_isa());
      const auto r = static_cast<std::uint32_t>(parameters_.radius);
      parallel_for(
          blocks,
          [&](std::size_t b) {
            const std::size_t first = b * detail::sdm_scan_block;
            const std::size_t count = std::min(detail::sdm_scan_block, parameters_.locations - first);
            scan_radius(kernel, first, count, address.words().data(), r, parts[b]);
          },
          threads.count);
    } else if (parameters_.activation == SdmActivation::nearest) {
      const std::vector<std::uint32_t> d = distances(address, threads);
      std::vector<std::uint64_t> keys(d.size());  // (distance, index): ties go to the lower index
      for (std::size_t i = 0; i < d.size(); ++i) keys[i] = (std::uint64_t{d[i]} << 32) | i;
      const auto k = static_cast<std::ptrdiff_t>(parameters_.nearest);
      std::nth_element(keys.begin(), keys.begin() + (k - 1), keys.end());
      keys.resize(parameters_.nearest);
      std::sort(keys.begin(), keys.end(),
                [](std::uint64_t a, std::uint64_t b) { return (a & 0xffffffffULL) < (b & 0xffffffffULL); });
      SdmActiveSet out;
      for (const auto key : keys) {
        out.locations.push_back(static_cast<std::size_t>(key & 0xffffffffULL));
        out.distances.push_back(static_cast<std::uint32_t>(key >> 32));
      }
      return out;
    } else {
      const std::size_t k = parameters_.selected_coordinates;
      const auto a = address.words();
      parallel_for(
          blocks,
          [&](std::size_t b) {
            const std::size_t first = b * detail::sdm_scan_block;
            const std::size_t last = std::min(parameters_.locations, first + detail::sdm_scan_block);
            for (std::size_t i = first; i < last; ++i) {
              const std::uint64_t* row = addresses_.data() + i * words_;
              const std::uint32_t* c = coordinates_.data() + i * k;
              bool match = true;
              for (std::size_t j = 0; j < k && match; ++j) {
                const std::size_t bit = c[j];
                match = (((row[bit >> 6] ^ a[bit >> 6]) >> (bit & 63)) & 1U) == 0;
              }
              if (match) {
                parts[b].locations.push_back(i);
                parts[b].distances.push_back(0);
              }
            }
          },
          threads.count);
    }
    return detail::concatenate_active_sets(parts);
  }

  /// The activations of several addresses, result[c] = activate(cues[c]) (the same sets, for every rule), with the
  /// addresses read once for all the cues instead of once per cue. Radius rule: each block of locations (about
  /// 64 KiB of addresses, which stays in the core's L2 cache) is tested against every cue before the next block is
  /// read (with VPOPCNTDQ, each 8 locations against 8 cues at a time while they are in L1), so B cues cost about
  /// one pass of memory traffic plus B times the XOR/popcount arithmetic (see the speed section of docs/sdm.md).
  /// Nearest rule: the same pass computes every cue's distances to a block, keeps the block's k nearest per cue,
  /// and the blocks' candidates are merged (the k least (distance, index) pairs: ties to the lower index, as
  /// activate). Selected-coordinate rule: each location's k coordinates and address are read once and tested
  /// against every cue. Cost: O(M·N/64·B) operations and one pass over the M·N/8 bytes of addresses (radius,
  /// nearest, plus O(B·M) selection and O(B·k·M/4096) merging for nearest); O(M·k·B) tests and one pass over the
  /// M·k coordinates (selected coordinates). Throws cairn::invalid_input for a cue of the wrong width. Thread
  /// safety: as activate(); the results are the same for any thread count.
  [[nodiscard]] std::vector<SdmActiveSet> activate_many(std::span<const BitVector> cues, Threads threads = {}) const {
    constexpr const char* fn = "cairn::SparseDistributedMemory::activate_many";
    for (std::size_t c = 0; c < cues.size(); ++c) {
      check_width(fn, "cues[" + std::to_string(c) + "]", cues[c], parameters_.address_bits);
    }
    std::vector<SdmActiveSet> out;
    out.reserve(cues.size());
    if (cues.size() <= 1) {
      for (const auto& cue : cues) out.push_back(activate(cue, threads));
      return out;
    }
    if (parameters_.activation == SdmActivation::nearest) return nearest_many(cues, threads);
    if (parameters_.activation == SdmActivation::selected_coordinates) return selected_many(cues, threads);
    const std::size_t blocks = block_count(parameters_.locations, detail::sdm_scan_block);
    std::vector<std::vector<SdmActiveSet>> parts(cues.size(), std::vector<SdmActiveSet>(blocks));  // [cue][block]
    const detail::hamming_kernel kernel = detail::hamming_kernel_for(detail::active_kernel_isa());
    const auto r = static_cast<std::uint32_t>(parameters_.radius);
    const std::size_t sub =
        std::clamp<std::size_t>(detail::sdm_batch_bytes / (words_ * sizeof(std::uint64_t)), 1, detail::sdm_scan_block);
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t first = b * detail::sdm_scan_block;
          const std::size_t count = std::min(detail::sdm_scan_block, parameters_.locations - first);
          std::vector<std::uint32_t> hit_rows(detail::hamming_max_queries * sub);
          std::vector<std::uint32_t> hit_distances(detail::hamming_max_queries * sub);
          for (std::size_t s = 0; s < count; s += sub) {
            const std::size_t n = std::min(sub, count - s);
            const std::uint64_t* rows = addresses_.data() + (first + s) * words_;
            for (std::size_t c0 = 0; c0 < cues.size(); c0 += detail::hamming_max_queries) {
              const std::size_t group = std::min(detail::hamming_max_queries, cues.size() - c0);
              const std::uint64_t* queries[detail::hamming_max_queries];
              std::size_t hits[detail::hamming_max_queries];
              for (std::size_t j = 0; j < group; ++j) queries[j] = cues[c0 + j].words().data();
              detail::hamming_rows_within_many(kernel, rows, words_, queries, group, n, r, hit_rows.data(),
                                               hit_distances.data(), hits);
              for (std::size_t j = 0; j < group; ++j) {
                SdmActiveSet& part = parts[c0 + j][b];
                for (std::size_t h = 0; h < hits[j]; ++h) {
                  part.locations.push_back(first + s + hit_rows[j * n + h]);
                  part.distances.push_back(hit_distances[j * n + h]);
                }
              }
            }
          }
        },
        threads.count);
    for (const auto& p : parts) out.push_back(detail::concatenate_active_sets(p));
    return out;
  }

  /// Reads at several addresses, result[c] = read(cues[c]); the activations are found by activate_many (one pass
  /// over the addresses for the radius rule). Throws as activate_many.
  [[nodiscard]] std::vector<SdmRead> read_many(std::span<const BitVector> cues, Threads threads = {}) const {
    const std::vector<SdmActiveSet> active = activate_many(cues, threads);
    std::vector<SdmRead> out;
    out.reserve(active.size());
    for (const auto& a : active) out.push_back(read(a, threads));
    return out;
  }

  /// Writes `data` at `address`: for every active location and data bit b, counter += (data_b ? +1 : −1),
  /// saturating (integer counters), or counter += α ((data_b ? +1 : −1) − counter) (float counters). Returns the
  /// activation. Cost: the activation plus O(active·D). Throws cairn::invalid_input for widths that differ from
  /// N (address) or D (data). Thread safety: exclusive access.
  SdmActiveSet write(const BitVector& address, const BitVector& data, Threads threads = {}) {
    check_width("cairn::SparseDistributedMemory::write", "data", data, parameters_.data_bits);
    SdmActiveSet active = activate(address, threads);
    write(active, data, threads);
    return active;
  }

  /// Writes `data` to the given active set (from activate(), possibly of another address).
  void write(const SdmActiveSet& active, const BitVector& data, Threads threads = {}) {
    check_width("cairn::SparseDistributedMemory::write", "data", data, parameters_.data_bits);
    write_part(active, data, 0, threads);
    ++writes_;
  }

  /// Writes `data` into data bits [first_bit, first_bit + data.size()) of the active locations only (the other
  /// counters keep their values): the sequence memory's k folds share one memory this way. Does not count as an
  /// item in writes(). Throws cairn::invalid_input when the range exceeds D, a location index is ≥ M, or the
  /// locations are not strictly ascending.
  void write_part(const SdmActiveSet& active, const BitVector& data, std::size_t first_bit, Threads threads = {}) {
    constexpr const char* fn = "cairn::SparseDistributedMemory::write_part";
    check_range(fn, first_bit, data.size());
    for (std::size_t j = 0; j < active.size(); ++j) {
      check_location(fn, active.locations[j]);
      // Strictly ascending (as activate() returns them): a location listed twice would be written by two threads.
      if (j > 0 && active.locations[j] <= active.locations[j - 1]) {
        detail::throw_invalid(fn, "active.locations[" + std::to_string(j) + "]", active.locations[j],
                              "must be greater than the previous location (ascending, no repeats)");
      }
    }
    std::vector<Counter> target(data.size());
    for (std::size_t b = 0; b < data.size(); ++b) target[b] = data[b] ? Counter{1} : Counter{-1};
    const std::size_t stride = parameters_.data_bits;
    constexpr std::size_t chunk = 64;
    parallel_for(
        block_count(active.size(), chunk),
        [&](std::size_t c) {
          const std::size_t last = std::min(active.size(), (c + 1) * chunk);
          for (std::size_t j = c * chunk; j < last; ++j) {
            Counter* row = counters_.data() + active.locations[j] * stride + first_bit;
            const std::size_t n = target.size();
            if constexpr (averaging) {
              const auto alpha = static_cast<Counter>(parameters_.averaging_rate);
              for (std::size_t b = 0; b < n; ++b) row[b] += alpha * (target[b] - row[b]);
            } else {
              using wide = std::conditional_t<(sizeof(Counter) < 4), int, std::int64_t>;
              constexpr wide top = std::numeric_limits<Counter>::max();
              for (std::size_t b = 0; b < n; ++b) {
                const wide v = static_cast<wide>(row[b]) + static_cast<wide>(target[b]);
                row[b] = static_cast<Counter>(v > top ? top : (v < -top ? -top : v));
              }
            }
          }
        },
        threads.count);
  }

  /// Reads at `address`: the sums of the active locations' counters per data bit, and bit = sum > 0.
  /// Cost: the activation plus O(active·D). Throws cairn::invalid_input for an address of the wrong width.
  [[nodiscard]] SdmRead read(const BitVector& address, Threads threads = {}) const {
    return read(activate(address, threads), threads);
  }

  /// Reads the given active set.
  [[nodiscard]] SdmRead read(const SdmActiveSet& active, Threads threads = {}) const {
    SdmRead out;
    out.sums = read_sums(active, 0, parameters_.data_bits, threads);
    out.active = active.size();
    out.bits = BitVector(parameters_.data_bits);
    for (std::size_t b = 0; b < out.sums.size(); ++b) {
      if (out.sums[b] > 0) out.bits.set(b);
    }
    return out;
  }

  /// Sums of data bits [first_bit, first_bit + bits) over the active locations, added in ascending location
  /// order (so float sums are the same for any thread count). Throws cairn::invalid_input for a range beyond D.
  [[nodiscard]] std::vector<double> read_sums(const SdmActiveSet& active, std::size_t first_bit, std::size_t bits,
                                              Threads threads = {}) const {
    constexpr const char* fn = "cairn::SparseDistributedMemory::read_sums";
    check_range(fn, first_bit, bits);
    for (const auto i : active.locations) check_location(fn, i);
    std::vector<double> sums(bits, 0.0);
    constexpr std::size_t chunk = 256;
    const std::size_t stride = parameters_.data_bits;
    parallel_for(
        block_count(bits, chunk),
        [&](std::size_t c) {
          const std::size_t lo = c * chunk;
          const std::size_t n = std::min(bits, lo + chunk) - lo;
          if constexpr (averaging) {
            double acc[chunk] = {};
            for (const auto i : active.locations) {
              const Counter* row = counters_.data() + i * stride + first_bit + lo;
              for (std::size_t b = 0; b < n; ++b) acc[b] += static_cast<double>(row[b]);
            }
            for (std::size_t b = 0; b < n; ++b) sums[lo + b] = acc[b];
          } else {
            std::int64_t acc[chunk] = {};
            for (const auto i : active.locations) {
              const Counter* row = counters_.data() + i * stride + first_bit + lo;
              for (std::size_t b = 0; b < n; ++b) acc[b] += row[b];
            }
            for (std::size_t b = 0; b < n; ++b) sums[lo + b] = static_cast<double>(acc[b]);
          }
        },
        threads.count);
    return sums;
  }

  /// Auto-associative recall: x_{s+1} = read(x_s).bits from x_0 = cue, until a fixed point (x_{s+1} = x_s), a
  /// cycle (x_{s+1} equals an earlier read), an address with no active location, or max_steps reads. Needs D = N.
  /// Cost: up to max_steps reads. Throws cairn::invalid_input when D ≠ N, max_steps = 0 or the cue's width is not N.
  [[nodiscard]] RecallResult recall(const BitVector& cue, const RecallOptions& options = {},
                                    Threads threads = {}) const {
    constexpr const char* fn = "cairn::SparseDistributedMemory::recall";
    if (parameters_.data_bits != parameters_.address_bits) {
      detail::throw_invalid(
          fn, "data_bits", parameters_.data_bits,
          "must equal address_bits = " + std::to_string(parameters_.address_bits) + " for iterated reads");
    }
    if (options.max_steps == 0) detail::throw_invalid(fn, "options.max_steps", options.max_steps, "must be >= 1");
    check_width(fn, "cue", cue, parameters_.address_bits);
    RecallResult out;
    out.bits = detail::iterate_reads(
        cue, options.max_steps,
        [&](const BitVector& x) {
          SdmRead r = read(x, threads);
          return std::tuple<BitVector, std::size_t, bool>{std::move(r.bits), r.active, r.active != 0};
        },
        out);
    return out;
  }

 private:
  /// activate_many for the nearest rule (see there): one pass of the addresses, each block's k nearest per cue,
  /// then the blocks' candidates merged per cue.
  [[nodiscard]] std::vector<SdmActiveSet> nearest_many(std::span<const BitVector> cues, Threads threads) const {
    const std::size_t blocks = block_count(parameters_.locations, detail::sdm_scan_block);
    const std::size_t cue_count = cues.size();
    const std::size_t k = parameters_.nearest;
    std::vector<std::vector<std::uint64_t>> candidates(blocks * cue_count);  // [block · B + cue]
    const detail::hamming_kernel kernel = detail::hamming_kernel_for(detail::active_kernel_isa());
    const std::size_t sub =
        std::clamp<std::size_t>(detail::sdm_batch_bytes / (words_ * sizeof(std::uint64_t)), 1, detail::sdm_scan_block);
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t first = b * detail::sdm_scan_block;
          const std::size_t count = std::min(detail::sdm_scan_block, parameters_.locations - first);
          std::vector<std::uint32_t> d(cue_count * count);  // [cue · count + row]
          for (std::size_t s = 0; s < count; s += sub) {    // each sub-block against every cue while it is in L2
            const std::size_t n = std::min(sub, count - s);
            const std::uint64_t* rows = addresses_.data() + (first + s) * words_;
            for (std::size_t c = 0; c < cue_count; ++c) {
              detail::hamming_rows(kernel, rows, words_, cues[c].words().data(), n, d.data() + c * count + s);
            }
          }
          const std::size_t keep = std::min(k, count);
          for (std::size_t c = 0; c < cue_count; ++c) {
            std::vector<std::uint64_t>& keys = candidates[b * cue_count + c];
            keys.resize(count);  // (distance, index): ties go to the lower index
            for (std::size_t i = 0; i < count; ++i) keys[i] = (std::uint64_t{d[c * count + i]} << 32) | (first + i);
            std::nth_element(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(keep - 1), keys.end());
            keys.resize(keep);
          }
        },
        threads.count);
    std::vector<SdmActiveSet> out(cue_count);
    for (std::size_t c = 0; c < cue_count; ++c) {
      std::vector<std::uint64_t> keys;
      for (std::size_t b = 0; b < blocks; ++b) {
        const auto& part = candidates[b * cue_count + c];
        keys.insert(keys.end(), part.begin(), part.end());
      }
      // The k least keys of the union are the k least of all M: each block kept its own k least.
      std::nth_element(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(k - 1), keys.end());
      keys.resize(k);
      std::sort(keys.begin(), keys.end(),
                [](std::uint64_t a, std::uint64_t b) { return (a & 0xffffffffULL) < (b & 0xffffffffULL); });
      for (const auto key : keys) {
        out[c].locations.push_back(static_cast<std::size_t>(key & 0xffffffffULL));
        out[c].distances.push_back(static_cast<std::uint32_t>(key >> 32));
      }
    }
    return out;
  }

  /// activate_many for the selected-coordinate rule (see there): each location read once, tested for every cue.
  [[nodiscard]] std::vector<SdmActiveSet> selected_many(std::span<const BitVector> cues, Threads threads) const {
    const std::size_t blocks = block_count(parameters_.locations, detail::sdm_scan_block);
    const std::size_t cue_count = cues.size();
    const std::size_t k = parameters_.selected_coordinates;
    std::vector<std::vector<SdmActiveSet>> parts(cue_count, std::vector<SdmActiveSet>(blocks));  // [cue][block]
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t first = b * detail::sdm_scan_block;
          const std::size_t last = std::min(parameters_.locations, first + detail::sdm_scan_block);
          for (std::size_t i = first; i < last; ++i) {
            const std::uint64_t* row = addresses_.data() + i * words_;
            const std::uint32_t* coordinate = coordinates_.data() + i * k;
            for (std::size_t c = 0; c < cue_count; ++c) {
              const auto a = cues[c].words();
              bool match = true;
              for (std::size_t j = 0; j < k && match; ++j) {
                const std::size_t bit = coordinate[j];
                match = (((row[bit >> 6] ^ a[bit >> 6]) >> (bit & 63)) & 1U) == 0;
              }
              if (match) {
                parts[c][b].locations.push_back(i);
                parts[c][b].distances.push_back(0);
              }
            }
          }
        },
        threads.count);
    std::vector<SdmActiveSet> out;
    out.reserve(cue_count);
    for (const auto& p : parts) out.push_back(detail::concatenate_active_sets(p));
    return out;
  }

  friend struct detail::SdmAccess;
  struct placed_tag {};
  struct unallocated_tag {};  // persistence fills the arrays section by section

  SparseDistributedMemory(const SdmParameters& parameters, placed_tag) : parameters_(checked(parameters)) {
    allocate();
  }
  SparseDistributedMemory(const SdmParameters& parameters, unallocated_tag)
      : parameters_(checked(parameters)), words_(bit_words(parameters_.address_bits)) {}

  static SdmParameters checked(SdmParameters p) {
    constexpr const char* fn = "cairn::SparseDistributedMemory";
    if (p.address_bits == 0) detail::throw_invalid(fn, "parameters.address_bits", p.address_bits, "must be >= 1");
    if (p.data_bits == 0) p.data_bits = p.address_bits;
    if (p.locations == 0) detail::throw_invalid(fn, "parameters.locations", p.locations, "must be >= 1");
    if (p.locations > std::numeric_limits<std::uint32_t>::max()) {
      detail::throw_invalid(fn, "parameters.locations", p.locations, "must be < 2^32");
    }
    if (p.address_bits > std::numeric_limits<std::uint32_t>::max()) {
      detail::throw_invalid(fn, "parameters.address_bits", p.address_bits, "must be < 2^32");
    }
    switch (p.activation) {
      case SdmActivation::radius:
        if (p.radius > p.address_bits) {
          detail::throw_invalid(fn, "parameters.radius", p.radius,
                                "must be <= address_bits = " + std::to_string(p.address_bits));
        }
        break;
      case SdmActivation::nearest:
        if (p.nearest == 0 || p.nearest > p.locations) {
          detail::throw_invalid(fn, "parameters.nearest", p.nearest,
                                "must be in [1, locations = " + std::to_string(p.locations) + "]");
        }
        break;
      case SdmActivation::selected_coordinates:
        if (p.selected_coordinates == 0 || p.selected_coordinates > p.address_bits) {
          detail::throw_invalid(fn, "parameters.selected_coordinates", p.selected_coordinates,
                                "must be in [1, address_bits = " + std::to_string(p.address_bits) + "]");
        }
        break;
      default:
        detail::throw_invalid(fn, "parameters.activation", static_cast<int>(p.activation),
                              "must be radius (0), nearest (1) or selected_coordinates (2)");
    }
    if constexpr (averaging) {
      if (!(p.averaging_rate > 0.0 && p.averaging_rate <= 1.0)) {
        detail::throw_invalid(fn, "parameters.averaging_rate", p.averaging_rate, "must be in (0, 1]");
      }
    }
    return p;
  }

  void allocate() {
    constexpr const char* fn = "cairn::SparseDistributedMemory";
    words_ = bit_words(parameters_.address_bits);
    // M·W address words and M·D counters, checked (a product that overflows, or past the memory limit, throws
    // limit_exceeded before anything is allocated).
    detail::require_memory_of(fn, "hard-location addresses", {parameters_.locations, words_, sizeof(std::uint64_t)});
    detail::require_memory_of(fn, "counters", {parameters_.locations, parameters_.data_bits, sizeof(Counter)});
    addresses_.assign(parameters_.locations * words_, 0);
    counters_.assign(parameters_.locations * parameters_.data_bits, Counter{0});
  }

  void clear_row_padding(std::uint64_t* row) const noexcept {
    const std::size_t rem = parameters_.address_bits % 64;
    if (rem != 0) row[words_ - 1] &= (std::uint64_t{1} << rem) - 1;
  }

  // Jaeckel's design: k distinct coordinates per location, drawn by a partial Fisher–Yates (seeded per block).
  void choose_coordinates() {
    if (parameters_.activation != SdmActivation::selected_coordinates) return;
    const std::size_t k = parameters_.selected_coordinates;
    const std::size_t n = parameters_.address_bits;
    coordinates_.assign(parameters_.locations * k, 0);
    parallel_for(block_count(parameters_.locations, detail::sdm_scan_block), [&](std::size_t b) {
      Rng rng = Rng::stream(parameters_.seed ^ 0x6a09e667f3bcc909ULL, b);
      std::vector<std::uint32_t> pool(n);
      const std::size_t first = b * detail::sdm_scan_block;
      const std::size_t last = std::min(parameters_.locations, first + detail::sdm_scan_block);
      for (std::size_t i = first; i < last; ++i) {
        for (std::size_t j = 0; j < n; ++j) pool[j] = static_cast<std::uint32_t>(j);
        for (std::size_t j = 0; j < k; ++j) {
          std::swap(pool[j], pool[j + static_cast<std::size_t>(uniform_index(rng, n - j))]);
          coordinates_[i * k + j] = pool[j];
        }
        std::sort(coordinates_.begin() + static_cast<std::ptrdiff_t>(i * k),
                  coordinates_.begin() + static_cast<std::ptrdiff_t>(i * k + k));
      }
    });
  }

  // Appends the locations of [first, first + count) within Hamming distance r of `query` to `out`, ascending
  // (count <= sdm_scan_block).
  void scan_radius(detail::hamming_kernel kernel, std::size_t first, std::size_t count, const std::uint64_t* query,
                   std::uint32_t r, SdmActiveSet& out) const {
    std::uint32_t rows[detail::sdm_scan_block];
    std::uint32_t dist[detail::sdm_scan_block];
    const std::size_t hits =
        detail::hamming_rows_within(kernel, addresses_.data() + first * words_, words_, query, count, r, rows, dist);
    for (std::size_t h = 0; h < hits; ++h) {
      out.locations.push_back(first + rows[h]);
      out.distances.push_back(dist[h]);
    }
  }

  static void check_width(const char* fn, const std::string& argument, const BitVector& v, std::size_t bits) {
    if (v.size() != bits) {
      detail::throw_invalid(fn, argument + ".size()", v.size(), "must equal " + std::to_string(bits) + " bits");
    }
  }
  void check_location(const char* fn, std::size_t i) const {
    if (i >= parameters_.locations) {
      detail::throw_invalid(fn, "location", i, "must be < locations = " + std::to_string(parameters_.locations));
    }
  }
  void check_range(const char* fn, std::size_t first_bit, std::size_t bits) const {
    if (first_bit > parameters_.data_bits || bits > parameters_.data_bits - first_bit) {
      detail::throw_invalid(fn, "first_bit + bits", first_bit + bits,
                            "must be <= data_bits = " + std::to_string(parameters_.data_bits));
    }
  }

  SdmParameters parameters_;
  std::size_t words_ = 0;
  detail::sdm_vector<std::uint64_t> addresses_;
  detail::sdm_vector<Counter> counters_;
  std::vector<std::uint32_t> coordinates_;
  std::uint64_t writes_ = 0;
};

}  // namespace cairn
