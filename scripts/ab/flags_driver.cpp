// Driver for scripts/ab/flags.sh: the working tree's headers compiled into two binaries that differ only in
// their compiler flags (say plain -O3 against -O3 -march=native); each run times one workload and prints its
// minimum. Workloads (argument 1):
//   scene        the bundled 300 x 14 scene clustered end to end (float tree + 2 pruning passes, one thread),
//                minimum over 30 rounds of 300 calls, in microseconds per call
//   tree N D T   a random N x D tree (float, or double with -DAB_SCALAR=double) on T threads, minimum of 3
//                builds, in seconds
#include <cairn/cluster/density_mst.hpp>
#include <cairn/io/csv.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#ifndef AB_SCALAR
#define AB_SCALAR float
#endif

namespace {

template <class F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string workload = argc > 1 ? argv[1] : "scene";
  double best = 1e300;
  if (workload == "scene") {
    using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Matrix x = cairn::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv").matrix().cast<float>();
    for (int round = 0; round < 30; ++round) {
      best = std::min(best, seconds([&] {
                              for (int i = 0; i < 300; ++i) {
                                const cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{},
                                                              {.threads = {1}});
                                const auto c = cairn::prune(tree, cairn::DensityMstParameters{});
                                asm volatile("" ::"r"(c.labels.data()));
                              }
                            }) / 300 *
                                1e6);
    }
    std::printf("%s scene %.2f us\n", cairn::detail::kernel_isa_name(cairn::detail::active_kernel_isa()).data(), best);
    return 0;
  }
  const long n = argc > 2 ? std::atol(argv[2]) : 20000, d = argc > 3 ? std::atol(argv[3]) : 16;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  Eigen::Matrix<AB_SCALAR, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(n, d);
  std::mt19937 rng(7);
  std::normal_distribution<AB_SCALAR> g;
  for (long i = 0; i < n; ++i)
    for (long k = 0; k < d; ++k) x(i, k) = g(rng) + AB_SCALAR(i % 7);
  for (int r = 0; r < 3; ++r) {
    best = std::min(best, seconds([&] {
                      const cairn::DensityTree tree(x, cairn::Euclidean{}, cairn::InverseSum{}, {.threads = {threads}});
                      asm volatile("" ::"r"(tree.parent.data()));
                    }));
  }
  std::printf("%s tree n=%ld d=%ld threads=%d %s %.4f s\n",
              cairn::detail::kernel_isa_name(cairn::detail::active_kernel_isa()).data(), n, d, threads,
              sizeof(AB_SCALAR) == 4 ? "float" : "double", best);
}
