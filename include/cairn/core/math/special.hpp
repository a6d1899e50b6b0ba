// Special functions on the positive reals: log-gamma, digamma ψ, trigamma ψ′, and the digamma difference
// ψ(α + m) − ψ(α) = Σ_{c<m} 1/(α + c) that maximum-likelihood fits of Dirichlet and Dirichlet-compound-multinomial
// models need (Minka 2000, "Estimating a Dirichlet distribution", eq. 9 and §3).
//
// Domain: every function here is defined for x > 0 (and α > 0) only. x ≤ 0 and NaN throw cairn::invalid_input
// (the poles of ψ and ψ′ are at 0, −1, −2, …, and Γ changes sign on the negative axis, so none of the models
// these serve ever evaluates there); +∞ is accepted (log_gamma(∞) = digamma(∞) = ∞, trigamma(∞) = 0).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "cairn/core/error.hpp"

namespace cairn {

namespace detail {

inline void require_positive_argument(const char* function, const char* argument, double x) {
  if (!(x > 0.0)) throw_invalid(function, argument, x, "must be > 0");
}

// Arguments at or above this use the asymptotic (Stirling-type) series directly; smaller ones are shifted up
// with the recurrences first. At 12 the first omitted term is below 5e−17 relative for both series.
inline constexpr double asymptotic_threshold = 12.0;

// ψ(y) − ln y for y ≥ asymptotic_threshold: −1/(2y) − Σ_{k=1..7} B_{2k} / (2k y^{2k}) (Abramowitz & Stegun 6.3.18).
inline double digamma_asymptotic_tail(double y) noexcept {
  const double r = 1.0 / y;
  const double r2 = r * r;
  const double series =
      r2 * (1.0 / 12 -
            r2 * (1.0 / 120 -
                  r2 * (1.0 / 252 - r2 * (1.0 / 240 - r2 * (1.0 / 132 - r2 * (691.0 / 32760 - r2 * (1.0 / 12)))))));
  return -0.5 * r - series;
}

// ψ′(y) for y ≥ asymptotic_threshold: 1/y + 1/(2y²) + Σ_{k=1..7} B_{2k} / y^{2k+1} (Abramowitz & Stegun 6.4.12).
inline double trigamma_asymptotic(double y) noexcept {
  const double r = 1.0 / y;
  const double r2 = r * r;
  const double series =
      r2 * r *
      (1.0 / 6 -
       r2 * (1.0 / 30 - r2 * (1.0 / 42 - r2 * (1.0 / 30 - r2 * (5.0 / 66 - r2 * (691.0 / 2730 - r2 * (7.0 / 6)))))));
  return r + 0.5 * r2 + series;
}

}  // namespace detail

/// ln Γ(x) for x > 0. On glibc and Apple systems through lgamma_r, which (unlike std::lgamma) does not write the
/// global `signgam` and so is safe to call from several threads; elsewhere through std::lgamma, which those C
/// libraries implement without shared state. Accuracy is the C library's (≤ 1 ulp on glibc away from the zeros at
/// x = 1 and x = 2, where the absolute error is ~1e−16).
/// O(1), thread-safe. Throws cairn::invalid_input when x ≤ 0 or x is NaN.
inline double log_gamma(double x) {
  detail::require_positive_argument("cairn::log_gamma", "x", x);
#if defined(__GLIBC__) || defined(__APPLE__)
  int sign = 0;
  return ::lgamma_r(x, &sign);
#else
  return std::lgamma(x);
#endif
}

/// Digamma ψ(x) = d/dx ln Γ(x) for x > 0: the recurrence ψ(x) = ψ(x + 1) − 1/x shifts x to at least 12, where the
/// asymptotic series (Abramowitz & Stegun 6.3.18, seven Bernoulli terms) is used. Relative error ~1e−15 (≤ 1e−14
/// in the tests against mpmath), except within ~1e−3 of ψ's one positive root x₀ ≈ 1.4616321, where the absolute
/// error ~2e−16 is what remains. ψ(1) = −γ, ψ(1/2) = −γ − 2 ln 2, ψ(∞) = ∞.
/// O(1) (at most 12 recurrence steps), thread-safe. Throws cairn::invalid_input when x ≤ 0 or x is NaN.
inline double digamma(double x) {
  detail::require_positive_argument("cairn::digamma", "x", x);
  if (std::isinf(x)) return x;
  double shift = 0.0;  // Σ 1/(x + c) over the recurrence steps, subtracted once at the end
  while (x < detail::asymptotic_threshold) {
    shift += 1.0 / x;
    x += 1.0;
  }
  return (std::log(x) + detail::digamma_asymptotic_tail(x)) - shift;
}

/// Trigamma ψ′(x) = d²/dx² ln Γ(x) for x > 0: the recurrence ψ′(x) = ψ′(x + 1) + 1/x² shifts x to at least 12,
/// where the asymptotic series (Abramowitz & Stegun 6.4.12, seven Bernoulli terms) is used. All terms are
/// positive, so the relative error is ~1e−15 everywhere. ψ′(1) = π²/6, ψ′(1/2) = π²/2, ψ′(∞) = 0; ψ′(x) overflows
/// to +∞ for x below ~1e−154, as 1/x² does.
/// O(1) (at most 12 recurrence steps), thread-safe. Throws cairn::invalid_input when x ≤ 0 or x is NaN.
inline double trigamma(double x) {
  detail::require_positive_argument("cairn::trigamma", "x", x);
  if (std::isinf(x)) return 0.0;
  double shift = 0.0;
  while (x < detail::asymptotic_threshold) {
    shift += 1.0 / (x * x);
    x += 1.0;
  }
  return detail::trigamma_asymptotic(x) + shift;
}

/// Sums up to this many terms exactly in digamma_difference; longer sums go through the asymptotic series.
inline constexpr std::size_t digamma_difference_direct_terms = 32;

/// ψ(α + m) − ψ(α) = Σ_{c=0}^{m−1} 1/(α + c), for α > 0 and a whole number m ≥ 0 (0 for m = 0): the count term of
/// the Dirichlet-compound-multinomial likelihood gradient (Minka 2000, §3). For m ≤ 32 the sum itself, in order;
/// beyond, α is shifted to at least 12 by summing the first terms, and the rest is
/// log1p(m′/α′) + tail(α′ + m′) − tail(α′) with the asymptotic tails of ψ, which keeps full relative accuracy even
/// when α ≫ m (where subtracting two digamma values would lose log10(α) digits). Relative error ≤ ~1e−15 on either
/// side; the two agree to ~1e−15 at the switch. Increasing in m, decreasing in α.
/// O(min(m, 32)) time, thread-safe. Throws cairn::invalid_input when α ≤ 0 or α is NaN or infinite.
inline double digamma_difference(double alpha, std::size_t m) {
  detail::require_positive_argument("cairn::digamma_difference", "alpha", alpha);
  if (std::isinf(alpha)) detail::throw_invalid("cairn::digamma_difference", "alpha", alpha, "must be finite");
  if (m <= digamma_difference_direct_terms) {
    double sum = 0.0;
    for (std::size_t c = 0; c < m; ++c) sum += 1.0 / (alpha + static_cast<double>(c));
    return sum;
  }
  double head = 0.0;
  double remaining = static_cast<double>(m);
  while (alpha < detail::asymptotic_threshold) {  // fewer than 12 steps, and m > 32, so remaining stays > 20
    head += 1.0 / alpha;
    alpha += 1.0;
    remaining -= 1.0;
  }
  const double end = alpha + remaining;
  const double tails = detail::digamma_asymptotic_tail(end) - detail::digamma_asymptotic_tail(alpha);
  return head + (std::log1p(remaining / alpha) + tails);
}

}  // namespace cairn
