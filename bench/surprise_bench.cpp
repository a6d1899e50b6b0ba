// Surprise benchmarks: one landmark-detector step (expected surprise from N = 100 samples, the measurement's
// surprise, the update) with the incremental EDCM place model at W = 10⁴ and 10⁵, histograms of 300 non-zeros, a
// place of 20 histograms; against a straightforward dense re-fit measured in the same run (each of the N + 1
// surprises re-fits the EDCM to the place's dense D × W counts without and with the measurement, sums term by term,
// and takes the KL over all W words). The paired benchmark times both in each iteration on the same samples, reports
// the ratio, and the largest relative difference of the two results (a check that both compute the same thing).
#include <benchmark/benchmark.h>

// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 sum reduction (avx512fintrin.h) when this file
// is built with -march=native; the warning is in Eigen's packet code, not in the benchmark or in cairn.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <limits>
#include <memory>
#include <span>
#include <time.h>
#include <vector>

#include <Eigen/Core>

#include <cairn/surprise.hpp>

namespace {

constexpr std::size_t place_size = 20;
constexpr std::size_t nonzeros = 300;
constexpr std::size_t samples = 100;

struct Data {
  std::vector<cairn::SparseHistogram> place;   // the place's measurements
  std::vector<cairn::SparseHistogram> stream;  // measurements pushed by the benchmark, same place
};

// A place over 1500 words of W: each histogram holds 300 distinct words with counts 1–3; seeded.
cairn::SparseHistogram place_histogram(std::size_t W, const std::vector<std::size_t>& support, cairn::Rng& rng) {
  std::vector<std::size_t> words = support;
  cairn::shuffle(words.begin(), words.end(), rng);
  words.resize(nonzeros);
  std::sort(words.begin(), words.end());
  std::vector<cairn::WordCount> entries;
  for (const std::size_t w : words) entries.push_back({w, 1 + static_cast<std::size_t>(cairn::uniform_index(rng, 3))});
  return cairn::SparseHistogram(W, std::move(entries));
}

const Data& data(std::size_t W) {
  static std::map<std::size_t, Data> cache;
  auto [it, fresh] = cache.try_emplace(W);
  if (fresh) {
    cairn::Rng rng(20261218 + W);
    std::vector<std::size_t> support(1500);
    for (auto& w : support) w = static_cast<std::size_t>(cairn::uniform_index(rng, W));
    std::sort(support.begin(), support.end());
    support.erase(std::unique(support.begin(), support.end()), support.end());
    for (std::size_t d = 0; d < place_size; ++d) it->second.place.push_back(place_histogram(W, support, rng));
    for (std::size_t d = 0; d < 64; ++d) it->second.stream.push_back(place_histogram(W, support, rng));
  }
  return it->second;
}

cairn::EdcmPlaceModel place_model(std::size_t W) {
  cairn::EdcmPlaceModel model(W);
  for (const auto& h : data(W).place) model.add(h);
  return model;
}

// ---- the previous implementation ---------------------------------------------------------------------------

// The concentration solve as it was: F(s) summed run by run with concentration_term (the s-only parts recomputed for
// every length), and a step below u's last bit at the root taken as leaving the bracket (u then jumps by e^4 and
// bisects back: about 1 solve in 7 on these data took 30–50 steps instead of 3–4).
double previous_solve(std::span<const cairn::detail::LengthRun> runs, double target, double start,
                      cairn::detail::LengthRun extra = {}) {
  constexpr double tolerance = 1e-14;
  double histograms = static_cast<double>(extra.histograms);
  double tokens = static_cast<double>(extra.histograms) * static_cast<double>(extra.length);
  for (const auto& run : runs) {
    histograms += static_cast<double>(run.histograms);
    tokens += static_cast<double>(run.histograms) * static_cast<double>(run.length);
  }
  if (!(target > histograms)) return 0.0;
  if (!(target < tokens)) return std::numeric_limits<double>::infinity();
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double u = std::log(start > 0 && std::isfinite(start) ? start : 1.0);
  for (int it = 1; it <= 200; ++it) {
    double value = 0, slope = 0;
    for (const auto& run : runs) {
      const auto t = cairn::detail::concentration_term(std::exp(u), run.length);
      value += static_cast<double>(run.histograms) * t.value;
      slope += static_cast<double>(run.histograms) * t.log_derivative;
    }
    if (extra.histograms > 0) {
      const auto t = cairn::detail::concentration_term(std::exp(u), extra.length);
      value += static_cast<double>(extra.histograms) * t.value;
      slope += static_cast<double>(extra.histograms) * t.log_derivative;
    }
    const double residual = value - target;
    if (residual == 0.0) break;
    if (residual < 0) {
      lo = u;
    } else {
      hi = u;
    }
    double next = slope > 0 ? u - residual / slope : std::numeric_limits<double>::quiet_NaN();
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {
        next = residual < 0 ? u + 4.0 : u - 4.0;
      }
    }
    const double change = std::fabs(next - u);
    u = next;
    if (change <= tolerance * std::max(1.0, std::fabs(u))) break;
  }
  return std::exp(u);
}

