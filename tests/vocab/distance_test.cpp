// The altitude penalty (limits, monotonicity, the option to disable it), wrapped angle differences, the feature
// distance, and the set distance and set-distance matrix against a brute-force loop written here from the paper's
// eqs. 2–4, for every copy of the SIMD kernel, every thread count and every symmetrisation; bad input.
#include <cairn/vocab/distance.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "support/catch.hpp"
#include "support/kernel_isas.hpp"
#include "support/messages.hpp"

namespace {

using cairn::testing::invalid_input_message;
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const std::vector<cairn::detail::kernel_isa>& isas() {
  static const auto list = cairn::testing::kernel_isas_under_test("vocab set distance");
  return list;
}

// The oracle: eqs. 2–4 written out, in double.
template <class T>
double oracle_feature(const T* a, double ta, const T* b, double tb, std::size_t d, const cairn::AltitudePenalty& p) {
  double s = 0;
  for (std::size_t k = 0; k < d; ++k) {
    const double t = static_cast<double>(a[k]) - static_cast<double>(b[k]);
    s += t * t;
  }
  double x = std::fabs(std::fmod(ta, 2 * std::numbers::pi) - std::fmod(tb, 2 * std::numbers::pi));
  if (x > std::numbers::pi) x = 2 * std::numbers::pi - x;
  const double f = p.enabled ? 1 + p.a * std::exp(p.b * std::exp(p.c * x)) : 1.0;
  return std::sqrt(s) * f;
}

template <class T>
double oracle_set(const cairn::FeatureStore<T>& store, std::size_t i, std::size_t j, const cairn::AltitudePenalty& p) {
  const auto o = store.offsets();
  double sum = 0;
  for (std::size_t k = o[i]; k < o[i + 1]; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t l = o[j]; l < o[j + 1]; ++l) {
      best = std::min(best, oracle_feature(store.descriptor_data(k), store.theta(k), store.descriptor_data(l),
                                           store.theta(l), store.dimension(), p));
    }
    sum += best;
  }
  return sum / static_cast<double>(o[i + 1] - o[i]);
}

// m sets of 1 … max_size features, d dimensions, descriptors in a few clumps, θ in [0, π/2].
cairn::FeatureStore<float> random_store(std::size_t m, std::size_t max_size, std::size_t d, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::uniform_int_distribution<std::size_t> size(1, max_size);
  cairn::FeatureStore<float> store(d);
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t n = size(rng);
    Matrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
    std::vector<double> theta(n);
    const float centre = static_cast<float>(s % 3);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < d; ++k)
        x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = centre + u(rng);
      theta[i] = static_cast<double>(u(rng)) * std::numbers::pi / 2;
    }
    store.add_set(x, theta);
  }
  return store;
}

}  // namespace

TEST_CASE("the altitude penalty has the limits and shape of the paper's Fig. 2", "[vocab][distance]") {
  const cairn::AltitudePenalty f;
  CHECK(f(0.0) == Approx(1 + 4 * std::exp(-7.5)).epsilon(1e-15));
  CHECK(f(0.0) == Approx(1.0022124).epsilon(1e-7));
  // as x grows exp(c·x) → 0, so f → 1 + a·e^0 = 5
  CHECK(f(std::numbers::pi) == Approx(5.0).epsilon(1e-11));
  CHECK(f(std::numbers::pi) < 5.0);
  CHECK(f(1.0) == Approx(1 + 4 * std::exp(-7.5 * std::exp(-10.0))).epsilon(1e-15));
  double previous = f(0.0);
  for (int i = 1; i <= 3142; ++i) {
    const double x = i * 1e-3;
    const double v = f(x);
    CHECK(v >= previous);  // non-decreasing on a fine grid of [0, π]
    previous = v;
  }
  CHECK(f(0.1) < 1.5);  // flat near 0, steep around 0.2 rad, flat again beyond 0.5
  CHECK(f(0.5) > 4.7);
  cairn::AltitudePenalty off;
  off.enabled = false;
  CHECK(off(0.0) == 1.0);
  CHECK(off(2.0) == 1.0);
  cairn::AltitudePenalty custom{2.0, -1.0, -3.0, true};
  CHECK(custom(0.5) == Approx(1 + 2 * std::exp(-std::exp(-1.5))).epsilon(1e-15));
}

