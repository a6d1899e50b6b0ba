// FastICA (Hyvärinen 1999, "Fast and robust fixed-point algorithms for independent component analysis", IEEE Trans.
// Neural Networks 10(3)): independent components of data whitened by PCA, with the logcosh, exp and cube contrasts,
// by deflation or symmetric (parallel) orthogonalisation; fewer components than dimensions reduce the data.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/core/random.hpp"
#include "cairn/reduce/detail/fastica_iteration.hpp"
#include "cairn/reduce/detail/input.hpp"

namespace cairn {

/// The contrast G whose non-Gaussianity FastICA maximises (Hyvärinen 1999, eqs. 8–10); g = G' is what it evaluates.
enum class IcaContrast {
  logcosh,  ///< G(u) = log cosh(αu)/α, g(u) = tanh(αu): a good general-purpose choice (the default)
  exp,      ///< G(u) = −exp(−u²/2), g(u) = u·exp(−u²/2): robust, for super-Gaussian sources
  cube,     ///< G(u) = u⁴/4, g(u) = u³ (kurtosis): fast, sensitive to outliers
};

/// How the components are kept apart.
enum class IcaAlgorithm {
  symmetric,  ///< all components at once, W ← (WWᵀ)^(−1/2)W after each step (scikit-learn's "parallel"; the default)
  deflation,  ///< one component after another, each made orthogonal to the previous ones (Gram–Schmidt)
};

/// The scale of the sources that transform returns.
enum class IcaWhitening {
  unit_variance,       ///< each source scaled to unit variance over the fitted data (scikit-learn's "unit-variance")
  arbitrary_variance,  ///< no rescaling after the iteration (scikit-learn's "arbitrary-variance": variance 1/n)
};

/// Options of fit_fastica (defaults are scikit-learn's, with whiten="unit-variance").
struct FastIcaOptions {
  std::size_t components = 0;  ///< c; 0 = min(n, d). Must be ≤ min(n, d).
  IcaAlgorithm algorithm = IcaAlgorithm::symmetric;
  IcaContrast contrast = IcaContrast::logcosh;
  double alpha = 1.0;  ///< α of the logcosh contrast, in [1, 2]
  IcaWhitening whitening = IcaWhitening::unit_variance;
  std::size_t max_iterations = 200;  ///< per run (symmetric) or per component (deflation); ≥ 1
  /// Converged when max_k | |⟨w_k(new), w_k(old)⟩| − 1 | < tolerance (scikit-learn's tol). ≥ 0.
  double tolerance = 1e-4;
  std::uint64_t seed = 0;  ///< the initial W is c × c standard normal draws from cairn::Rng(seed), row by row
  /// A user initial W (c × c, scikit-learn's w_init); replaces the seeded draw.
  std::optional<Eigen::MatrixXd> initial_unmixing{};
  /// A whitened direction with variance ≤ whiten_tolerance × the largest is an error (rank-deficient data).
  double whiten_tolerance = 1e-10;
  Threads threads{};  ///< for the per-iteration products (results do not depend on it)
};

/// A fitted FastICA model (scikit-learn's attribute names). c components of d-dimensional data: the sources of a
/// point x are s = components·(x − mean), and x ≈ mixing·s + mean.
struct FastIca {
  Eigen::RowVectorXd mean;    ///< 1 × d
  Eigen::MatrixXd whitening;  ///< c × d, K: the PCA whitening (scikit-learn's whitening_); K(x − mean)·√n is white
  Eigen::MatrixXd unmixing;   ///< c × c, W: the rotation found in the whitened space (scaled for unit variance)
  Eigen::MatrixXd components;  ///< c × d, W·K: the unmixing matrix of the data (scikit-learn's components_)
  Eigen::MatrixXd mixing;      ///< d × c, the pseudo-inverse of components (scikit-learn's mixing_)
  std::size_t iterations = 0;  ///< iterations run (deflation: the most any component took)
  bool converged = false;      ///< every component reached the tolerance within max_iterations
  double last_change = 0.0;    ///< the convergence measure at the last iteration (deflation: the largest)
  std::vector<std::size_t> component_iterations;  ///< deflation: iterations per component; symmetric: {iterations}
  std::size_t samples = 0;