// EdcmPlaceModel as it was before sample_surprise (kept here so that the speed-up is measured in the same run): the
// same incremental fit and closed-form surprise (a per-word loop instead of counts of counts), and sample() by the
// sequential Pólya urn — one uniform per draw for fresh-or-repeat, then the fresh word or the copied draw — with
// every sample built as a SparseHistogram (a sort of its fresh draws) before it is scored, and the concentration
// solve above. The default options (prior‖posterior, no pseudo-count) only.
class PreviousEdcmPlaceModel {
 public:
  using measurement_type = cairn::SparseHistogram;

  explicit PreviousEdcmPlaceModel(std::size_t W) : frequency_(W, 0) {}

  [[nodiscard]] std::size_t size() const noexcept { return lengths_.size(); }

  void add(const cairn::SparseHistogram& z) {
    for (const auto& e : z.entries()) {
      ++frequency_[e.word];
      incidences_.push_back(static_cast<std::uint32_t>(e.word));
    }
    lengths_.push_back(z.total_count());
    runs_.insert(z.total_count());
    while (log_ratio_.size() <= lengths_.size()) {
      const auto c = static_cast<double>(log_ratio_.size());
      log_ratio_.push_back(c > 0 ? std::log(c / (c + 1.0)) : 0.0);
    }
    s_ = previous_solve(runs_.runs(), total(), start());
  }

  void clear() {
    for (const std::uint32_t w : incidences_) frequency_[w] = 0;
    incidences_.clear();
    lengths_.clear();
    runs_.clear();
    s_ = 1.0;
  }

  [[nodiscard]] double surprise(const cairn::SparseHistogram& z) const {
    const std::size_t n = z.total_count();
    const double prior_total = total();
    double nnz = 0, prior_mass = 0, prior_terms = 0;
    for (const auto& e : z.entries()) {
      const std::uint32_t count = frequency_[e.word];
      const auto c = static_cast<double>(count);
      nnz += 1;
      prior_mass += c;
      if (c > 0) prior_terms += c * log_ratio_[count];
    }
    const double log_growth = std::log1p(nnz / prior_total);
    const double posterior_s = previous_solve(runs_.runs(), prior_total + nnz, start(), {n, 1});
    const double categorical = std::max(0.0, (prior_terms + prior_mass * log_growth) / prior_total +
                                                 (prior_total - prior_mass) / prior_total * log_growth);
    return cairn::detail::edcm_distinct_words(s_, n) * categorical +
           cairn::detail::edcm_concentration_divergence(s_, posterior_s, n);
  }

