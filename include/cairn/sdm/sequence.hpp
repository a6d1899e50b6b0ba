// Sequences in a sparse distributed memory: x_t is stored as the address of x_{t+1} (Kanerva 1988, ch. 8), with
// k-fold memories that predict from the last k items, and route following from any view as in view-sequence robot
// navigation (Mendes, Crisóstomo & Coimbra 2008): follow until the route's end or until lost.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/sdm/bits.hpp"
#include "cairn/sdm/memory.hpp"

namespace cairn {

/// Why follow() stopped.
enum class FollowStop : int {
  end_of_sequence = 0,  ///< the last view matched is the last item of a stored sequence
  no_active = 1,        ///< lost: a read activated no hard location
  too_far = 2,          ///< lost: the read is farther than lost_distance from every stored view
  step_limit = 3,       ///< max_steps predictions made
  cycle = 4,            ///< the route came back to a view it had already matched
};

struct FollowOptions {
  std::size_t max_steps = 1000;  ///< ≥ 1 predictions
  /// The read is "lost" when its Hamming distance to the nearest stored view exceeds this. 0 = the default,
  /// N / 4: half the distance N / 2 at which two unrelated words lie (Kanerva 1988, ch. 2).
  std::size_t lost_distance = 0;
};

/// A followed route: views[0] is the cue, views[s] the s-th read; matched[s] the index (in stored order) of the
/// stored view nearest views[s] and distance[s] its Hamming distance.
struct FollowResult {
  std::vector<BitVector> views;
  std::vector<std::size_t> matched;
  std::vector<std::size_t> distance;
  std::vector<std::size_t> active;  ///< active locations of each prediction (summed over the folds)
  FollowStop stop = FollowStop::step_limit;
  [[nodiscard]] std::size_t steps() const noexcept { return views.empty() ? 0 : views.size() - 1; }
};

namespace detail {

/// follow()'s verdict on a view whose nearest stored view is `nearest` = {index, distance}: false, with `stop`
/// set, when the view is lost (no stored view, or farther than `lost`), matches a view already matched on this
/// route (`seen`, updated) or one that ends its sequence (`ends`); true when the route goes on.
inline bool follow_continues(std::pair<std::size_t, std::size_t> nearest, std::size_t lost,
                             std::vector<unsigned char>& seen, std::span<const unsigned char> ends, FollowStop& stop) {
  const auto [index, distance] = nearest;
  if (index == std::numeric_limits<std::size_t>::max() || distance > lost) {
    stop = FollowStop::too_far;
    return false;
  }
  if (seen[index] != 0) {
    stop = FollowStop::cycle;
    return false;
  }
  seen[index] = 1;
  if (ends[index] != 0) {
    stop = FollowStop::end_of_sequence;
    return false;
  }
  return true;
}

}  // namespace detail

/// A k-fold sequence memory (Kanerva 1988, ch. 8): one sparse distributed memory of N-bit addresses and k·N-bit
/// data, fold j (1 ≤ j ≤ k) in data bits [(j−1)·N, j·N). Storing x_1 … x_T writes x_{t+j} into fold j at address
/// x_t; predicting after …, h_{t−1}, h_t adds fold j's sums read at h_{t−j+1} over the available j and thresholds
/// at 0. With k = 1 it is the plain x_t → x_{t+1} memory. It also keeps the stored views (T·N bits), to recognise
/// where a route is and when it is lost. Thread safety as SparseDistributedMemory.
template <SdmCounter Counter = std::int8_t>
class SequenceMemory {
 public:
  /// parameters.address_bits = N (parameters.data_bits must be 0 or k·N); folds = k ≥ 1.
  /// Throws cairn::invalid_input for folds = 0, a data width other than 0 or k·N, or as SparseDistributedMemory.
  SequenceMemory(SdmParameters parameters, std::size_t folds)
      : folds_(checked_folds(parameters, folds)), memory_(with_data_bits(parameters, folds)) {}

