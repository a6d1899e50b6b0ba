// Internal: order-preserving integer keys for scores, large default-initialised buffers, and an LSD radix sort
// over a given number of key bits. ROC quantities are sorting problems; radix sorting the bit patterns runs at
// memory speed where std::sort's O(n log n) comparisons do not (see docs/roc.md, "Speed").
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/core/detail/huge_pages.hpp"
#include "cairn/core/error.hpp"

namespace cairn::detail {

/// The unsigned key type of a score type: 32 bits for types of at most 4 bytes, else 64 bits.
template <class S>
using score_key_t = std::conditional_t<(sizeof(S) <= 4), std::uint32_t, std::uint64_t>;

/// Maps a score to an unsigned key with the same order: a < b ⇔ key(a) < key(b), a == b ⇔ key(a) == key(b).
/// Floating point: the sign bit is flipped for non-negative values and every bit for negative ones; −0 is
/// first turned into +0 so that the two zeros tie. Integers: the sign bit is flipped.
template <class S>
constexpr score_key_t<S> score_key(S score) noexcept {
  using Key = score_key_t<S>;
  static_assert(std::is_arithmetic_v<S>, "scores must be arithmetic");
  static_assert(!std::is_same_v<std::remove_cv_t<S>, long double>, "long double scores: convert to double first");
  constexpr Key top = Key{1} << (sizeof(Key) * 8 - 1);
  if constexpr (std::is_floating_point_v<S>) {
    using Bits = std::conditional_t<sizeof(S) == 4, std::uint32_t, std::uint64_t>;
    static_assert(sizeof(S) == sizeof(Bits), "unsupported floating-point type");
    const Bits bits = std::bit_cast<Bits>(static_cast<S>(score + S(0)));  // -0 + 0 = +0
    const Bits mask = static_cast<Bits>(-static_cast<std::make_signed_t<Bits>>(bits >> (sizeof(Bits) * 8 - 1))) | top;
    return static_cast<Key>(bits ^ mask);
  } else if constexpr (std::is_same_v<std::remove_cv_t<S>, bool>) {
    return static_cast<Key>(score ? 1 : 0);
  } else if constexpr (std::is_signed_v<S>) {
    using Signed = std::make_signed_t<Key>;
    return static_cast<Key>(static_cast<Key>(static_cast<Signed>(score)) ^ top);
  } else {
    return static_cast<Key>(score);
  }
}

/// The score a key came from (the inverse of score_key; −0 comes back as +0).
template <class S>
constexpr S key_score(score_key_t<S> key) noexcept {
  using Key = score_key_t<S>;
  constexpr Key top = Key{1} << (sizeof(Key) * 8 - 1);
  if constexpr (std::is_floating_point_v<S>) {
    using Bits = std::conditional_t<sizeof(S) == 4, std::uint32_t, std::uint64_t>;
    const Bits k = static_cast<Bits>(key);
    const Bits bits = (k & top) != 0 ? (k ^ top) : ~k;
    return std::bit_cast<S>(bits);
  } else if constexpr (std::is_same_v<std::remove_cv_t<S>, bool>) {
    return key != 0;
  } else if constexpr (std::is_signed_v<S>) {
    using Signed = std::make_signed_t<Key>;
    return static_cast<S>(static_cast<Signed>(key ^ top));
  } else {
    return static_cast<S>(key);
  }
}

/// A vector with room for `count` elements whose memory is advised for huge pages, still empty.
template <class Vector>
void reserve_huge(Vector& vector, std::size_t count) {
  vector.reserve(count);
  advise_huge_pages(vector.data(), count * sizeof(typename Vector::value_type));
}

/// Allocator for large work buffers: elements are default-initialised (no zeroing pass before the real
/// writes), and blocks of 4 MiB or more are 2 MiB-aligned and advised for transparent huge pages on Linux —
/// first-touch page faults otherwise cost more than the sort on some virtual machines.
template <class T>
struct BufferAllocator {
  using value_type = T;
  static constexpr std::size_t huge_page = huge_page_bytes;
  static constexpr std::size_t huge_threshold = huge_page_min_bytes;

