// Point sets: one uniform view over Eigen matrices and expressions (rows = points), ranges of points,
// and ranges of arbitrary items paired with a user distance. Algorithms ask a view for n, d, a point,
// a coordinate and, when the storage allows, a data pointer with strides (selected at compile time).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <iterator>
#include <limits>
#include <ranges>
#include <string>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/point.hpp"

namespace cairn {

/// A non-owning view of n points of dimension d in memory: coordinate k of point i is at
/// data[i * point_stride + k * coordinate_stride]. Row-major matrices have coordinate_stride 1,
/// column-major ones point_stride 1.
template <detail::arithmetic T>
class StridedPoints {
 public:
  using scalar = T;
  using point_type = PointRef<T>;
  static constexpr bool strided = true;

  constexpr StridedPoints(const T* data, std::size_t size, std::size_t dimension, std::ptrdiff_t point_stride,
                          std::ptrdiff_t coordinate_stride) noexcept
      : data_(data),
        size_(size),
        dimension_(dimension),
        point_stride_(point_stride),
        coordinate_stride_(coordinate_stride) {}

  [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
  [[nodiscard]] constexpr std::size_t dimension() const noexcept { return dimension_; }
  [[nodiscard]] constexpr const T* data() const noexcept { return data_; }
  [[nodiscard]] constexpr std::ptrdiff_t point_stride() const noexcept { return point_stride_; }
  [[nodiscard]] constexpr std::ptrdiff_t coordinate_stride() const noexcept { return coordinate_stride_; }
  [[nodiscard]] constexpr T coordinate(std::size_t i, std::size_t k) const noexcept {
    return data_[static_cast<std::ptrdiff_t>(i) * point_stride_ + static_cast<std::ptrdiff_t>(k) * coordinate_stride_];
  }
  [[nodiscard]] constexpr PointRef<T> point(std::size_t i) const noexcept {
    return {data_ + static_cast<std::ptrdiff_t>(i) * point_stride_, coordinate_stride_, dimension_};
  }

 private:
  const T* data_;
  std::size_t size_;
  std::size_t dimension_;
  std::ptrdiff_t point_stride_;
  std::ptrdiff_t coordinate_stride_;
};

/// An Eigen expression without direct storage, evaluated once into a row-major matrix that the view owns.
template <detail::arithmetic T>
class EvaluatedPoints {
 public:
  using scalar = T;
  using point_type = PointRef<T>;
  static constexpr bool strided = true;
  using matrix_type = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  template <class Derived>
  explicit EvaluatedPoints(const Eigen::DenseBase<Derived>& expression) : matrix_(expression) {}

  [[nodiscard]] std::size_t size() const noexcept { return static_cast<std::size_t>(matrix_.rows()); }
  [[nodiscard]] std::size_t dimension() const noexcept { return static_cast<std::size_t>(matrix_.cols()); }
  [[nodiscard]] const T* data() const noexcept { return matrix_.data(); }
  [[nodiscard]] std::ptrdiff_t point_stride() const noexcept { return static_cast<std::ptrdiff_t>(matrix_.cols()); }
  [[nodiscard]] static constexpr std::ptrdiff_t coordinate_stride() noexcept { return 1; }
  [[nodiscard]] T coordinate(std::size_t i, std::size_t k) const noexcept {
    return matrix_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
  }
  [[nodiscard]] PointRef<T> point(std::size_t i) const noexcept {
    return {data() + static_cast<std::ptrdiff_t>(i) * point_stride(), 1, dimension()};
  }

 private:
  matrix_type matrix_;
};

/// A non-owning view of a random-access range. Its points are the range's elements (const P&), so a user
/// distance on P applies directly. When P is a Point the view also has dimension() and coordinate(); when
/// P is a PackedPoint in a contiguous range it also exposes strided storage for the fast kernels.
template <std::ranges::random_access_range R>
class RangePoints {
 public:
  using point_type = std::ranges::range_value_t<R>;
  static constexpr bool strided = std::ranges::contiguous_range<R> && PackedPoint<point_type>;

