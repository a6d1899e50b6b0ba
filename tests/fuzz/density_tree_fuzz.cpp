// Structured fuzz target: make_density_tree / DensityTree on random shapes, values (NaN, ±Inf, huge, subnormal,
// duplicates) and parameters (density kind, thread count 0-3, float or double, fast or generic path), against a naive
// O(n²) oracle of the nearest-denser-neighbour tree written here (the documented summation order: 16 lanes
// j mod 16, folded by halves, in blocks of 128; the order by density then index; the parent the nearest denser
// point, ties to the lower index). Property: cairn::invalid_input exactly when a coordinate is not finite, else a
// consistent tree; bit for bit the oracle's on the generic path, and on the fast path for integer coordinates
// (exact distances).
#include <cairn/cluster/density_mst.hpp>
#include <cairn/cluster/density_tree.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "fuzz_support.hpp"

namespace {

constexpr std::size_t none = cairn::DensityTree::no_parent;

struct Oracle {
  std::vector<double> density, edge_length;
  std::vector<std::size_t> order, rank, parent, subtree_size;
};

template <class Policy>
Oracle oracle(std::size_t n, const std::vector<double>& D, const Policy& policy) {
  Oracle t;
  t.density.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t J = 0; J * 128 < n; ++J) {
      double lane[16] = {};
      for (std::size_t j = J * 128; j < std::min(n, J * 128 + 128); ++j) {
        if (j != i) lane[j % 16] += policy.contribution(D[i * n + j]);
      }
      for (std::size_t w = 8; w > 0; w /= 2)
        for (std::size_t l = 0; l < w; ++l) lane[l] += lane[l + w];
      sum += lane[0];
    }
    t.density[i] = policy.finish(sum);
  }
  t.order.resize(n);
  std::iota(t.order.begin(), t.order.end(), std::size_t{0});
  std::sort(t.order.begin(), t.order.end(), [&](std::size_t a, std::size_t b) {
    return t.density[a] > t.density[b] || (t.density[a] == t.density[b] && a < b);
  });
  t.rank.resize(n);
  for (std::size_t r = 0; r < n; ++r) t.rank[t.order[r]] = r;
  t.parent.assign(n, none);
  t.edge_length.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (t.rank[j] >= t.rank[i]) continue;
      const double dij = D[i * n + j];
      if (t.parent[i] == none || dij < t.edge_length[i] || (dij == t.edge_length[i] && j < t.parent[i])) {
        t.parent[i] = j;
        t.edge_length[i] = dij;
      }
    }
  }
  t.subtree_size.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = i; a != none; a = t.parent[a]) ++t.subtree_size[a];
  return t;
}

/// What every returned tree satisfies, whatever the values.
void check_consistent(const cairn::DensityTree& t, std::size_t n) {
  using cairn_fuzz::check;
  check(t.size() == n && t.density.size() == n && t.order.size() == n && t.rank.size() == n &&
            t.edge_length.size() == n && t.subtree_size.size() == n,
        "tree vectors of the wrong size");
  std::vector<char> seen(n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    check(t.order[r] < n && !seen[t.order[r]], "order is not a permutation");
    seen[t.order[r]] = 1;
    check(t.rank[t.order[r]] == r, "rank is not the inverse of order");
    check(!std::isnan(t.density[t.order[r]]), "a NaN density");
    if (r > 0) {
      const std::size_t a = t.order[r - 1], b = t.order[r];
      check(t.density[a] > t.density[b] || (t.density[a] == t.density[b] && a < b), "order not by density, index");
    }
  }
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == t.root()) {
      check(t.parent[i] == none && t.edge_length[i] == 0.0, "the root has a parent");
    } else {
      check(t.parent[i] < n && t.rank[t.parent[i]] < t.rank[i], "a parent is not denser");
      check(!std::isnan(t.edge_length[i]) && t.edge_length[i] >= 0.0, "a NaN or negative edge length");
    }
  }
  for (std::size_t r = n; r-- > 0;) {
    const std::size_t i = t.order[r];
    size[i] += 1;
    if (t.parent[i] != none) size[t.parent[i]] += size[i];
  }
  check(size == t.subtree_size, "subtree sizes do not add up");
}