TEST_CASE("angle differences are wrapped to [0, pi]", "[vocab][distance]") {
  CHECK(cairn::wrapped_angle_difference(0.25, 1.0) == 0.75);
  CHECK(cairn::wrapped_angle_difference(1.0, 0.25) == 0.75);
  CHECK(cairn::wrapped_angle_difference(0.1, 2 * std::numbers::pi - 0.1) == Approx(0.2).epsilon(1e-12));
  CHECK(cairn::wrapped_angle_difference(0.0, std::numbers::pi) == Approx(std::numbers::pi));
  CHECK(cairn::wrapped_angle_difference(-0.5, 0.5) == Approx(1.0).epsilon(1e-12));
  CHECK(cairn::wrapped_angle_difference(7.0, 7.0 - 2 * std::numbers::pi) == Approx(0.0).margin(1e-12));
  for (double a = -10; a < 10; a += 0.37) {
    for (double b = -10; b < 10; b += 0.41) {
      const double x = cairn::wrapped_angle_difference(a, b);
      CHECK(x >= 0.0);
      CHECK(x <= std::numbers::pi);
      CHECK(x == cairn::wrapped_angle_difference(b, a));
    }
  }
}

TEST_CASE("the feature distance is the descriptor distance times f", "[vocab][distance]") {
  const std::array<float, 3> a{0, 0, 0}, b{3, 4, 0};
  CHECK(cairn::feature_distance(a, 0.2, b, 0.2) == Approx(5 * (1 + 4 * std::exp(-7.5))));
  CHECK(cairn::feature_distance(a, 0.0, b, 1.0) == Approx(5 * cairn::AltitudePenalty{}(1.0)));
  CHECK(cairn::feature_distance(a, 0.0, b, 1.0, cairn::AltitudePenalty{4, -7.5, -10, false}) == Approx(5.0));
  // binary descriptors through Hamming
  const std::array<std::uint64_t, 2> p{0b1011, 0}, q{0b0001, 1};
  CHECK(cairn::feature_distance(p, 0.0, q, 0.0, {}, cairn::Hamming{}) == Approx(3 * (1 + 4 * std::exp(-7.5))));
  CHECK(invalid_input_message([&] { (void)cairn::feature_distance(a, std::nan(""), b, 0.0); }) ==
        "cairn::feature_distance: theta_1 = nan: must be finite");
  const std::array<float, 2> short_b{1, 2};
  CHECK_THROWS_AS(cairn::feature_distance(a, 0.0, short_b, 0.0), cairn::invalid_input);
}

TEST_CASE("set distance: hand cases", "[vocab][distance]") {
  cairn::FeatureStore<float> store(2);
  const std::vector<std::array<float, 2>> s0{{0, 0}, {1, 0}};
  const std::vector<std::array<float, 2>> s1{{0, 0}};
  const std::vector<double> t0{0.3, 0.3}, t1{0.3};
  store.add_set(s0, t0);
  store.add_set(s1, t1);
  store.add_set(s0, t0);  // identical to set 0
  const cairn::AltitudePenalty off{4, -7.5, -10, false};
  // D(0, 1): (0 + 1) / 2; D(1, 0): 0
  CHECK(cairn::set_distance(store, 0, 1, off) == 0.5);
  CHECK(cairn::set_distance(store, 1, 0, off) == 0.0);
  CHECK(cairn::set_distance(store, 0, 2) == 0.0);
  CHECK(cairn::set_distance(store, 0, 0) == 0.0);
  const double f0 = 1 + 4 * std::exp(-7.5);
  CHECK(cairn::set_distance(store, 0, 1) == Approx(0.5 * f0));
  cairn::SetDistanceOptions options;
  options.penalty = off;
  for (const auto sym : {cairn::Symmetrisation::none, cairn::Symmetrisation::max, cairn::Symmetrisation::mean,
                         cairn::Symmetrisation::min}) {
    options.symmetrisation = sym;
    const Eigen::MatrixXd D = cairn::set_distance_matrix(store, options);
    const double expected01 = sym == cairn::Symmetrisation::min ? 0.0 : sym == cairn::Symmetrisation::mean ? 0.25 : 0.5;
    const double expected10 = sym == cairn::Symmetrisation::none ? 0.0 : expected01;
    CHECK(D(0, 1) == expected01);
    CHECK(D(1, 0) == expected10);
    CHECK(D(0, 2) == 0.0);
    CHECK(D(2, 0) == 0.0);
    CHECK(D(1, 1) == 0.0);
  }
}

