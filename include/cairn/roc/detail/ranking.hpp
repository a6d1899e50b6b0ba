// Internal: the one sort every ROC quantity starts from. A pass checks the input and finds the key range; a
// histogram of key prefixes (taken in that pass for large inputs) cuts the range into buckets of about 16K samples; one
// scatter writes every sample as ((key − bucket base) << 1 | is_positive) into its bucket; each bucket is radix-sorted
// in cache. The result is one array sorted by (score, label) that the walks below visit best first.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/roc/input.hpp"
#include "cairn/roc/detail/radix_sort.hpp"

namespace cairn::detail {

/// Tag for "no sample weights".
struct NoWeights {};

/// Samples sorted by (score, label). Element e of bucket b stands for the key bucket_base[b] + (e >> 1) and is
/// positive when (e & 1) = 1; buckets are ascending and so is every bucket. Payload (weights: double; sample
/// indices: unsigned) travels with the elements. Zero-weight samples are not stored.
template <class S, class Payload = NoPayload>
struct RankedSamples {
  using Key = score_key_t<S>;
  static constexpr bool weighted = std::is_same_v<Payload, double>;

  Buffer<Key> elements;
  Buffer<Payload> payload;                   // empty for NoPayload
  std::vector<Key> bucket_base;              // smallest key of each bucket's range
  std::vector<std::size_t> bucket_start{0};  // bucket b holds elements [bucket_start[b], bucket_start[b + 1])
  std::size_t positive_count = 0;
  std::size_t negative_count = 0;

  [[nodiscard]] std::size_t positives() const noexcept { return positive_count; }
  [[nodiscard]] std::size_t negatives() const noexcept { return negative_count; }
  [[nodiscard]] std::size_t buckets() const noexcept { return bucket_base.size(); }
  [[nodiscard]] Key key(std::size_t bucket, Key element) const noexcept {
    return static_cast<Key>(bucket_base[bucket] + (element >> 1));
  }
};

inline constexpr std::size_t ranking_bucket_target = 16384;  // samples per bucket: the bucket sort stays in L2

/// Builds the ranking of the kept samples (keep(i) false: a zero weight). Checks finiteness and labels in its
/// first pass (messages name `function` and `score_argument`). O(n) time: two or three reads of the input, one
/// scatter, in-cache radix sorts; memory: n elements (+ n payloads) and one bucket of scratch.
template <class S, class Payload, class T, class PayloadOf, class Keep>
RankedSamples<S, Payload> build_ranking(std::string_view function, std::string_view score_argument,
                                        std::span<const S> scores, const LabelView<T>& labels, PayloadOf payload_of,
                                        Keep keep) {
  using Key = score_key_t<S>;
  constexpr bool with_payload = !std::is_same_v<Payload, NoPayload>;
  constexpr unsigned key_bits = sizeof(Key) * 8;
  const std::size_t n = scores.size();
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw_invalid(function, std::string(score_argument) + ".size()", n, "must be < 2^32");
  }
  const S* score = scores.data();

  // Pass 1: validity, key range, class counts; for large inputs also a histogram of the top 16 key bits.
  constexpr unsigned coarse_shift = key_bits - 16;
  const bool coarse = n >= (std::size_t{1} << 16);
  std::vector<std::uint32_t> coarse_count(coarse ? std::size_t{1} << 16 : 0, 0);
  bool finite = true;
  bool valid_labels = true;
  Key lo = std::numeric_limits<Key>::max();
  Key hi = 0;
  std::size_t positives = 0;
  std::size_t kept = 0;
  auto first_pass = [&](auto with_histogram) {
    for (std::size_t i = 0; i < n; ++i) {
      const S s = score[i];
      if constexpr (std::is_floating_point_v<S>) finite &= std::isfinite(s);
      valid_labels &= labels.valid(i);
      if (!keep(i)) continue;
      const Key key = score_key(s);
      lo = std::min(lo, key);
      hi = std::max(hi, key);
      if constexpr (decltype(with_histogram)::value) ++coarse_count[static_cast<std::size_t>(key >> coarse_shift)];
      positives += labels.is_positive(i) ? 1 : 0;
      ++kept;
    }
  };
  if (coarse) {
    first_pass(std::true_type{});
  } else {
    first_pass(std::false_type{});
  }
  if (!finite) throw_bad_score(function, score_argument, scores);
  if (!valid_labels) throw_bad_label(function, labels);
  RankedSamples<S, Payload> ranked;
  ranked.positive_count = positives;
  ranked.negative_count = kept - positives;
  if (kept == 0) return ranked;

