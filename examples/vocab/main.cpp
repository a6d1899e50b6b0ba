// The enhanced visual vocabulary (Rituerto et al. 2016) on a small synthetic ceiling: six objects whose descriptors
// drift with the altitude angle θ they are seen from, tracked over a few frames each; the tracked sets are clustered
// into classes by DBSCAN, words made per class, then a walk through three rooms is turned into bag-of-words
// histograms and the surprise landmark detector (Ranganathan & Dellaert) finds where the rooms change.
#include <cairn/surprise.hpp>
#include <cairn/vocab.hpp>

#include <cstdio>
#include <numbers>
#include <vector>

namespace {

constexpr std::size_t dimension = 16, objects = 6;
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// An object's descriptor seen at altitude θ: its base appearance, a drift proportional to θ, noise.
struct Ceiling {
  Matrix base{objects, dimension};
  Matrix drift{objects, dimension};
  explicit Ceiling(cairn::Rng& rng) {
    for (Eigen::Index i = 0; i < base.size(); ++i) {
      base.data()[i] = static_cast<float>(cairn::uniform_real(rng, 0, 4));
      drift.data()[i] = static_cast<float>(cairn::uniform_real(rng, -0.3, 0.3));
    }
  }
  void observe(std::size_t object, double theta, cairn::Rng& rng, float* out) const {
    for (std::size_t k = 0; k < dimension; ++k) {
      const auto o = static_cast<Eigen::Index>(object), kk = static_cast<Eigen::Index>(k);
      out[k] = base(o, kk) + static_cast<float>(theta) * drift(o, kk) +
               static_cast<float>(0.05 * cairn::standard_normal(rng));
    }
  }
};

}  // namespace

int main() {
  cairn::Rng rng(2016);
  const Ceiling ceiling(rng);

  // Training: each object tracked 8 times, each track 6 frames long while the altitude angle sweeps through [0, π/2].
  cairn::FeatureStore<float> store(dimension);
  std::vector<std::size_t> object_of_set;
  std::vector<float> descriptor(dimension);
  for (std::size_t track = 0; track < 8; ++track) {
    for (std::size_t o = 0; o < objects; ++o) {
      const double start = cairn::uniform_real(rng, 0.0, 1.2);
      for (std::size_t frame = 0; frame < 6; ++frame) {
        const double theta = start + 0.06 * static_cast<double>(frame);
        ceiling.observe(o, theta, rng, descriptor.data());
        store.add_feature(descriptor, theta, frame == 0);  // a new set at each track's first frame
      }
      object_of_set.push_back(o);
    }
  }

  // Classes of tracked sets, then words inside each class.
  const Eigen::MatrixXd distances = cairn::set_distance_matrix(store);  // symmetrised by max
  const cairn::SetClasses classes = cairn::classify_sets(distances, {.epsilon = 1.5, .min_points = 3});
  const cairn::Vocabulary<float> vocabulary = cairn::build_vocabulary(store, classes, {.words = 24});
  std::printf("%zu tracked sets of %zu objects -> %zu classes (non-paired: %s), %zu words\n", store.set_count(),
              objects, classes.class_count, classes.non_paired_class == cairn::SetClasses::no_class ? "none" : "yes",
              vocabulary.size());
  for (std::size_t c = 0; c < classes.class_count; ++c) {
    std::size_t count[objects] = {};
    for (std::size_t s = 0; s < store.set_count(); ++s) count[object_of_set[s]] += classes.class_of_set[s] == c;
    std::printf("  class %zu%s:", c, c == classes.non_paired_class ? " (non-paired)" : "");
    for (std::size_t o = 0; o < objects; ++o) {
      if (count[o] > 0) std::printf(" %zu sets of object %zu;", count[o], o);
    }
    std::printf("\n");
  }

  // A walk through rooms A (objects 0, 1), B (2, 3), C (4, 5), back to A: 20 images per room, 5 features per visible
  // object per image, each feature assigned to its word (th_M = 2), one histogram per image.
  const std::size_t rooms[4] = {0, 1, 2, 0};
  std::vector<float> walk;
  std::vector<double> walk_theta;
  std::vector<std::size_t> image_of_feature;
  std::size_t image = 0;
  for (const std::size_t room : rooms) {
    for (std::size_t step = 0; step < 20; ++step, ++image) {
      for (std::size_t o = 2 * room; o < 2 * room + 2; ++o) {
        for (std::size_t f = 0; f < 5; ++f) {
          const double theta = cairn::uniform_real(rng, 0.0, std::numbers::pi / 2);
          ceiling.observe(o, theta, rng, descriptor.data());
          walk.insert(walk.end(), descriptor.begin(), descriptor.end());
          walk_theta.push_back(theta);
          image_of_feature.push_back(image);
        }
      }
    }
  }
  const Eigen::Map<const Matrix> features(walk.data(), static_cast<Eigen::Index>(walk_theta.size()),
                                          static_cast<Eigen::Index>(dimension));
  const auto assignments = cairn::assign_words(vocabulary, features, walk_theta, {.match_threshold = 2.0});
  std::size_t unmatched = 0;
  for (const auto& a : assignments) unmatched += a.word == cairn::no_word;
  const cairn::BagOfWords histograms = cairn::bag_of_words(assignments, image_of_feature, image, vocabulary.size());
  std::printf("walk: %zu images, %zu features, %zu matched no word\n", image, assignments.size(), unmatched);

  // Landmarks by surprise on the histograms.
  const auto series = cairn::detect_landmarks(cairn::EdcmPlaceModel(vocabulary.size(), {.pseudo_count = 0.2}),
                                              histograms, {.window = 3, .samples = 30, .seed = 1});
  std::printf("landmarks at images:");
  for (const std::size_t l : series.landmarks) std::printf(" %zu", l);
  std::printf("   (rooms change at images 20 40 60)\n");
  return 0;
}
