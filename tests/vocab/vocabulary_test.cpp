// Classes of sets (DBSCAN and agglomerative, the non-paired class), the k_i rule with its rounding and bounds, the
// per-class words and their altitudes, the k-means baseline, assignment with its th_M boundary (against a brute-force
// nearest word), the bag-of-words histograms, thread-count invariance, and bad input.
#include <cairn/vocab.hpp>

#include <array>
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
  static const auto list = cairn::testing::kernel_isas_under_test("vocab assignment");
  return list;
}

// `objects` objects, each a descriptor centre far from the others; `sets_per_object` tracked sets of `size` features
// per object, descriptors near the centre, θ near the object's altitude; plus `loners` sets far from everything.
struct Scene {
  cairn::FeatureStore<float> store{4};
  std::vector<std::size_t> object_of_set;
};

Scene make_scene(std::size_t objects, std::size_t sets_per_object, std::size_t size, std::size_t loners,
                 std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  Scene scene;
  for (std::size_t o = 0; o < objects; ++o) {
    for (std::size_t s = 0; s < sets_per_object; ++s) {
      Matrix x(static_cast<Eigen::Index>(size), 4);
      std::vector<double> theta(size);
      for (std::size_t i = 0; i < size; ++i) {
        for (Eigen::Index k = 0; k < 4; ++k) {
          x(static_cast<Eigen::Index>(i), k) = static_cast<float>(10 * o + (k == 0 ? 1 : 0)) + noise(rng);
        }
        theta[i] = 0.2 + 0.3 * static_cast<double>(o % 3) + static_cast<double>(noise(rng)) * 0.1;
      }
      scene.store.add_set(x, theta);
      scene.object_of_set.push_back(o);
    }
  }
  for (std::size_t l = 0; l < loners; ++l) {
    Matrix x = Matrix::Constant(1, 4, static_cast<float>(1000 + 100 * l));
    scene.store.add_set(x, std::vector<double>{0.5});
    scene.object_of_set.push_back(objects + l);
  }
  return scene;
}

}  // namespace

TEST_CASE("k_i = ceil(K n_i / N), at least 1, at most n_i", "[vocab][words]") {
  using V = std::vector<std::size_t>;
  CHECK(cairn::words_per_class(V{50, 30, 20}, 10) == V{5, 3, 2});  // exact
  CHECK(cairn::words_per_class(V{51, 29, 20}, 10) == V{6, 3, 2});  // 5.1 → 6, 2.9 → 3
  CHECK(cairn::words_per_class(V{1000, 1}, 10) == V{10, 1});       // 0.0099… → 1 (at least one)
  CHECK(cairn::words_per_class(V{3, 3}, 100) == V{3, 3});          // 50 → 3 (at most the class size)
  CHECK(cairn::words_per_class(V{7}, 3) == V{3});
  CHECK(cairn::words_per_class(V{std::size_t{1} << 40, std::size_t{1} << 40}, std::size_t{1} << 40) ==
        V{std::size_t{1} << 39, std::size_t{1} << 39});  // K·n_i past 2^64, exact
  CHECK(invalid_input_message([] { (void)cairn::words_per_class(V{3}, 0); }) ==
        "cairn::words_per_class: K = 0: must be at least 1");
  CHECK(invalid_input_message([] {
          (void)cairn::words_per_class(V{3, 0}, 2);
        }) == "cairn::words_per_class: features_per_class[1] = 0: must be at least 1");
}

