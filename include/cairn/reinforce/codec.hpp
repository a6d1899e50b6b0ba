// Parameter codecs: groups of a network's output bits → an index → a parameter value by a linear, logarithmic or
// table rule, and Peng & Bhanu's (1998, Table 1) four Phoenix segmentation parameters as a ready codec.
// See docs/reinforce.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"

namespace cairn {

/// How a group's index i in [0, 2^bits) becomes a value.
enum class CodecRule {
  linear,       ///< value = first + step · i
  logarithmic,  ///< value = exp(first + step · i) + shift (first, step in log units)
  table,        ///< value = table[i]
};

/// How a group's bits spell its index.
enum class IndexCode {
  binary,  ///< the binary numeral, the group's first bit least significant
  gray,    ///< the reflected Gray code of the index (same bit order): neighbouring indices differ in one bit, so a
           ///< reward that falls off with the distance to the best index has no local optimum in bit space
};

/// One parameter: `bits` consecutive output bits read as an index (by `code`), mapped to a value by `rule`.
/// Build one with the factories, e.g. ParameterGroup::linear("hsmooth", 5, 1.0, 2.0); set `.code` after.
struct ParameterGroup {
  std::string name;
  std::size_t bits = 5;
  CodecRule rule = CodecRule::linear;
  double first = 0.0;
  double step = 1.0;
  double shift = 0.0;
  std::vector<double> table;
  IndexCode code = IndexCode::binary;

  /// value = first + step · i.
  [[nodiscard]] static ParameterGroup linear(std::string name, std::size_t bits, double first, double step) {
    return {std::move(name), bits, CodecRule::linear, first, step, 0.0, {}, IndexCode::binary};
  }
  /// value = exp(log_first + log_step · i) + shift.
  [[nodiscard]] static ParameterGroup logarithmic(std::string name, std::size_t bits, double log_first, double log_step,
                                                  double shift = 0.0) {
    return {std::move(name), bits, CodecRule::logarithmic, log_first, log_step, shift, {}, IndexCode::binary};
  }
  /// value = values[i]; values.size() must be 2^bits.
  [[nodiscard]] static ParameterGroup from_table(std::string name, std::size_t bits, std::vector<double> values) {
    return {std::move(name), bits, CodecRule::table, 0.0, 1.0, 0.0, std::move(values), IndexCode::binary};
  }

  /// Number of indices, 2^bits.
  [[nodiscard]] std::size_t index_count() const noexcept { return std::size_t{1} << bits; }
  /// The value of index i (i < index_count(); not checked).
  [[nodiscard]] double value(std::size_t index) const noexcept {
    const double i = static_cast<double>(index);
    switch (rule) {
      case CodecRule::linear:
        return first + step * i;
      case CodecRule::logarithmic:
        return std::exp(first + step * i) + shift;
      case CodecRule::table:
        return table[index];
    }
    return 0.0;
  }
};

/// Decodes (and encodes) a network's output bits as parameter values. Group g reads the bits
/// [offset(g), offset(g) + bits_g) of the output vector, groups in order from bit 0; with the binary code its
/// index is the numeral with the group's FIRST bit least significant, i = Σ_b y[offset(g) + b] · 2^b (with the
/// Gray code, that numeral is the Gray code word of i). Output bits after the last group are ignored. Immutable once
/// built: every member may be called concurrently.
class ParameterCodec {
 public:
  /// Codec over `outputs` output bits. Throws cairn::invalid_input when groups is empty, a group has 0 bits or
  /// more than 30, a table group's table is empty or has not 2^bits finite entries, a linear or logarithmic
  /// group's first/step/shift is not finite, or the groups need more bits than `outputs`.
  ParameterCodec(std::vector<ParameterGroup> groups, std::size_t outputs)
      : groups_(std::move(groups)), outputs_(outputs) {
    constexpr const char* function = "cairn::ParameterCodec";
    detail::require_non_empty(function, "groups", groups_.size());
    offsets_.reserve(groups_.size());
    std::size_t total = 0;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const ParameterGroup& group = groups_[g];
      const std::string at = "groups[" + std::to_string(g) + "]";
      detail::require(group.bits >= 1 && group.bits <= 30, function, at + ".bits", group.bits, "must be in [1, 30]");
      if (group.rule == CodecRule::table) {
        detail::require_non_empty(function, at + ".table", group.table.size());
        if (group.table.size() != group.index_count()) {
          detail::throw_invalid(function, at + ".table.size()", group.table.size(),
                                "must equal 2^bits = " + std::to_string(group.index_count()));
        }
        detail::require_all_finite(function, at + ".table", group.table, group.table.size());
      } else {
        detail::require_finite(function, at + ".first", group.first);
        detail::require_finite(function, at + ".step", group.step);
        detail::require_finite(function, at + ".shift", group.shift);
      }
      offsets_.push_back(total);
      total += group.bits;
    }
    if (total > outputs_) {
      detail::throw_invalid(function, "outputs", outputs_,
                            "the groups need " + std::to_string(total) + " bits, more than the outputs");
    }
    bits_ = total;
  }