  [[nodiscard]] Eigen::Index component_count() const noexcept { return components.rows(); }
  [[nodiscard]] Eigen::Index dimension() const noexcept { return components.cols(); }

  /// The sources of the rows of `x` (m × d): (x − mean)·componentsᵀ, m × c. O(m·d·c). Throws cairn::invalid_input
  /// when x has another number of columns than d or a non-finite entry. Thread safety: const.
  template <class Derived>
  [[nodiscard]] Eigen::MatrixXd transform(const Eigen::MatrixBase<Derived>& x) const {
    detail::require_reduction_columns("cairn::FastIca::transform", "x", x, dimension(), "the fitted dimension");
    return (x.template cast<double>().rowwise() - mean) * components.transpose();
  }

  /// Back to the data space: s·mixingᵀ + mean (m × c → m × d). O(m·d·c). Throws cairn::invalid_input when s has
  /// another number of columns than c or a non-finite entry.
  template <class Derived>
  [[nodiscard]] Eigen::MatrixXd inverse_transform(const Eigen::MatrixBase<Derived>& s) const {
    detail::require_reduction_columns("cairn::FastIca::inverse_transform", "s", s, component_count(),
                                      "the number of components");
    Eigen::MatrixXd x = s.template cast<double>() * mixing.transpose();
    x.rowwise() += mean;
    return x;
  }
};

namespace detail {

/// (W Wᵀ)^(−1/2) W: the nearest orthonormal rows to W (symmetric decorrelation). False when W is singular.
inline bool symmetric_decorrelation(Eigen::MatrixXd& w) {
  const Eigen::MatrixXd gram = w * w.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const Eigen::VectorXd& s = eigen.eigenvalues();
  if (!(s.minCoeff() > std::numeric_limits<double>::epsilon() * s.maxCoeff() * static_cast<double>(w.rows())))
    return false;
  const Eigen::MatrixXd& u = eigen.eigenvectors();
  w = (u * s.cwiseSqrt().cwiseInverse().asDiagonal() * u.transpose() * w).eval();
  return true;
}

inline IcaNonlinearity nonlinearity_of(IcaContrast contrast) {
  switch (contrast) {
    case IcaContrast::exp:
      return IcaNonlinearity::exp;
    case IcaContrast::cube:
      return IcaNonlinearity::cube;
    case IcaContrast::logcosh:
      break;
  }
  return IcaNonlinearity::logcosh;
}

}  // namespace detail

/// Fits FastICA to the points of `x` (rows are points: an Eigen matrix or expression of float or double, or any
/// cairn point set with coordinates). Computation is in double.
///
/// Steps: centre; whiten by PCA onto the c leading directions (the covariance's eigenvectors, each signed so that
/// its first coordinate is ≥ 0, as scikit-learn does), Z = K(x − mean)·√n with unit variance (divisor n); iterate
/// W ← E{z g(Wz)ᵀ}… (Hyvärinen 1999, eq. 20) from the initial W, orthogonalised by options.algorithm, until the
/// change is below options.tolerance or options.max_iterations is reached; then scale the sources
/// (options.whitening). The same data, options and initial W give scikit-learn's FastICA result (1.2.1, with
/// whiten="unit-variance") up to rounding; a run that stops at max_iterations has converged = false.
///
/// Sources come back in no particular order and with arbitrary sign (ICA's ambiguity): compare up to both.
/// Complexity: O(n·d² + d³) to whiten, then O(n·c²) per iteration (two products and n·c evaluations of g);
/// O(n·(d + 2c)) memory. Parallel over blocks of 1024 samples on the core pool; results are bit-identical for any
/// thread count. Preconditions: n ≥ 2, finite coordinates, 1 ≤ c ≤ min(n, d).
/// Throws cairn::invalid_input for fewer than 2 points, a non-finite coordinate, too many components, α outside
/// [1, 2], max_iterations = 0, a negative or non-finite tolerance, an initial W of the wrong size, non-finite or
/// singular, and data of lower rank than c (a whitened direction of near-zero variance, named with the rank).
/// Thread safety: reentrant.
template <CoordinatePointSet S>
[[nodiscard]] FastIca fit_fastica(const S& x, const FastIcaOptions& options = {}) {
  constexpr std::string_view function = "cairn::fit_fastica";
  Eigen::MatrixXd centred = detail::reduction_matrix(function, "x", x, 2);
  const Eigen::Index n = centred.rows();
  const Eigen::Index d = centred.cols();
  const Eigen::Index rank_limit = std::min(n, d);
  if (options.components > static_cast<std::size_t>(rank_limit)) {
    detail::throw_invalid(function, "options.components", options.components,
                          "must be <= min(n, d) = " + std::to_string(rank_limit) + " (n = " + std::to_string(n) +
                              " points of dimension d = " + std::to_string(d) + ")");
  }
  const Eigen::Index c = options.components == 0 ? rank_limit : static_cast<Eigen::Index>(options.components);
  if (!(options.alpha >= 1.0 && options.alpha <= 2.0))
    detail::throw_invalid(function, "options.alpha", options.alpha, "must be in [1, 2]");
  if (options.max_iterations == 0)
    detail::throw_invalid(function, "options.max_iterations", options.max_iterations, "must be >= 1");
  if (!(options.tolerance >= 0.0 && std::isfinite(options.tolerance)))
    detail::throw_invalid(function, "options.tolerance", options.tolerance, "must be finite and >= 0");
  if (!(options.whiten_tolerance >= 0.0 && std::isfinite(options.whiten_tolerance)))
    detail::throw_invalid(function, "options.whiten_tolerance", options.whiten_tolerance, "must be finite and >= 0");
  Eigen::MatrixXd w_init(c, c);
  if (options.initial_unmixing) {
    const Eigen::MatrixXd& given = *options.initial_unmixing;
    if (given.rows() != c || given.cols() != c) {
      detail::throw_invalid(function, "options.initial_unmixing",
                            std::to_string(given.rows()) + " x " + std::to_string(given.cols()),
                            "must be c x c = " + std::to_string(c) + " x " + std::to_string(c));
    }
    detail::require_reduction_columns(function, "options.initial_unmixing", given, c, "c");
    w_init = given;
  } else {
    Rng rng(options.seed);
    for (Eigen::Index i = 0; i < c; ++i)
      for (Eigen::Index j = 0; j < c; ++j) w_init(i, j) = standard_normal(rng);
  }
  const int threads = options.threads.count;
  if (threads < 0) detail::throw_invalid(function, "options.threads.count", threads, "must be >= 0");

  FastIca model;
  model.samples = static_cast<std::size_t>(n);
  model.mean = centred.colwise().mean();
  centred.rowwise() -= model.mean;

  // Whitening: K = (u / √λ)ᵀ for the c leading eigenpairs of XcᵀXc (λ = squared singular values of Xc).
  {
    Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(d, d);
    scatter.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scatter.selfadjointView<Eigen::Lower>());
    const double largest = std::max(0.0, eigen.eigenvalues()(d - 1));
    model.whitening.resize(c, d);
    for (Eigen::Index k = 0; k < c; ++k) {
      const double lambda = eigen.eigenvalues()(d - 1 - k);
      if (!(lambda > options.whiten_tolerance * largest) || largest == 0.0) {
        const double variance = std::max(0.0, lambda) / static_cast<double>(n);
        detail::throw_invalid(
            function, "x",
            "whitened direction " + std::to_string(k) + " has variance " + detail::format_value(variance) +
                ", near zero (<= options.whiten_tolerance = " + detail::format_value(options.whiten_tolerance) +
                " times the largest variance " + detail::format_value(largest / static_cast<double>(n)) +
                "): the data has rank " + std::to_string(k) +
                " and whitening would divide by that variance; ask for "
                "at most " +
                std::to_string(k) + " components");
      }
      Eigen::VectorXd u = eigen.eigenvectors().col(d - 1 - k);
      if (u(0) < 0.0) u = -u;
      model.whitening.row(k) = u.transpose() / std::sqrt(lambda);
    }
  }
  const Eigen::MatrixXd z = (std::sqrt(static_cast<double>(n)) * model.whitening) * centred.transpose();  // c × n
  centred.resize(0, 0);

