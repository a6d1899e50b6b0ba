// One-dimensional inputs (scores, labels, weights): any contiguous range or Eigen vector, seen as a span.
#pragma once

#include <concepts>
#include <cstddef>
#include <ranges>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

namespace detail {
template <class V>
concept eigen_vector_like = eigen_dense<V> &&(std::remove_cvref_t<V>::IsVectorAtCompileTime != 0);
}  // namespace detail

/// A one-dimensional sequence of values: a contiguous range or an Eigen vector (any storage).
template <class V>
concept ValueSequence = std::ranges::contiguous_range<const V> || detail::eigen_vector_like<V>;

/// Values held as a span; owns a copy only when the input has no contiguous storage (an Eigen
/// expression, a strided block). Keep the input alive while the view is in use.
template <class T>
class ValuesView {
 public:
  explicit ValuesView(std::span<const T> view) : view_(view) {}
  explicit ValuesView(std::vector<T> owned) : owned_(std::move(owned)), view_(owned_) {}
  ValuesView(const ValuesView&) = delete;
  ValuesView& operator=(const ValuesView&) = delete;

  [[nodiscard]] std::span<const T> span() const noexcept { return view_; }
  [[nodiscard]] std::size_t size() const noexcept { return view_.size(); }
  const T& operator[](std::size_t i) const noexcept { return view_[i]; }

 private:
  std::vector<T> owned_;
  std::span<const T> view_;
};

namespace detail {
template <class V>
struct value_type_of {
  using type = std::ranges::range_value_t<const V>;
};
template <eigen_vector_like V>
struct value_type_of<V> {
  using type = typename std::remove_cvref_t<V>::Scalar;
};
}  // namespace detail

/// The element type of a ValueSequence.
template <ValueSequence V>
using value_type_of_t = std::remove_cv_t<typename detail::value_type_of<V>::type>;

/// View `values` as a contiguous span, copying only when it has no unit-stride storage.
template <ValueSequence V>
ValuesView<value_type_of_t<V>> values_view(const V& values) {
  using T = value_type_of_t<V>;
  if constexpr (detail::eigen_vector_like<V>) {
    using D = std::remove_cvref_t<V>;
    if constexpr ((Eigen::internal::traits<D>::Flags & Eigen::DirectAccessBit) != 0) {
      if (values.innerStride() == 1)
        return ValuesView<T>(std::span<const T>(values.data(), static_cast<std::size_t>(values.size())));
    }
    std::vector<T> copy(static_cast<std::size_t>(values.size()));
    for (Eigen::Index i = 0; i < values.size(); ++i) copy[static_cast<std::size_t>(i)] = values.coeff(i);
    return ValuesView<T>(std::move(copy));
  } else {
    return ValuesView<T>(std::span<const T>(std::ranges::data(values), std::ranges::size(values)));
  }
}

}  // namespace cairn