  /// Codec whose groups use exactly their bits (outputs = the sum of the groups' bits).
  explicit ParameterCodec(std::vector<ParameterGroup> groups) : ParameterCodec(groups, total_bits(groups)) {}

  [[nodiscard]] const std::vector<ParameterGroup>& groups() const noexcept { return groups_; }
  [[nodiscard]] std::size_t group_count() const noexcept { return groups_.size(); }
  /// Number of output bits the codec reads (the sum of the groups' bits).
  [[nodiscard]] std::size_t bit_count() const noexcept { return bits_; }
  /// Number of network outputs the codec is for (bits.size() of every decode and encode).
  [[nodiscard]] std::size_t output_count() const noexcept { return outputs_; }
  /// First output bit of group g (g < group_count(); not checked).
  [[nodiscard]] std::size_t offset(std::size_t group) const noexcept { return offsets_[group]; }

  /// Group g's index from the output bits (any nonzero byte is a 1). O(bits_g). Throws cairn::invalid_input when
  /// bits.size() != output_count() or g >= group_count().
  [[nodiscard]] std::size_t index(std::span<const std::uint8_t> bits, std::size_t group) const {
    check_bits("cairn::ParameterCodec::index", bits.size());
    check_group("cairn::ParameterCodec::index", group);
    return read(bits, group);
  }
  /// Every group's index into `indices` (size group_count()); no allocation. Throws as index, and when
  /// indices.size() != group_count().
  void indices(std::span<const std::uint8_t> bits, std::span<std::size_t> indices) const {
    check_bits("cairn::ParameterCodec::indices", bits.size());
    check_count("cairn::ParameterCodec::indices", "indices", indices.size());
    for (std::size_t g = 0; g < groups_.size(); ++g) indices[g] = read(bits, g);
  }
  [[nodiscard]] std::vector<std::size_t> indices(std::span<const std::uint8_t> bits) const {
    std::vector<std::size_t> out(groups_.size());
    indices(bits, out);
    return out;
  }

  /// Group g's value for index i. Throws cairn::invalid_input when g >= group_count() or i >= 2^bits_g.
  [[nodiscard]] double value(std::size_t group, std::size_t index) const {
    check_group("cairn::ParameterCodec::value", group);
    check_index("cairn::ParameterCodec::value", "index", group, index);
    return groups_[group].value(index);
  }

  /// Every group's value into `values` (size group_count()); no allocation. O(bit_count()).
  /// Throws cairn::invalid_input when bits.size() != output_count() or values.size() != group_count().
  void decode(std::span<const std::uint8_t> bits, std::span<double> values) const {
    check_bits("cairn::ParameterCodec::decode", bits.size());
    check_count("cairn::ParameterCodec::decode", "values", values.size());
    for (std::size_t g = 0; g < groups_.size(); ++g) values[g] = groups_[g].value(read(bits, g));
  }
  [[nodiscard]] std::vector<double> decode(std::span<const std::uint8_t> bits) const {
    std::vector<double> out(groups_.size());
    decode(bits, out);
    return out;
  }