  const auto kind = detail::nonlinearity_of(options.contrast);
  detail::FasticaScratch scratch;
  Eigen::MatrixXd gz;
  Eigen::VectorXd dg;
  Eigen::MatrixXd w(c, c);
  if (options.algorithm == IcaAlgorithm::symmetric) {
    w = w_init;
    if (!detail::symmetric_decorrelation(w))
      detail::throw_invalid(function, "options.initial_unmixing", "is singular (W Wᵀ has a zero eigenvalue)");
    Eigen::MatrixXd next(c, c);
    double change = std::numeric_limits<double>::infinity();
    std::size_t iteration = 0;
    while (iteration < options.max_iterations) {
      detail::fastica_expectations(w, z, kind, options.alpha, scratch, gz, dg, threads);
      next = gz - dg.asDiagonal() * w;
      if (!detail::symmetric_decorrelation(next)) {
        detail::throw_invalid(function, "x",
                              "the FastICA update became singular at iteration " + std::to_string(iteration + 1) +
                                  " (the data may be Gaussian along some whitened direction)");
      }
      change = ((next.cwiseProduct(w).rowwise().sum().cwiseAbs().array() - 1.0).abs()).maxCoeff();
      w = next;
      ++iteration;
      if (change < options.tolerance) break;
    }
    model.iterations = iteration;
    model.component_iterations = {iteration};
    model.converged = change < options.tolerance;
    model.last_change = change;
  } else {
    w.setZero();
    model.converged = true;
    Eigen::MatrixXd row(1, c), next(1, c);
    for (Eigen::Index j = 0; j < c; ++j) {
      row = w_init.row(j);
      const double norm0 = row.norm();
      if (!(norm0 > 0.0))
        detail::throw_invalid(function, "options.initial_unmixing", "row " + std::to_string(j) + " is zero");
      row /= norm0;
      double change = std::numeric_limits<double>::infinity();
      std::size_t iteration = 0;
      while (iteration < options.max_iterations) {
        detail::fastica_expectations(row, z, kind, options.alpha, scratch, gz, dg, threads);
        next = gz - dg(0) * row;
        if (j > 0) next -= (next * w.topRows(j).transpose()) * w.topRows(j);  // Gram–Schmidt against earlier ones
        const double norm = next.norm();
        if (!(norm > 0.0 && std::isfinite(norm))) {
          detail::throw_invalid(function, "x",
                                "the FastICA update of component " + std::to_string(j) + " vanished at iteration " +
                                    std::to_string(iteration + 1) +
                                    " (the data may be Gaussian along the remaining directions)");
        }
        next /= norm;
        change = std::abs(std::abs(next.cwiseProduct(row).sum()) - 1.0);
        row = next;
        ++iteration;
        if (change < options.tolerance) break;
      }
      w.row(j) = row;
      model.component_iterations.push_back(iteration);
      model.iterations = std::max(model.iterations, iteration);
      model.converged = model.converged && change < options.tolerance;
      model.last_change = std::max(model.last_change, change);
    }
  }

  if (options.whitening == IcaWhitening::unit_variance) {
    // Sources S = W·K·Xcᵀ = W·Z/√n; divide each row of W by its source's standard deviation (divisor n).
    const Eigen::MatrixXd sources = (w * z) / std::sqrt(static_cast<double>(n));
    for (Eigen::Index k = 0; k < c; ++k) {
      const double mu = sources.row(k).mean();
      const double sd = std::sqrt((sources.row(k).array() - mu).square().mean());
      w.row(k) /= sd;
    }
  }
  model.unmixing = w;
  model.components = w * model.whitening;
  model.mixing = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(model.components).pseudoInverse();
  return model;
}

}  // namespace cairn
