// Driver for scripts/ab/flags.sh: the working tree's headers compiled twice, in two translation units with
// different compiler flags (namespaces cairn_a and cairn_b, as scripts/ab/run.sh renames them), linked into one
// binary that alternates them in paired trials. Workloads (arguments):
//   scene        the bundled 300 x 14 scene clustered end to end (float tree + 2 pruning passes, one thread),
//                40 trials of 300 calls, microseconds per call
//   scene_tree   the same, the tree alone
//   tree N D T   a random N x D tree (float, or double with -DAB_SCALAR=double) on T threads, 7 trials, seconds
// Built three times: -DAB_PART=a / b (one revision's trial function, under that side's flags) and -DAB_PART=main.
// Inline functions outside cairn (the standard library, Eigen) are shared between the two sides by the linker
// (flags.sh gives Eigen one alignment on both sides, so that its allocations match).
#include <cstdio>
#include <cstdlib>
#include <string>

#ifndef AB_SCALAR
#define AB_SCALAR float
#endif

double trial_a(const std::string& workload, long n, long d, int threads);
double trial_b(const std::string& workload, long n, long d, int threads);
const char* isa_a();
const char* isa_b();

#if defined(AB_PART_MAIN)
#include <algorithm>

int main(int argc, char** argv) {
  const std::string workload = argc > 1 ? argv[1] : "scene";
  const long n = argc > 2 ? std::atol(argv[2]) : 20000, d = argc > 3 ? std::atol(argv[3]) : 16;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const char* requested = std::getenv("AB_TRIALS");  // paired trials (default 7 for a tree, 40 for the scene)
  const int trials = requested != nullptr ? std::atoi(requested) : workload == "tree" ? 7 : 40;
  double best_a = 1e300, best_b = 1e300;
  int b_faster = 0;
  for (int t = 0; t < trials; ++t) {
    const double a = trial_a(workload, n, d, threads);
    const double b = trial_b(workload, n, d, threads);
    best_a = std::min(best_a, a);
    best_b = std::min(best_b, b);
    b_faster += b < a;
  }
  std::printf("kernels A: %s, B: %s\n", isa_a(), isa_b());
  std::printf("A: %.6g  B: %.6g (minima, %s)  A / B = %.3f  B faster in %d of %d paired trials\n", best_a, best_b,
              workload == "tree" ? "s" : "us per call", best_a / best_b, b_faster, trials);
}
#else
#include AB_HEADER_MST
#include AB_HEADER_CSV

#include <chrono>
#include <random>

namespace {

template <class F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const char* AB_ISA() { return AB_NS::detail::kernel_isa_name(AB_NS::detail::active_kernel_isa()).data(); }

double AB_TRIAL(const std::string& workload, long n, long d, int threads) {
  if (workload == "scene" || workload == "scene_tree") {
    using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    static const Matrix x = AB_NS::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv").matrix().cast<float>();
    const bool prune = workload == "scene";
    return seconds([&] {
             for (int i = 0; i < 300; ++i) {
               const AB_NS::DensityTree tree(x, AB_NS::Euclidean{}, AB_NS::InverseSum{}, {.threads = {1}});
               if (prune) {
                 const auto c = AB_NS::prune(tree, AB_NS::DensityMstParameters{});
                 asm volatile("" ::"r"(c.labels.data()));
               }
               asm volatile("" ::"r"(tree.parent.data()));
             }
           }) /
           300 * 1e6;
  }
  static const auto x = [&] {
    Eigen::Matrix<AB_SCALAR, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(n, d);
    std::mt19937 rng(7);
    std::normal_distribution<AB_SCALAR> g;
    for (long i = 0; i < n; ++i)
      for (long k = 0; k < d; ++k) m(i, k) = g(rng) + AB_SCALAR(i % 7);
    return m;
  }();
  return seconds([&] {
    const AB_NS::DensityTree tree(x, AB_NS::Euclidean{}, AB_NS::InverseSum{}, {.threads = {threads}});
    asm volatile("" ::"r"(tree.parent.data()));
  });
}
#endif