TEST_CASE("classes by DBSCAN and by agglomerative clustering, with the non-paired class", "[vocab][classes]") {
  // 4 sets: 0 and 1 close, 2 alone, 3 close to 1 only through 1
  Eigen::MatrixXd D(4, 4);
  D << 0, 0.05, 0.9, 0.3, 0.05, 0, 0.8, 0.08, 0.9, 0.8, 0, 0.7, 0.3, 0.08, 0.7, 0;
  cairn::SetClassOptions options;
  options.epsilon = 0.1;
  options.min_points = 2;
  const auto db = cairn::classify_sets(D, options);
  CHECK(db.class_of_set == std::vector<std::size_t>{0, 0, 1, 0});  // 3 reaches 0 through 1 (density-reachable)
  CHECK(db.class_count == 2);
  CHECK(db.non_paired_class == 1);
  CHECK(db.sets_per_class == std::vector<std::size_t>{3, 1});
  options.clustering = cairn::SetClustering::agglomerative;
  options.threshold = 0.1;  // complete linkage: 3 is 0.3 from 0, so it stays out
  const auto ag = cairn::classify_sets(D, options);
  CHECK(ag.class_of_set == std::vector<std::size_t>{0, 0, 1, 1});
  CHECK(ag.non_paired_class == 1);
  CHECK(ag.class_count == 2);
  options.linkage = cairn::Linkage::single;
  const auto single = cairn::classify_sets(D, options);
  CHECK(single.class_of_set == std::vector<std::size_t>{0, 0, 1, 0});
  options.threshold = 1.0;  // everything in one class, no non-paired class
  const auto all = cairn::classify_sets(D, options);
  CHECK(all.class_count == 1);
  CHECK(all.non_paired_class == cairn::SetClasses::no_class);
  // bad input
  options.clustering = cairn::SetClustering::dbscan;
  options.epsilon = -0.1;
  CHECK(invalid_input_message([&] { (void)cairn::classify_sets(D, options); }) ==
        "cairn::classify_sets: options.epsilon = -0.10000000000000001: must be finite and >= 0");
  options.epsilon = 0.1;
  options.min_points = 0;
  CHECK_THROWS_AS(cairn::classify_sets(D, options), cairn::invalid_input);
  options.min_points = 2;
  Eigen::MatrixXd asymmetric = D;
  asymmetric(0, 1) = 0.2;  // symmetrised by max: 0 and 1 no longer within ε
  CHECK(cairn::classify_sets(asymmetric, options).class_of_set == std::vector<std::size_t>{1, 0, 1, 0});
  options.symmetrisation = cairn::Symmetrisation::min;
  CHECK(cairn::classify_sets(asymmetric, options).class_of_set == std::vector<std::size_t>{0, 0, 1, 0});
  options.symmetrisation = cairn::Symmetrisation::none;
  CHECK_THROWS_AS(cairn::classify_sets(asymmetric, options), cairn::invalid_input);
  CHECK(cairn::classify_sets(D, options).class_of_set == std::vector<std::size_t>{0, 0, 1, 0});
  CHECK(cairn::parse_set_clustering("agglomerative") == cairn::SetClustering::agglomerative);
  CHECK_THROWS_AS(cairn::parse_set_clustering("kmeans"), cairn::invalid_input);
}

TEST_CASE("the enhanced vocabulary on a scene of separated objects", "[vocab][words]") {
  const Scene scene = make_scene(3, 4, 10, 2, 11);
  const Eigen::MatrixXd D = cairn::set_distance_matrix(scene.store);
  cairn::SetClassOptions class_options;
  class_options.epsilon = 1.0;
  class_options.min_points = 2;
  const cairn::SetClasses classes = cairn::classify_sets(D, class_options);
  REQUIRE(classes.class_count == 4);  // three objects and the non-paired class of the two loners
  for (std::size_t s = 0; s < scene.object_of_set.size(); ++s) {
    const std::size_t o = scene.object_of_set[s];
    CHECK(classes.class_of_set[s] == (o < 3 ? o : classes.non_paired_class));
  }
  cairn::VocabularyOptions options;
  options.words = 12;  // 122 features: classes of 40, 40, 40, 2 → 4, 4, 4, 1
  const auto vocabulary = cairn::build_vocabulary(scene.store, classes, options);
  CHECK(vocabulary.size() == 13);
  CHECK(vocabulary.dimension() == 4);
  CHECK(vocabulary.word_class == std::vector<std::size_t>{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3});
  CHECK(vocabulary.class_count == 4);
  CHECK(vocabulary.non_paired_class == 3);
  for (std::size_t w = 0; w < 12; ++w) {
    const std::size_t o = vocabulary.word_class[w];
    CHECK(vocabulary.words(static_cast<Eigen::Index>(w), 1) == Approx(10.0 * static_cast<double>(o)).margin(0.2));
    CHECK(vocabulary.theta[w] == Approx(0.2 + 0.3 * static_cast<double>(o)).margin(0.05));
  }
  // the loners' word: the mean of their two descriptors and altitudes
  CHECK(vocabulary.words(12, 0) == Approx(1050.0));
  CHECK(vocabulary.theta[12] == Approx(0.5));
  // every training feature goes to a word of its own object's class
  const auto assigned = cairn::assign_words(vocabulary, scene.store);
  for (std::size_t f = 0; f < scene.store.size(); ++f) {
    const std::size_t s = scene.store.set_of(f);
    if (scene.object_of_set[s] < 3) CHECK(vocabulary.word_class[assigned[f].word] == scene.object_of_set[s]);
  }
  // same seed, same vocabulary, for any thread count
  options.kmeans.threads.count = 1;
  const auto again = cairn::build_vocabulary(scene.store, classes, options);
  CHECK((again.words.array() == vocabulary.words.array()).all());
  CHECK(again.theta == vocabulary.theta);
  // the baseline: one class, the same number of words asked for
  const auto plain = cairn::build_kmeans_vocabulary(scene.store, options);
  CHECK(plain.size() == 12);
  CHECK(plain.class_count == 1);
  CHECK(plain.word_class == std::vector<std::size_t>(12, 0));
}

