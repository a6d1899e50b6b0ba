// Derivative-free minimisation of f: ℝᴺ → ℝ by the Nelder–Mead simplex method (Nelder & Mead 1965) with the
// dimension-adaptive coefficients of Gao & Han (2012), an optional box with clamping, a seeded Latin-hypercube
// initial design, seeded restarts and an evaluation cache. Works on piecewise-constant objectives too: ties are
// accepted, so that a simplex walks across plateaus instead of shrinking on them.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cairn/core/error.hpp"
#include "cairn/core/random.hpp"

namespace cairn {

/// Why a Nelder–Mead search stopped.
enum class NelderMeadStop {
  target_reached,   // the best value is at most options.target
  max_evaluations,  // options.max_evaluations evaluations were spent
  max_restarts,     // the first run and options.max_restarts restarts all ended (stall or collapse)
  no_new_points,    // options.max_idle_restarts runs in a row were answered from the cache alone
};

/// The name of a stop reason ("target_reached", ...).
[[nodiscard]] constexpr std::string_view to_string(NelderMeadStop stop) noexcept {
  switch (stop) {
    case NelderMeadStop::target_reached:
      return "target_reached";
    case NelderMeadStop::max_evaluations:
      return "max_evaluations";
    case NelderMeadStop::max_restarts:
      return "max_restarts";
    case NelderMeadStop::no_new_points:
      return "no_new_points";
  }
  return "unknown";
}

/// The state of a search, passed to NelderMeadOptions::progress after the initial design, after every
/// iteration and when a run ends.
struct NelderMeadProgress {
  std::size_t iteration = 0;             // Nelder–Mead iterations so far, over all runs (0 = after the design)
  std::size_t evaluations = 0;           // evaluations of f so far (cached repeats are not counted)
  std::size_t restart = 0;               // the current run, 0-based (0 also before the first run)
  double best_value = 0.0;               // the best value so far
  std::span<const double> best_point{};  // where it was found; valid during the call only
};

struct NelderMeadOptions {
  std::uint64_t seed = 0;               // the only source of randomness (design, simplex axes and signs)
  std::size_t max_evaluations = 10000;  // evaluations of f (cached repeats are free)
  /// The box: empty (unbounded), or one bound per coordinate (−inf / +inf allowed). Every point is clamped into
  /// it before f sees it, a start point outside it included.
  std::vector<double> lower{};
  std::vector<double> upper{};
  /// Simplex sizes: run r starts a simplex whose edges are initial_steps[(r / 2) mod size] along each
  /// coordinate, times the box width of that coordinate (upper − lower) when both its bounds are finite.
  std::vector<double> initial_steps{0.25, 0.1, 0.04};
  /// Points of a seeded Latin hypercube in the box, scored after the start point and before the first run
  /// (needs finite bounds). Odd-numbered runs start from them in order of value (see nelder_mead()).
  std::size_t design_points = 0;
  std::size_t max_restarts = std::numeric_limits<std::size_t>::max();  // runs after the first
  std::size_t max_idle_restarts = 16;  // stop after this many consecutive runs that evaluated no new point
  double x_tolerance = 1e-8;           // a run ends when every vertex is within this of the best (max-norm)
  double value_tolerance = 0.0;        // ... or when the simplex's values span less than this (0 = never)
  std::size_t stall_iterations = 0;    // ... or after this many iterations without a better run best (0 = 12·N)
  bool adaptive = true;  // Gao & Han (2012) coefficients 1, 1 + 2/N, 0.75 − 1/(2N), 1 − 1/N; false: 1, 2, ½, ½
  bool cache = true;     // answer repeated points from a cache (exact equality) without calling f
  double target = -std::numeric_limits<double>::infinity();   // stop as soon as the best value is at most this
  std::function<void(const NelderMeadProgress&)> progress{};  // called on the calling thread
};

struct NelderMeadResult {
  std::vector<double> point;                               // the best point found (inside the box)
  double value = std::numeric_limits<double>::infinity();  // f(point)
  std::size_t evaluations = 0;                             // calls of f
  std::size_t iterations = 0;                              // Nelder–Mead iterations over all runs
  std::size_t restarts = 0;  // Nelder–Mead runs started, the first included (0 when the design spent the budget)
  NelderMeadStop stop = NelderMeadStop::max_evaluations;
};

namespace detail {

/// One search of nelder_mead(): the state shared by the design, the runs and the cache.
template <class F>
class NelderMeadSearch {
 public:
  NelderMeadSearch(F& f, std::size_t dimension, const NelderMeadOptions& options)
      : f_(f), n_(dimension), options_(options), rng_(Rng::stream(options.seed, 0)), width_(dimension, 1.0) {
    bounded_ = !options.lower.empty();
    if (bounded_) {
      for (std::size_t k = 0; k < n_; ++k) {
        if (std::isfinite(options.lower[k]) && std::isfinite(options.upper[k]))
          width_[k] = options.upper[k] - options.lower[k];
      }
    }
  }

