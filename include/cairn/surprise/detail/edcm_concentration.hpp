// The EDCM concentration equation of Elkan (2006, "Clustering documents with an exponential-family approximation
// of the Dirichlet compound multinomial distribution", §4): s·H(s) = Σ_d Σ_{k<n_d} s/(s+k) = U, solved by
// safeguarded Newton steps in log s over the distinct histogram lengths.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "cairn/core/math/special.hpp"

namespace cairn::detail {

/// `histograms` histograms of length `length` (a run of the length multiset).
struct LengthRun {
  std::uint64_t length = 0;
  std::uint64_t histograms = 0;
};

/// f(s, n) = Σ_{k<n} s/(s+k) and s·f′(s, n) = Σ_{k<n} s·k/(s+k)², the derivative in log s. O(min(n, 32)).
struct ConcentrationTerm {
  double value = 0;
  double log_derivative = 0;
};

inline ConcentrationTerm concentration_term(double s, std::uint64_t n) {
  ConcentrationTerm t;
  if (n == 0) return t;
  if (n <= digamma_difference_direct_terms) {
    for (std::uint64_t k = 0; k < n; ++k) {
      const double r = s / (s + static_cast<double>(k));
      t.value += r;
      t.log_derivative += r * (1.0 - r);  // s·k/(s+k)² = r(1 − r)
    }
    return t;
  }
  // Σ s/(s+k) = s(ψ(s+n) − ψ(s)); Σ s k/(s+k)² = Σ s/(s+k) − s² Σ 1/(s+k)² with Σ 1/(s+k)² = ψ′(s) − ψ′(s+n).
  // The derivative only steers Newton, so the cancellation in ψ′(s) − ψ′(s+n) for s ≫ n costs speed, not accuracy.
  t.value = s * digamma_difference(s, static_cast<std::size_t>(n));
  const double squares = trigamma(s) - trigamma(s + static_cast<double>(n));
  t.log_derivative = std::max(0.0, t.value - s * s * squares);
  return t;
}

/// concentration_term at one s for many lengths: the parts of f(s, n) that depend on s alone (the shift of s to at
/// least 12 in ψ(s + n) − ψ(s), ψ's asymptotic tail there, ψ′(s)) are computed once, so that each length n > 32
/// costs one log1p and two short series. term(n) equals concentration_term(s, n) bit for bit.
class ConcentrationPoint {
 public:
  explicit ConcentrationPoint(double s) : s_(s), shifted_(s) {
    if (!(s > 0 && std::isfinite(s))) return;  // term() then defers to concentration_term (which rejects such s)
    while (shifted_ < asymptotic_threshold) {  // as digamma_difference does for m > 32
      head_ += 1.0 / shifted_;
      shifted_ += 1.0;
      shift_ += 1.0;
    }
    tail_ = digamma_asymptotic_tail(shifted_);
    trigamma_s_ = trigamma(s);
    ready_ = true;
  }

  [[nodiscard]] ConcentrationTerm term(std::uint64_t n) const {
    if (n <= digamma_difference_direct_terms || !ready_) return concentration_term(s_, n);
    const double remaining = static_cast<double>(n) - shift_;
    const double end = shifted_ + remaining;
    const double tails = digamma_asymptotic_tail(end) - tail_;
    ConcentrationTerm t;
    t.value = s_ * (head_ + (std::log1p(remaining / shifted_) + tails));
    const double squares = trigamma_s_ - trigamma(s_ + static_cast<double>(n));
    t.log_derivative = std::max(0.0, t.value - s_ * s_ * squares);
    return t;
  }