TEST_CASE("word altitudes: circular and arithmetic means", "[vocab][words]") {
  cairn::FeatureStore<double> store(1);
  store.add_set(std::vector<std::array<double, 1>>{{0.0}, {0.0}}, std::vector<double>{0.1, 2 * std::numbers::pi - 0.1});
  cairn::SetClasses one{{0}, 1, cairn::SetClasses::no_class, {1}};
  cairn::VocabularyOptions options;
  options.words = 1;
  CHECK(cairn::build_vocabulary(store, one, options).theta[0] == Approx(0.0).margin(1e-12));
  options.angle_mean = cairn::AngleMean::arithmetic;
  CHECK(cairn::build_vocabulary(store, one, options).theta[0] == Approx(std::numbers::pi));
}

TEST_CASE("assignment: the nearest word by d, th_M boundary, every kernel copy", "[vocab][assignment]") {
  CAIRN_TEST_FOR_EACH_KERNEL_ISA(isas());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  cairn::Vocabulary<float> vocabulary;
  const std::size_t W = 37, d = 9;
  vocabulary.words.resize(W, d);
  for (Eigen::Index w = 0; w < static_cast<Eigen::Index>(W); ++w)
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(d); ++k) vocabulary.words(w, k) = u(rng);
  for (std::size_t w = 0; w < W; ++w) vocabulary.theta.push_back(static_cast<double>(u(rng)) * 1.5);
  vocabulary.word_class.assign(W, 0);
  vocabulary.class_count = 1;
  const std::size_t n = 300;
  Matrix x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  std::vector<double> theta(n);
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(n); ++i) {
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(d); ++k) x(i, k) = u(rng);
    theta[static_cast<std::size_t>(i)] = static_cast<double>(u(rng)) * 1.5;
  }
  for (const bool enabled : {true, false}) {
    vocabulary.penalty.enabled = enabled;
    const auto all = cairn::assign_words(vocabulary, x, theta);
    for (std::size_t i = 0; i < n; ++i) {
      // brute force: the least d, in double
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t w = 0; w < W; ++w) {
        double s = 0;
        for (std::size_t k = 0; k < d; ++k) {
          const double t =
              static_cast<double>(x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k))) -
              static_cast<double>(vocabulary.words(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(k)));
          s += t * t;
        }
        best = std::min(best, std::sqrt(s) * vocabulary.penalty(std::fabs(theta[i] - vocabulary.theta[w])));
      }
      REQUIRE(all[i].distance == Approx(best).epsilon(1e-5));
      REQUIRE(all[i].word == all[i].nearest);  // th_M = ∞: always assigned
      // the distance reported is the nearest word's d
      const std::size_t w = all[i].nearest;
      const double dw = cairn::feature_distance(x.row(static_cast<Eigen::Index>(i)).transpose().eval(), theta[i],
                                                vocabulary.words.row(static_cast<Eigen::Index>(w)).transpose().eval(),
                                                vocabulary.theta[w], vocabulary.penalty);
      REQUIRE(all[i].distance == Approx(dw).epsilon(1e-5));
    }
    // th_M: assigned exactly when d < th_M
    cairn::AssignmentOptions options;
    options.match_threshold = all[7].distance;
    const auto cut = cairn::assign_words(vocabulary, x, theta, options);
    CHECK(cut[7].word == cairn::no_word);  // d = th_M is not below it
    CHECK(cut[7].nearest == all[7].nearest);
    options.match_threshold = std::nextafter(all[7].distance, std::numeric_limits<double>::infinity());
    CHECK(cairn::assign_words(vocabulary, x, theta, options)[7].word == all[7].nearest);
    options.match_threshold = all[7].distance;
    for (std::size_t i = 0; i < n; ++i) {
      REQUIRE((cut[i].word != cairn::no_word) == (all[i].distance < all[7].distance));
    }
    options.match_threshold = 0.0;
    for (const auto& a : cairn::assign_words(vocabulary, x, theta, options)) REQUIRE(a.word == cairn::no_word);
    // one feature at a time gives the same answers; any thread count too
    const std::array<float, 9> one{x(5, 0), x(5, 1), x(5, 2), x(5, 3), x(5, 4), x(5, 5), x(5, 6), x(5, 7), x(5, 8)};
    const auto single = cairn::assign_word(vocabulary, one, theta[5]);
    CHECK(single.nearest == all[5].nearest);
    CHECK(single.distance == all[5].distance);
    for (const int threads : {1, 2, 3}) {
      options.match_threshold = std::numeric_limits<double>::infinity();
      options.threads.count = threads;
      const auto again = cairn::assign_words(vocabulary, x, theta, options);
      for (std::size_t i = 0; i < n; ++i) {
        REQUIRE(again[i].nearest == all[i].nearest);
        REQUIRE(again[i].distance == all[i].distance);
      }
    }
  }
}