void check_equal(const cairn::DensityTree& t, const Oracle& o) {
  using cairn_fuzz::check;
  check(t.density == o.density, "density differs from the oracle");
  check(t.order == o.order && t.rank == o.rank, "order differs from the oracle");
  check(t.parent == o.parent, "parent differs from the oracle");
  check(t.edge_length == o.edge_length, "edge length differs from the oracle");
  check(t.subtree_size == o.subtree_size, "subtree sizes differ from the oracle");
}

template <class Policy>
void run(const Eigen::MatrixXd& x, bool integer, cairn::DensityKind kind, const Policy& policy, int threads,
         bool single) {
  const auto n = static_cast<std::size_t>(x.rows());
  const bool finite = x.allFinite();
  const cairn::DensityTreeOptions options{cairn::Threads{threads}};
  const auto generic = [](const auto& a, const auto& b) { return cairn::Euclidean{}(a, b); };

  cairn::DensityTree fast, slow;
  const bool fast_ok = cairn_fuzz::documented([&] {
    if (single) {
      const Eigen::MatrixXf xf = x.cast<float>();
      fast = cairn::make_density_tree(xf, kind, cairn::Euclidean{}, options);
    } else {
      fast = cairn::make_density_tree(x, kind, cairn::Euclidean{}, options);
    }
  });
  const bool slow_ok = cairn_fuzz::documented([&] { slow = cairn::DensityTree(x, generic, policy, options); });
  // Huge finite coordinates may still be refused (a squared distance that overflows); NaN/Inf always are.
  if (!finite) cairn_fuzz::check(!fast_ok && !slow_ok, "non-finite coordinates were accepted");
  if (integer) cairn_fuzz::check(fast_ok && slow_ok, "integer coordinates were refused");
  if (fast_ok) check_consistent(fast, n);
  if (!slow_ok) return;
  check_consistent(slow, n);

  std::vector<double> D(n * n, 0.0);
  const auto view = cairn::points(x);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) D[i * n + j] = D[j * n + i] = generic(view.point(i), view.point(j));
  const Oracle o = oracle(n, D, policy);
  check_equal(slow, o);
  if (!integer || !fast_ok) return;
  // Integer coordinates: the squared distances are exact on every path, so the fast path gives the correctly
  // rounded square root in its own precision.
  if (!single) {
    check_equal(fast, o);
    return;
  }
  std::vector<double> Df(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double s = (x.row(static_cast<Eigen::Index>(i)) - x.row(static_cast<Eigen::Index>(j))).squaredNorm();
      Df[i * n + j] = Df[j * n + i] = static_cast<double>(std::sqrt(static_cast<float>(s)));
    }
  }
  check_equal(fast, oracle(n, Df, policy));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cairn_fuzz::Input in(data, size);
  const std::uint8_t mode = in.byte();
  const bool integer = (mode & 1u) != 0;
  const bool single = integer && (mode & 2u) != 0;  // float coordinates (integers stay exact in float)
  const auto kind = (mode & 4u) != 0 ? cairn::DensityKind::sum_inverse : cairn::DensityKind::inverse_sum;
  // Mostly one thread: a pool hand-off costs a scheduler wake-up, which dominates a small input under nice.
  const int threads = std::array<int, 8>{1, 1, 1, 1, 1, 0, 2, 3}[in.in_range(0, 7)];
  const std::size_t n = in.in_range(1, 150);
  const std::size_t d = in.in_range(1, 5);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  const bool duplicates = (mode & 8u) != 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      if (duplicates && i > 0 && (in.byte() & 3u) == 0) {
        x(i, k) = x(i - 1, k);
      } else {
        x(i, k) = integer ? static_cast<double>(static_cast<std::int8_t>(in.byte()) / 4) : in.value();
      }
    }
  }
  if (kind == cairn::DensityKind::sum_inverse) {
    run(x, integer, kind, cairn::SumInverse{}, threads, single);
  } else {
    run(x, integer, kind, cairn::InverseSum{}, threads, single);
  }
  return 0;
}
