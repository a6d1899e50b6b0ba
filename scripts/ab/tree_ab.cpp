// Driver for scripts/ab/run.sh: one random tree built by revision A and by revision B, alternated in 12 paired
// trials. Size and threads from the environment; the scalar type by AB_CXXFLAGS=-DAB_SCALAR=double (default float):
//   AB_N=16384 AB_D=16 AB_T=2 scripts/ab/run.sh HEAD~1 HEAD scripts/ab/tree_ab.cpp
#include <cairn_a/cluster/density_tree.hpp>
#include <cairn_b/cluster/density_tree.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#ifndef AB_SCALAR
#define AB_SCALAR float
#endif
template <class F>
double ms(F&& f) {
  auto t = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
int main() {
  const long n = std::atol(std::getenv("AB_N")), d = std::atol(std::getenv("AB_D"));
  const int th = std::atoi(std::getenv("AB_T"));
  Eigen::Matrix<AB_SCALAR, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(n, d);
  std::mt19937 rng(7);
  std::normal_distribution<AB_SCALAR> g;
  for (long i = 0; i < n; ++i)
    for (long k = 0; k < d; ++k) x(i, k) = g(rng) + AB_SCALAR(i % 7);
  double ba = 1e300, bb = 1e300;
  int bf = 0;
  int differ = 0;
  for (int t = 0; t < 12; ++t) {
    std::vector<std::size_t> pa, pb;
    const double a = ms([&] {
      const cairn_a::DensityTree tr(x, cairn_a::Euclidean{}, cairn_a::InverseSum{}, {.threads = {th}});
      pa = tr.parent;
    });
    const double b = ms([&] {
      const cairn_b::DensityTree tr(x, cairn_b::Euclidean{}, cairn_b::InverseSum{}, {.threads = {th}});
      pb = tr.parent;
    });
    ba = std::min(ba, a);
    bb = std::min(bb, b);
    bf += b < a;
    if (t == 0)
      for (long i = 0; i < n; ++i) differ += pa[i] != pb[i];
  }
  std::printf("n=%ld d=%ld threads=%d: A %.2f ms, B %.2f ms (minima), B faster in %d of 12; parents differing %d\n", n,
              d, th, ba, bb, bf, differ);
}