 private:
  double s_;
  double shifted_;
  double head_ = 0.0;
  double shift_ = 0.0;
  double tail_ = 0.0;
  double trigamma_s_ = 0.0;
  bool ready_ = false;
};

/// F(s) = Σ_runs histograms · f(s, length), with its log-s derivative.
inline ConcentrationTerm concentration_sum(double s, std::span<const LengthRun> runs) {
  const ConcentrationPoint point(s);
  ConcentrationTerm total;
  for (const LengthRun& run : runs) {
    const ConcentrationTerm t = point.term(run.length);
    const auto m = static_cast<double>(run.histograms);
    total.value += m * t.value;
    total.log_derivative += m * t.log_derivative;
  }
  return total;
}

/// Where the solution of s·H(s) = U lies.
enum class ConcentrationBoundary {
  none,      ///< a finite s > 0 solves the equation
  zero,      ///< U ≤ D: every histogram holds one distinct word; the likelihood grows as s → 0
  infinite,  ///< U ≥ Σ n_d: no word repeats inside a histogram; the likelihood grows as s → ∞
};

struct ConcentrationSolution {
  double s = 0;
  ConcentrationBoundary boundary = ConcentrationBoundary::none;
  std::size_t iterations = 0;
  double last_change = 0;  ///< |Δ log s| of the last step
  bool converged = true;
};

/// Solves Σ_runs m·f(s, n) = target for s > 0. F rises from D (s → 0) to N = Σ m n (s → ∞), strictly when some
/// n ≥ 2, so a root exists iff D < target < N; the edges are reported, not iterated. Newton in u = log s keeps
/// to a bracket that every step narrows (bisection when a step would leave it). `start` > 0 is the first guess.
/// O(iterations · runs · 32).
/// `extra` adds one more run without copying the multiset (the posterior's new measurement; histograms = 0 for none).
/// `at_start`, when given, is concentration_sum(exp(log(start)), runs) — F over `runs` at the first iterate, which a
/// caller solving many times from one start has already (EdcmPlaceModel keeps it for its posterior solves); the
/// result is then the same as without it, one evaluation of F cheaper.
inline ConcentrationSolution solve_concentration(std::span<const LengthRun> runs, double target, double start = 1.0,
                                                 std::size_t max_iterations = 200, double tolerance = 1e-14,
                                                 LengthRun extra = {}, const ConcentrationTerm* at_start = nullptr) {
  ConcentrationSolution out;
  double histograms = static_cast<double>(extra.histograms);
  double tokens = static_cast<double>(extra.histograms) * static_cast<double>(extra.length);
  for (const LengthRun& run : runs) {
    histograms += static_cast<double>(run.histograms);
    tokens += static_cast<double>(run.histograms) * static_cast<double>(run.length);
  }
  // Relative slack for the edge tests: U and D are sums of integers (plus W·ε), exact in double below 2^53.
  if (!(target > histograms)) {
    out.s = 0.0;
    out.boundary = ConcentrationBoundary::zero;
    return out;
  }
  if (!(target < tokens)) {
    out.s = std::numeric_limits<double>::infinity();
    out.boundary = ConcentrationBoundary::infinite;
    return out;
  }
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double u = std::log(start > 0 && std::isfinite(start) ? start : 1.0);
  out.converged = false;
  for (std::size_t it = 1; it <= max_iterations; ++it) {
    out.iterations = it;
    ConcentrationTerm f = it == 1 && at_start != nullptr ? *at_start : concentration_sum(std::exp(u), runs);
    if (extra.histograms > 0) {
      const ConcentrationTerm e = concentration_term(std::exp(u), extra.length);
      f.value += static_cast<double>(extra.histograms) * e.value;
      f.log_derivative += static_cast<double>(extra.histograms) * e.log_derivative;
    }
    const double residual = f.value - target;
    if (residual == 0.0) {
      out.last_change = 0.0;
      out.converged = true;
      break;
    }
    if (residual < 0) {
      lo = u;
    } else {
      hi = u;
    }
    double next = f.log_derivative > 0 ? u - residual / f.log_derivative : std::numeric_limits<double>::quiet_NaN();
    // A Newton step below the tolerance is convergence even when it does not move u strictly inside the bracket:
    // at the root the residual is rounding noise, the step can be smaller than u's last bit (next == u, an endpoint
    // of the bracket), and treating that as "outside" would throw u away by e^4 and bisect back for ~40 steps.
    const double resolution = tolerance * std::max(1.0, std::fabs(u));
    if (std::fabs(next - u) <= resolution) {
      out.last_change = std::fabs(next - u);
      u = next;
      out.converged = true;
      break;
    }
    if (!(next > lo && next < hi)) {
      // Outside the bracket (or no slope): bisect when bracketed, else move out by a factor e^4 towards the root.
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {
        next = residual < 0 ? u + 4.0 : u - 4.0;
      }
    }
    out.last_change = std::fabs(next - u);
    u = next;
    if (out.last_change <= tolerance * std::max(1.0, std::fabs(u))) {
      out.converged = true;
      break;
    }
  }
  out.s = std::exp(u);
  return out;
}

/// The multiset of histogram lengths as sorted runs, with O(log runs) insertion and removal.
class LengthMultiset {
 public:
  void insert(std::uint64_t length, std::uint64_t count = 1) {
    auto it = std::lower_bound(runs_.begin(), runs_.end(), length,
                               [](const LengthRun& r, std::uint64_t n) { return r.length < n; });
    if (it != runs_.end() && it->length == length) {
      it->histograms += count;
    } else {
      runs_.insert(it, LengthRun{length, count});
    }
  }
  void clear() noexcept { runs_.clear(); }
  [[nodiscard]] std::span<const LengthRun> runs() const noexcept { return runs_; }

 private:
  std::vector<LengthRun> runs_;
};

}  // namespace cairn::detail
