// The k-means iterations over a point space (kmeans_space.hpp): Lloyd (1982), Hamerly's bounds (2010, "Making
// k-means even faster", Algorithm 2) and Elkan's (2003, "Using the triangle inequality to accelerate k-means",
// Algorithm 1), iteration and stopping rules as scikit-learn's KMeans, and the greedy
// k-means++ seeding (Arthur & Vassilvitskii 2007, with scikit-learn's 2 + ⌊ln k⌋ local trials).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "cairn/cluster/detail/kmeans_space.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"

namespace cairn::detail {

/// One k-means run's outcome.
struct KMeansRun {
  std::vector<cluster_label> labels;
  KMeansCentres centres;
  double inertia = 0.0;
  std::size_t iterations = 0;
  bool converged = false;
};

/// Points per block of the parallel loops: fixed by n, k and d alone (never by the thread count), so the per-block
/// partial sums, combined in block order, are the same for any number of threads. At least 1024, and large enough
/// that the partial centre sums stay within about 32 MB.
inline std::size_t kmeans_block_size(std::size_t n, std::size_t k, std::size_t d) {
  constexpr std::size_t budget = std::size_t{1} << 22;  // doubles of partial sums
  const std::size_t per_block = k * (d + 1);
  const std::size_t blocks_allowed = std::max<std::size_t>(1, budget / std::max<std::size_t>(1, per_block));
  return std::max<std::size_t>(1024, block_count(n, blocks_allowed));
}

/// Σ_i w_i · term(i) over blocks of points, summed in order within a block and blocks in order.
template <class Term>
double ordered_sum(std::size_t n, std::size_t block, const Term& term, int threads) {
  return parallel_reduce(
      block_count(n, block), 0.0,
      [&](std::size_t b) {
        double sum = 0.0;
        const std::size_t end = std::min(n, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i) sum += term(i);
        return sum;
      },
      [](double a, double b) { return a + b; }, threads);
}

/// Which bounds the iterations keep: none (Lloyd), Hamerly's two per point, or Elkan's one upper and k lower.
enum class KMeansBounds { none, hamerly, elkan };

/// Lloyd, Hamerly or Elkan iterations from `centres` (k × d; rounded by the space as it loads them). weights: null or n
/// values ≥ 0 with a positive sum. Each iteration assigns every point to its nearest centre (ties to the lower
/// index), then moves each centre to the weighted mean of its points. Stops when no label changed from the previous
/// iteration (converged), when the squared centre shifts sum to ≤ tolerance (converged), or after max_iterations
/// (not converged); unless the labels did not change, the points are then assigned once more to the final centres.
/// Empty clusters (no point, or zero total weight) take, in ascending cluster order, the points farthest from their
/// assigned centres (ties to the lower point index), one point each, never the last point of a cluster; the point's
/// label changes at the next assignment.
template <class Space>
KMeansRun run_kmeans_iterations(Space& space, KMeansCentres centres, const double* weights, std::size_t max_iterations,
                                double tolerance, KMeansBounds bounds, int threads) {
  const bool hamerly = bounds == KMeansBounds::hamerly;
  const bool elkan = bounds == KMeansBounds::elkan;
  const bool bounded = hamerly || elkan;
  const std::size_t n = space.size();
  const std::size_t d = space.dimension();
  const std::size_t k = static_cast<std::size_t>(centres.rows());
  const std::size_t block = kmeans_block_size(n, k, d);
  const std::size_t blocks = block_count(n, block);
  const std::size_t stride = d + 1;  // per cluster: d weighted coordinate sums, then the weight
  const double keep = 1.0 - space.bound_margin();
  space.load_centres(centres);

  KMeansRun run;
  run.labels.assign(n, noise_label);
  std::vector<double> upper, lower, half_gap, shift;  // Hamerly: u(i), l(i), s(c) / 2 … and the last moves
  std::vector<double> half_centre, drift, drift_up;  // Elkan: δ(c, c′) / 2 (k × k), and each centre's summed shifts
  if (bounded) {
    upper.assign(n, 0.0);
    lower.assign(elkan ? n * k : n, 0.0);  // Elkan: l(i, c) at [i·k + c]
    half_gap.assign(k, 0.0);
    shift.assign(k, 0.0);
  }
  if (elkan) {
    half_centre.assign(k * k, 0.0);
    drift.assign(k, 0.0);
    drift_up.assign(k, 0.0);
  }
  bool bounds_ready = false;  // Hamerly's bounds describe the points against the loaded centres
  bool shift_pending = false;
  std::size_t farthest_move = 0;  // index of the largest shift
  double max_shift = 0.0, second_shift = 0.0;
  std::vector<cluster_label> next_label(n);  // scratch, each block using its own range [i0, i1)
  std::vector<cluster_label> scratch_label(hamerly ? n : 0);
  std::vector<std::size_t> scratch_index(hamerly ? n : 0);
  std::vector<double> scratch_value(hamerly ? n : 0), scratch_second(hamerly ? n : 0);
  std::vector<double> partial(blocks * k * stride);
  std::vector<std::ptrdiff_t> partial_members(blocks * k);
  std::vector<std::size_t> changed(blocks);

  auto centre_gaps = [&] {
    if (!bounded) return;
    for (std::size_t c = 0; c < k; ++c) half_gap[c] = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = a + 1; b < k; ++b) {
        double sum = 0.0;
        for (std::size_t j = 0; j < d; ++j) {
          const double t = centres(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(j)) -
                           centres(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(j));
          sum += t * t;
        }
        const double half = 0.5 * std::sqrt(sum);
        if (elkan) half_centre[a * k + b] = half_centre[b * k + a] = half;
        half_gap[a] = std::min(half_gap[a], half);
        half_gap[b] = std::min(half_gap[b], half);
      }
    }
  };

  // Elkan's assignment of points i0 … i1−1 (labels to label[0 …]). Point i keeps an upper bound u on the distance
  // to its centre a and lower bounds l(i, c) on the distances to every centre, stored as l(i, c) + drift(c) (drift:
  // the sum of c's shifts so far, rounded up), so that a centre's move costs O(1), not O(n), and a point settled by
  // u < s(a) never reads its k bounds. Otherwise the centres c with u ≥ max(l(i, c), δ(a, c)/2) are candidates; u
  // is then made exact, the candidates filtered again, and the rest measured (or, when more than a quarter of the
  // centres remain, the point is scanned against every centre by the kernel). The tests use the space's relative
  // margin, and a point whose measured best is not ahead of its measured second by that margin is scanned by the
  // kernel, as Lloyd's: so the labels are Lloyd's, bit for bit. The first assignment scans every point.
  constexpr double round_down = 1.0 - 4.0 * std::numeric_limits<double>::epsilon();
  constexpr double round_up = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
  auto elkan_block = [&](std::size_t i0, std::size_t i1, cluster_label* label) {
    const auto full_scan = [&](std::size_t first, std::size_t count, cluster_label* out) {
      double* l = lower.data() + first * k;
      space.squared_distances(nullptr, first, count, l);
      for (std::size_t r = 0; r < count; ++r) {
        double* row = l + r * k;
        double best = 0.0, second = 0.0;
        least_two(row, k, out[r], best, second);
        upper[first + r] = std::sqrt(best);
        for (std::size_t c = 0; c < k; ++c) row[c] = std::sqrt(row[c]) + drift[c];
      }
    };
    if (!bounds_ready) {
      full_scan(i0, i1 - i0, label);
      return;
    }
    std::vector<cluster_label> candidate(k);
    constexpr std::size_t ahead = 8;  // points whose bounds and coordinates are prefetched
    for (std::size_t i = i0; i < i1; ++i) {
      if (i + ahead < i1) {
        const char* next = reinterpret_cast<const char*>(lower.data() + (i + ahead) * k);
        for (std::size_t b = 0; b < k * sizeof(double); b += 64) __builtin_prefetch(next + b);
        space.prefetch(i + ahead);
      }
      const cluster_label a = run.labels[i];
      double u = upper[i];
      if (shift_pending) u += shift[a];
      label[i - i0] = a;
      upper[i] = u;
      if (u < half_gap[a] * keep) continue;
      double* l = lower.data() + i * k;
      const double* half = half_centre.data() + a * k;
      const double* lift = drift_up.data();
      const auto excluded = [&](std::size_t c, double bound) {
        return bound < std::max(l[c] * round_down - lift[c], half[c]) * keep;
      };
      // First only whether any centre but a is a candidate: a loop without stores, which the compiler vectorises.
      std::size_t hits = 0;
      for (std::size_t c = 0; c < k; ++c) hits += static_cast<std::size_t>(!excluded(c, u));
      if (hits == static_cast<std::size_t>(!excluded(a, u))) continue;
      std::size_t q = 0;
      for (std::size_t c = 0; c < k; ++c) {
        candidate[q] = c;
        q += static_cast<std::size_t>(c != a && !excluded(c, u));
      }
      if (q == 0) continue;
      u = space.distance(i, a);
      l[a] = u + drift[a];
      upper[i] = u;
      std::size_t q2 = 0;
      for (std::size_t t = 0; t < q; ++t) {
        candidate[q2] = candidate[t];
        q2 += static_cast<std::size_t>(!excluded(candidate[t], u));
      }
      if (q2 == 0) continue;
      if (4 * q2 > k) {
        full_scan(i, 1, label + (i - i0));
        continue;
      }
      double best = u, second = std::numeric_limits<double>::infinity();
      cluster_label b = a;
      for (std::size_t t = 0; t < q2; ++t) {
        const cluster_label c = candidate[t];
        const double v = space.distance(i, c);
        l[c] = v + drift[c];
        if (v < best) {
          second = best;
          best = v;
          b = c;
        } else {
          second = std::min(second, v);
        }
      }
      if (!(best < second * keep)) {
        full_scan(i, 1, label + (i - i0));  // a near tie: the kernel decides, as in Lloyd's
        continue;
      }
      label[i - i0] = b;
      upper[i] = best;
    }
  };

  // One assignment of every point to the loaded centres; with `update`, each block's weighted sums per cluster.
  auto assign = [&](bool update) {
    centre_gaps();
    if (elkan && shift_pending) {
      for (std::size_t c = 0; c < k; ++c) {
        drift[c] += shift[c];
        drift_up[c] = drift[c] * round_up;
      }
    }
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t i0 = b * block;
          const std::size_t i1 = std::min(n, i0 + block);
          const std::size_t m = i1 - i0;
          cluster_label* label = next_label.data() + i0;  // this block's part of the run-wide scratch arrays
          std::size_t moved = 0;
          // The points whose label may have changed: candidate r is point candidate_index[r] (i0 + r when null)
          // with the new label candidate_label[r].
          const std::size_t* candidate_index = nullptr;
          const cluster_label* candidate_label = label;
          std::size_t candidates = m;
          if (!bounded) {
            space.nearest(nullptr, i0, m, label, nullptr, nullptr);
          } else if (elkan) {
            elkan_block(i0, i1, label);
          } else if (!bounds_ready) {
            space.nearest(nullptr, i0, m, label, upper.data() + i0, lower.data() + i0);
          } else {
            // Points whose bounds do not settle them; their distances to their own centres are then computed in
            // one loop without data-dependent branches, so that the cache misses on their rows overlap.
            std::size_t* loose = scratch_index.data() + i0;
            double* bound_of = scratch_value.data() + i0;
            std::size_t loose_count = 0;
            for (std::size_t i = i0; i < i1; ++i) {
              const cluster_label a = run.labels[i];
              if (shift_pending) {
                upper[i] += shift[a];
                lower[i] -= a == farthest_move ? second_shift : max_shift;
              }
              const double bound = std::max(half_gap[a], lower[i]) * keep;
              if (upper[i] < bound) continue;
              loose[loose_count] = i;
              bound_of[loose_count++] = bound;
            }
            constexpr std::size_t ahead = 8;
            for (std::size_t t = 0; t < std::min(ahead, loose_count); ++t) space.prefetch(loose[t]);
            for (std::size_t t = 0; t < loose_count; ++t) {
              if (t + ahead < loose_count) space.prefetch(loose[t + ahead]);
              upper[loose[t]] = space.distance(loose[t], run.labels[loose[t]]);
            }
            std::size_t rescan_count = 0;  // compacted in place: loose[0 … rescan_count)
            for (std::size_t t = 0; t < loose_count; ++t) {
              if (!(upper[loose[t]] < bound_of[t])) loose[rescan_count++] = loose[t];
            }
            cluster_label* fresh = scratch_label.data() + i0;
            double* best = scratch_value.data() + i0;  // bound_of is not needed any more
            double* second = scratch_second.data() + i0;
            space.nearest(loose, 0, rescan_count, fresh, best, second);
            for (std::size_t r = 0; r < rescan_count; ++r) {
              upper[loose[r]] = best[r];
              lower[loose[r]] = second[r];
            }
            candidate_index = loose;
            candidate_label = fresh;
            candidates = rescan_count;
          }
          // With `update`, the block's change of the per-cluster sums: each point whose label changed leaves its
          // old cluster's sums and joins its new one's (all points on the first pass).
          double* delta = partial.data() + b * k * stride;
          std::ptrdiff_t* count = partial_members.data() + b * k;
          if (update) {
            std::fill_n(delta, k * stride, 0.0);
            std::fill_n(count, k, 0);
          }
          for (std::size_t r = 0; r < candidates; ++r) {
            const std::size_t i = candidate_index == nullptr ? i0 + r : candidate_index[r];
            const cluster_label to_label = candidate_label[r];
            const cluster_label from = run.labels[i];
            if (from == to_label) continue;
            ++moved;
            run.labels[i] = to_label;
            if (!update) continue;
            const double w = weights == nullptr ? 1.0 : weights[i];
            if (!(w > 0.0)) continue;  // a point of weight 0 counts in no sum
            double* to = delta + to_label * stride;
            ++count[to_label];
            if (from == noise_label) {
              for (std::size_t j = 0; j < d; ++j) to[j] += w * space.coordinate(i, j);
            } else {
              double* away = delta + from * stride;
              for (std::size_t j = 0; j < d; ++j) {
                const double x = w * space.coordinate(i, j);
                to[j] += x;
                away[j] -= x;
              }
              away[d] -= w;
              --count[from];
            }
            to[d] += w;
          }
          changed[b] = moved;
        },
        threads);
    if (bounded) {
      bounds_ready = true;
      shift_pending = false;
    }
    std::size_t moved = 0;
    for (const std::size_t c : changed) moved += c;
    return moved;
  };

  // The new centres: the running sums updated by the blocks' changes (in block order), then the empty-cluster rule
  // on a copy (it moves centres, not labels); returns Σ shift².
  std::vector<double> running(k * stride, 0.0);  // Σ w·x and Σ w per cluster over the current labels
  std::vector<std::ptrdiff_t> members(k, 0);     // points of positive weight per cluster
  auto update_centres = [&] {
    for (std::size_t b = 0; b < blocks; ++b) {
      if (changed[b] == 0) continue;
      const double* p = partial.data() + b * k * stride;
      for (std::size_t e = 0; e < k * stride; ++e) running[e] += p[e];
      for (std::size_t c = 0; c < k; ++c) members[c] += partial_members[b * k + c];
    }
    for (std::size_t c = 0; c < k; ++c) {  // a cluster left by all its points: exactly zero, whatever the rounding
      if (members[c] == 0) std::fill_n(running.data() + c * stride, stride, 0.0);
    }
    std::vector<double> sums = running;
    std::vector<std::size_t> empty;
    for (std::size_t c = 0; c < k; ++c) {
      if (members[c] == 0) empty.push_back(c);
    }
    std::vector<std::ptrdiff_t> left = members;  // points of positive weight per cluster after the moves
    if (!empty.empty()) {
      std::vector<std::pair<double, std::size_t>> far;
      for (std::size_t i = 0; i < n; ++i) {
        if (weights != nullptr && !(weights[i] > 0.0)) continue;
        far.emplace_back(-space.squared_term(i, run.labels[i]), i);
      }
      std::sort(far.begin(), far.end());
      std::size_t next = 0;
      for (const std::size_t e : empty) {
        while (next < far.size() && left[run.labels[far[next].second]] < 2) ++next;
        if (next == far.size()) break;  // fewer points of positive weight than clusters: the centre stays
        const std::size_t i = far[next++].second;
        const std::size_t from = run.labels[i];
        const double w = weights == nullptr ? 1.0 : weights[i];
        --left[from];
        ++left[e];
        for (std::size_t j = 0; j < d; ++j) {
          const double x = w * space.coordinate(i, j);
          sums[from * stride + j] -= x;
          sums[e * stride + j] = x;
        }
        sums[from * stride + d] -= w;
        sums[e * stride + d] = w;
      }
    }
    KMeansCentres moved = centres;
    for (std::size_t c = 0; c < k; ++c) {
      const double w = sums[c * stride + d];
      if (left[c] == 0 || !(w > 0.0)) continue;
      for (std::size_t j = 0; j < d; ++j) {
        moved(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(j)) = sums[c * stride + j] / w;
      }
    }
    space.load_centres(moved);
    double total = 0.0;
    max_shift = second_shift = 0.0;
    farthest_move = 0;
    for (std::size_t c = 0; c < k; ++c) {
      double sum = 0.0;
      for (std::size_t j = 0; j < d; ++j) {
        const double t = moved(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(j)) -
                         centres(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(j));
        sum += t * t;
      }
      total += sum;
      if (bounded) {
        // Bounds grow by the shift, rounded up so that they stay bounds.
        const double s = std::sqrt(sum) * (1.0 + 4.0 * std::numeric_limits<double>::epsilon());
        shift[c] = s;
        if (s > max_shift) {
          second_shift = max_shift;
          max_shift = s;
          farthest_move = c;
        } else if (s > second_shift) {
          second_shift = s;
        }
      }
    }
    centres = std::move(moved);
    shift_pending = bounded;
    return total;
  };

  bool strict = false;
  for (std::size_t iteration = 0; iteration < max_iterations; ++iteration) {
    const std::size_t moved = assign(true);
    const double total_shift = update_centres();
    run.iterations = iteration + 1;
    if (iteration > 0 && moved == 0) {
      strict = true;
      run.converged = true;
      break;
    }
    if (total_shift <= tolerance) {
      run.converged = true;
      break;
    }
  }
  if (!strict) assign(false);
  run.inertia = ordered_sum(
      n, block,
      [&](std::size_t i) {
        const double w = weights == nullptr ? 1.0 : weights[i];
        return w * space.squared_term(i, run.labels[i]);
      },
      threads);
  run.centres = std::move(centres);
  return run;
}