  template <class Engine>
  [[nodiscard]] cairn::SparseHistogram sample(Engine& engine) const {
    const std::size_t n = lengths_[static_cast<std::size_t>(cairn::uniform_index(engine, lengths_.size()))];
    std::vector<cairn::WordCount> tables;
    tables.reserve(
        std::min<std::size_t>(n, 64 + static_cast<std::size_t>(4 * cairn::detail::edcm_distinct_words(s_, n))));
    std::vector<std::uint32_t> seat(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto kd = static_cast<double>(k);
      const bool fresh = k == 0 || std::isinf(s_) || cairn::uniform01(engine) * (s_ + kd) < s_;
      if (!fresh) {
        seat[k] = seat[static_cast<std::size_t>(cairn::uniform_index(engine, k))];
        ++tables[seat[k]].count;
        continue;
      }
      const std::size_t word = incidences_[static_cast<std::size_t>(cairn::uniform_index(engine, incidences_.size()))];
      seat[k] = static_cast<std::uint32_t>(tables.size());
      tables.push_back({word, 1});
    }
    std::sort(tables.begin(), tables.end(),
              [](const cairn::WordCount& a, const cairn::WordCount& b) { return a.word < b.word; });
    std::vector<cairn::WordCount> entries;
    entries.reserve(tables.size());
    for (const cairn::WordCount& t : tables) {
      if (!entries.empty() && entries.back().word == t.word) {
        entries.back().count += t.count;
      } else {
        entries.push_back(t);
      }
    }
    return cairn::SparseHistogram(frequency_.size(), std::move(entries));
  }

 private:
  [[nodiscard]] double total() const noexcept { return static_cast<double>(incidences_.size()); }
  [[nodiscard]] double start() const noexcept { return std::isfinite(s_) && s_ > 0 ? s_ : 1.0; }

  std::vector<std::uint32_t> frequency_;
  std::vector<std::uint32_t> incidences_;
  std::vector<std::size_t> lengths_;
  std::vector<double> log_ratio_;
  cairn::detail::LengthMultiset runs_;
  double s_ = 1.0;
};
static_assert(cairn::PlaceModel<PreviousEdcmPlaceModel>);

PreviousEdcmPlaceModel previous_place_model(std::size_t W) {
  PreviousEdcmPlaceModel model(W);
  for (const auto& h : data(W).place) model.add(h);
  return model;
}

// ---- the straightforward dense re-fit ----------------------------------------------------------------------

struct DenseEdcm {
  Eigen::VectorXd beta;
  double s = 0;
};

// ML EDCM from a dense D × W matrix: c_w by scanning every entry, s by Newton on Σ_d Σ_{k<n_d} s/(s+k) = U with the
// sums written out term by term per histogram, β = c / H(s).
DenseEdcm dense_fit(const Eigen::MatrixXd& x) {
  const Eigen::Index D = x.rows(), W = x.cols();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(W);
  std::vector<int> lengths(static_cast<std::size_t>(D));
  for (Eigen::Index d = 0; d < D; ++d) {
    double n = 0;
    for (Eigen::Index w = 0; w < W; ++w) {
      const double v = x(d, w);
      n += v;
      if (v > 0) c[w] += 1;
    }
    lengths[static_cast<std::size_t>(d)] = static_cast<int>(n);
  }
  const double U = c.sum();
  double s = 1.0;
  for (int it = 0; it < 100; ++it) {
    double f = 0, df = 0;
    for (const int n : lengths) {
      for (int k = 0; k < n; ++k) {
        f += s / (s + k);
        df += k / ((s + k) * (s + k));
      }
    }
    const double next = std::max(0.5 * s, s - (f - U) / df);
    if (std::fabs(next - s) <= 1e-14 * s) break;
    s = next;
  }
  double h = 0;
  for (const int n : lengths) {
    for (int k = 0; k < n; ++k) h += 1.0 / (s + k);
  }
  return {c / h, s};
}

// KL(q‖p) for length n over all W words: H_q(n) Σ_w β^q ln(β^q/β^p) − Σ_{k<n} ln((s_q + k)/(s_p + k)).
double dense_kl(const DenseEdcm& q, const DenseEdcm& p, int n) {
  double h = 0, g = 0;
  for (int k = 0; k < n; ++k) {
    h += 1.0 / (q.s + k);
    g += std::log((q.s + k) / (p.s + k));
  }
  double cat = 0;
  for (Eigen::Index w = 0; w < q.beta.size(); ++w) {
    if (q.beta[w] > 0) cat += q.beta[w] * std::log(q.beta[w] / p.beta[w]);
  }
  return h * cat - g;
}