  /// From a memory whose data bits are k·N (persistence uses it). Throws cairn::invalid_input otherwise.
  SequenceMemory(SparseDistributedMemory<Counter> memory, std::size_t folds, std::vector<BitVector> views,
                 std::vector<unsigned char> ends)
      : folds_(folds), memory_(std::move(memory)), views_(std::move(views)), ends_(std::move(ends)) {
    constexpr const char* fn = "cairn::SequenceMemory";
    if (folds_ == 0 || memory_.data_bits() != folds_ * memory_.address_bits()) {
      detail::throw_invalid(fn, "folds", folds_,
                            "must be >= 1 with memory.data_bits() = folds * address_bits (data_bits = " +
                                std::to_string(memory_.data_bits()) + ")");
    }
    detail::require_same_size(fn, "ends", ends_.size(), "views", views_.size());
    for (std::size_t i = 0; i < views_.size(); ++i) {
      if (views_[i].size() != memory_.address_bits()) {
        detail::throw_invalid(fn, "views[" + std::to_string(i) + "].size()", views_[i].size(),
                              "must equal " + std::to_string(memory_.address_bits()) + " bits");
      }
    }
  }

  [[nodiscard]] std::size_t folds() const noexcept { return folds_; }
  [[nodiscard]] std::size_t bits() const noexcept { return memory_.address_bits(); }
  [[nodiscard]] const SparseDistributedMemory<Counter>& memory() const noexcept { return memory_; }
  /// The stored views, in the order stored (every sequence's items, one after another).
  [[nodiscard]] std::span<const BitVector> views() const noexcept { return views_; }
  /// ends()[i] != 0 iff views()[i] is the last item of its sequence.
  [[nodiscard]] std::span<const unsigned char> ends() const noexcept { return ends_; }

  /// Stores the sequence x_1 … x_T (T ≥ 1): for every t and fold j with t + j ≤ T, x_{t+j} into fold j at x_t.
  /// Cost: T activations and T·k·N counter updates. Throws cairn::invalid_input for an empty sequence or an item
  /// of the wrong width. Thread safety: exclusive access.
  void store(std::span<const BitVector> sequence, Threads threads = {}) {
    store(sequence, threads, [](std::size_t) {});
  }

  /// As store(sequence, threads), calling on_item(t + 1) after item t is stored (progress reports; on the
  /// calling thread, in order).
  template <class OnItem>
  void store(std::span<const BitVector> sequence, Threads threads, OnItem&& on_item) {
    constexpr const char* fn = "cairn::SequenceMemory::store";
    detail::require_non_empty(fn, "sequence", sequence.size());
    for (std::size_t t = 0; t < sequence.size(); ++t) check(fn, "sequence[" + std::to_string(t) + "]", sequence[t]);
    for (std::size_t t = 0; t < sequence.size(); ++t) {
      if (t + 1 < sequence.size()) {
        const SdmActiveSet active = memory_.activate(sequence[t], threads);
        for (std::size_t j = 1; j <= folds_ && t + j < sequence.size(); ++j) {
          memory_.write_part(active, sequence[t + j], (j - 1) * bits(), threads);
        }
      }
      views_.push_back(sequence[t]);
      ends_.push_back(t + 1 == sequence.size() ? 1 : 0);
      on_item(t + 1);
    }
  }

  /// The prediction after `history` (oldest first; the last min(k, size) items are used): the thresholded sum
  /// of fold j read at history[size − j]. `active` is the total of active locations over the folds.
  /// Throws cairn::invalid_input for an empty history or an item of the wrong width.
  [[nodiscard]] SdmRead predict(std::span<const BitVector> history, Threads threads = {}) const {
    constexpr const char* fn = "cairn::SequenceMemory::predict";
    detail::require_non_empty(fn, "history", history.size());
    SdmRead out;
    out.sums.assign(bits(), 0.0);
    for (std::size_t j = 1; j <= folds_ && j <= history.size(); ++j) {
      const BitVector& h = history[history.size() - j];
      check(fn, "history[" + std::to_string(history.size() - j) + "]", h);
      const SdmActiveSet active = memory_.activate(h, threads);
      out.active += active.size();
      const std::vector<double> sums = memory_.read_sums(active, (j - 1) * bits(), bits(), threads);
      for (std::size_t b = 0; b < bits(); ++b) out.sums[b] += sums[b];  // integer-valued or ascending: exact order
    }
    out.bits = BitVector(bits());
    for (std::size_t b = 0; b < bits(); ++b) {
      if (out.sums[b] > 0) out.bits.set(b);
    }
    return out;
  }

