// Driver for scripts/ab/run.sh: the bundled 300 x 14 scene clustered end to end (float tree + 2 pruning passes,
// one thread) by revision A and revision B, alternated in 200 paired trials of 300 calls each.
#include <cairn_a/cluster/density_mst.hpp>
#include <cairn_a/io/csv.hpp>
#include <cairn_b/cluster/density_mst.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace {

template <class F>
double microseconds_per_call(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 300; ++i) f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / 300;
}

}  // namespace

int main() {
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Matrix x = cairn_a::io::read_csv(CAIRN_SOURCE_DIR "/examples/data/scene_3.csv").matrix().cast<float>();
  const auto run_a = [&] {
    const cairn_a::DensityTree tree(x, cairn_a::Euclidean{}, cairn_a::InverseSum{}, {.threads = {1}});
    const auto c = cairn_a::prune(tree, cairn_a::DensityMstParameters{});
    asm volatile("" ::"r"(c.labels.data()));
  };
  const auto run_b = [&] {
    const cairn_b::DensityTree tree(x, cairn_b::Euclidean{}, cairn_b::InverseSum{}, {.threads = {1}});
    const auto c = cairn_b::prune(tree, cairn_b::DensityMstParameters{});
    asm volatile("" ::"r"(c.labels.data()));
  };
  const cairn_a::DensityTree ta(x, cairn_a::Euclidean{}, cairn_a::InverseSum{}, {.threads = {1}});
  const cairn_b::DensityTree tb(x, cairn_b::Euclidean{}, cairn_b::InverseSum{}, {.threads = {1}});
  int differing = 0;
  for (std::size_t i = 0; i < ta.size(); ++i)
    differing += ta.density[i] != tb.density[i] || ta.parent[i] != tb.parent[i];
  std::printf("points whose density or parent differ between A and B: %d of %zu\n", differing, ta.size());
  double best_a = 1e300, best_b = 1e300;
  int b_faster = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double a = microseconds_per_call(run_a);
    const double b = microseconds_per_call(run_b);
    best_a = std::min(best_a, a);
    best_b = std::min(best_b, b);
    b_faster += b < a;
  }
  std::printf("A: %.2f us   B: %.2f us (minima)   B faster in %d of 200 paired trials\n", best_a, best_b, b_faster);
}
