// Internal: the inputs of the ROC entry points as spans, and the checks they share (non-empty, sizes agree,
// finite scores, valid labels, finite non-negative weights, both classes present), with cairn's messages.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "cairn/core/error.hpp"
#include "cairn/core/values.hpp"

namespace cairn {
template <ValueSequence V>
struct BinaryLabels;  // cairn/roc/input.hpp
}  // namespace cairn

namespace cairn::detail {

template <class T>
struct is_binary_labels : std::false_type {};
template <class V>
struct is_binary_labels<BinaryLabels<V>> : std::true_type {};

/// Labels seen as a span plus the positive value. `strict`: the default labels, where every value must be
/// 0, 1 or −1 (a 2 would otherwise be silently negative).
template <class T>
struct LabelView {
  ValuesView<T> values;
  T positive;
  bool strict;

  [[nodiscard]] std::size_t size() const noexcept { return values.size(); }
  [[nodiscard]] bool is_positive(std::size_t i) const noexcept { return values[i] == positive; }
  [[nodiscard]] bool valid(std::size_t i) const noexcept {
    if constexpr (std::is_same_v<T, bool> || !std::is_arithmetic_v<T>) {
      return true;
    } else {
      const T v = values[i];
      if (!strict) {
        if constexpr (std::is_floating_point_v<T>) return !std::isnan(v);
        return true;
      }
      if constexpr (std::is_signed_v<T>) return v == T(0) || v == T(1) || v == T(-1);
      return v == T(0) || v == T(1);
    }
  }
};

template <class L>
auto label_view(const L& labels) {
  if constexpr (is_binary_labels<L>::value) {
    using T = value_type_of_t<std::remove_cvref_t<decltype(labels.values)>>;
    return LabelView<T>{values_view(labels.values), labels.positive, false};
  } else {
    using T = value_type_of_t<L>;
    return LabelView<T>{values_view(labels), static_cast<T>(1), true};
  }
}

/// Throws for the first invalid label (called only after a pass found one).
template <class T>
[[noreturn]] void throw_bad_label(std::string_view function, const LabelView<T>& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels.valid(i)) {
      const std::string argument = "labels[" + std::to_string(i) + "]";
      if (!labels.strict) throw_invalid(function, argument, labels.values[i], "must not be NaN");
      throw_invalid(function, argument, labels.values[i],
                    "must be 0 or 1 (or -1/+1); for other label values use cairn::binary_labels(labels, positive)");
    }
  }
  throw_invalid(function, "labels", "invalid label");  // not reached
}

/// Throws for the first non-finite score (called only after a pass found one).
template <class S>
[[noreturn]] void throw_bad_score(std::string_view function, std::string_view argument, std::span<const S> scores) {
  require_all_finite(function, argument, scores, scores.size());
  throw_invalid(function, argument, "non-finite score");  // not reached
}

/// The largest total weight the ROC functions accept: half the largest double, so that sums of the weights in
/// any order (the curves' counts, the class totals) stay finite.
inline constexpr double max_weight_total = std::numeric_limits<double>::max() / 2;

/// Throws for the first weight that is not finite and ≥ 0, and when the weights sum to more than
/// max_weight_total (the curves and confusion counts are sums of weights; such a sum would be inf).
template <class W>
void check_weights(std::string_view function, std::span<const W> weights) {
  double total = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double w = static_cast<double>(weights[i]);
    if (!std::isfinite(w) || w < 0.0) {
      throw_invalid(function, "weights[" + std::to_string(i) + "]", weights[i],
                    std::isfinite(w) ? "must be >= 0" : "must be finite");
    }
    total += w;
  }
  if (!(total <= max_weight_total)) {
    throw_invalid(function, "sum(weights)", total,
                  "must be at most half the largest double (8.9884656743115795e+307): divide the weights by a "
                  "common factor");
  }
}

/// The checks shared by the entry points: non-empty, sizes agree.
template <class S, class T>
void check_sizes(std::string_view function, std::string_view score_argument, std::span<const S> scores,
                 const LabelView<T>& labels) {
  if (scores.empty()) throw_invalid(function, score_argument, "must not be empty");
  require_same_size(function, "labels", labels.size(), score_argument, scores.size());
}

/// Throws unless both classes are present (after dropping zero-weight samples).
inline void require_both_classes(std::string_view function, std::size_t positives, std::size_t negatives) {
  if (positives == 0 || negatives == 0) {
    const std::string counts =
        "(" + std::to_string(positives) + " positive, " + std::to_string(negatives) + " negative samples)";
    throw_invalid(function, "labels",
                  std::string(positives == 0 ? "no positive samples " : "no negative samples ") + counts +
                      ": ROC analysis needs both classes");
  }
}

}  // namespace cairn::detail
