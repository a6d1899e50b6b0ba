// Scratch storage for drawing histograms from a place model without building them: a buffer that lives on the stack
// when it is small, and a set of word indices (open addressing, linear probing) that reports whether a word is new.
// Used by EdcmPlaceModel::sample_surprise to find the distinct words among the urn's fresh draws in O(draws).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cairn::detail {

/// `size` values of T set to `fill`, in an inline array when size ≤ Inline (no allocation), else on the heap.
template <class T, std::size_t Inline>
class ScratchBuffer {
 public:
  ScratchBuffer(std::size_t size, T fill) : size_(size) {
    if (size <= Inline) {
      data_ = local_.data();
    } else {
      heap_.resize(size);
      data_ = heap_.data();
    }
    std::fill(data_, data_ + size, fill);
  }
  ScratchBuffer(const ScratchBuffer&) = delete;
  ScratchBuffer& operator=(const ScratchBuffer&) = delete;

  [[nodiscard]] T& operator[](std::size_t i) noexcept { return data_[i]; }
  [[nodiscard]] const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] const T* data() const noexcept { return data_; }

 private:
  std::size_t size_;
  std::array<T, Inline> local_;
  std::vector<T> heap_;
  T* data_ = nullptr;
};

/// A set of up to `capacity` word indices below 2^32 − 1, in a table of the next power of two ≥ 2·capacity slots
/// (load ≤ ½, so an insertion probes about 1.5 slots). insert() is O(1) expected.
class WordSet {
 public:
  explicit WordSet(std::size_t capacity)
      : slots_(std::bit_ceil(std::max<std::size_t>(16, 2 * capacity)), empty),
        shift_(64 - std::countr_zero(slots_.size())) {}

  /// Adds `word`; true if it was not in the set yet.
  bool insert(std::uint32_t word) noexcept {
    const std::size_t mask = slots_.size() - 1;
    // Fibonacci hashing: the top bits of word · 2^64/φ spread neighbouring indices over the table.
    std::size_t i = static_cast<std::size_t>((static_cast<std::uint64_t>(word) * 0x9E3779B97F4A7C15ULL) >> shift_);
    while (true) {
      const std::uint32_t held = slots_[i];
      if (held == word) return false;
      if (held == empty) {
        slots_[i] = word;
        return true;
      }
      i = (i + 1) & mask;
    }
  }

 private:
  static constexpr std::uint32_t empty = 0xFFFFFFFFu;
  ScratchBuffer<std::uint32_t, 1024> slots_;
  int shift_;
};

}  // namespace cairn::detail
