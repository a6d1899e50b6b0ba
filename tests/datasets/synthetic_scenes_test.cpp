// Tests for include/cairn/datasets/synthetic_scenes.hpp: the paper-like scene generator used to train and
// evaluate the density-MST clusterer (Mundhenk et al. 2004 §2.3, §3.1).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <set>
#include <vector>

#include "cairn/datasets/synthetic_scenes.hpp"
#include "support/catch.hpp"

namespace {

double total_variance(const cairn::SceneMatrix& points, Eigen::Index first, Eigen::Index count) {
  double total = 0.0;
  for (Eigen::Index c = first; c < first + count; ++c) {
    const auto column = points.col(c);
    total += (column.array() - column.mean()).square().sum() / static_cast<double>(points.rows());
  }
  return total;
}

double channel_mean(const std::vector<cairn::SyntheticScene>& scenes, std::size_t channel) {
  double sum = 0.0;
  double count = 0.0;
  for (const auto& scene : scenes) {
    const auto block = scene.points.middleCols(static_cast<Eigen::Index>(channel * cairn::scene_scales),
                                               static_cast<Eigen::Index>(cairn::scene_scales));
    sum += block.sum();
    count += static_cast<double>(block.size());
  }
  return sum / count;
}

}  // namespace

TEST_CASE("generate_scenes: the paper's scene structure", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  REQUIRE(catalogue.objects.size() == 8);
  cairn::SceneOptions options;
  const auto scenes = cairn::generate_scenes(catalogue, 120, options, 1);
  REQUIRE(scenes.size() == 120);
  std::set<std::size_t> sizes_seen;
  double total_objects = 0.0;
  for (const auto& scene : scenes) {
    REQUIRE(scene.points.rows() == 300);
    REQUIRE(scene.points.cols() == 42);
    REQUIRE(scene.labels.size() == 300);
    const std::size_t k = scene.object_count();
    CHECK((k >= 1 && k <= 8));
    CHECK(std::is_sorted(scene.objects.begin(), scene.objects.end()));
    CHECK(std::adjacent_find(scene.objects.begin(), scene.objects.end()) == scene.objects.end());
    sizes_seen.insert(k);
    total_objects += static_cast<double>(k);
    // Every present object has at least min_features_per_object features, and only present objects appear.
    for (const auto object : scene.objects) {
      CHECK(std::count(scene.labels.begin(), scene.labels.end(), object) >= 10);
    }
    CHECK(std::all_of(scene.labels.begin(), scene.labels.end(), [&](std::size_t label) {
      return std::binary_search(scene.objects.begin(), scene.objects.end(), label);
    }));
    CHECK(scene.points.allFinite());
  }
  CHECK(sizes_seen.size() == 8);  // 1 to 8 objects all occur
  // Default count weights: mean 0.25·1 + 0.28·2 + 0.2·3 + 0.11·4 + 0.06·5 + 0.04·6 + 0.03·7 + 0.03·8 = 2.84.
  CHECK(total_objects / 120.0 == Approx(2.84).margin(0.35));
  CHECK(cairn::object_counts(scenes).size() == 120);
  CHECK(cairn::object_counts(scenes)[7] == scenes[7].object_count());
}

TEST_CASE("generate_scenes is seeded: reproducible, scene-by-scene, independent of threads", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  cairn::SceneOptions options;
  options.spatial = true;
  options.threads = cairn::Threads{1};
  const auto one = cairn::generate_scenes(catalogue, 12, options, 77);
  options.threads = cairn::Threads{2};
  const auto two = cairn::generate_scenes(catalogue, 12, options, 77);
  const auto other = cairn::generate_scenes(catalogue, 12, options, 78);
  bool any_difference = false;
  for (std::size_t s = 0; s < one.size(); ++s) {
    CHECK(one[s].points == two[s].points);
    CHECK(one[s].labels == two[s].labels);
    const auto single = cairn::generate_scene(catalogue, options, 77, s);
    CHECK(single.points == one[s].points);
    if (other[s].points.rows() != one[s].points.rows() || other[s].points != one[s].points) any_difference = true;
  }
  CHECK(any_difference);
}

TEST_CASE("generate_scenes: spatial coordinates balanced against the features", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  cairn::SceneOptions options;
  options.spatial = true;
  const auto scenes = cairn::generate_scenes(catalogue, 10, options, 3);
  for (const auto& scene : scenes) {
    REQUIRE(scene.points.cols() == 44);
    // Paper §3.1: "the sum total of spatial features were weighted about the same as the sum total of
    // non-spatial features" — here exactly, per scene.
    CHECK(total_variance(scene.points, 42, 2) == Approx(total_variance(scene.points, 0, 42)).epsilon(1e-9));
  }
  options.spatial_weight = 2.0;
  for (const auto& scene : cairn::generate_scenes(catalogue, 10, options, 3)) {
    CHECK(scene.points.rightCols(2).minCoeff() >= 0.0);
    CHECK(scene.points.rightCols(2).maxCoeff() <= 2.0);
  }
}