TEST_CASE("bag-of-words histograms, dense and sparse", "[vocab][assignment]") {
  std::vector<cairn::WordAssignment> a(6);
  const std::size_t words[6] = {0, 2, 2, cairn::no_word, 1, 2};
  for (std::size_t i = 0; i < 6; ++i) a[i].word = words[i];
  const std::vector<std::size_t> image{0, 0, 0, 1, 2, 2};
  const cairn::BagOfWords dense = cairn::bag_of_words(a, image, 3, 3);
  cairn::BagOfWords expected(3, 3);
  expected << 1, 0, 2, 0, 0, 0, 0, 1, 1;
  CHECK((dense.array() == expected.array()).all());
  const cairn::SparseHistogramSet sparse = cairn::sparse_bag_of_words(a, image, 3, 3);
  REQUIRE(sparse.size() == 3);
  CHECK(sparse[0].entries.size() == 2);
  CHECK(sparse[0].entries[1].word == 2);
  CHECK(sparse[0].entries[1].count == 2);
  CHECK(sparse[1].entries.empty());
  CHECK(cairn::to_dense_histogram(sparse[2]) == Eigen::VectorXd{{0.0, 1.0, 1.0}});
  const std::vector<std::size_t> bad{0, 0, 0, 1, 2, 3};
  CHECK(invalid_input_message([&] { (void)cairn::bag_of_words(a, bad, 3, 3); }) ==
        "cairn::bag_of_words: image_of_feature[5] = 3: must be < images = 3");
  CHECK_THROWS_AS(cairn::sparse_bag_of_words(a, image, 3, 2), cairn::invalid_input);
}

TEST_CASE("vocabulary and assignment: bad input", "[vocab][words][assignment]") {
  const Scene scene = make_scene(2, 2, 3, 0, 1);
  cairn::SetClasses classes{{0, 0, 1, 1}, 2, cairn::SetClasses::no_class, {2, 2}};
  cairn::VocabularyOptions options;
  options.words = 0;
  CHECK(invalid_input_message([&] { (void)cairn::build_vocabulary(scene.store, classes, options); }) ==
        "cairn::build_vocabulary: options.words = 0: must be at least 1");
  options.words = 2;
  cairn::SetClasses short_classes{{0, 0, 1}, 2, cairn::SetClasses::no_class, {2, 1}};
  CHECK_THROWS_AS(cairn::build_vocabulary(scene.store, short_classes, options), cairn::invalid_input);
  const auto vocabulary = cairn::build_vocabulary(scene.store, classes, options);
  const Matrix x = Matrix::Zero(2, 3);
  CHECK(invalid_input_message([&] {
          (void)cairn::assign_words(vocabulary, x, std::vector<double>{0, 0});
        }) == "cairn::assign_words: descriptors dimension = 3: must equal the vocabulary's dimension 4");
  const Matrix y = Matrix::Zero(2, 4);
  CHECK(invalid_input_message([&] {
          (void)cairn::assign_words(vocabulary, y, std::vector<double>{0, std::nan("")});
        }) == "cairn::assign_words: theta[1] = nan: must be finite");
  CHECK_THROWS_AS(cairn::assign_words(vocabulary, y, std::vector<double>{0}), cairn::invalid_input);
  cairn::AssignmentOptions bad;
  bad.match_threshold = std::nan("");
  CHECK_THROWS_AS(cairn::assign_words(vocabulary, y, std::vector<double>{0, 0}, bad), cairn::invalid_input);
}
