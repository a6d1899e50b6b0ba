// REINFORCE benchmarks: one sample + update of Peng & Bhanu's (1998) local network (4 → 3 → 20, outputs fed by the
// hidden units) and of their global one (4 → 8 → 20), with Williams' rule and with the trace-eligibility rule
// (α = 0.2, γ = 0.85, δ = 0.005), against a straightforward Eigen implementation of the same step measured in the
// same run (Eigen::MatrixXd weights, Eigen::VectorXd activations, temporaries allocated every step as a user would
// write it). Both draw the same uniform numbers and compute the same reward. After the Google Benchmark output,
// a table gives updates per second and the ratio to the Eigen step (fastest real time of the repetitions; on a
// loaded machine run it with --benchmark_enable_random_interleaving=true so both see the same load).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <cairn/core/random.hpp>
#include <cairn/reinforce.hpp>

namespace {

constexpr int repetitions = 10;
constexpr std::size_t n_inputs = 4, n_outputs = 20, n_samples = 64;

// 64 seeded input vectors in [0, 1]^4, swept in turn (a training sweep over a region's images).
const std::vector<Eigen::Vector4d>& samples() {
  static const std::vector<Eigen::Vector4d> s = [] {
    cairn::Rng rng(1998);
    std::vector<Eigen::Vector4d> v(n_samples);
    for (auto& x : v) {
      for (int j = 0; j < 4; ++j) x(j) = cairn::uniform01(rng);
    }
    return v;
  }();
  return s;
}

// The reward: the fraction of output bits that agree with a fixed target pattern (cheap, the same for both).
template <class Bits>
double agreement(const Bits& y) {
  int agree = 0;
  for (std::size_t k = 0; k < n_outputs; ++k) {
    const bool bit = y[static_cast<decltype(y.size())>(k)] != 0;
    agree += bit == (((0x5A3C7U >> k) & 1U) != 0) ? 1 : 0;
  }
  return agree / static_cast<double>(n_outputs);
}

cairn::ReinforceOptions options_for(bool trace_rule) {
  if (trace_rule) {
    return {.rule = cairn::ReinforceRule::trace_eligibility,
            .learning_rate = 0.2,
            .trace_decay = 0.85,
            .weight_decay = 0.005};
  }
  return {.rule = cairn::ReinforceRule::williams, .learning_rate = 0.2, .trace_decay = 0.85};
}

void BM_cairn_step(benchmark::State& state) {
  const auto hidden = static_cast<std::size_t>(state.range(0));
  const bool trace_rule = state.range(1) != 0;
  cairn::BernoulliNetwork net(cairn::NetworkShape{.inputs = n_inputs, .hidden = hidden, .outputs = n_outputs});
  cairn::Rng init(7);
  net.randomize(init, 0.5);
  cairn::ReinforceLearner learner(net, options_for(trace_rule));
  cairn::Rng rng(11);
  const auto& xs = samples();
  std::size_t i = 0;
  double total = 0.0;
  for (auto _ : state) {
    total += learner.step(xs[i], rng, [](std::span<const std::uint8_t> y) { return agreement(y); });
    i = i + 1 == n_samples ? 0 : i + 1;
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations());
}

// The same step as a user would write it with Eigen: matrices and vectors, temporaries every step.
struct EigenNetwork {
  Eigen::MatrixXd w1, w2;  // hidden × inputs, outputs × hidden
  Eigen::VectorXd b1, b2;
  Eigen::VectorXd trace1, trace2;
  double reward_trace = 0.0;
};

void BM_eigen_step(benchmark::State& state) {
  const auto hidden = static_cast<Eigen::Index>(state.range(0));
  const bool trace_rule = state.range(1) != 0;
  const cairn::ReinforceOptions o = options_for(trace_rule);
  const auto n_out = static_cast<Eigen::Index>(n_outputs);
  EigenNetwork net;
  cairn::Rng init(7);
  net.w1.resize(hidden, 4);
  net.b1.resize(hidden);
  net.w2.resize(n_out, hidden);
  net.b2.resize(n_out);
  for (Eigen::Index h = 0; h < hidden; ++h) {
    for (Eigen::Index j = 0; j < 4; ++j) net.w1(h, j) = cairn::uniform_real(init, -0.5, 0.5);
    net.b1(h) = cairn::uniform_real(init, -0.5, 0.5);
  }
  for (Eigen::Index k = 0; k < n_out; ++k) {
    for (Eigen::Index h = 0; h < hidden; ++h) net.w2(k, h) = cairn::uniform_real(init, -0.5, 0.5);
    net.b2(k) = cairn::uniform_real(init, -0.5, 0.5);
  }
  net.trace1 = Eigen::VectorXd::Zero(hidden);
  net.trace2 = Eigen::VectorXd::Zero(n_out);
  auto logistic = [](double s) { return 1.0 / (1.0 + std::exp(-s)); };
  cairn::Rng rng(11);
  const auto& xs = samples();
  std::size_t i = 0;
  double total = 0.0;
  for (auto _ : state) {
    const Eigen::VectorXd x = xs[i];
    Eigen::VectorXd p1 = (net.w1 * x + net.b1).unaryExpr(logistic);
    Eigen::VectorXd h(hidden);
    for (Eigen::Index u = 0; u < hidden; ++u) h(u) = cairn::uniform01(rng) < p1(u) ? 1.0 : 0.0;
    Eigen::VectorXd p2 = (net.w2 * h + net.b2).unaryExpr(logistic);
    Eigen::VectorXd y(n_out);
    for (Eigen::Index k = 0; k < n_out; ++k) y(k) = cairn::uniform01(rng) < p2(k) ? 1.0 : 0.0;
    const double r = agreement(y);
    const double factor = o.learning_rate * (r - net.reward_trace);
    Eigen::VectorXd e1 = trace_rule ? Eigen::VectorXd(h - net.trace1) : Eigen::VectorXd(h - p1);
    Eigen::VectorXd e2 = trace_rule ? Eigen::VectorXd(y - net.trace2) : Eigen::VectorXd(y - p2);
    const double keep = 1.0 - o.weight_decay;
    net.w1 = keep * net.w1 + factor * e1 * x.transpose();
    net.b1 = keep * net.b1 + factor * e1;
    net.w2 = keep * net.w2 + factor * e2 * h.transpose();
    net.b2 = keep * net.b2 + factor * e2;
    net.reward_trace = o.trace_decay * net.reward_trace + (1.0 - o.trace_decay) * r;
    net.trace1 = o.trace_decay * net.trace1 + (1.0 - o.trace_decay) * h;
    net.trace2 = o.trace_decay * net.trace2 + (1.0 - o.trace_decay) * y;
    total += r;
    i = i + 1 == n_samples ? 0 : i + 1;
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations());
}

void shapes(benchmark::internal::Benchmark* b) {
  for (long hidden : {3L, 8L}) {
    for (long trace_rule : {0L, 1L}) b->Args({hidden, trace_rule});
  }
  b->ArgNames({"hidden", "trace_rule"})->Repetitions(repetitions)->MinTime(0.1);
}

BENCHMARK(BM_cairn_step)->Apply(shapes);
BENCHMARK(BM_eigen_step)->Apply(shapes);

// Keeps the fastest real time per iteration of every benchmark (over its repetitions) for the summary table.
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
  std::printf("\nSummary (fastest of %d repetitions; one step = sample + reward + update):\n", repetitions);
  std::printf("%-10s %-18s %16s %16s %10s\n", "network", "rule", "cairn [upd/s]", "Eigen [upd/s]", "speed-up");
  for (const long hidden : {3L, 8L}) {
    for (const long trace_rule : {0L, 1L}) {
      const std::string args = "hidden:" + std::to_string(hidden) + "/trace_rule:" + std::to_string(trace_rule);
      const auto ours = fastest.find("BM_cairn_step/" + args);
      const auto eigen = fastest.find("BM_eigen_step/" + args);
      if (ours == fastest.end() || eigen == fastest.end()) continue;
      const std::string network = "4-" + std::to_string(hidden) + "-20";
      std::printf("%-10s %-18s %16.3e %16.3e %9.2fx\n", network.c_str(),
                  trace_rule != 0 ? "trace_eligibility" : "williams", 1.0 / ours->second, 1.0 / eigen->second,
                  eigen->second / ours->second);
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