  /// Writes the bits of every group's index into `bits` (size output_count(); bits after the groups are set
  /// to 0). The inverse of indices. Throws cairn::invalid_input when indices.size() != group_count(), an index is
  /// >= 2^bits of its group, or bits.size() != output_count().
  void encode(std::span<const std::size_t> indices, std::span<std::uint8_t> bits) const {
    constexpr const char* function = "cairn::ParameterCodec::encode";
    check_count(function, "indices", indices.size());
    check_bits(function, bits.size());
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      check_index(function, "indices[" + std::to_string(g) + "]", g, indices[g]);
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::size_t word = groups_[g].code == IndexCode::gray ? indices[g] ^ (indices[g] >> 1) : indices[g];
      for (std::size_t b = 0; b < groups_[g].bits; ++b) {
        bits[offsets_[g] + b] = static_cast<std::uint8_t>((word >> b) & 1U);
      }
    }
    for (std::size_t b = bits_; b < outputs_; ++b) bits[b] = 0;
  }
  [[nodiscard]] std::vector<std::uint8_t> encode(std::span<const std::size_t> indices) const {
    std::vector<std::uint8_t> out(outputs_, 0);
    encode(indices, out);
    return out;
  }

 private:
  static std::size_t total_bits(const std::vector<ParameterGroup>& groups) {
    std::size_t total = 0;
    for (const auto& g : groups) total += g.bits;
    return total;
  }

  [[nodiscard]] std::size_t read(std::span<const std::uint8_t> bits, std::size_t group) const noexcept {
    const std::size_t offset = offsets_[group];
    std::size_t index = 0;
    for (std::size_t b = 0; b < groups_[group].bits; ++b) {
      index |= static_cast<std::size_t>(bits[offset + b] != 0 ? 1U : 0U) << b;
    }
    if (groups_[group].code == IndexCode::gray) {
      for (std::size_t shift = 1; shift < groups_[group].bits; shift <<= 1) index ^= index >> shift;
    }
    return index;
  }

  void check_bits(const char* function, std::size_t size) const {
    if (size != outputs_) {
      detail::throw_invalid(function, "bits.size()", size, "must equal outputs = " + std::to_string(outputs_));
    }
  }
  void check_count(const char* function, const char* argument, std::size_t size) const {
    if (size != groups_.size()) {
      detail::throw_invalid(function, std::string(argument) + ".size()", size,
                            "must equal group_count() = " + std::to_string(groups_.size()));
    }
  }
  void check_group(const char* function, std::size_t group) const {
    if (group >= groups_.size()) {
      detail::throw_invalid(function, "group", group, "must be < group_count() = " + std::to_string(groups_.size()));
    }
  }
  void check_index(const char* function, const std::string& argument, std::size_t group, std::size_t index) const {
    if (index >= groups_[group].index_count()) {
      detail::throw_invalid(
          function, argument, index,
          "must be < 2^bits = " + std::to_string(groups_[group].index_count()) + " of group " + groups_[group].name);
    }
  }

  std::vector<ParameterGroup> groups_;
  std::vector<std::size_t> offsets_;
  std::size_t outputs_ = 0;
  std::size_t bits_ = 0;
};

/// Peng & Bhanu's (1998, Table 1) codec of four Phoenix segmentation parameters, 5 bits each (20 outputs), in
/// this order: hsmooth = 1 + 2i (1…63, histogram smoothing window), maxmin = exp(ln 100 + 0.05 i) + 0.5
/// (100.5…471.6, peak-to-valley ratio), splitmin = 9 + 2i (9…71, minimum region size), height = 1 + 2i (1…63,
/// minimum peak height, % of the second highest peak); i in [0, 31]. Output bits 0–4 are hsmooth's index (bit 0
/// least significant), 5–9 maxmin's, 10–14 splitmin's, 15–19 height's.
[[nodiscard]] inline ParameterCodec phoenix_codec() {
  return ParameterCodec(
      {ParameterGroup::linear("hsmooth", 5, 1.0, 2.0),
       ParameterGroup::logarithmic("maxmin", 5, std::log(100.0), 0.05, 0.5),
       ParameterGroup::linear("splitmin", 5, 9.0, 2.0), ParameterGroup::linear("height", 5, 1.0, 2.0)},
      20);
}

}  // namespace cairn