TEST_CASE("set-distance matrix against the brute-force loop, every kernel copy and thread count", "[vocab][distance]") {
  CAIRN_TEST_FOR_EACH_KERNEL_ISA(isas());
  const std::size_t d = GENERATE(1, 5, 16, 37);
  const auto store = random_store(45, 30, d, static_cast<std::uint32_t>(d) * 7 + 1);  // several chunks of sets
  for (const bool enabled : {true, false}) {
    cairn::SetDistanceOptions options;
    options.penalty.enabled = enabled;
    options.symmetrisation = cairn::Symmetrisation::none;
    options.threads.count = 1;
    const Eigen::MatrixXd D = cairn::set_distance_matrix(store, options);
    for (std::size_t i = 0; i < store.set_count(); ++i) {
      for (std::size_t j = 0; j < store.set_count(); ++j) {
        INFO("d = " << d << ", penalty " << enabled << ", sets " << i << ", " << j);
        const double expected = oracle_set(store, i, j, options.penalty);
        REQUIRE(D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) ==
                Approx(expected).epsilon(1e-5).margin(1e-6));
        if (i == j) REQUIRE(D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) == 0.0);
      }
    }
    for (const int threads : {2, 3, 0}) {
      options.threads.count = threads;
      const Eigen::MatrixXd again = cairn::set_distance_matrix(store, options);
      REQUIRE((again.array() == D.array()).all());  // bit-identical for any thread count
    }
  }
}

TEST_CASE("set-distance matrix of double descriptors against the brute-force loop", "[vocab][distance]") {
  CAIRN_TEST_FOR_EACH_KERNEL_ISA(isas());
  const auto single = random_store(20, 40, 7, 3);
  cairn::FeatureStore<double> store(7);
  for (std::size_t s = 0; s < single.set_count(); ++s) {
    const auto set = single.set(s);
    store.add_set(set.descriptors, set.theta);
  }
  cairn::SetDistanceOptions options;
  options.symmetrisation = cairn::Symmetrisation::none;
  const Eigen::MatrixXd D = cairn::set_distance_matrix(store, options);
  for (std::size_t i = 0; i < store.set_count(); ++i) {
    for (std::size_t j = 0; j < store.set_count(); ++j) {
      REQUIRE(D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) ==
              Approx(oracle_set(store, i, j, options.penalty)).epsilon(1e-12).margin(1e-13));
    }
  }
}

TEST_CASE("the blocked path and the direct one agree on one kernel copy", "[vocab][distance]") {
  const auto store = random_store(30, 12, 8, 99);
  cairn::SetDistanceOptions options;
  options.symmetrisation = cairn::Symmetrisation::none;
  const Eigen::MatrixXd D = cairn::set_distance_matrix(store, options);
  for (std::size_t i = 0; i < store.set_count(); ++i) {
    for (std::size_t j = 0; j < store.set_count(); ++j) {
      REQUIRE(D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) ==
              Approx(cairn::set_distance(store, i, j)).epsilon(1e-5).margin(1e-6));
    }
  }
}

TEST_CASE("symmetrisations of the matrix", "[vocab][distance]") {
  const auto store = random_store(12, 6, 4, 5);
  cairn::SetDistanceOptions options;
  options.symmetrisation = cairn::Symmetrisation::none;
  const Eigen::MatrixXd A = cairn::set_distance_matrix(store, options);
  for (const auto sym : {cairn::Symmetrisation::max, cairn::Symmetrisation::mean, cairn::Symmetrisation::min}) {
    options.symmetrisation = sym;
    const Eigen::MatrixXd S = cairn::set_distance_matrix(store, options);
    REQUIRE((S.array() == S.transpose().array()).all());
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      REQUIRE(S(i, i) == 0.0);
      for (Eigen::Index j = 0; j < A.cols(); ++j) {
        const double e = sym == cairn::Symmetrisation::max   ? std::max(A(i, j), A(j, i))
                         : sym == cairn::Symmetrisation::min ? std::min(A(i, j), A(j, i))
                                                             : (A(i, j) + A(j, i)) / 2;
        REQUIRE(S(i, j) == e);
      }
    }
    REQUIRE((cairn::symmetrise(A, sym).array() == S.array()).all());
  }
  CHECK(cairn::parse_symmetrisation("mean") == cairn::Symmetrisation::mean);
  CHECK(invalid_input_message([] { (void)cairn::parse_symmetrisation("avg"); }) ==
        "cairn::parse_symmetrisation: name = avg: must be one of none, max, mean, min");
}