  // Prefixes (key >> shift) − (lo >> shift): the coarse histogram when it spreads the keys over ≥ 4096 prefixes,
  // else pass 2, a histogram at a shift fitted to the key range (at most 2^16 + 1 prefixes).
  unsigned shift = coarse_shift;
  std::vector<std::uint32_t> prefix_count;
  if (coarse && (hi >> coarse_shift) - (lo >> coarse_shift) >= 4096) {
    prefix_count.assign(coarse_count.begin() + static_cast<std::ptrdiff_t>(lo >> coarse_shift),
                        coarse_count.begin() + static_cast<std::ptrdiff_t>(hi >> coarse_shift) + 1);
  } else {
    const auto width = static_cast<unsigned>(std::bit_width(static_cast<Key>(hi - lo)));
    const unsigned prefix_bits = std::clamp(static_cast<unsigned>(std::bit_width(kept)), 1u, 16u);
    shift = width > prefix_bits ? width - prefix_bits : 0;
    prefix_count.assign(static_cast<std::size_t>((hi >> shift) - (lo >> shift)) + 1, 0);
    const Key lo_prefix = lo >> shift;
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep(i)) continue;
      ++prefix_count[static_cast<std::size_t>((score_key(score[i]) >> shift) - lo_prefix)];
    }
  }
  coarse_count = {};
  const Key lo_prefix = lo >> shift;
  const std::size_t prefixes = prefix_count.size();

  // Buckets: runs of prefixes holding about ranking_bucket_target samples, and narrow enough that
  // (key − base) << 1 fits a key: span · 2^shift ≤ 2^(key_bits − 1). A bucket's base is aligned to 2^shift.
  const std::size_t max_span = std::size_t{1} << std::min<unsigned>(key_bits - 1 - shift, 62);
  std::vector<std::uint32_t>& bucket_of = prefix_count;  // reused: prefix → bucket after the counts are read
  std::vector<std::size_t> next;                         // scatter cursor per bucket
  std::vector<unsigned> bucket_bits;
  {
    std::size_t first_prefix = 0;
    std::size_t count = 0;
    std::size_t offset = 0;
    auto close = [&](std::size_t end_prefix) {
      ranked.bucket_base.push_back(static_cast<Key>((lo_prefix + static_cast<Key>(first_prefix)) << shift));
      next.push_back(offset);
      offset += count;
      ranked.bucket_start.push_back(offset);
      const auto span = static_cast<Key>(end_prefix - first_prefix);
      bucket_bits.push_back(static_cast<unsigned>(std::bit_width(static_cast<Key>((span << shift) - 1))) + 1);
    };
    for (std::size_t p = 0; p < prefixes; ++p) {
      const std::size_t c = prefix_count[p];
      if ((count > 0 && count + c > ranking_bucket_target) || p - first_prefix >= max_span) {
        close(p);
        first_prefix = p;
        count = 0;
      }
      count += c;
      bucket_of[p] = static_cast<std::uint32_t>(ranked.bucket_base.size());
    }
    close(prefixes);
  }

  // Pass 3: scatter.
  ranked.elements.resize(kept);
  if constexpr (with_payload) ranked.payload.resize(kept);
  Key* out = ranked.elements.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep(i)) continue;
    const Key key = score_key(score[i]);
    const std::size_t b = bucket_of[static_cast<std::size_t>((key >> shift) - lo_prefix)];
    const std::size_t position = next[b]++;
    out[position] =
        static_cast<Key>((static_cast<Key>(key - ranked.bucket_base[b]) << 1) | (labels.is_positive(i) ? 1u : 0u));
    if constexpr (with_payload) ranked.payload[position] = payload_of(i);
  }

  // Sort every bucket in cache.
  std::size_t largest = 0;
  for (std::size_t b = 0; b < ranked.buckets(); ++b) {
    largest = std::max(largest, ranked.bucket_start[b + 1] - ranked.bucket_start[b]);
  }
  Buffer<Key> scratch(largest);
  Buffer<Payload> payload_scratch(with_payload ? largest : 0);
  std::vector<std::uint32_t> counts;
  for (std::size_t b = 0; b < ranked.buckets(); ++b) {
    const std::size_t first = ranked.bucket_start[b];
    const std::size_t size = ranked.bucket_start[b + 1] - first;
    std::span<Key> keys(ranked.elements.data() + first, size);
    if constexpr (with_payload) {
      radix_sort_bits<Key, Payload>(keys, std::span<Key>(scratch.data(), size), bucket_bits[b], counts,
                                    std::span<Payload>(ranked.payload.data() + first, size),
                                    std::span<Payload>(payload_scratch.data(), size));
    } else {
      radix_sort_bits<Key>(keys, std::span<Key>(scratch.data(), size), bucket_bits[b], counts);
    }
  }
  return ranked;
}