// One detector step the straightforward way: the place's dense counts plus one spare row for the measurement. The
// samples are the incremental model's own (same engines as cairn::expected_surprise), so both give the same number.
double dense_step(Eigen::MatrixXd& rows, const cairn::EdcmPlaceModel& model, const cairn::SparseHistogram& z,
                  std::uint64_t step) {
  const Eigen::Index last = rows.rows() - 1;
  const Eigen::MatrixXd place = rows.topRows(last);
  const DenseEdcm prior = dense_fit(place);
  const auto surprise_of = [&](const cairn::SparseHistogram& h) {
    rows.row(last).setZero();
    for (const auto& e : h.entries()) rows(last, static_cast<Eigen::Index>(e.word)) = static_cast<double>(e.count);
    return dense_kl(prior, dense_fit(rows), static_cast<int>(h.total_count()));
  };
  double expected = 0;
  const std::uint64_t mix = cairn::Rng::stream(1, step)();
  for (std::size_t i = 0; i < samples; ++i) {
    cairn::Rng rng = cairn::Rng::stream(mix, i);
    expected += surprise_of(model.sample(rng));
  }
  return expected / samples + surprise_of(z);
}

Eigen::MatrixXd dense_rows(std::size_t W) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(place_size + 1), static_cast<Eigen::Index>(W));
  const auto& place = data(W).place;
  for (std::size_t d = 0; d < place_size; ++d) {
    for (const auto& e : place[d].entries()) {
      rows(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(e.word)) = static_cast<double>(e.count);
    }
  }
  return rows;
}

// ---- benchmarks --------------------------------------------------------------------------------------------

// Thread CPU time in seconds (the paired benchmarks run on one thread, so this is the work done).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Pushes into a LandmarkDetector whose place starts with 20 histograms; every 64 pushes (timing paused) the
// detector starts again, so the place holds 20 … 83 histograms (mean 51.5) whatever the iteration count. κ = 10⁶
// keeps landmarks from firing, so every push is one step: expected surprise (N = 100), surprise, add, smoothing.
// Arg(1) = threads for the expected surprise (0 = all).
template <class Model>
void detector_steps(benchmark::State& state, Model (*make)(std::size_t), cairn::ExpectedSurpriseMethod method) {
  const auto W = static_cast<std::size_t>(state.range(0));
  const auto& stream = data(W).stream;
  const cairn::LandmarkDetectorOptions options{.window = 5,
                                               .samples = samples,
                                               .seed = 1,
                                               .threshold_factor = 1e6,
                                               .threads = static_cast<int>(state.range(1)),
                                               .expected_method = method};
  auto detector = std::make_unique<cairn::LandmarkDetector<Model>>(make(W), options);
  std::size_t i = 0, place = 0;
  for (auto _ : state) {
    if (i == stream.size()) {
      state.PauseTiming();
      detector = std::make_unique<cairn::LandmarkDetector<Model>>(make(W), options);
      i = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(detector->push(stream[i++]));
    place += detector->model().size();
  }
  state.counters["mean_place_histograms"] = static_cast<double>(place) / static_cast<double>(state.iterations());
}

// The library's path: EdcmPlaceModel, each sample scored by sample_surprise.
void BM_detector_step(benchmark::State& state) {
  detector_steps(state, &place_model, cairn::ExpectedSurpriseMethod::fused);
}
// The same detector with every sample built, then scored (ExpectedSurpriseMethod::sample_then_score).
void BM_detector_step_sample_then_score(benchmark::State& state) {
  detector_steps(state, &place_model, cairn::ExpectedSurpriseMethod::sample_then_score);
}
// The previous implementation (PreviousEdcmPlaceModel above).
void BM_detector_step_previous(benchmark::State& state) {
  detector_steps(state, &previous_place_model, cairn::ExpectedSurpriseMethod::sample_then_score);
}

// The expected surprise alone (N = 100), one thread, place of 20. Arg(1): 0 = fused (the default), 1 = sample then
// score, 2 = the previous implementation.
void BM_expected_surprise(benchmark::State& state) {
  const auto W = static_cast<std::size_t>(state.range(0));
  const auto model = place_model(W);
  const auto previous = previous_place_model(W);
  const cairn::ExpectedSurpriseOptions options{.samples = samples,
                                               .seed = 1,
                                               .threads = 1,
                                               .method = state.range(1) == 0
                                                             ? cairn::ExpectedSurpriseMethod::fused
                                                             : cairn::ExpectedSurpriseMethod::sample_then_score};
  std::uint64_t stream = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(state.range(1) == 2 ? cairn::expected_surprise(previous, options, stream++)
                                                 : cairn::expected_surprise(model, options, stream++));
  }
}