/// Greedy k-means++ seeding (scikit-learn's _kmeans_plusplus): the first centre drawn with probability ∝ w_i, each
/// next one the best, by potential Σ_i w_i·min_c δ(x_i, c)², of 2 + ⌊ln k⌋ candidates drawn with probability
/// ∝ w_i·D(x_i)². O(k·(2 + ln k)·n·d). Returns the chosen points' coordinates.
template <class Space>
KMeansCentres kmeans_plus_plus(Space& space, std::size_t k, const double* weights, Rng& rng, int threads) {
  const std::size_t n = space.size();
  const std::size_t d = space.dimension();
  const std::size_t block = kmeans_block_size(n, k, d);
  const std::size_t blocks = block_count(n, block);
  const auto trials =
      static_cast<std::size_t>(2 + static_cast<std::size_t>(std::floor(std::log(static_cast<double>(k)))));
  auto weight = [&](std::size_t i) { return weights == nullptr ? 1.0 : weights[i]; };
  KMeansCentres centres(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(d));
  auto set_centre = [&](KMeansCentres& target, std::size_t row, std::size_t i) {
    for (std::size_t j = 0; j < d; ++j) {
      target(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(j)) = space.coordinate(i, j);
    }
  };
  // The first index i with cumulative[i] > r (r < total), for a draw ∝ the cumulative's increments.
  auto draw = [&](const std::vector<double>& cumulative, double r) {
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
    return std::min<std::size_t>(n - 1, static_cast<std::size_t>(it - cumulative.begin()));
  };
  std::vector<double> cumulative(n);
  std::size_t first = 0;
  if (weights == nullptr) {
    first = static_cast<std::size_t>(uniform_index(rng, n));
  } else {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) cumulative[i] = total += weights[i];
    first = draw(cumulative, uniform01(rng) * total);
  }
  set_centre(centres, 0, first);
  std::vector<double> closest(n);
  {
    KMeansCentres one = centres.topRows(1);
    space.load_centres(one);
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t i0 = b * block;
          space.squared_distances(nullptr, i0, std::min(n, i0 + block) - i0, closest.data() + i0);
        },
        threads);
  }
  double potential = ordered_sum(
      n, block, [&](std::size_t i) { return weight(i) * closest[i]; }, threads);
  std::vector<double> candidate_distance(n * trials);
  std::vector<std::size_t> candidate(trials);
  for (std::size_t c = 1; c < k; ++c) {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) cumulative[i] = total += weight(i) * closest[i];
    for (std::size_t t = 0; t < trials; ++t) {
      // Every remaining point coincides with a centre (potential 0): draw by weight alone.
      candidate[t] =
          total > 0.0 ? draw(cumulative, uniform01(rng) * total) : static_cast<std::size_t>(uniform_index(rng, n));
    }
    KMeansCentres probes(static_cast<Eigen::Index>(trials), static_cast<Eigen::Index>(d));
    for (std::size_t t = 0; t < trials; ++t) set_centre(probes, t, candidate[t]);
    space.load_centres(probes);
    parallel_for(
        blocks,
        [&](std::size_t b) {
          const std::size_t i0 = b * block;
          space.squared_distances(nullptr, i0, std::min(n, i0 + block) - i0, candidate_distance.data() + i0 * trials);
        },
        threads);
    std::size_t best = 0;
    double best_potential = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < trials; ++t) {
      const double p = ordered_sum(
          n, block, [&](std::size_t i) { return weight(i) * std::min(closest[i], candidate_distance[i * trials + t]); },
          threads);
      if (p < best_potential) {
        best_potential = p;
        best = t;
      }
    }
    for (std::size_t i = 0; i < n; ++i) closest[i] = std::min(closest[i], candidate_distance[i * trials + best]);
    potential = best_potential;
    set_centre(centres, c, candidate[best]);
  }
  (void)potential;
  return centres;
}

}  // namespace cairn::detail