TEST_CASE("generate_scenes: the validation condition is darker and seen from another viewpoint", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  cairn::SceneOptions options;
  const auto train = cairn::generate_scenes(catalogue, 40, options, 5);
  options.condition = cairn::training_condition;
  CHECK(cairn::generate_scenes(catalogue, 3, options, 5)[2].points == train[2].points);  // the default condition
  CHECK(cairn::validation_condition.lighting < 1.0);
  CHECK(cairn::validation_condition.viewpoint != 0.0);

  // Lighting alone: same seed, so the same objects and draws; the intensity channel (4) scales with the lighting
  // (its mean is λ·Σ gain·c·profile plus zero-mean variation and noise), colour opponency by 0.4 + 0.6·λ.
  options.condition = {0.5, 0.0};
  const auto dark = cairn::generate_scenes(catalogue, 40, options, 5);
  for (std::size_t s = 0; s < train.size(); ++s) CHECK(dark[s].objects == train[s].objects);
  CHECK(channel_mean(dark, 4) / channel_mean(train, 4) == Approx(0.5).margin(0.03));
  CHECK(channel_mean(dark, 6) / channel_mean(train, 6) == Approx(0.7).margin(0.03));

  // The validation condition: darker, and the viewpoint moves orientation energy between channels.
  options.condition = cairn::validation_condition;
  const auto validation = cairn::generate_scenes(catalogue, 40, options, 5);
  for (std::size_t s = 0; s < train.size(); ++s) CHECK(validation[s].objects == train[s].objects);
  CHECK(channel_mean(validation, 4) < channel_mean(train, 4));
  CHECK(validation[0].points != train[0].points);
}

TEST_CASE("paper_like catalogue: similar objects, multi-modal objects", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  const auto distance = [&](std::size_t a, std::size_t b) {
    double sum = 0.0;
    for (std::size_t c = 0; c < cairn::scene_channels; ++c) {
      const double d = catalogue.objects[a].modes[0].channels[c] - catalogue.objects[b].modes[0].channels[c];
      sum += d * d;
    }
    return std::sqrt(sum);
  };
  CHECK(catalogue.objects[2].modes.size() == 2);  // heat sink
  CHECK(catalogue.objects[3].modes.size() == 3);  // mini tripod
  // The three glossy black objects are much closer to each other than the orange cylinder is to any of them.
  for (std::size_t a = 5; a < 8; ++a) {
    for (std::size_t b = a + 1; b < 8; ++b) CHECK(distance(a, b) < 0.5 * distance(0, a));
  }
}

TEST_CASE("generate_scenes rejects bad options", "[datasets][scenes]") {
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  cairn::SceneOptions options;
  options.object_count_weights = {};
  CHECK_THROWS_WITH(cairn::generate_scenes(catalogue, 2, options, 0),
                    Catch::Contains("cairn::generate_scenes") && Catch::Contains("object_count_weights"));
  options.object_count_weights = std::vector<double>(9, 1.0);
  CHECK_THROWS_WITH(cairn::generate_scenes(catalogue, 2, options, 0),
                    Catch::Contains("object_count_weights.size() = 9") && Catch::Contains("catalogue size 8"));
  options.object_count_weights = {1.0, -0.5};
  CHECK_THROWS_WITH(cairn::generate_scenes(catalogue, 2, options, 0),
                    Catch::Contains("object_count_weights[1] = -0.5"));
  options.object_count_weights = {0.0, 0.0};
  CHECK_THROWS_WITH(cairn::generate_scenes(catalogue, 2, options, 0), Catch::Contains("positive sum"));
  options = {};
  options.features_per_scene = 70;  // 8 objects × 10 features do not fit
  CHECK_THROWS_WITH(cairn::generate_scenes(catalogue, 2, options, 0), Catch::Contains("features_per_scene = 70"));
  options.object_count_weights = {1.0, 1.0};  // at most 2 objects: 70 features are enough
  CHECK(cairn::generate_scenes(catalogue, 2, options, 0).size() == 2);
  options = {};
  options.condition.lighting = 0.0;
  CHECK_THROWS_WITH(cairn::generate_scene(catalogue, options, 0, 0),
                    Catch::Contains("cairn::generate_scene") && Catch::Contains("lighting = 0"));
  options = {};
  options.spatial_weight = -1.0;
  CHECK_THROWS_AS(cairn::generate_scenes(catalogue, 1, options, 0), cairn::invalid_input);
  CHECK_THROWS_WITH(cairn::generate_scenes(cairn::ObjectCatalogue{}, 1, {}, 0), Catch::Contains("catalogue.objects"));
}