/// The payload type for a weights type: double weights, or none.
template <class W>
using weight_payload_t = std::conditional_t<std::is_same_v<W, NoWeights>, NoPayload, double>;

/// Checks the inputs and builds the ranking (weights, when given, become the payload; zero-weight samples are
/// dropped). `need_both`: throw when one class is missing. `score_argument` names the scores in messages.
template <class S, class T, class W>
RankedSamples<S, weight_payload_t<W>> rank_samples(std::string_view function, std::span<const S> scores,
                                                   const LabelView<T>& labels, std::span<const W> weights,
                                                   bool need_both = true, std::string_view score_argument = "scores") {
  constexpr bool with_weights = !std::is_same_v<W, NoWeights>;
  check_sizes(function, score_argument, scores, labels);
  if constexpr (with_weights) {
    require_same_size(function, "weights", weights.size(), score_argument, scores.size());
    check_weights(function, weights);
    auto ranked = build_ranking<S, double>(
        function, score_argument, scores, labels, [&](std::size_t i) { return static_cast<double>(weights[i]); },
        [&](std::size_t i) { return weights[i] != W(0); });
    if (need_both) require_both_classes(function, ranked.positives(), ranked.negatives());
    return ranked;
  } else {
    auto ranked = build_ranking<S, NoPayload>(
        function, score_argument, scores, labels, [](std::size_t) { return NoPayload{}; },
        [](std::size_t) { return true; });
    if (need_both) require_both_classes(function, ranked.positives(), ranked.negatives());
    return ranked;
  }
}

/// Calls visit(bucket, first, last) for every group of equal scores, best first (descending scores for
/// higher_is_positive): [first, last) are element indices; inside a group, negatives precede positives.
template <class S, class P, class Visit>
void for_each_group_range(const RankedSamples<S, P>& ranked, ScoreDirection direction, Visit&& visit) {
  using Key = score_key_t<S>;
  const Key* e = ranked.elements.data();
  const std::size_t buckets = ranked.buckets();
  if (direction == ScoreDirection::higher_is_positive) {
    for (std::size_t b = buckets; b-- > 0;) {
      const std::size_t first = ranked.bucket_start[b];
      std::size_t last = ranked.bucket_start[b + 1];
      while (last > first) {
        const Key group = e[last - 1] >> 1;
        std::size_t start = last - 1;
        while (start > first && (e[start - 1] >> 1) == group) --start;
        visit(b, start, last);
        last = start;
      }
    }
  } else {
    for (std::size_t b = 0; b < buckets; ++b) {
      std::size_t first = ranked.bucket_start[b];
      const std::size_t last = ranked.bucket_start[b + 1];
      while (first < last) {
        const Key group = e[first] >> 1;
        std::size_t end = first + 1;
        while (end < last && (e[end] >> 1) == group) ++end;
        visit(b, first, end);
        first = end;
      }
    }
  }
}

/// Calls visit(key, positives, negatives) for every distinct score, best first. Counts are std::uint64_t
/// when unweighted (exact arithmetic), sums of weights (double, in walk order) when weighted. O(n).
template <class S, class P, class Visit>
void for_each_group(const RankedSamples<S, P>& ranked, ScoreDirection direction, Visit&& visit) {
  const auto* e = ranked.elements.data();
  for_each_group_range(ranked, direction, [&](std::size_t bucket, std::size_t first, std::size_t last) {
    if constexpr (RankedSamples<S, P>::weighted) {
      double cp = 0.0;
      double cn = 0.0;
      for (std::size_t i = first; i < last; ++i) ((e[i] & 1) != 0 ? cp : cn) += ranked.payload[i];
      visit(ranked.key(bucket, e[first]), cp, cn);
    } else {
      std::uint64_t cp = 0;
      for (std::size_t i = first; i < last; ++i) cp += e[i] & 1;
      visit(ranked.key(bucket, e[first]), cp, static_cast<std::uint64_t>(last - first) - cp);
    }
  });
}

