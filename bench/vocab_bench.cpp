// cairn_bench_vocab: the enhanced vocabulary's three costly steps on a synthetic scene of 1 000 tracked sets of 20
// features of 128 floats (50 objects, each set near its object's descriptor, θ uniform in [0, π/2]):
// - the full 1 000 × 1 000 set-distance matrix (cairn, 1 and 2 threads) against a straightforward loop written here
//   (eqs. 2–4 as printed: for every pair of sets, for every feature the least d over the other set, d by a plain
//   scalar Euclidean distance times f), timed in the same process on the first 20 rows of sets (20 000 set pairs) —
//   compare the counters set_pairs_per_s;
// - building the vocabulary (DBSCAN classes on the matrix, then K = 500 words by per-class k-means);
// - assigning 10⁵ features to the words (cairn, 1 and 2 threads) against the straightforward nearest-word loop on
//   the first 2 000 features — compare features_per_s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include <cairn/core.hpp>
#include <cairn/vocab.hpp>

namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr std::size_t set_count = 1000, set_size = 20, dimension = 128, objects = 50;

struct Scene {
  cairn::FeatureStore<float> store{dimension};
  Matrix queries;  // 10⁵ new features
  std::vector<double> query_theta;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    cairn::Rng rng(2016);
    Matrix centre(static_cast<Eigen::Index>(objects), static_cast<Eigen::Index>(dimension));
    for (Eigen::Index i = 0; i < centre.size(); ++i)
      centre.data()[i] = static_cast<float>(cairn::uniform_real(rng, 0, 1));
    Matrix x(static_cast<Eigen::Index>(set_size), static_cast<Eigen::Index>(dimension));
    std::vector<double> theta(set_size);
    for (std::size_t s = 0; s < set_count; ++s) {
      const auto o = static_cast<Eigen::Index>(s % objects);
      for (std::size_t i = 0; i < set_size; ++i) {
        for (std::size_t k = 0; k < dimension; ++k) {
          x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
              centre(o, static_cast<Eigen::Index>(k)) + static_cast<float>(0.05 * cairn::standard_normal(rng));
        }
        theta[i] = cairn::uniform_real(rng, 0, std::numbers::pi / 2);
      }
      out.store.add_set(x, theta);
    }
    constexpr Eigen::Index n = 100000;
    out.queries.resize(n, static_cast<Eigen::Index>(dimension));
    out.query_theta.resize(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto o = static_cast<Eigen::Index>(cairn::uniform_index(rng, objects));
      for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(dimension); ++k) {
        out.queries(i, k) = centre(o, k) + static_cast<float>(0.05 * cairn::standard_normal(rng));
      }
      out.query_theta[static_cast<std::size_t>(i)] = cairn::uniform_real(rng, 0, std::numbers::pi / 2);
    }
    return out;
  }();
  return s;
}

// ---- the straightforward reference ----------------------------------------------------------------

double plain_distance(const float* a, double ta, const float* b, double tb, const cairn::AltitudePenalty& f) {
  float s = 0;
  for (std::size_t k = 0; k < dimension; ++k) {
    const float t = a[k] - b[k];
    s += t * t;
  }
  return static_cast<double>(std::sqrt(s)) * f(cairn::wrapped_angle_difference(ta, tb));
}

double plain_set_distance(const cairn::FeatureStore<float>& store, std::size_t i, std::size_t j,
                          const cairn::AltitudePenalty& f) {
  const auto o = store.offsets();
  double sum = 0;
  for (std::size_t k = o[i]; k < o[i + 1]; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t l = o[j]; l < o[j + 1]; ++l) {
      best = std::min(
          best, plain_distance(store.descriptor_data(k), store.theta(k), store.descriptor_data(l), store.theta(l), f));
    }
    sum += best;
  }
  return sum / static_cast<double>(o[i + 1] - o[i]);
}

void BM_SetDistanceMatrix(benchmark::State& state) {
  const auto& s = scene();
  cairn::SetDistanceOptions options;
  options.threads.count = static_cast<int>(state.range(0));
  options.penalty.enabled = state.range(1) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(cairn::set_distance_matrix(s.store, options).data());
  state.counters["set_pairs_per_s"] =
      benchmark::Counter(static_cast<double>(set_count * set_count), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SetDistanceMatrix)
    ->ArgNames({"threads", "penalty"})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SetDistanceReferenceLoop(benchmark::State& state) {
  const auto& s = scene();
  constexpr std::size_t rows = 20;
  const cairn::AltitudePenalty f;
  for (auto _ : state) {
    double total = 0;
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < set_count; ++j) total += plain_set_distance(s.store, i, j, f);
    benchmark::DoNotOptimize(total);
  }
  state.counters["set_pairs_per_s"] =
      benchmark::Counter(static_cast<double>(rows * set_count), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SetDistanceReferenceLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

struct Built {
  Eigen::MatrixXd distances;
  cairn::SetClasses classes;
  cairn::Vocabulary<float> vocabulary;
};

cairn::SetClassOptions class_options() {
  cairn::SetClassOptions o;
  o.epsilon = 2.0;  // sets of one object are ≈ 1 apart, of two objects ≈ 4.6 (the 0.05 noise, 128 dimensions)
  o.min_points = 3;
  return o;
}

cairn::VocabularyOptions vocabulary_options() {
  cairn::VocabularyOptions o;
  o.words = 500;
  o.kmeans.seed = 1;
  return o;
}

const Built& built() {
  static const Built b = [] {
    Built out;
    out.distances = cairn::set_distance_matrix(scene().store);
    out.classes = cairn::classify_sets(out.distances, class_options());
    out.vocabulary = cairn::build_vocabulary(scene().store, out.classes, vocabulary_options());
    return out;
  }();
  return b;
}

void BM_BuildVocabulary(benchmark::State& state) {
  const auto& b = built();
  auto options = vocabulary_options();
  options.kmeans.threads.count = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto classes = cairn::classify_sets(b.distances, class_options());
    benchmark::DoNotOptimize(cairn::build_vocabulary(scene().store, classes, options).words.data());
  }
  state.counters["classes"] = static_cast<double>(b.classes.class_count);
  state.counters["words"] = static_cast<double>(b.vocabulary.size());
}
BENCHMARK(BM_BuildVocabulary)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AssignWords(benchmark::State& state) {
  const auto& s = scene();
  const auto& v = built().vocabulary;
  cairn::AssignmentOptions options;
  options.threads.count = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(cairn::assign_words(v, s.queries, s.query_theta, options).data());
  state.counters["features_per_s"] =
      benchmark::Counter(static_cast<double>(s.queries.rows()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["words"] = static_cast<double>(v.size());
}
BENCHMARK(BM_AssignWords)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AssignWordsReferenceLoop(benchmark::State& state) {
  const auto& s = scene();
  const auto& v = built().vocabulary;
  constexpr std::size_t n = 2000;
  for (auto _ : state) {
    std::size_t checksum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t word = 0;
      for (std::size_t w = 0; w < v.size(); ++w) {
        const double dw = plain_distance(s.queries.row(static_cast<Eigen::Index>(i)).data(), s.query_theta[i],
                                         v.words.row(static_cast<Eigen::Index>(w)).data(), v.theta[w], v.penalty);
        if (dw < best) {
          best = dw;
          word = w;
        }
      }
      checksum += word;
    }
    benchmark::DoNotOptimize(checksum);
  }
  state.counters["features_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AssignWordsReferenceLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