  NelderMeadResult run(std::span<const double> start) {
    // 1. The start point, then a Latin hypercube: one point per stratum of every coordinate.
    std::vector<std::pair<double, std::vector<double>>> design;
    const double f0 = value(std::vector<double>(start.begin(), start.end()));
    design.emplace_back(f0, last_);
    const std::size_t m = options_.design_points;
    if (m > 0) {
      std::vector<std::vector<std::size_t>> strata(n_);
      for (auto& s : strata) {
        s.resize(m);
        std::iota(s.begin(), s.end(), std::size_t{0});
        cairn::shuffle(s.begin(), s.end(), rng_);
      }
      for (std::size_t i = 0; i < m && !done(); ++i) {
        std::vector<double> z(n_);
        for (std::size_t k = 0; k < n_; ++k) {
          const double u = (static_cast<double>(strata[k][i]) + uniform01(rng_)) / static_cast<double>(m);
          z[k] = options_.lower[k] + u * (options_.upper[k] - options_.lower[k]);
        }
        const double f = value(z);
        design.emplace_back(f, last_);
      }
    }
    std::stable_sort(design.begin(), design.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    report();
    // 2. Runs: from the best point with shrinking simplices, interleaved with runs from the next design points,
    //    until the budget is spent, the target reached, the restarts used up or the cache answers everything.
    const std::vector<double>& sizes = options_.initial_steps;
    std::size_t next_design = 1;
    std::size_t idle_runs = 0;  // consecutive runs answered entirely from the cache
    bool stopped = false;
    for (std::size_t run = 0; !done() && idle_runs < options_.max_idle_restarts; ++run) {
      if (run > 0 && run - 1 >= options_.max_restarts) break;
      restarts_ = run + 1;
      std::vector<double> start_point = best_point_;
      double size = sizes[(run / 2) % sizes.size()];
      if (run % 2 == 1 && next_design < design.size()) {
        start_point = design[next_design++].second;
        size = sizes[0];
      }
      const std::size_t before = evaluations_;
      if (!nelder_mead(start_point, size)) {
        stopped = true;
        break;
      }
      idle_runs = evaluations_ == before ? idle_runs + 1 : 0;
    }

    NelderMeadResult result;
    result.point = best_point_;
    result.value = best_value_;
    result.evaluations = evaluations_;
    result.iterations = iterations_;
    result.restarts = restarts_;
    if (best_value_ <= options_.target) {
      result.stop = NelderMeadStop::target_reached;
    } else if (stopped || evaluations_ >= options_.max_evaluations) {
      result.stop = NelderMeadStop::max_evaluations;
    } else if (idle_runs >= options_.max_idle_restarts) {
      result.stop = NelderMeadStop::no_new_points;
    } else {
      result.stop = NelderMeadStop::max_restarts;
    }
    return result;
  }

 private:
  struct Vertex {
    std::vector<double> z;
    double f;
    std::size_t age;  // creation stamp: among equal values the newer vertex ranks better (walks plateaus)
  };

  [[nodiscard]] bool done() const noexcept {
    return evaluations_ >= options_.max_evaluations || best_value_ <= options_.target;
  }

  void clamp(std::vector<double>& z) const noexcept {
    if (!bounded_) return;
    for (std::size_t k = 0; k < n_; ++k) z[k] = std::clamp(z[k], options_.lower[k], options_.upper[k]);
  }

  /// f at z clamped into the box (NaN counts as +inf), from the cache when z was seen before; +inf without a
  /// call once the budget is spent. The clamped point is left in last_.
  double value(std::vector<double> z) {
    clamp(z);
    last_ = z;
    if (options_.cache) {
      if (const auto it = cache_.find(z); it != cache_.end()) return it->second;
    }
    if (evaluations_ >= options_.max_evaluations) return std::numeric_limits<double>::infinity();  // budget spent
    double f = static_cast<double>(std::invoke(f_, std::span<const double>(z)));
    if (std::isnan(f)) f = std::numeric_limits<double>::infinity();
    ++evaluations_;
    if (f < best_value_ || evaluations_ == 1) {
      best_value_ = f;
      best_point_ = z;
    }
    if (options_.cache) cache_.emplace(std::move(z), f);
    return f;
  }

  Vertex make_vertex(std::vector<double> z) {
    const double f = value(std::move(z));
    return {last_, f, stamp_++};
  }

  void report() const {
    if (options_.progress) {
      options_.progress(NelderMeadProgress{iterations_, evaluations_, restarts_ == 0 ? 0 : restarts_ - 1, best_value_,
                                           std::span<const double>(best_point_)});
    }
  }

  /// One Nelder–Mead run from `start` with a random axis-aligned simplex of edge `size` (times the box width).
  /// Returns false when the budget or the target stops the search.
  bool nelder_mead(const std::vector<double>& start, double size) {
    const std::size_t n = n_;
    const double dim = static_cast<double>(n);
    const double alpha = 1.0;
    const double chi = options_.adaptive ? 1.0 + 2.0 / dim : 2.0;
    const double rho = options_.adaptive ? 0.75 - 1.0 / (2.0 * dim) : 0.5;
    const double sigma = options_.adaptive ? 1.0 - 1.0 / dim : 0.5;
    const std::size_t stall_limit = options_.stall_iterations == 0 ? 12 * n : options_.stall_iterations;

    // A random axis-aligned simplex: each edge along a shuffled axis with a random sign, turned inwards at a face.
    std::vector<std::size_t> axes(n);
    std::iota(axes.begin(), axes.end(), std::size_t{0});
    cairn::shuffle(axes.begin(), axes.end(), rng_);
    std::vector<Vertex> simplex;
    simplex.reserve(n + 1);
    simplex.push_back(make_vertex(start));
    for (std::size_t i = 0; i < n && !done(); ++i) {
      std::vector<double> z = simplex[0].z;
      const std::size_t k = axes[i];
      const double edge = size * width_[k];
      double step = uniform01(rng_) < 0.5 ? -edge : edge;
      if (bounded_ && (z[k] + step < options_.lower[k] || z[k] + step > options_.upper[k])) step = -step;
      z[k] += step;
      simplex.push_back(make_vertex(std::move(z)));
    }
    if (done()) return false;
    const auto order = [](const Vertex& a, const Vertex& b) { return a.f < b.f || (a.f == b.f && a.age > b.age); };
    double run_best = std::numeric_limits<double>::infinity();
    std::size_t stall = 0;
    std::vector<double> centroid(n);
    const auto along = [&](double t, const std::vector<double>& towards) {
      std::vector<double> z(n);
      for (std::size_t k = 0; k < n; ++k) z[k] = centroid[k] + t * (towards[k] - centroid[k]);
      return z;
    };
    while (!done()) {
      std::sort(simplex.begin(), simplex.end(), order);
      ++iterations_;
      if (simplex[0].f < run_best) {
        run_best = simplex[0].f;
        stall = 0;
      } else if (++stall > stall_limit) {
        report();
        return true;
      }
      double diameter = 0.0;
      for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t k = 0; k < n; ++k) diameter = std::max(diameter, std::abs(simplex[i].z[k] - simplex[0].z[k]));
      if (diameter < options_.x_tolerance || simplex[n].f - simplex[0].f < options_.value_tolerance) {
        report();
        return true;
      }
      std::fill(centroid.begin(), centroid.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < n; ++k) centroid[k] += simplex[i].z[k] / dim;
      Vertex& worst = simplex[n];
      Vertex reflected = make_vertex(along(-alpha, worst.z));
      if (reflected.f < simplex[0].f) {
        Vertex expanded = make_vertex(along(-alpha * chi, worst.z));
        worst = expanded.f < reflected.f ? std::move(expanded) : std::move(reflected);
      } else if (reflected.f <= simplex[n - 1].f) {
        worst = std::move(reflected);  // ties accepted: the simplex moves across plateaus instead of shrinking
      } else {
        const bool outside = reflected.f < worst.f;
        Vertex contracted = make_vertex(along(outside ? -alpha * rho : rho, worst.z));
        if (outside ? contracted.f <= reflected.f : contracted.f < worst.f) {
          worst = std::move(contracted);
        } else {
          for (std::size_t i = 1; i <= n && !done(); ++i) {
            std::vector<double> z(n);
            for (std::size_t k = 0; k < n; ++k) z[k] = simplex[0].z[k] + sigma * (simplex[i].z[k] - simplex[0].z[k]);
            simplex[i] = make_vertex(std::move(z));
          }
        }
      }
      report();
    }
    return false;
  }

