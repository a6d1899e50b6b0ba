// Driver for scripts/ab/run.sh: cairn::auc of n float scores (N(0, 1) + label, balanced uint8_t labels, seeded) by
// revision A and by revision B, alternated in paired trials (the order flips every trial). Size and trial count
// from the environment (defaults: 10^7 scores, 30 trials):
//   AB_N=10000000 AB_TRIALS=30 scripts/ab/run.sh HEAD~1 WORKTREE scripts/ab/auc_ab.cpp
// Prints both minima and medians, the median of the per-trial ratios B/A, how often B was faster, and whether the
// two AUCs are bit-identical.
#include <algorithm>
#include <cairn_a/roc.hpp>
#include <cairn_b/roc.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

template <class F>
double ms(F&& f) {
  const auto t = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

int main() {
  const char* n_env = std::getenv("AB_N");
  const char* t_env = std::getenv("AB_TRIALS");
  const std::size_t n = n_env != nullptr ? std::strtoull(n_env, nullptr, 10) : 10000000;
  const int trials = t_env != nullptr ? std::atoi(t_env) : 30;
  std::vector<float> scores(n);
  std::vector<std::uint8_t> labels(n);
  std::mt19937_64 rng(42);
  std::normal_distribution<float> g;
  for (std::size_t i = 0; i < n; ++i) {
    labels[i] = static_cast<std::uint8_t>(i & 1);
    scores[i] = g(rng) + static_cast<float>(labels[i]);
  }
  std::vector<double> ta, tb, ratio;
  double auc_a = 0.0, auc_b = 0.0;
  int b_faster = 0;
  for (int t = 0; t < trials; ++t) {
    double a = 0.0, b = 0.0;
    const auto run_a = [&] { a = ms([&] { auc_a = cairn_a::auc(scores, labels); }); };
    const auto run_b = [&] { b = ms([&] { auc_b = cairn_b::auc(scores, labels); }); };
    if (t % 2 == 0) {
      run_a();
      run_b();
    } else {
      run_b();
      run_a();
    }
    ta.push_back(a);
    tb.push_back(b);
    ratio.push_back(b / a);
    b_faster += b < a ? 1 : 0;
  }
  std::printf("auc of n=%zu floats, %d paired trials: A min %.1f ms median %.1f ms; B min %.1f ms median %.1f ms\n", n,
              trials, *std::min_element(ta.begin(), ta.end()), median(ta), *std::min_element(tb.begin(), tb.end()),
              median(tb));
  std::printf("median B/A %.3f, B faster in %d of %d; AUC A %.17g, B %.17g (%s)\n", median(ratio), b_faster, trials,
              auc_a, auc_b, auc_a == auc_b ? "identical" : "DIFFERENT");
}
