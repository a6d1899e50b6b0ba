// The agglomerative linkages' inner algorithms: Prim's sequence for single linkage on any distance, the
// nearest-neighbour chain with Lance–Williams updates on a condensed matrix for complete, average and Ward
// (Murtagh 1983; Müllner 2011), and SciPy's relabelling of a merge list into its linkage-matrix ids.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

#include "cairn/core/detail/condensed_matrix.hpp"
#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/range_query.hpp"
#include "cairn/core/detail/square_matrix.hpp"
#include "cairn/core/parallel.hpp"

namespace cairn::detail {

/// Merges before relabelling: clusters (by any member's slot) a and b joined at `height`.
struct RawMerges {
  std::vector<std::size_t> a;
  std::vector<std::size_t> b;
  std::vector<double> height;
};

/// Prim's algorithm from point 0 over distance(x, i) (double), recorded as SciPy's mst_single_linkage does (see
/// prim_sequence in range_query.hpp): each step takes the outside point of least distance to the tree, ties to the
/// least index. O(n²) distance calls, O(n) memory.
template <class Distance>
RawMerges prim_generic(std::size_t n, const Distance& distance) {
  RawMerges merges;
  merges.a.resize(n - 1);
  merges.b.resize(n - 1);
  merges.height.resize(n - 1);
  std::vector<double> least(n, std::numeric_limits<double>::infinity());
  std::vector<unsigned char> inside(n, 0);
  std::size_t x = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    inside[x] = 1;
    double best = std::numeric_limits<double>::infinity();
    std::size_t y = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (inside[i] != 0) continue;
      const double dxi = distance(x, i);
      if (dxi < least[i]) least[i] = dxi;
      if (y == n || least[i] < best) {
        best = least[i];
        y = i;
      }
    }
    merges.a[k] = x;
    merges.b[k] = y;
    merges.height[k] = best;
    x = y;
  }
  return merges;
}

/// The linkage rules' Lance–Williams updates, written as SciPy 1.10 writes them (same operations in the same
/// order, so the same roundings): the distance from cluster i to x ∪ y.
enum class LinkageUpdate { complete, average, ward };

inline double lance_williams(LinkageUpdate rule, double d_xi, double d_yi, double d_xy, std::size_t size_x,
                             std::size_t size_y, std::size_t size_i) noexcept {
  switch (rule) {
    case LinkageUpdate::complete:
      return std::max(d_xi, d_yi);
    case LinkageUpdate::average:
      return (static_cast<double>(size_x) * d_xi + static_cast<double>(size_y) * d_yi) /
             static_cast<double>(size_x + size_y);
    case LinkageUpdate::ward: {
      const double t = 1.0 / static_cast<double>(size_x + size_y + size_i);
      const double xi = static_cast<double>(size_i + size_x) * t * d_xi * d_xi;
      const double yi = static_cast<double>(size_i + size_y) * t * d_yi * d_yi;
      const double xy = static_cast<double>(size_i) * t * d_xy * d_xy;
      return std::sqrt((xi + yi) - xy);
    }
  }
  return 0.0;
}

/// Entry (i, j), i < j, of the condensed layout.
constexpr std::size_t condensed_index(std::size_t n, std::size_t i, std::size_t j) noexcept {
  return n * i - i * (i + 1) / 2 + j - i - 1;
}

