// ROC/AUC benchmarks: AUC, full ROC curve, average precision, DeLong variance, the paired
// DeLong test and a 1000-replicate bootstrap for n = 10³ … 10⁷ float scores, against two references measured in
// the same run: a std::sort-based AUC (sort (score, label) pairs, one walk) and a single pass over the data
// (a sum of the scores) — the memory-speed floor. After the Google Benchmark output, a table gives each
// benchmark's time, its ratio to the std::sort reference and the single pass's share of its time (fastest of the
// repetitions, so that other load on the machine counts as little as possible).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <cairn/roc.hpp>

namespace {

struct Data {
  std::vector<float> scores;
  std::vector<float> scores2;  // a second, correlated classifier (paired DeLong test)
  std::vector<std::uint8_t> labels;
  std::vector<double> weights;
};

// Balanced classes, positive scores shifted by one standard deviation (AUC ≈ 0.76); seeded.
const Data& data(std::size_t n) {
  static std::map<std::size_t, Data> cache;
  auto [it, fresh] = cache.try_emplace(n);
  if (fresh) {
    cairn::Rng rng(20240501 + n);
    Data& d = it->second;
    d.scores.resize(n);
    d.scores2.resize(n);
    d.labels.resize(n);
    d.weights.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      d.labels[i] = cairn::uniform01(rng) < 0.5 ? 1 : 0;
      d.scores[i] = static_cast<float>(cairn::standard_normal(rng) + d.labels[i]);
      d.scores2[i] = static_cast<float>(d.scores[i] + 0.8 * cairn::standard_normal(rng));
      d.weights[i] = cairn::uniform_real(rng, 0.5, 1.5);
    }
  }
  return it->second;
}

// The reference: std::sort of (score, label) pairs, then one walk over the groups of equal scores.
double std_sort_auc(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels) {
  std::vector<std::pair<float, std::uint8_t>> pairs(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) pairs[i] = {scores[i], labels[i]};
  std::sort(pairs.begin(), pairs.end());
  std::uint64_t twice_u = 0;
  std::uint64_t negatives_below = 0;
  std::uint64_t positives = 0;
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t j = i;
    std::uint64_t p = 0;
    for (; j < pairs.size() && pairs[j].first == pairs[i].first; ++j) p += pairs[j].second;
    const std::uint64_t q = (j - i) - p;
    twice_u += p * (2 * negatives_below + q);
    negatives_below += q;
    positives += p;
    i = j;
  }
  return static_cast<double>(twice_u) / (2.0 * static_cast<double>(positives) * static_cast<double>(negatives_below));
}

