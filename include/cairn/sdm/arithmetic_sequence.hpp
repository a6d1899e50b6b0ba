// Routes in the arithmetic sparse distributed memory (Mendes, Crisóstomo & Coimbra 2008, "Robot navigation using a
// sparse distributed memory"): view x_{t+1} is written at the address x_t, and a route is followed from any view by
// reading the next view, recognising it among the stored views (L1 distance), until the route's end or until lost.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ranges>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/sdm/arithmetic_memory.hpp"
#include "cairn/sdm/sequence.hpp"

namespace cairn {

/// A route followed in an arithmetic memory: views[0] is the cue (rounded to bytes), views[s] the s-th read;
/// matched[s] the index (in stored order) of the stored view nearest views[s] and distance[s] its L1 distance.
struct ArithmeticFollowResult {
  std::vector<std::vector<int>> views;
  std::vector<std::size_t> matched;
  std::vector<std::size_t> distance;
  std::vector<std::size_t> active;  ///< active locations of each read (0 for the cue)
  FollowStop stop = FollowStop::step_limit;
  [[nodiscard]] std::size_t steps() const noexcept { return views.empty() ? 0 : views.size() - 1; }
};

/// An arithmetic memory that stores sequences x_1 … x_T as x_t → x_{t+1} (the 1-fold sequence memory of
/// Kanerva 1988, ch. 8, over byte vectors) and keeps the stored views to recognise where a route is.
/// data_values = address_values = n. Thread safety as ArithmeticSparseDistributedMemory.
class ArithmeticSequenceMemory {
 public:
  /// A new memory (parameters.data_values must be 0 or address_values). Throws cairn::invalid_input for another
  /// data width, or as ArithmeticSparseDistributedMemory.
  explicit ArithmeticSequenceMemory(const ArithmeticSdmParameters& parameters)
      : ArithmeticSequenceMemory(ArithmeticSparseDistributedMemory(checked(parameters)), {}, {}) {}

  /// From a memory and the views stored in it (a saved route: the cairn tool keeps the views with the memory).
  /// ends[i] != 0 iff views[i] ends its sequence. Throws cairn::invalid_input when data_values ≠ address_values,
  /// ends and views differ in size, or a view has the wrong width or a value outside [0, 255].
  ArithmeticSequenceMemory(ArithmeticSparseDistributedMemory memory, std::vector<std::vector<int>> views,
                           std::vector<unsigned char> ends)
      : memory_(std::move(memory)), views_(std::move(views)), ends_(std::move(ends)) {
    constexpr const char* fn = "cairn::ArithmeticSequenceMemory";
    (void)checked(memory_.parameters());
    detail::require_same_size(fn, "ends", ends_.size(), "views", views_.size());
    for (std::size_t i = 0; i < views_.size(); ++i) {
      (void)detail::checked_byte_values(fn, "views[" + std::to_string(i) + "]", views_[i], "address_values",
                                        memory_.address_values());
    }
  }

  [[nodiscard]] const ArithmeticSparseDistributedMemory& memory() const noexcept { return memory_; }
  [[nodiscard]] std::size_t values() const noexcept { return memory_.address_values(); }
  /// The stored views, in the order stored (every sequence's items, one after another).
  [[nodiscard]] std::span<const std::vector<int>> views() const noexcept { return views_; }
  /// ends()[i] != 0 iff views()[i] is the last item of its sequence.
  [[nodiscard]] std::span<const unsigned char> ends() const noexcept { return ends_; }

  /// Stores the sequence x_1 … x_T (T ≥ 1; each a sized range of n values in [0, 255]): x_{t+1} written at
  /// address x_t for t < T. Cost: T − 1 writes. Throws cairn::invalid_input for an empty sequence or a bad item
  /// (before anything is written). Thread safety: exclusive access.
  template <std::ranges::sized_range Sequence>
  void store(const Sequence& sequence, Threads threads = {}) {
    constexpr const char* fn = "cairn::ArithmeticSequenceMemory::store";
    detail::require_non_empty(fn, "sequence", static_cast<std::size_t>(std::ranges::size(sequence)));
    std::vector<std::vector<int>> items;
    for (const auto& item : sequence) {
      const auto v = detail::checked_byte_values(fn, "sequence[" + std::to_string(items.size()) + "]", item,
                                                 "address_values", values());
      std::vector<int> bytes(v.size());
      for (std::size_t j = 0; j < v.size(); ++j) bytes[j] = static_cast<int>(std::lround(v[j]));
      items.push_back(std::move(bytes));
    }
    for (std::size_t t = 0; t < items.size(); ++t) {
      if (t + 1 < items.size()) memory_.write(items[t], items[t + 1], threads);
      views_.push_back(items[t]);
      ends_.push_back(t + 1 == items.size() ? 1 : 0);
    }
  }