/// The nearest-neighbour chain on the condensed matrix D (overwritten), following SciPy 1.10's nn_chain step for
/// step: the chain starts at the least live cluster; the nearest neighbour of the chain's top x is the previous
/// chain element unless another cluster is strictly nearer, the least index among equals; mutual neighbours
/// x < y merge into slot y. Dead clusters' entries are set to +∞ when they die, so the scan needs no liveness test
/// (the part j > x of x's row is contiguous and scanned by first_minimum in the copy `isa`). O(n²) time, the
/// n(n−1)/2 doubles of D and O(n) more.
inline RawMerges nn_chain(CondensedMatrix& D, std::size_t n, LinkageUpdate rule, kernel_isa isa) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  RawMerges merges;
  merges.a.resize(n - 1);
  merges.b.resize(n - 1);
  merges.height.resize(n - 1);
  std::vector<std::size_t> size(n, 1);
  std::vector<std::size_t> chain;
  chain.reserve(n);
  const auto at = [&](std::size_t i, std::size_t j) -> double& {
    return i < j ? D[condensed_index(n, i, j)] : D[condensed_index(n, j, i)];
  };
  std::size_t first_live = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (chain.empty()) {
      while (size[first_live] == 0) ++first_live;
      chain.push_back(first_live);
    }
    std::size_t x = 0, y = 0;
    double current = infinity;
    for (;;) {
      x = chain.back();
      const bool has_previous = chain.size() > 1;
      if (has_previous) {
        y = chain[chain.size() - 2];
        current = at(x, y);
      } else {
        current = infinity;
      }
      // i < x: column x of the upper triangle (strided), in ascending i.
      std::size_t e = x >= 1 ? condensed_index(n, 0, x) : 0;
      for (std::size_t i = 0; i < x; ++i) {
        const double v = D[e];
        if (v < current) {
          current = v;
          y = i;
        }
        e += n - i - 2;
      }
      // i > x: row x, contiguous.
      if (x + 1 < n) {
        double least = infinity;
        const std::size_t at_least = run_first_minimum(isa, D.data() + condensed_index(n, x, x + 1), n - x - 1, least);
        if (least < current) {
          current = least;
          y = x + 1 + at_least;
        }
      }
      if (has_previous && y == chain[chain.size() - 2]) break;
      chain.push_back(y);
    }
    chain.resize(chain.size() - 2);
    if (x > y) std::swap(x, y);
    const std::size_t nx = size[x], ny = size[y];
    merges.a[k] = x;
    merges.b[k] = y;
    merges.height[k] = current;
    size[x] = 0;
    size[y] = nx + ny;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == x || i == y) continue;
      double& dxi = at(x, i);
      if (size[i] != 0) {
        double& dyi = at(y, i);
        dyi = lance_williams(rule, dxi, dyi, current, nx, ny, size[i]);
      }
      dxi = infinity;  // x is dead
    }
    at(x, y) = infinity;
  }
  return merges;
}

/// The square matrix from distance(i, j) (i < j, called once per pair, rows in blocks of 16 in parallel), mirrored,
/// +∞ on the diagonal.
template <class Distance>
SquareMatrix square_from(std::size_t n, const Distance& distance, int threads) {
  SquareMatrix D(n);
  constexpr std::size_t rows = 16;
  parallel_for(
      block_count(n, rows),
      [&](std::size_t b) {
        for (std::size_t i = b * rows; i < std::min(n, (b + 1) * rows); ++i) {
          D(i, i) = std::numeric_limits<double>::infinity();
          for (std::size_t j = i + 1; j < n; ++j) D(i, j) = distance(i, j);
        }
      },
      threads);
  for (std::size_t i = 0; i < n; ++i) {  // the lower triangle from the upper, block by block (cache friendly)
    for (std::size_t j0 = 0; j0 < i; j0 += 64) {
      const std::size_t j1 = std::min(i, j0 + 64);
      for (std::size_t j = j0; j < j1; ++j) D(i, j) = D(j, i);
    }
  }
  return D;
}

#if defined(__clang__)
#define CAIRN_DETAIL_NO_CONTRACT
#define CAIRN_DETAIL_NO_CONTRACT_BODY _Pragma("clang fp contract(off)")
#elif defined(__GNUC__)
#define CAIRN_DETAIL_NO_CONTRACT __attribute__((optimize("fp-contract=off")))
#define CAIRN_DETAIL_NO_CONTRACT_BODY
#else
#define CAIRN_DETAIL_NO_CONTRACT
#define CAIRN_DETAIL_NO_CONTRACT_BODY
#endif

/// Row y ← the Lance–Williams update of rows x and y, every entry (size[i] = 0 for a dead cluster i: its value is
/// finite garbage or +∞, never NaN from finite inputs, and the caller ignores it). The same operations as
/// lance_williams, element by element (so the same roundings as SciPy's unfused C: no multiply-add contraction here),
/// written as one loop per rule over contiguous rows so that the compiler vectorises it; Ward's square roots by the
/// copy `isa` (std::sqrt may set errno, which keeps the compiler from vectorising it).
CAIRN_DETAIL_NO_CONTRACT inline void lance_williams_rows(LinkageUpdate rule, const double* dx, double* dy, double d_xy,
                                                         std::size_t size_x, std::size_t size_y, const double* size,
                                                         std::size_t n, kernel_isa isa) {
  CAIRN_DETAIL_NO_CONTRACT_BODY
  const auto nx = static_cast<double>(size_x);
  const auto ny = static_cast<double>(size_y);
  const auto nxy = static_cast<double>(size_x + size_y);
  switch (rule) {
    case LinkageUpdate::complete:
      for (std::size_t i = 0; i < n; ++i) dy[i] = std::max(dx[i], dy[i]);
      return;
    case LinkageUpdate::average:
      for (std::size_t i = 0; i < n; ++i) dy[i] = (nx * dx[i] + ny * dy[i]) / nxy;
      return;
    case LinkageUpdate::ward:
      for (std::size_t i = 0; i < n; ++i) {
        // lance_williams's integer sums are exact in double (sizes below 2^53), so the same values.
        const double t = 1.0 / (nxy + size[i]);
        const double xi = (size[i] + nx) * t * dx[i] * dx[i];
        const double yi = (size[i] + ny) * t * dy[i] * dy[i];
        const double xy = size[i] * t * d_xy * d_xy;
        dy[i] = (xi + yi) - xy;
      }
      run_sqrt_in_place(isa, dy, n);
      return;
  }
}