/// Twice the Mann–Whitney U of unweighted samples, in one branch-free sequential pass:
/// Σ over groups of winners × (2 · losers below + losers tied), the winners being the positives when higher
/// scores are positive (the negatives otherwise). Exact integer arithmetic.
template <class S, class P>
std::uint64_t twice_mann_whitney_u(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  using Key = score_key_t<S>;
  const Key* e = ranked.elements.data();
  const Key winner_bit = direction == ScoreDirection::higher_is_positive ? 1 : 0;
  std::uint64_t twice_u = 0;
  std::uint64_t losers_below = 0;
  std::uint64_t winners = 0;  // in the current group
  std::uint64_t losers = 0;
  for (std::size_t b = 0; b < ranked.buckets(); ++b) {
    Key previous = std::numeric_limits<Key>::max();  // no element has all bits set in (e >> 1)
    const std::size_t last = ranked.bucket_start[b + 1];
    for (std::size_t i = ranked.bucket_start[b]; i < last; ++i) {
      const Key element = e[i];
      const Key group = element >> 1;
      const std::uint64_t is_winner = (element & 1) == winner_bit ? 1 : 0;
      const std::uint64_t fresh = group != previous ? 1 : 0;
      twice_u += fresh * winners * (2 * losers_below + losers);
      losers_below += fresh * losers;
      winners = (1 - fresh) * winners + is_winner;
      losers = (1 - fresh) * losers + (1 - is_winner);
      previous = group;
    }
  }
  twice_u += winners * (2 * losers_below + losers);
  return twice_u;
}

/// Total positive and negative mass (counts or weight sums), summed in the walk's order so that the last
/// vertex of a curve is exactly (1, 1).
struct ClassTotals {
  double positives = 0.0;
  double negatives = 0.0;
};

template <class S, class P>
ClassTotals class_totals(const RankedSamples<S, P>& ranked, ScoreDirection direction) {
  ClassTotals totals;
  if constexpr (!RankedSamples<S, P>::weighted) {
    (void)direction;
    totals.positives = static_cast<double>(ranked.positives());
    totals.negatives = static_cast<double>(ranked.negatives());
  } else {
    for_each_group(ranked, direction, [&](auto, double cp, double cn) {
      totals.positives += cp;
      totals.negatives += cn;
    });
  }
  return totals;
}

/// An exact scaling by a power of two 2^k, |k| up to 1073, applied as two multiplications so that neither
/// factor overflows (the product is rounded at most once, and only when it is subnormal).
struct PowerOfTwoScale {
  double first = 1.0;
  double second = 1.0;
  [[nodiscard]] double operator()(double x) const noexcept { return x * first * second; }
};

/// The power of two that brings `largest` into [0.5, 1); identity for 0. Scaling weights by it keeps every sum of
/// up to n of them below n and away from underflow, and every ratio of two of them unchanged.
inline PowerOfTwoScale scale_to_unit(double largest) noexcept {
  if (!(largest > 0.0) || !std::isfinite(largest)) return {};
  const int k = -(std::ilogb(largest) + 1);
  const int half = k / 2;
  return {std::ldexp(1.0, half), std::ldexp(1.0, k - half)};
}

/// The scales of the positive and the negative weights (each class's largest into [0.5, 1)): the AUC is a ratio
/// Σ w⁺ w⁻ ψ / (Σ w⁺ Σ w⁻) unchanged by scaling either class, and scaled weights neither overflow (1e300 × 1e300)
/// nor underflow (1e-320 × 1e-320) in its products.
struct ClassWeightScales {
  PowerOfTwoScale positive;
  PowerOfTwoScale negative;
};

template <class S, class P>
ClassWeightScales class_weight_scales(const RankedSamples<S, P>& ranked) noexcept {
  double largest_positive = 0.0;
  double largest_negative = 0.0;
  if constexpr (RankedSamples<S, P>::weighted) {
    const auto* e = ranked.elements.data();
    for (std::size_t i = 0; i < ranked.elements.size(); ++i) {
      double& largest = (e[i] & 1) != 0 ? largest_positive : largest_negative;
      largest = std::max(largest, ranked.payload[i]);
    }
  }
  return {scale_to_unit(largest_positive), scale_to_unit(largest_negative)};
}

/// The β after the last group: ∓∞ (everything positive).
constexpr double end_threshold(ScoreDirection direction) noexcept {
  return direction == ScoreDirection::higher_is_positive ? -std::numeric_limits<double>::infinity()
                                                         : std::numeric_limits<double>::infinity();
}

}  // namespace cairn::detail

namespace cairn::detail {

/// The opening every ROC entry point shares: `scores`, `labels` (and `weights`) seen as spans, checked as
/// rank_samples does (messages name `function`; both classes required) and ranked. O(n).
template <class S, class L>
auto rank_input(std::string_view function, const S& scores, const L& labels) {
  const auto s = values_view(scores);
  return rank_samples(function, s.span(), label_view(labels), std::span<const NoWeights>{});
}

template <class S, class L, class W>
auto rank_input(std::string_view function, const S& scores, const L& labels, const W& weights) {
  const auto s = values_view(scores);
  const auto w = values_view(weights);
  return rank_samples(function, s.span(), label_view(labels), w.span());
}

}  // namespace cairn::detail