  BufferAllocator() = default;
  template <class U>
  constexpr BufferAllocator(const BufferAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t count) {
    const std::size_t bytes = count * sizeof(T);
    if (bytes >= huge_threshold) {
      void* block = ::operator new (bytes, std::align_val_t{huge_page});
      advise_huge_pages(block, bytes);  // the block is aligned: every whole huge page of it
      return static_cast<T*>(block);
    }
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* block, std::size_t count) noexcept {
    if (count * sizeof(T) >= huge_threshold) {
      ::operator delete (block, std::align_val_t{huge_page});
    } else {
      ::operator delete(block);
    }
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend constexpr bool operator==(const BufferAllocator&, const BufferAllocator&) noexcept { return true; }
};

/// A std::vector whose resize() does not zero its elements.
template <class T>
using Buffer = std::vector<T, BufferAllocator<T>>;

struct NoPayload {};

/// The digit counts and offsets are 32-bit (half the cache of 64-bit ones): the most keys one radix sort takes is
/// 2^32 − 1, every count and offset then exact. build_ranking refuses 2^32 samples or more before it sorts; this
/// check keeps the sort itself from wrapping a count if a caller does not.
inline void check_radix_count(std::size_t keys) {
  if (keys > std::numeric_limits<std::uint32_t>::max()) {
    throw_invalid("cairn::detail::radix_sort_bits", "keys.size()", keys, "must be below 2^32 (32-bit digit counts)");
  }
}

/// Turns digit counts into the offsets of each digit's first key (an exclusive prefix sum) and returns the total.
/// Exact while the counts sum to less than 2^32 (check_radix_count).
inline std::uint32_t counts_to_offsets(std::uint32_t* count, std::size_t bins) noexcept {
  std::uint32_t sum = 0;
  for (std::size_t b = 0; b < bins; ++b) sum += std::exchange(count[b], sum);
  return sum;
}

/// LSD radix sort of `keys` on their lowest `bits` bits (all other bits must be 0), moving `payload[i]` with
/// `keys[i]` unless Payload is NoPayload. Digits of at most 12 bits, as few passes as the bits need; a digit on
/// which all keys agree costs no pass. `scratch` / `payload_scratch` hold at least keys.size() elements;
/// `counts` is reused between calls. The result is left in `keys` (and `payload`). Stable. Short inputs
/// go to insertion sort or std::stable_sort, where clearing the digit counts would cost more than sorting.
/// O(k · passes + passes · 2^digit) time.
template <class Key, class Payload = NoPayload>
void radix_sort_bits(std::span<Key> keys, std::span<Key> scratch, unsigned bits, std::vector<std::uint32_t>& counts,
                     std::span<Payload> payload = {}, std::span<Payload> payload_scratch = {}) {
  constexpr bool with_payload = !std::is_same_v<Payload, NoPayload>;
  const std::size_t k = keys.size();
  if (k < 2 || bits == 0) return;
  check_radix_count(k);
  const unsigned passes = (bits + 11) / 12;
  const unsigned digit = (bits + passes - 1) / passes;
  if (k <= 24) {  // insertion sort: cheaper than clearing digit counts
    for (std::size_t i = 1; i < k; ++i) {
      const Key key = keys[i];
      [[maybe_unused]] Payload carried{};
      if constexpr (with_payload) carried = payload[i];
      std::size_t j = i;
      for (; j > 0 && keys[j - 1] > key; --j) {
        keys[j] = keys[j - 1];
        if constexpr (with_payload) payload[j] = payload[j - 1];
      }
      keys[j] = key;
      if constexpr (with_payload) payload[j] = carried;
    }
    return;
  }
  if (k < (std::size_t{passes} << digit) / 4) {  // few keys for the digit counts: a comparison sort is cheaper
    if constexpr (with_payload) {
      std::vector<std::pair<Key, Payload>> pairs(k);
      for (std::size_t i = 0; i < k; ++i) pairs[i] = {keys[i], payload[i]};
      std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t i = 0; i < k; ++i) {
        keys[i] = pairs[i].first;
        payload[i] = pairs[i].second;
      }
    } else {
      std::sort(keys.begin(), keys.end());
    }
    return;
  }
  const std::size_t bins = std::size_t{1} << digit;
  const Key mask = static_cast<Key>(bins - 1);
  counts.assign(passes * bins, 0);
  for (std::size_t i = 0; i < k; ++i) {
    const Key key = keys[i];
    for (unsigned p = 0; p < passes; ++p) ++counts[p * bins + static_cast<std::size_t>((key >> (p * digit)) & mask)];
  }
  Key* source = keys.data();
  Key* target = scratch.data();
  Payload* payload_source = payload.data();
  Payload* payload_target = payload_scratch.data();
  bool in_scratch = false;
  for (unsigned p = 0; p < passes; ++p) {
    std::uint32_t* count = counts.data() + p * bins;
    if (std::any_of(count, count + bins, [k](std::uint32_t c) { return c == k; })) continue;
    counts_to_offsets(count, bins);
    const unsigned shift = p * digit;
    for (std::size_t i = 0; i < k; ++i) {
      const Key key = source[i];
      const std::uint32_t position = count[static_cast<std::size_t>((key >> shift) & mask)]++;
      target[position] = key;
      if constexpr (with_payload) payload_target[position] = payload_source[i];
    }
    std::swap(source, target);
    if constexpr (with_payload) std::swap(payload_source, payload_target);
    in_scratch = !in_scratch;
  }
  if (in_scratch) {
    std::copy(source, source + k, keys.data());
    if constexpr (with_payload) std::copy(payload_source, payload_source + k, payload.data());
  }
}

}  // namespace cairn::detail