/// nn_chain on the full symmetric matrix D (overwritten; +∞ on the diagonal): the same steps, merges and
/// heights, but every scan reads a contiguous row (first_minimum_penalised in the copy `isa`, with +∞ added for
/// dead clusters, so a dead cluster's column is never written) and the update reads and writes rows. Column y is
/// not mirrored when row y is rewritten (a strided write, a cache miss per live cluster): each row carries the
/// merge count at which it was last complete (`synced`), each slot the merge count at which its row was last
/// rewritten (`written`), and the rewritten slots are logged in merge order. Row i is current in column j when
/// synced[i] ≥ written[j]; before row i is scanned or compacted its stale entries are pulled from the rows
/// rewritten since (D(j, i) for each logged j whose latest rewrite that is; a slot rewritten twice is pulled once,
/// a dead one never), which reads rows that are often still in cache; a row that dies first is never completed. The
/// values pulled are the ones the mirror wrote, so the dendrogram is the same bit for bit. When half the slots are dead
/// the matrix is compacted in place to the live clusters (order kept, so "least index" still means the least cluster),
/// which keeps the rows short and, towards the end, the whole matrix in cache. O(n²) time, the n × stride doubles of D
/// and O(n) more.
inline RawMerges nn_chain_square(SquareMatrix& D, LinkageUpdate rule, kernel_isa isa) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const std::size_t n = D.points();
  RawMerges merges;
  merges.a.resize(n - 1);
  merges.b.resize(n - 1);
  merges.height.resize(n - 1);
  // Slots 0 … m−1, slot s holding cluster id[s] (ascending), row s at base + s·stride.
  double* const base = D.row(0);
  std::size_t stride = D.stride();
  std::size_t m = n;
  std::vector<std::size_t> id(n);
  std::iota(id.begin(), id.end(), std::size_t{0});
  std::vector<std::size_t> size(n, 1);
  std::vector<double> size_d(n, 1.0);   // the sizes as doubles, 0 for a dead slot
  std::vector<double> penalty(n, 0.0);  // +∞ for a dead slot
  std::vector<std::size_t> live(n);     // the live slots, ascending
  std::iota(live.begin(), live.end(), std::size_t{0});
  std::vector<std::size_t> chain;  // slots
  chain.reserve(n);
  // Lazy mirror: log[p] is the slot whose row merge p + 1 rewrote; written[s] the merge count at slot s's latest
  // rewrite (0: never, or dead), synced[s] the merge count at which row s was last complete.
  std::vector<std::size_t> log;
  log.reserve(n);
  std::vector<std::size_t> written(n, 0);
  std::vector<std::size_t> synced(n, 0);
  const auto row = [&](std::size_t s) { return base + s * stride; };
  std::vector<std::size_t> pending;  // sync's stale columns
  pending.reserve(n);
  const auto sync = [&](std::size_t s) {
    pending.clear();
    for (std::size_t p = synced[s]; p < log.size(); ++p) {
      const std::size_t j = log[p];
      if (written[j] == p + 1) pending.push_back(j);
    }
    synced[s] = log.size();
    // Independent loads from other rows (most miss the cache): prefetched a few ahead.
    double* const r = row(s);
    constexpr std::size_t ahead = 8;
    const std::size_t q = pending.size();
    for (std::size_t t = 0; t < std::min(ahead, q); ++t) __builtin_prefetch(row(pending[t]) + s);
    for (std::size_t t = 0; t < q; ++t) {
      if (t + ahead < q) __builtin_prefetch(row(pending[t + ahead]) + s);
      r[pending[t]] = row(pending[t])[s];
    }
  };
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (chain.empty()) chain.push_back(live.front());
    std::size_t x = 0, y = 0;
    double current = infinity;
    for (;;) {
      x = chain.back();
      sync(x);
      const bool has_previous = chain.size() > 1;
      if (has_previous) {
        y = chain[chain.size() - 2];
        current = row(x)[y];
      } else {
        current = infinity;
      }
      // x itself holds +∞, dead slots are penalised to +∞: the first least entry of the row, if below current, is
      // SciPy's choice (least index among equals, the previous chain element kept unless another is strictly
      // nearer).
      double least = infinity;
      const std::size_t at_least = run_first_minimum_penalised(isa, row(x), penalty.data(), m, least);
      if (least < current) {
        current = least;
        y = at_least;
      }
      if (has_previous && y == chain[chain.size() - 2]) break;
      chain.push_back(y);
    }
    chain.resize(chain.size() - 2);
    if (x > y) std::swap(x, y);
    // The rows the update reads must be complete: x was just scanned, but y may have been scanned before the
    // previous merge (it was below the merged pair in the chain).
    sync(x);
    sync(y);
    const std::size_t nx = size[x], ny = size[y];
    merges.a[k] = id[x];
    merges.b[k] = id[y];
    merges.height[k] = current;
    size[x] = 0;
    size_d[x] = 0.0;
    penalty[x] = infinity;
    written[x] = 0;
    live.erase(std::lower_bound(live.begin(), live.end(), x));
    // Row y for every column (the dead ones get values never read: they are penalised).
    lance_williams_rows(rule, row(x), row(y), current, nx, ny, size_d.data(), m, isa);
    size[y] = nx + ny;
    size_d[y] = static_cast<double>(nx + ny);
    row(y)[y] = infinity;
    log.push_back(y);
    written[y] = log.size();
    synced[y] = log.size();
    if (live.size() >= 64 && 2 * live.size() <= m) {
      // Compact: live slot live[r] becomes slot r, rows of live.size() entries padded to 8. In place: every entry
      // moves to a lower address, and rows and entries are moved in ascending order. Stale entries move with their
      // rows: the stamps and the log follow the slots (a dead slot's log entries point at slot m2, never written).
      const std::size_t m2 = live.size();
      const std::size_t stride2 = (m2 + 7) / 8 * 8;
      std::vector<std::size_t> slot_of(m + 1, m2);  // m: the previous sentinel
      for (std::size_t r = 0; r < m2; ++r) slot_of[live[r]] = r;
      for (std::size_t r = 0; r < m2; ++r) {
        const double* from = row(live[r]);
        double* to = base + r * stride2;
        for (std::size_t c = 0; c < m2; ++c) to[c] = from[live[c]];
      }
      for (std::size_t r = 0; r < m2; ++r) {
        id[r] = id[live[r]];
        size[r] = size[live[r]];
        size_d[r] = size_d[live[r]];
        penalty[r] = 0.0;
        written[r] = written[live[r]];
        synced[r] = synced[live[r]];
      }
      written[m2] = 0;
      for (std::size_t& j : log) j = slot_of[j];
      for (std::size_t& c : chain) c = slot_of[c];
      std::iota(live.begin(), live.end(), std::size_t{0});
      m = m2;
      stride = stride2;
    }
  }
  return merges;
}