TEST_CASE("binary descriptors: the set-distance matrix under Hamming", "[vocab][distance]") {
  cairn::FeatureStore<std::uint64_t> store(2);
  const std::vector<std::array<std::uint64_t, 2>> a{{0b1111, 0}, {0, 0}}, b{{0b0111, 0}}, c{{0b1111, 1}, {0, 3}};
  store.add_set(a, std::vector<double>{0.1, 0.2});
  store.add_set(b, std::vector<double>{0.1});
  store.add_set(c, std::vector<double>{0.1, 0.2});
  cairn::SetDistanceOptions options;
  options.penalty.enabled = false;
  options.symmetrisation = cairn::Symmetrisation::none;
  const Eigen::MatrixXd D = cairn::set_distance_matrix(store, options);
  CHECK(D(0, 1) == (1.0 + 3.0) / 2);  // {1111, 0} to {0111}: 1 and 3 bits
  CHECK(D(1, 0) == 1.0);
  CHECK(D(0, 2) == (1.0 + 2.0) / 2);
  CHECK(D(2, 0) == (1.0 + 2.0) / 2);
  options.penalty.enabled = true;
  const Eigen::MatrixXd P = cairn::set_distance_matrix(store, options);
  CHECK(P(1, 0) == Approx(cairn::AltitudePenalty{}(0.0)));
}

TEST_CASE("binary descriptors and other metrics: the generic path against a brute-force loop, any thread count",
          "[vocab][distance]") {
  // 25 sets of 1-6 features: 192-bit binary descriptors under Hamming, and the same bits as 0/1 floats under L1
  // (the same distances), with the altitude penalty; the brute force writes eqs. 2-4 with std::exp and popcounts.
  std::mt19937_64 engine(31);
  std::uniform_real_distribution<double> angle(0.0, std::numbers::pi / 2);
  constexpr std::size_t words = 3, sets = 25;
  cairn::FeatureStore<std::uint64_t> bits(words);
  cairn::FeatureStore<float> floats(words * 64);
  std::vector<std::vector<std::array<std::uint64_t, words>>> raw(sets);
  std::vector<std::vector<double>> theta(sets);
  for (std::size_t s = 0; s < sets; ++s) {
    const std::size_t n = 1 + engine() % 6;
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> as_floats(static_cast<Eigen::Index>(n),
                                                                                    Eigen::Index{words * 64});
    for (std::size_t k = 0; k < n; ++k) {
      std::array<std::uint64_t, words> d{};
      for (auto& w : d) w = engine() & engine();  // sparse-ish bits: distances of every size
      raw[s].push_back(d);
      theta[s].push_back(angle(engine));
      for (std::size_t b = 0; b < words * 64; ++b) {
        as_floats(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(b)) =
            static_cast<float>((d[b / 64] >> (b % 64)) & 1U);
      }
    }
    bits.add_set(raw[s], theta[s]);
    floats.add_set(as_floats, theta[s]);
  }
  const cairn::AltitudePenalty f;
  const auto penalty = [&](double x) { return 1.0 + f.a * std::exp(f.b * std::exp(f.c * x)); };
  Eigen::MatrixXd expected(sets, sets);
  for (std::size_t i = 0; i < sets; ++i) {
    for (std::size_t j = 0; j < sets; ++j) {
      double sum = 0.0;
      for (std::size_t k = 0; k < raw[i].size(); ++k) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t l = 0; l < raw[j].size(); ++l) {
          int h = 0;
          for (std::size_t w = 0; w < words; ++w) h += std::popcount(raw[i][k][w] ^ raw[j][l][w]);
          const double gap = std::fabs(theta[i][k] - theta[j][l]);
          best = std::min(best, static_cast<double>(h) * penalty(gap));
        }
        sum += best;
      }
      expected(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = sum / static_cast<double>(raw[i].size());
    }
  }
  cairn::SetDistanceOptions options;
  options.symmetrisation = cairn::Symmetrisation::none;
  options.threads.count = 1;
  const Eigen::MatrixXd hamming_1 = cairn::set_distance_matrix(bits, options);
  const Eigen::MatrixXd l1_1 = cairn::set_distance_matrix(floats, options, cairn::L1{});
  options.threads.count = 2;
  const Eigen::MatrixXd hamming_2 = cairn::set_distance_matrix(bits, options);
  const Eigen::MatrixXd l1_2 = cairn::set_distance_matrix(floats, options, cairn::L1{});
  CHECK((hamming_1.array() == hamming_2.array()).all());  // thread-count invariant, to the bit
  CHECK((l1_1.array() == l1_2.array()).all());
  for (Eigen::Index i = 0; i < expected.rows(); ++i) {
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      INFO("sets " << i << ", " << j);
      CHECK(hamming_1(i, j) == Approx(expected(i, j)).epsilon(1e-12).margin(1e-300));
      CHECK(l1_1(i, j) == Approx(expected(i, j)).epsilon(1e-12).margin(1e-300));
      if (i == j) CHECK(hamming_1(i, j) == 0.0);
    }
  }
  CHECK(hamming_1(0, 1) > 0.0);
  // The pairwise form agrees with the matrix.
  CHECK(cairn::set_distance(bits, 3, 7) == hamming_1(3, 7));
}