  explicit constexpr RangePoints(const R& range) noexcept : range_(&range) {}

  [[nodiscard]] constexpr std::size_t size() const { return static_cast<std::size_t>(std::ranges::size(*range_)); }
  [[nodiscard]] constexpr const point_type& point(std::size_t i) const {
    return std::ranges::begin(*range_)[static_cast<std::ranges::range_difference_t<R>>(i)];
  }
  /// Dimension of the points (of the first point when the dimension is dynamic; validate_points checks the rest).
  [[nodiscard]] constexpr std::size_t dimension() const requires Point<point_type> {
    if constexpr (static_dimension_v<point_type> != dynamic_dimension) {
      return static_dimension_v<point_type>;
    } else {
      return size() == 0 ? 0 : cairn::dimension(point(0));
    }
  }
  [[nodiscard]] constexpr auto coordinate(std::size_t i, std::size_t k) const requires Point<point_type> {
    return cairn::coordinate(point(i), k);
  }
  [[nodiscard]] const auto* data() const requires strided {
    return point_traits<point_type>::data(*std::ranges::data(*range_));
  }
  [[nodiscard]] static constexpr std::ptrdiff_t point_stride() noexcept requires strided {
    return static_cast<std::ptrdiff_t>(static_dimension_v<point_type>);
  }
  [[nodiscard]] static constexpr std::ptrdiff_t coordinate_stride() noexcept requires strided { return 1; }