/// SciPy's `label`: stable sort of the merges by height, then each merge's two clusters named by their ids (a
/// point i is i, the cluster formed by row r is n + r), smaller id first, and the merged size. Fills rows of
/// (a, b, height, size).
template <class Merge>
std::vector<Merge> relabel_merges(const RawMerges& raw, std::size_t n) {
  const std::size_t m = raw.height.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t p, std::size_t q) { return raw.height[p] < raw.height[q]; });
  std::vector<std::size_t> parent(2 * n - 1);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::vector<std::size_t> size(2 * n - 1, 1);
  const auto find = [&](std::size_t v) {
    std::size_t root = v;
    while (parent[root] != root) root = parent[root];
    while (parent[v] != root) {
      const std::size_t next = parent[v];
      parent[v] = root;
      v = next;
    }
    return root;
  };
  std::vector<Merge> merges(m);
  for (std::size_t r = 0; r < m; ++r) {
    const std::size_t p = order[r];
    const std::size_t ra = find(raw.a[p]), rb = find(raw.b[p]);
    const std::size_t id = n + r;
    parent[ra] = id;
    parent[rb] = id;
    size[id] = size[ra] + size[rb];
    merges[r] = Merge{std::min(ra, rb), std::max(ra, rb), raw.height[p], size[id]};
  }
  return merges;
}

}  // namespace cairn::detail