TEST_CASE("the masked and the plain conditionals of the penalty's exp and angle wrap give the same bits",
          "[vocab][distance]") {
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  for (double y = -800.0; y <= 800.0; y += 0.37) {
    CHECK(same(cairn::detail::exp_polynomial<true>(y), cairn::detail::exp_polynomial<false>(y)));
  }
  for (const double y : {-708.0, 709.0, -1e300, 1e300, -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity(), -0.0}) {
    CHECK(same(cairn::detail::exp_polynomial<true>(y), cairn::detail::exp_polynomial<false>(y)));
  }
  CHECK(std::isnan(cairn::detail::exp_polynomial<true>(std::nan(""))));
  CHECK(std::isnan(cairn::detail::exp_polynomial<false>(std::nan(""))));
  for (double a = 0.0; a < 2 * std::numbers::pi; a += 0.05) {
    for (const double b : {0.0, 0.3, std::numbers::pi, 4.0, 6.2}) {
      CHECK(same(cairn::detail::angle_gap<true>(a, b), cairn::detail::angle_gap<false>(a, b)));
    }
  }
  CHECK(cairn::detail::select_double(true, 1.5, -2.0) == 1.5);
  CHECK(cairn::detail::select_double(false, 1.5, -2.0) == -2.0);
}

TEST_CASE("set distances: bad input", "[vocab][distance]") {
  cairn::FeatureStore<float> store(2);
  CHECK(invalid_input_message([&] { (void)cairn::set_distance_matrix(store); }) ==
        "cairn::set_distance_matrix: store: has no tracked sets");
  store.add_set(std::vector<std::array<float, 2>>{{0, 0}}, std::vector<double>{0});
  CHECK(invalid_input_message([&] { (void)cairn::set_distance(store, 0, 1); }) ==
        "cairn::set_distance: set_j = 1: must be < the number of sets 1");
  cairn::SetDistanceOptions options;
  options.threads.count = -1;
  CHECK_THROWS_AS(cairn::set_distance_matrix(store, options), cairn::invalid_input);
  options.threads.count = 0;
  options.penalty.a = std::nan("");
  CHECK(invalid_input_message([&] { (void)cairn::set_distance_matrix(store, options); }) ==
        "cairn::set_distance_matrix: penalty.a = nan: must be finite");
  options.penalty.a = -2.0;
  CHECK_THROWS_AS(cairn::set_distance_matrix(store, options), cairn::invalid_input);
}

TEST_CASE("the penalty's exp is within 2 ulp of std::exp, and every kernel copy computes f", "[vocab][distance]") {
  double worst = 0;
  for (double y = -708.0; y <= 709.0; y += 0.0137) {
    const double e = std::exp(y);
    worst = std::max(worst, std::fabs(cairn::detail::exp_polynomial(y) - e) / e);
  }
  CHECK(worst < 4.5e-16);
  CHECK(cairn::detail::exp_polynomial(0.0) == 1.0);
  CHECK(cairn::detail::exp_polynomial(-1000.0) == cairn::detail::exp_polynomial(-708.0));  // clamped
  CHECK(std::isfinite(cairn::detail::exp_polynomial(1000.0)));
  std::vector<float> squared(100);
  std::vector<double> angle(100), reference(100), out(100);
  for (std::size_t c = 0; c < 100; ++c) {
    squared[c] = static_cast<float>(c) * 0.25f;
    angle[c] = static_cast<double>(c) * 0.06;
  }
  const cairn::AltitudePenalty f;
  cairn::detail::penalised_squared_row<float>(cairn::detail::kernel_isa::scalar, squared.data(), angle.data(), 100, 2.0,
                                              f, reference.data());
  for (std::size_t c = 0; c < 100; ++c) {
    const double expected = static_cast<double>(squared[c]) * f(cairn::detail::angle_gap(2.0, angle[c])) *
                            f(cairn::detail::angle_gap(2.0, angle[c]));
    REQUIRE(reference[c] == Approx(expected).epsilon(1e-14));
  }
  for (const auto isa : isas()) {
    cairn::detail::penalised_squared_row<float>(isa, squared.data(), angle.data(), 100, 2.0, f, out.data());
    INFO(cairn::detail::kernel_isa_name(isa));
    // the same bits unless the build fuses multiply-adds (GCC's GNU mode at -O2 does, in the FMA copies)
    for (std::size_t c = 0; c < 100; ++c) REQUIRE(out[c] == Approx(reference[c]).epsilon(1e-14));
  }
}