  /// The stored view nearest `view` in L1 distance (first in stored order among ties) and its distance;
  /// {max, max} if none is stored.
  [[nodiscard]] std::pair<std::size_t, std::size_t> nearest_view(std::span<const int> view) const {
    std::pair<std::size_t, std::size_t> best{std::numeric_limits<std::size_t>::max(),
                                             std::numeric_limits<std::size_t>::max()};
    for (std::size_t i = 0; i < views_.size(); ++i) {
      std::size_t d = 0;
      for (std::size_t j = 0; j < view.size(); ++j) {
        d += static_cast<std::size_t>(views_[i][j] > view[j] ? views_[i][j] - view[j] : view[j] - views_[i][j]);
      }
      if (d < best.second) best = {i, d};
    }
    return best;
  }

  /// Follows the route from `cue` as SequenceMemory::follow does: reads the next view from the last, and stops
  /// when a read activates no written location (no_active), lies farther than lost_distance in L1 from every
  /// stored view (too_far), matches a view that ends its sequence (end_of_sequence) or one already matched on
  /// this route (cycle), or after max_steps reads. The cue is matched first. lost_distance 0 = the default
  /// 255·n/6 (integer division): half the mean L1 distance, about 85.3·n, of two unrelated uniform byte vectors.
  /// Cost: per step one activation, O(M·n), plus O(T·n) for the nearest view. Throws cairn::invalid_input for a
  /// bad cue (as activate()) or max_steps = 0.
  template <std::ranges::sized_range R>
  [[nodiscard]] ArithmeticFollowResult follow(const R& cue, const FollowOptions& options = {},
                                              Threads threads = {}) const {
    constexpr const char* fn = "cairn::ArithmeticSequenceMemory::follow";
    const auto c = detail::checked_byte_values(fn, "cue", cue, "address_values", values());
    if (options.max_steps == 0) detail::throw_invalid(fn, "options.max_steps", options.max_steps, "must be >= 1");
    const std::size_t lost = options.lost_distance == 0 ? 255 * values() / 6 : options.lost_distance;
    ArithmeticFollowResult out;
    std::vector<unsigned char> seen(views_.size(), 0);
    auto accept = [&](std::vector<int> v, std::size_t active) {  // false: stop (reason set)
      const auto nearest = nearest_view(v);
      out.views.push_back(std::move(v));
      out.matched.push_back(nearest.first);
      out.distance.push_back(nearest.second);
      out.active.push_back(active);
      return detail::follow_continues(nearest, lost, seen, ends_, out.stop);
    };
    std::vector<int> start(c.size());
    for (std::size_t j = 0; j < c.size(); ++j) start[j] = static_cast<int>(std::lround(c[j]));
    if (!accept(std::move(start), 0)) return out;
    for (std::size_t s = 0; s < options.max_steps; ++s) {
      const ArithmeticSdmRead next = memory_.read(out.views.back(), threads);
      if (next.written == 0) {
        out.stop = FollowStop::no_active;
        return out;
      }
      if (!accept(next.values, next.active)) return out;
    }
    out.stop = FollowStop::step_limit;
    return out;
  }

 private:
  static ArithmeticSdmParameters checked(ArithmeticSdmParameters p) {
    if (p.data_values != 0 && p.data_values != p.address_values) {
      detail::throw_invalid("cairn::ArithmeticSequenceMemory", "parameters.data_values", p.data_values,
                            "must be 0 or address_values = " + std::to_string(p.address_values));
    }
    return p;
  }

  ArithmeticSparseDistributedMemory memory_;
  std::vector<std::vector<int>> views_;
  std::vector<unsigned char> ends_;
};

}  // namespace cairn