  /// The stored view nearest `view` (first in stored order among ties) and its distance; {max, max} if none.
  [[nodiscard]] std::pair<std::size_t, std::size_t> nearest_view(const BitVector& view) const {
    std::pair<std::size_t, std::size_t> best{std::numeric_limits<std::size_t>::max(),
                                             std::numeric_limits<std::size_t>::max()};
    for (std::size_t i = 0; i < views_.size(); ++i) {
      const std::size_t d = hamming_distance(views_[i], view);
      if (d < best.second) best = {i, d};
    }
    return best;
  }

  /// Follows the route from `cue`: predicts the next view from the views read so far (the last k), appends it,
  /// and stops (the reason in `stop`) when a prediction activates no location or lies farther than
  /// lost_distance from every stored view (lost), when the matched stored view ends its sequence, when it
  /// matches a stored view already matched on this route (cycle), or after max_steps. The cue itself is matched
  /// first: a cue nearest a sequence's last view stops at once (end_of_sequence) and one too far is lost.
  /// Cost: per step k activations plus T·N/64 for the nearest view. Throws cairn::invalid_input for a cue of the
  /// wrong width or max_steps = 0.
  [[nodiscard]] FollowResult follow(const BitVector& cue, const FollowOptions& options = {},
                                    Threads threads = {}) const {
    constexpr const char* fn = "cairn::SequenceMemory::follow";
    check(fn, "cue", cue);
    if (options.max_steps == 0) detail::throw_invalid(fn, "options.max_steps", options.max_steps, "must be >= 1");
    const std::size_t lost = options.lost_distance == 0 ? bits() / 4 : options.lost_distance;
    FollowResult out;
    std::vector<unsigned char> seen(views_.size(), 0);
    auto accept = [&](const BitVector& v, std::size_t active) {  // false: stop (reason set)
      const auto nearest = nearest_view(v);
      out.views.push_back(v);
      out.matched.push_back(nearest.first);
      out.distance.push_back(nearest.second);
      out.active.push_back(active);
      return detail::follow_continues(nearest, lost, seen, ends_, out.stop);
    };
    if (!accept(cue, 0)) return out;
    for (std::size_t s = 0; s < options.max_steps; ++s) {
      const std::size_t from = out.views.size() - std::min(out.views.size(), folds_);
      const SdmRead next = predict(std::span<const BitVector>(out.views).subspan(from), threads);
      if (next.active == 0) {
        out.stop = FollowStop::no_active;
        return out;
      }
      if (!accept(next.bits, next.active)) return out;
    }
    out.stop = FollowStop::step_limit;
    return out;
  }

 private:
  static std::size_t checked_folds(const SdmParameters& p, std::size_t folds) {
    constexpr const char* fn = "cairn::SequenceMemory";
    if (folds == 0) detail::throw_invalid(fn, "folds", folds, "must be >= 1");
    if (p.data_bits != 0 && p.data_bits != folds * p.address_bits) {
      detail::throw_invalid(fn, "parameters.data_bits", p.data_bits,
                            "must be 0 or folds * address_bits = " + std::to_string(folds * p.address_bits));
    }
    return folds;
  }
  static SdmParameters with_data_bits(SdmParameters p, std::size_t folds) {
    p.data_bits = folds * p.address_bits;
    return p;
  }
  void check(const char* fn, const std::string& argument, const BitVector& v) const {
    if (v.size() != bits()) {
      detail::throw_invalid(fn, argument + ".size()", v.size(), "must equal " + std::to_string(bits()) + " bits");
    }
  }

  std::size_t folds_;
  SparseDistributedMemory<Counter> memory_;
  std::vector<BitVector> views_;
  std::vector<unsigned char> ends_;
};

}  // namespace cairn
