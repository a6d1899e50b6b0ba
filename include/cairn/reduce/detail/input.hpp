// The data matrix of a reduction: any cairn point set (an Eigen matrix or expression with rows as points, a range
// of points, an adapted user type) validated once and copied into a column-major double matrix.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "cairn/core/detail/magnitude.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/point_set.hpp"

namespace cairn::detail {

/// Checks `x` (at least `min_points` points, one dimension ≥ 1, finite coordinates; the message names `function`
/// and `argument`) and returns it as an n × d double matrix. O(n·d).
template <CoordinatePointSet S>
Eigen::MatrixXd reduction_matrix(std::string_view function, std::string_view argument, const S& x,
                                 std::size_t min_points) {
  const auto view = cairn::points(x);
  validate_points(function, argument, view, min_points);
  require_squarable_coordinates(function, argument, view);  // covariances are sums of squares
  const auto n = static_cast<Eigen::Index>(view.size());
  const auto d = static_cast<Eigen::Index>(view.dimension());
  if constexpr (eigen_dense<S>) {
    return x.template cast<double>();
  } else {
    Eigen::MatrixXd m(n, d);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < d; ++k)
        m(i, k) = static_cast<double>(view.coordinate(static_cast<std::size_t>(i), static_cast<std::size_t>(k)));
    return m;
  }
}

/// Checks that a matrix given to transform / inverse_transform has `columns` columns and finite entries.
template <class Derived>
void require_reduction_columns(std::string_view function, std::string_view argument,
                               const Eigen::MatrixBase<Derived>& x, Eigen::Index columns, std::string_view what) {
  if (x.cols() != columns) {
    throw_invalid(function, std::string(argument) + ".cols()", x.cols(),
                  "must equal " + std::string(what) + " = " + std::to_string(columns));
  }
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      const auto v = x.coeff(i, k);
      if (!std::isfinite(static_cast<double>(v))) {
        throw_invalid(function, std::string(argument) + "[" + std::to_string(i) + "][" + std::to_string(k) + "]", v,
                      "must be finite");
      }
    }
  }
}

/// Flips the sign of each column k of `basis` (d × c, one component per column) so that the score column
/// scores.col(k) has its largest absolute entry positive (scikit-learn's svd_flip with u_based_decision; the first
/// such entry on ties). `scores` is n × c and is flipped with it.
inline void flip_by_scores(Eigen::MatrixXd& basis, Eigen::MatrixXd& scores) {
  for (Eigen::Index k = 0; k < basis.cols(); ++k) {
    Eigen::Index at = 0;
    double largest = -1.0;
    for (Eigen::Index i = 0; i < scores.rows(); ++i) {
      const double a = std::abs(scores(i, k));
      if (a > largest) {
        largest = a;
        at = i;
      }
    }
    if (scores.rows() > 0 && scores(at, k) < 0.0) {
      basis.col(k) = -basis.col(k);
      scores.col(k) = -scores.col(k);
    }
  }
}

}  // namespace cairn::detail