void BM_single_pass(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (const float s : d.scores) sum += s;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_std_sort_auc(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(std_sort_auc(d.scores, d.labels));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_auc(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::auc(d.scores, d.labels));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  const double reference = std_sort_auc(d.scores, d.labels);
  if (cairn::auc(d.scores, d.labels) != reference) state.SkipWithError("AUC differs from the std::sort reference");
}

void BM_auc_double(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  const std::vector<double> scores(d.scores.begin(), d.scores.end());
  for (auto _ : state) benchmark::DoNotOptimize(cairn::auc(scores, d.labels));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_auc_weighted(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::auc(d.scores, d.labels, d.weights));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_roc_curve(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto curve = cairn::roc_curve(d.scores, d.labels);
    benchmark::DoNotOptimize(curve.recall.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_average_precision(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::average_precision(d.scores, d.labels));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_delong_variance(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::delong_variance(d.scores, d.labels));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_delong_test(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::delong_test(d.scores, d.scores2, d.labels).z);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_best_threshold(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::best_threshold(d.scores, d.labels).threshold);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Everything `cairn roc` reports, from one ranking (roc_summary)...
void BM_roc_summary(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::roc_summary(d.scores, d.labels).auc);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// ... and the same figures from the seven separate calls it replaces (each ranks the data again).
void BM_roc_separate_calls(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(cairn::auc(d.scores, d.labels));
    benchmark::DoNotOptimize(cairn::hanley_mcneil_ci(d.scores, d.labels).lower);
    benchmark::DoNotOptimize(cairn::delong_variance(d.scores, d.labels));
    benchmark::DoNotOptimize(cairn::delong_ci(d.scores, d.labels).lower);
    benchmark::DoNotOptimize(cairn::average_precision(d.scores, d.labels));
    benchmark::DoNotOptimize(cairn::best_threshold(d.scores, d.labels).threshold);
    benchmark::DoNotOptimize(cairn::roc_curve(d.scores, d.labels).size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// 1000 stratified replicates; range(1) = threads.
void BM_bootstrap_1000(benchmark::State& state) {
  const auto& d = data(static_cast<std::size_t>(state.range(0)));
  const cairn::BootstrapOptions options{.replicates = 1000, .seed = 1, .threads = {static_cast<int>(state.range(1))}};
  for (auto _ : state) benchmark::DoNotOptimize(cairn::bootstrap_auc_ci(d.scores, d.labels, options).lower);
  state.SetItemsProcessed(state.iterations() * state.range(0) * 1000);
}

constexpr int repetitions = 3;

void sizes(benchmark::internal::Benchmark* b) {
  for (const long n : {1000L, 100000L, 1000000L, 10000000L}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(repetitions);
}

BENCHMARK(BM_single_pass)->Apply(sizes);
BENCHMARK(BM_std_sort_auc)->Apply(sizes);
BENCHMARK(BM_auc)->Apply(sizes);
BENCHMARK(BM_auc_double)->Apply(sizes);
BENCHMARK(BM_auc_weighted)->Apply(sizes);
BENCHMARK(BM_roc_curve)->Apply(sizes);
BENCHMARK(BM_average_precision)->Apply(sizes);
BENCHMARK(BM_delong_variance)->Apply(sizes);
BENCHMARK(BM_delong_test)->Apply(sizes);
BENCHMARK(BM_best_threshold)->Apply(sizes);
BENCHMARK(BM_roc_summary)->Apply(sizes);
BENCHMARK(BM_roc_separate_calls)->Apply(sizes);
// 10⁷ × 1000 replicates (2·10¹⁰ random draws) takes minutes: up to 10⁶ only.
BENCHMARK(BM_bootstrap_1000)
    ->ArgsProduct({{1000, 100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1)
    ->Repetitions(repetitions);

// Keeps the fastest real time of every benchmark (over its repetitions) for the summary table.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const double seconds = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      const std::string name = run.run_name.function_name + "/" + run.run_name.args;
      auto [it, fresh] = fastest_.try_emplace(name, seconds);
      if (!fresh) it->second = std::min(it->second, seconds);
    }
  }
  [[nodiscard]] const std::map<std::string, double>& fastest() const { return fastest_; }

 private:
  std::map<std::string, double> fastest_;
};

void print_summary(const std::map<std::string, double>& fastest) {
  std::printf(
      "\nSummary (fastest of %d repetitions; ratio = time / std::sort-reference AUC at the same n;\n"
      "single pass = share of the time that one sum over the scores takes):\n",
      repetitions);
  std::printf("%-28s %10s %12s %10s %12s\n", "benchmark", "n", "time [ms]", "ratio", "single pass");
  const char* names[] = {"BM_std_sort_auc",      "BM_auc",
                         "BM_auc_double",        "BM_auc_weighted",
                         "BM_roc_curve",         "BM_average_precision",
                         "BM_delong_variance",   "BM_delong_test",
                         "BM_best_threshold",    "BM_roc_summary",
                         "BM_roc_separate_calls"};
  for (const long n : {1000L, 100000L, 1000000L, 10000000L}) {
    std::string suffix(1, '/');
    suffix += std::to_string(n);
    const auto reference = fastest.find("BM_std_sort_auc" + suffix);
    const auto pass = fastest.find("BM_single_pass" + suffix);
    if (reference == fastest.end() || pass == fastest.end()) continue;
    auto row = [&](const std::string& label, double seconds) {
      std::printf("%-28s %10ld %12.3f %10.3f %11.1f%%\n", label.c_str(), n, 1e3 * seconds, seconds / reference->second,
                  100.0 * pass->second / seconds);
    };
    for (const char* name : names) {
      const auto it = fastest.find(name + suffix);
      if (it != fastest.end()) row(name, it->second);
    }
    for (const int threads : {1, 2}) {
      const auto it = fastest.find("BM_bootstrap_1000" + suffix + "/" + std::to_string(threads));
      if (it == fastest.end()) continue;
      std::string label = "BM_bootstrap_1000, threads ";
      label += std::to_string(threads);
      row(label, it->second);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_summary(reporter.fastest());
  benchmark::Shutdown();
  return 0;
}
