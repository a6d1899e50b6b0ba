// Inputs of the ROC tools: scores, binary labels from any label type with a positive value, optional sample
// weights, the score direction and RocOptions, the options of the functions that need nothing but the direction.
// Every entry point checks its inputs the same way (cairn/roc/detail/input.hpp).
#pragma once

#include <type_traits>
#include <utility>

#include "cairn/core/values.hpp"
#include "cairn/roc/detail/input.hpp"

namespace cairn {

/// Which end of the score scale means "positive". The default, higher_is_positive, classifies a sample
/// positive when s > β (Bonin-Font et al. 2010: discrepancy D above β → obstacle); lower_is_positive when s < β.
enum class ScoreDirection { higher_is_positive, lower_is_positive };

/// Options of the ROC functions that need only the score direction (auc, average_precision, the
/// precision–recall curve, delong, delong_test, youden_threshold, confusion_at, hanley_mcneil_se).
/// Every other options struct of the module ends with the same `direction` member.
struct RocOptions {
  ScoreDirection direction = ScoreDirection::higher_is_positive;  ///< default: high scores are positive
};

/// Labels of any type with the value that means "positive"; every other value is negative.
/// Build with cairn::binary_labels(values, positive). Holds a reference: use it within the call.
template <ValueSequence V>
struct BinaryLabels {
  const V& values;
  value_type_of_t<V> positive;
};

/// `cairn::auc(scores, cairn::binary_labels(names, std::string("obstacle")))`: labels equal to `positive`
/// are positive, all others negative. Without it, labels must be bool or numeric 0/1 (or −1/+1).
template <ValueSequence V>
BinaryLabels<V> binary_labels(const V& values, value_type_of_t<V> positive) {
  return BinaryLabels<V>{values, std::move(positive)};
}

/// Deleted: BinaryLabels keeps a reference to its values, which a temporary would leave dangling
/// (`auto l = binary_labels(std::vector<int>{…}, 1);` then `auc(scores, l)` reads freed memory). Name the labels.
template <ValueSequence V>
BinaryLabels<V> binary_labels(const V&& values, value_type_of_t<V> positive) = delete;

/// Scores: a contiguous range or Eigen vector of an arithmetic type (float, double, integers).
template <class S>
concept ScoreSequence =
    ValueSequence<S> && std::is_arithmetic_v<value_type_of_t<S>> && !std::is_same_v<value_type_of_t<S>, long double>;

/// Sample weights: a contiguous range or Eigen vector of an arithmetic type, finite and ≥ 0.
template <class W>
concept WeightSequence = ValueSequence<W> && std::is_arithmetic_v<value_type_of_t<W>>;

/// Labels: bool or numeric 0/1 (−1/+1) values, or any label type through cairn::binary_labels.
template <class L>
concept LabelInput = detail::is_binary_labels<L>::value ||(ValueSequence<L>&& std::is_arithmetic_v<value_type_of_t<L>>);

}  // namespace cairn