 private:
  const R* range_;
};

namespace detail {
// Any Eigen dense object. Tested by conversion to DenseBase<D>* for some D, because derived expression types
// (VectorBlock, the result of head() and segment()) derive from DenseBase of their base class, not of themselves.
template <class D>
std::true_type eigen_dense_test(const Eigen::DenseBase<D>*);
std::false_type eigen_dense_test(...);
template <class T>
concept eigen_dense = decltype(eigen_dense_test(std::declval<const std::remove_cvref_t<T>*>()))::value;

template <class T>
concept eigen_direct_access = eigen_dense<T> &&
    ((Eigen::internal::traits<std::remove_cvref_t<T>>::Flags & Eigen::DirectAccessBit) != 0);

template <class T>
struct is_point_view : std::false_type {};
template <class T>
struct is_point_view<StridedPoints<T>> : std::true_type {};
template <class T>
struct is_point_view<EvaluatedPoints<T>> : std::true_type {};
template <class R>
struct is_point_view<RangePoints<R>> : std::true_type {};
}  // namespace detail

/// The view of a point set:
/// - an Eigen matrix, map, block or Ref with storage → StridedPoints (no copy; rows are points);
/// - any other Eigen expression → EvaluatedPoints (evaluated once);
/// - a random-access range → RangePoints (no copy);
/// - a view → itself.
template <class S>
requires detail::eigen_direct_access<S>
auto points(const S& matrix) {
  using T = typename S::Scalar;
  return StridedPoints<T>(matrix.data(), static_cast<std::size_t>(matrix.rows()),
                          static_cast<std::size_t>(matrix.cols()), static_cast<std::ptrdiff_t>(matrix.rowStride()),
                          static_cast<std::ptrdiff_t>(matrix.colStride()));
}

template <class S>
requires(detail::eigen_dense<S> && !detail::eigen_direct_access<S>) auto points(const S& expression) {
  return EvaluatedPoints<typename S::Scalar>(expression);
}

template <class S>
requires(!detail::eigen_dense<S> && !detail::is_point_view<S>::value && std::ranges::random_access_range<const S> &&
         std::ranges::sized_range<const S>) auto points(const S& range) {
  return RangePoints<S>(range);
}

template <class S>
requires detail::is_point_view<S>::value const S& points(const S& view) { return view; }

// ---- concepts ------------------------------------------------------------------------------------

/// Anything cairn::points accepts: it has a size and indexed points.
template <class S>
concept PointSet = requires(const S& s) {
  { cairn::points(s).size() } -> std::convertible_to<std::size_t>;
  cairn::points(s).point(std::size_t{});
};

template <PointSet S>
using point_view_t = std::remove_cvref_t<decltype(cairn::points(std::declval<const S&>()))>;

template <PointSet S>
using point_set_point_t = typename point_view_t<S>::point_type;

/// A point set whose points have coordinates (a dimension and coordinate(i, k)).
template <class S>
concept CoordinatePointSet = PointSet<S> && Point<point_set_point_t<S>>;

/// A point set with floating-point coordinates in strided storage: fast kernels apply.
template <class S>
concept StridedPointSet = CoordinatePointSet<S> && point_view_t<S>::strided &&
    std::floating_point<std::remove_cvref_t<decltype(*cairn::points(std::declval<const S&>()).data())>>;

template <CoordinatePointSet S>
using point_set_scalar_t = point_scalar_t<point_set_point_t<S>>;

// ---- validation ----------------------------------------------------------------------------------

namespace detail {

/// True when every coordinate of points i0 … i1−1 is finite. Branch-free over the rows, so the loop vectorises
/// (contiguous storage is read as one flat array); the caller finds the bad coordinate only when this fails.
template <class View>
bool coordinates_finite(const View& view, std::size_t i0, std::size_t i1, std::size_t d) noexcept {
  using T = std::remove_cvref_t<decltype(view.coordinate(0, 0))>;
  constexpr T largest = std::numeric_limits<T>::max();
  unsigned bad = 0;  // |v| <= largest is false for ±inf and NaN
  if constexpr (requires { requires View::strided; }) {
    if (view.coordinate_stride() == 1 && view.point_stride() == static_cast<std::ptrdiff_t>(d)) {
      const T* p = view.data() + i0 * d;
      const std::size_t count = (i1 - i0) * d;
      for (std::size_t e = 0; e < count; ++e) bad |= !(std::fabs(p[e]) <= largest);
      return bad == 0;
    }
  }
  for (std::size_t i = i0; i < i1; ++i)
    for (std::size_t k = 0; k < d; ++k) bad |= !(std::fabs(view.coordinate(i, k)) <= largest);
  return bad == 0;
}

/// Checks a point set at an algorithm's entry: at least `min_size` points, the same dimension for every
/// point (≥ 1), and finite coordinates. Names the first bad point and coordinate.
template <class View>
void validate_points(std::string_view function, std::string_view argument, const View& view, std::size_t min_size = 1) {
  const std::size_t n = view.size();
  if (n < min_size) {
    throw_invalid(function, std::string(argument) + ".size()", n,
                  "needs at least " + std::to_string(min_size) + " point" + (min_size == 1 ? "" : "s"));
  }
  if constexpr (Point<typename View::point_type>) {
    const std::size_t d = view.dimension();
    if (d == 0) throw_invalid(function, std::string(argument) + " dimension", d, "must be at least 1");
    if constexpr (requires { view.point(0).size; } ||
                  static_dimension_v<typename View::point_type> == dynamic_dimension) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t di = cairn::dimension(view.point(i));
        if (di != d) {
          throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "] dimension", di,
                        "must equal the first point's dimension " + std::to_string(d));
        }
      }
    }
    if constexpr (std::floating_point<point_scalar_t<typename View::point_type>>) {
      constexpr std::size_t chunk = 64;  // rows checked per branch
      for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
        const std::size_t i1 = std::min(n, i0 + chunk);
        if (coordinates_finite(view, i0, i1, d)) continue;
        for (std::size_t i = i0; i < i1; ++i) {
          for (std::size_t k = 0; k < d; ++k) {
            const auto v = view.coordinate(i, k);
            if (!std::isfinite(v)) {
              throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                            v, "must be finite");
            }
          }
        }
      }
    }
  }
}
}  // namespace detail

}  // namespace cairn
