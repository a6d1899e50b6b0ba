// Metrics as function objects over cairn points: Euclidean, squared Euclidean, L1, cosine, and Hamming on
// bit-packed 64-bit words. Any callable double(const P&, const P&) is a metric too (stateful allowed).
// detail::check_point_set is the compile-time check of a (point set, metric) pair at an algorithm's entry.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <type_traits>

#include "cairn/core/error.hpp"
#include "cairn/core/point.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn {

/// A distance between two P: callable on (const P&, const P&) and convertible to double.
template <class M, class P>
concept MetricFor = std::copy_constructible<M> && std::invocable<const M&, const P&, const P&> &&
                    std::convertible_to < std::invoke_result_t<const M&, const P&, const P&>,
double > ;

namespace detail {
/// Accumulation type: the points' own floating type (float stays float, as in the fast kernels), double otherwise.
template <class A, class B>
using accumulate_t =
    std::conditional_t<std::is_floating_point_v<std::common_type_t<point_scalar_t<A>, point_scalar_t<B>>>,
                       std::common_type_t<point_scalar_t<A>, point_scalar_t<B>>, double>;

template <class A, class B>
std::size_t checked_dimension(const A& a, const B& b, const char* metric) {
  const std::size_t d = cairn::dimension(a);
  if (cairn::dimension(b) != d) {
    throw_invalid(metric, "b dimension", cairn::dimension(b), "must equal a's dimension " + std::to_string(d));
  }
  return d;
}
}  // namespace detail

/// Squared Euclidean distance Σ (a_k − b_k)². Not a metric in the strict sense, but order-preserving.
struct SquaredEuclidean {
  template <Point A, Point B>
  double operator()(const A& a, const B& b) const {
    using T = detail::accumulate_t<A, B>;
    const std::size_t d = detail::checked_dimension(a, b, "cairn::SquaredEuclidean");
    T sum = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const T diff = static_cast<T>(coordinate(a, k)) - static_cast<T>(coordinate(b, k));
      sum += diff * diff;
    }
    return static_cast<double>(sum);
  }
};

/// Euclidean distance √Σ (a_k − b_k)². The fast kernels recognise this type.
struct Euclidean {
  template <Point A, Point B>
  double operator()(const A& a, const B& b) const {
    using T = detail::accumulate_t<A, B>;
    const std::size_t d = detail::checked_dimension(a, b, "cairn::Euclidean");
    T sum = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const T diff = static_cast<T>(coordinate(a, k)) - static_cast<T>(coordinate(b, k));
      sum += diff * diff;
    }
    return static_cast<double>(std::sqrt(sum));
  }
};

/// L1 (Manhattan) distance Σ |a_k − b_k|.
struct L1 {
  template <Point A, Point B>
  double operator()(const A& a, const B& b) const {
    using T = detail::accumulate_t<A, B>;
    const std::size_t d = detail::checked_dimension(a, b, "cairn::L1");
    T sum = 0;
    for (std::size_t k = 0; k < d; ++k) {
      sum += std::abs(static_cast<T>(coordinate(a, k)) - static_cast<T>(coordinate(b, k)));
    }
    return static_cast<double>(sum);
  }
};

/// Cosine distance 1 − a·b / (‖a‖‖b‖), in [0, 2]. Throws cairn::invalid_input for a zero vector,
/// where the angle is undefined.
struct Cosine {
  template <Point A, Point B>
  double operator()(const A& a, const B& b) const {
    const std::size_t d = detail::checked_dimension(a, b, "cairn::Cosine");
    double dot = 0, na = 0, nb = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const auto x = static_cast<double>(coordinate(a, k));
      const auto y = static_cast<double>(coordinate(b, k));
      dot += x * y;
      na += x * x;
      nb += y * y;
    }
    if (na == 0.0) detail::throw_invalid("cairn::Cosine", "a", "is the zero vector: the angle is undefined");
    if (nb == 0.0) detail::throw_invalid("cairn::Cosine", "b", "is the zero vector: the angle is undefined");
    const double c = dot / std::sqrt(na * nb);
    return 1.0 - std::clamp(c, -1.0, 1.0);
  }
};

/// Hamming distance between bit strings packed into unsigned 64-bit words (std::array<std::uint64_t, W>,
/// std::vector<std::uint64_t>, …): the number of differing bits.
struct Hamming {
  template <Point A, Point B>
  requires std::same_as<point_scalar_t<A>, std::uint64_t> && std::same_as<point_scalar_t<B>, std::uint64_t>
  double operator()(const A& a, const B& b) const { return static_cast<double>(bits(a, b)); }
  /// The same count as an integer.
  template <Point A, Point B>
  requires std::same_as<point_scalar_t<A>, std::uint64_t> && std::same_as<point_scalar_t<B>, std::uint64_t>
  static std::size_t bits(const A& a, const B& b) {
    const std::size_t words = detail::checked_dimension(a, b, "cairn::Hamming");
    std::size_t count = 0;
    for (std::size_t k = 0; k < words; ++k)
      count += static_cast<std::size_t>(std::popcount(coordinate(a, k) ^ coordinate(b, k)));
    return count;
  }
};

// ---- compile-time check at an algorithm's entry -------------------------------------------------------

namespace detail {

template <class...>
inline constexpr bool always_false = false;

/// The one compile-time check of an algorithm's (points, metric) arguments. True when S is a cairn::PointSet whose
/// point type the metric can measure; otherwise exactly one static_assert fails, and its message names the missing
/// requirement (the compiler's "required from" note names S and Metric):
///   - S is not a point set at all;
///   - the points are not cairn points (no point_traits) and the metric is not callable on them — the usual case
///     being a user type passed with the default cairn::Euclidean;
///   - the points are cairn points but the metric is not callable as double(const P&, const P&).
/// An entry point uses it so that nothing else is instantiated after a failure, which keeps the diagnostic to
/// that one message:
///   template <class S, class Metric = Euclidean>
///   Result algorithm(const S& points, Metric metric = {}) {
///     if constexpr (detail::check_point_set<S, Metric>()) { …the algorithm… }
///   }
/// (an entry point constrained by `requires` instead reports "no matching function" with every candidate listed).
/// constexpr, no run-time cost.
template <class S, class Metric>
constexpr bool check_point_set() {
  if constexpr (!PointSet<S>) {
    static_assert(always_false<S, Metric>,
                  "cairn: the points argument is not a cairn point set. Pass an Eigen matrix or expression (one "
                  "point per row), a random-access sized range of points (std::vector<P>, std::span<const P>, ...), "
                  "or a cairn point view (cairn::StridedPoints, ...)");
    return false;
  } else if constexpr (MetricFor<Metric, point_set_point_t<S>>) {
    return true;
  } else if constexpr (!Point<point_set_point_t<S>>) {
    static_assert(always_false<S, Metric>,
                  "cairn: the point type is not a cairn point, and the metric cannot measure it. Either make it a "
                  "point (CAIRN_REGISTER_POINT, CAIRN_REGISTER_PACKED_POINT, CAIRN_REGISTER_POINT_ARRAY, a "
                  "cairn::point_traits specialisation, or cairn_dimension/cairn_coordinate found by ADL; see "
                  "docs/concepts.md), or pass a metric callable as double(const P&, const P&) on it");
    return false;
  } else {
    static_assert(always_false<S, Metric>,
                  "cairn: the metric cannot measure these points. A metric must be copy-constructible and callable "
                  "on two points of the set as double(const P&, const P&)");
    return false;
  }
}

}  // namespace detail

}  // namespace cairn