  F& f_;
  std::size_t n_;
  const NelderMeadOptions& options_;
  Rng rng_;
  std::vector<double> width_;  // per coordinate: the box width when both bounds are finite, else 1
  bool bounded_ = false;
  std::map<std::vector<double>, double> cache_;
  std::vector<double> last_;
  std::vector<double> best_point_;
  double best_value_ = std::numeric_limits<double>::infinity();
  std::size_t evaluations_ = 0;
  std::size_t iterations_ = 0;
  std::size_t restarts_ = 0;
  std::size_t stamp_ = 0;
};

inline void validate_nelder_mead(std::string_view function, std::span<const double> start,
                                 const NelderMeadOptions& options) {
  const std::size_t n = start.size();
  if (n == 0) throw_invalid(function, "start", "must not be empty (N = 0: nothing to minimise)");
  require_all_finite(function, "start", start, n);
  require(options.max_evaluations >= 1, function, "options.max_evaluations", options.max_evaluations, "must be >= 1");
  const bool bounded = !options.lower.empty() || !options.upper.empty();
  if (bounded) {
    require_same_size(function, "options.lower", options.lower.size(), "start", n);
    require_same_size(function, "options.upper", options.upper.size(), "start", n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::string lo = "options.lower[" + std::to_string(k) + "]";
      const std::string hi = "options.upper[" + std::to_string(k) + "]";
      const double l = options.lower[k];
      const double u = options.upper[k];
      require(!std::isnan(l) && l < std::numeric_limits<double>::infinity(), function, lo, l,
              "must be a number below +inf");
      require(!std::isnan(u) && u > -std::numeric_limits<double>::infinity(), function, hi, u,
              "must be a number above -inf");
      require(l <= u, function, hi, u, "must be >= " + lo + " = " + format_value(l));
    }
  }
  if (options.initial_steps.empty()) throw_invalid(function, "options.initial_steps", "must not be empty");
  for (std::size_t r = 0; r < options.initial_steps.size(); ++r) {
    const double s = options.initial_steps[r];
    require(std::isfinite(s) && s > 0.0, function, "options.initial_steps[" + std::to_string(r) + "]", s,
            "must be finite and > 0");
  }
  if (options.design_points > 0) {
    for (std::size_t k = 0; k < n; ++k) {
      if (!bounded || !std::isfinite(options.lower[k]) || !std::isfinite(options.upper[k])) {
        throw_invalid(function, "options.design_points", options.design_points,
                      "needs finite options.lower and options.upper for every coordinate (coordinate " +
                          std::to_string(k) + " has none)");
      }
    }
  }
  require(std::isfinite(options.x_tolerance) && options.x_tolerance >= 0.0, function, "options.x_tolerance",
          options.x_tolerance, "must be finite and >= 0");
  require(std::isfinite(options.value_tolerance) && options.value_tolerance >= 0.0, function, "options.value_tolerance",
          options.value_tolerance, "must be finite and >= 0");
  require(!std::isnan(options.target), function, "options.target", options.target, "must not be nan");
}

}  // namespace detail

/// Minimises f over ℝᴺ (N = start.size(), at run time), or over the box options.lower/upper, from `start`.
///
/// - f: called as f(std::span<const double>) with N coordinates, returning a value convertible to double; NaN is
///   taken as +inf. Called on the calling thread only, never concurrently; the span is valid during the call.
/// - The search: f(start) (start clamped into the box), then options.design_points Latin-hypercube points, then
///   Nelder–Mead runs (Nelder & Mead 1965; coefficients of Gao & Han 2012 when options.adaptive) from random
///   axis-aligned simplices. Run 0 starts from the best point; after it, odd runs start from the next-best design
///   point with the first simplex size, even runs (and odd ones once the design is used up) from the best point
///   so far with sizes cycling through options.initial_steps. Every trial point is clamped into the box; ties
///   are accepted, so a simplex walks across plateaus. A run ends when its best value has not improved for
///   options.stall_iterations iterations, or its vertices are all within options.x_tolerance of the best one, or
///   its values span less than options.value_tolerance. Repeated points are answered from a cache.
/// - Stops (NelderMeadResult::stop) at options.target, options.max_evaluations, after options.max_restarts
///   restarts, or after options.max_idle_restarts consecutive runs that met only cached points.
///
/// Deterministic: the points visited and the result depend only on f, start and the options (options.seed
/// drives every random choice). Costs O(N) per evaluation plus O(N log E) for the cache of E points, and O(N²)
/// per iteration for the centroid; memory O(E·N) with the cache. Thread safety: f and options.progress run on
/// the calling thread. Throws cairn::invalid_input (naming "cairn::nelder_mead") for an empty or non-finite
/// start, max_evaluations = 0, bounds of the wrong size, NaN or crossed bounds, initial_steps empty or not
/// positive, design_points without finite bounds, negative or non-finite tolerances, or a NaN target; an
/// exception thrown by f propagates.
template <class F>
requires std::invocable<F&, std::span<const double>> &&
    std::convertible_to < std::invoke_result_t<F&, std::span<const double>>,
double > NelderMeadResult nelder_mead(F&& f, std::span<const double> start, const NelderMeadOptions& options = {}) {
  detail::validate_nelder_mead("cairn::nelder_mead", start, options);
  detail::NelderMeadSearch<std::remove_reference_t<F>> search(f, start.size(), options);
  return search.run(start);
}

/// nelder_mead() from a std::vector start point (nelder_mead(f, {1.0, 2.0}) works too).
template <class F>
requires std::invocable<F&, std::span<const double>> &&
    std::convertible_to < std::invoke_result_t<F&, std::span<const double>>,
double > NelderMeadResult nelder_mead(F&& f, const std::vector<double>& start, const NelderMeadOptions& options = {}) {
  return nelder_mead(f, std::span<const double>(start), options);
}

}  // namespace cairn
