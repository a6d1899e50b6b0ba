// Driver for scripts/ab/run.sh: pruning by revision A and by revision B (DensityMstPruner::prepare and ::run, per
// node) on random recursive trees of 10³, 10⁵ and 10⁶ nodes like bench/density_mst_bench.cpp's, 15 paired trials:
//   scripts/ab/run.sh HEAD~1 HEAD scripts/ab/prune_ab.cpp
#include <cairn_a/cluster/density_mst.hpp>
#include <cairn_b/cluster/density_mst.hpp>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <random>
template <class Tree>
Tree make(std::size_t n) {
  std::mt19937_64 rng(n);
  Tree t;
  t.order.resize(n);
  std::iota(t.order.begin(), t.order.end(), std::size_t{0});
  std::shuffle(t.order.begin(), t.order.end(), rng);
  t.rank.resize(n);
  t.density.resize(n);
  t.parent.assign(n, Tree::no_parent);
  t.edge_length.assign(n, 0.0);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = t.order[r];
    t.rank[i] = r;
    t.density[i] = double(n - r);
    if (r == 0) continue;
    t.parent[i] = t.order[rng() % r];
    t.edge_length[i] = -std::log(1.0 - u(rng));
  }
  t.subtree_size.assign(n, 1);
  return t;
}
template <class F>
double ns(F&& f, int reps) {
  auto t = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) f();
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t).count() / reps;
}
int main() {
  for (std::size_t n : {1000ul, 100000ul, 1000000ul}) {
    const auto ta = make<cairn_a::DensityTree>(n);
    const auto tb = make<cairn_b::DensityTree>(n);
    cairn_a::detail::DensityMstPruner pa;
    cairn_b::detail::DensityMstPruner pb;
    cairn_a::DensityMstParameters qa{.C1 = 2.0, .K1 = 0.0, .C2 = 2.0, .K2 = 0.0, .min_members = 5};
    cairn_b::DensityMstParameters qb{.C1 = 2.0, .K1 = 0.0, .C2 = 2.0, .K2 = 0.0, .min_members = 5};
    cairn_a::DensityMstClustering ca;
    cairn_b::DensityMstClustering cb;
    const int reps = int(2e7 / n) + 1;
    double pra = 1e300, prb = 1e300, rua = 1e300, rub = 1e300;
    int pf = 0, rf = 0;
    for (int t = 0; t < 15; ++t) {
      const double a1 = ns([&] { pa.prepare(ta); }, reps / 4 + 1), b1 = ns([&] { pb.prepare(tb); }, reps / 4 + 1);
      const double a2 = ns([&] { pa.run(qa, ca); }, reps), b2 = ns([&] { pb.run(qb, cb); }, reps);
      pra = std::min(pra, a1);
      prb = std::min(prb, b1);
      rua = std::min(rua, a2);
      rub = std::min(rub, b2);
      pf += b1 < a1;
      rf += b2 < a2;
    }
    std::printf(
        "n=%zu prepare A %.1f B %.1f ns/node (B faster %d/15); run A %.1f B %.1f ns/node (B faster %d/15); labels "
        "equal %d\n",
        n, pra / n, prb / n, pf, rua / n, rub / n, rf, int(ca.labels == cb.labels));
  }
}