// One step without the update (expected surprise + surprise, place of 20, one thread) the new way and the previous
// way in each iteration, in thread CPU time; the ratio as a counter. Also checks that fused and sample-then-score
// agree bit for bit (`fused_differs` counts the steps where they do not: 0 expected), and reports the two
// implementations' mean expected surprise over the steps (different samples, the same estimator).
void BM_paired_fused_vs_previous(benchmark::State& state) {
  const auto W = static_cast<std::size_t>(state.range(0));
  const auto model = place_model(W);
  const auto previous = previous_place_model(W);
  const auto& stream = data(W).stream;
  const cairn::ExpectedSurpriseOptions fused{.samples = samples, .seed = 1, .threads = 1};
  auto built = fused;
  built.method = cairn::ExpectedSurpriseMethod::sample_then_score;
  double t_fused = 0, t_previous = 0, mean_fused = 0, mean_previous = 0, differs = 0;
  std::uint64_t step = 0;
  for (auto _ : state) {
    const auto& z = stream[step % stream.size()];
    const double t0 = cpu_seconds();
    const double e = cairn::expected_surprise(model, fused, step);
    benchmark::DoNotOptimize(e + model.surprise(z));
    const double t1 = cpu_seconds();
    const double p = cairn::expected_surprise(previous, built, step);
    benchmark::DoNotOptimize(p + previous.surprise(z));
    const double t2 = cpu_seconds();
    t_fused += t1 - t0;
    t_previous += t2 - t1;
    mean_fused += e;
    mean_previous += p;
    if (cairn::expected_surprise(model, built, step) != e) differs += 1;
    ++step;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["fused_ms"] = 1e3 * t_fused / n;
  state.counters["previous_ms"] = 1e3 * t_previous / n;
  state.counters["ratio"] = t_previous / t_fused;
  state.counters["fused_mean_expected"] = mean_fused / n;
  state.counters["previous_mean_expected"] = mean_previous / n;
  state.counters["fused_differs"] = differs;
}

// The same step both ways in each iteration (one thread): incremental (expected surprise + surprise on a copy-free
// model, without the add, so that the place stays at 20) and the dense re-fit; the ratio as a counter.
void BM_paired_incremental_vs_dense(benchmark::State& state) {
  const auto W = static_cast<std::size_t>(state.range(0));
  const auto model = place_model(W);
  Eigen::MatrixXd rows = dense_rows(W);
  const auto& stream = data(W).stream;
  double incremental = 0, dense = 0, check = 0;
  std::uint64_t step = 0;
  for (auto _ : state) {
    const auto& z = stream[step % stream.size()];
    const double t0 = cpu_seconds();
    const double a =
        cairn::expected_surprise(model, {.samples = samples, .seed = 1, .threads = 1}, step) + model.surprise(z);
    const double t1 = cpu_seconds();
    const double b = dense_step(rows, model, z, step);
    const double t2 = cpu_seconds();
    incremental += t1 - t0;
    dense += t2 - t1;
    check = std::max(check, std::fabs(a - b) / b);  // the same samples: the same value up to rounding
    ++step;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["incremental_ms"] = 1e3 * incremental / n;
  state.counters["dense_ms"] = 1e3 * dense / n;
  state.counters["ratio"] = dense / incremental;
  state.counters["max_rel_difference"] = check;
}

}  // namespace

BENCHMARK(BM_detector_step)
    ->Args({10'000, 1})
    ->Args({100'000, 1})
    ->Args({100'000, 0})
    ->Iterations(640)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_detector_step_sample_then_score)->Args({100'000, 1})->Iterations(640)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_detector_step_previous)
    ->Args({10'000, 1})
    ->Args({100'000, 1})
    ->Args({100'000, 0})
    ->Iterations(256)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_expected_surprise)->ArgsProduct({{10'000, 100'000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_paired_fused_vs_previous)->Arg(10'000)->Arg(100'000)->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_paired_incremental_vs_dense)->Arg(10'000)->Arg(100'000)->Iterations(3)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
