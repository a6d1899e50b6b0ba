// Synthetic scenes like those of Mundhenk et al. 2004 (§2.1, §2.3, §3.1): each scene holds 1–8 objects from a
// catalogue of 8, 300 salient-point features split among them, 42 feature dimensions (7 channels — orientations
// 0/45/90/135°, intensity, blue/yellow, red/green — at 6 scales), optional 2 spatial coordinates, and a
// lighting/viewpoint condition so that validation scenes can differ from training scenes as in the paper.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"

namespace cairn {

/// Feature layout of the paper's saliency features: channel-major, 7 channels × 6 scales = 42 dimensions.
inline constexpr std::size_t scene_channels = 7;
inline constexpr std::size_t scene_scales = 6;
inline constexpr std::size_t scene_feature_dimension = scene_channels * scene_scales;

/// One mode of an object's feature distribution (an object part as seen by the saliency model).
struct ObjectMode {
  std::array<double, scene_channels> channels{};  // mean response per channel (orientations 0..3, I, BY, RG)
  double scale_centre = 2.5;                      // scale (0..5) at which the part responds most
  double scale_width = 1.5;                       // width of the scale profile
  double spread = 0.1;                            // sd of the per-channel variation (shared across scales)
  double weight = 1.0;                            // share of the object's features from this mode
  std::array<double, 2> offset{};                 // position of the part inside the object, in object extents
};

/// One object of the catalogue.
struct CatalogueObject {
  std::string name;
  std::vector<ObjectMode> modes;
  double salience = 1.0;  // relative number of salient points the object attracts
  double extent = 0.06;   // spatial radius (sd) in image units (the image is the unit square)
};

/// The object catalogue and the sensor noise shared by every object.
struct ObjectCatalogue {
  std::vector<CatalogueObject> objects;
  double noise = 0.04;        // sd of independent per-dimension noise
  double contrast_sd = 0.12;  // sd of the log of a per-feature gain (local contrast) applied to all 42 values

  /// Eight objects modelled on the paper's: a distinct orange foam cylinder and GPS faceplate, three similar
  /// glossy black objects (wheel, drill battery, hook — the paper's usual mergers), a bimodal heat sink (the
  /// paper's usual split), a trimodal mini tripod and a bimodal web cam.
  static ObjectCatalogue paper_like();
};

/// Imaging condition: lighting (1 = the training f-stop, < 1 darker) and viewpoint change (radians).
struct SceneCondition {
  double lighting = 1.0;
  double viewpoint = 0.0;
};

/// The paper's two conditions: training images, and darker validation images from another viewpoint.
inline constexpr SceneCondition training_condition{1.0, 0.0};
inline constexpr SceneCondition validation_condition{0.8, 0.2};

/// The default distribution of the number of objects per scene (weights of 1, 2, …, 8 objects): small scenes
/// dominate, some scenes hold all eight; the mean (≈ 2.8) is close to the paper's 223 objects / 83 scenes = 2.7.
inline std::vector<double> paper_object_count_weights() { return {0.25, 0.28, 0.20, 0.11, 0.06, 0.04, 0.03, 0.03}; }

struct SceneOptions {
  std::size_t features_per_scene = 300;                                     // salient points per scene (the paper: 300)
  std::vector<double> object_count_weights = paper_object_count_weights();  // weight of k = index + 1 objects
  std::size_t min_features_per_object = 10;  // every object present gets at least this many features
  bool spatial = false;                      // append 2 spatial coordinates (segmentation, paper §3.1)
  double spatial_weight = 0.0;               // multiplier of the image coordinates; 0 = balance per scene so
                                             // that the spatial variance equals the feature variance
  double min_object_distance = 0.2;          // minimum distance between object centres (image units)
  SceneCondition condition = training_condition;
  Threads threads{};  // scenes are generated in parallel; results do not depend on it
};

/// Rows are features: 42 feature dimensions, then x, y when SceneOptions::spatial.
using SceneMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One generated scene.
struct SyntheticScene {
  SceneMatrix points;                // n × 42 (or n × 44 with spatial coordinates)
  std::vector<std::size_t> labels;   // catalogue object of each feature
  std::vector<std::size_t> objects;  // catalogue objects present, ascending
  [[nodiscard]] std::size_t object_count() const noexcept { return objects.size(); }
};

namespace detail {

inline ObjectMode scene_mode(std::array<double, scene_channels> channels, double scale_centre, double spread,
                             double weight = 1.0, std::array<double, 2> offset = {0.0, 0.0}, double scale_width = 1.5) {
  ObjectMode mode;
  mode.channels = channels;
  mode.scale_centre = scale_centre;
  mode.scale_width = scale_width;
  mode.spread = spread;
  mode.weight = weight;
  mode.offset = offset;
  return mode;
}

inline void validate_scene_options(std::string_view function, const ObjectCatalogue& catalogue,
                                   const SceneOptions& options) {
  detail::require_non_empty(function, "catalogue.objects", catalogue.objects.size());
  detail::require(catalogue.noise >= 0.0 && std::isfinite(catalogue.noise), function, "catalogue.noise",
                  catalogue.noise, "must be finite and >= 0");
  detail::require(catalogue.contrast_sd >= 0.0 && std::isfinite(catalogue.contrast_sd), function,
                  "catalogue.contrast_sd", catalogue.contrast_sd, "must be finite and >= 0");
  for (std::size_t o = 0; o < catalogue.objects.size(); ++o) {
    const auto& object = catalogue.objects[o];
    const std::string where = "catalogue.objects[" + std::to_string(o) + "]";
    detail::require_non_empty(function, where + ".modes", object.modes.size());
    detail::require(object.salience > 0.0 && std::isfinite(object.salience), function, where + ".salience",
                    object.salience, "must be finite and > 0");
    detail::require(object.extent >= 0.0 && std::isfinite(object.extent), function, where + ".extent", object.extent,
                    "must be finite and >= 0");
    for (std::size_t m = 0; m < object.modes.size(); ++m) {
      const auto& mode = object.modes[m];
      const std::string mw = where + ".modes[" + std::to_string(m) + "]";
      detail::require(mode.weight > 0.0 && std::isfinite(mode.weight), function, mw + ".weight", mode.weight,
                      "must be finite and > 0");
      detail::require(mode.scale_width > 0.0 && std::isfinite(mode.scale_width), function, mw + ".scale_width",
                      mode.scale_width, "must be finite and > 0");
      detail::require(mode.spread >= 0.0 && std::isfinite(mode.spread), function, mw + ".spread", mode.spread,
                      "must be finite and >= 0");
    }
  }
  detail::require_non_empty(function, "options.object_count_weights", options.object_count_weights.size());
  detail::require(options.object_count_weights.size() <= catalogue.objects.size(), function,
                  "options.object_count_weights.size()", options.object_count_weights.size(),
                  "must not exceed the catalogue size " + std::to_string(catalogue.objects.size()));
  double total = 0.0;
  for (std::size_t k = 0; k < options.object_count_weights.size(); ++k) {
    const double w = options.object_count_weights[k];
    detail::require(w >= 0.0 && std::isfinite(w), function, "options.object_count_weights[" + std::to_string(k) + "]",
                    w, "must be finite and >= 0");
    total += w;
  }
  detail::require(total > 0.0, function, "options.object_count_weights", total, "must have a positive sum");
  detail::require(options.min_features_per_object >= 1, function, "options.min_features_per_object",
                  options.min_features_per_object, "must be >= 1");
  std::size_t largest = options.object_count_weights.size();
  while (largest > 0 && options.object_count_weights[largest - 1] == 0.0) --largest;
  detail::require(options.features_per_scene >= largest * options.min_features_per_object, function,
                  "options.features_per_scene", options.features_per_scene,
                  "must hold min_features_per_object = " + std::to_string(options.min_features_per_object) +
                      " for each of up to " + std::to_string(largest) + " objects");
  detail::require(options.spatial_weight >= 0.0 && std::isfinite(options.spatial_weight), function,
                  "options.spatial_weight", options.spatial_weight, "must be finite and >= 0");
  detail::require(options.min_object_distance >= 0.0 && std::isfinite(options.min_object_distance), function,
                  "options.min_object_distance", options.min_object_distance, "must be finite and >= 0");
  detail::require(options.condition.lighting > 0.0 && std::isfinite(options.condition.lighting), function,
                  "options.condition.lighting", options.condition.lighting, "must be finite and > 0");
  detail::require_finite(function, "options.condition.viewpoint", options.condition.viewpoint);
}

/// Draws an index with probability proportional to weights[i].
template <class Engine>
std::size_t draw_weighted(Engine& engine, const std::vector<double>& weights) {
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double u = uniform01(engine) * total;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (u < weights[i]) return i;
    u -= weights[i];
  }
  std::size_t last = weights.size() - 1;
  while (last > 0 && weights[last] == 0.0) --last;
  return last;
}

/// Splits `total` items into shares proportional to `weights`, each share at least `minimum` (largest remainder).
inline std::vector<std::size_t> split_counts(std::size_t total, const std::vector<double>& weights,
                                             std::size_t minimum) {
  const std::size_t k = weights.size();
  const std::size_t free_items = total - k * minimum;
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<std::size_t> counts(k, minimum);
  std::vector<std::pair<double, std::size_t>> remainder(k);
  std::size_t assigned = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double exact = static_cast<double>(free_items) * weights[i] / sum;
    const auto whole = static_cast<std::size_t>(std::floor(exact));
    counts[i] += whole;
    assigned += whole;
    remainder[i] = {exact - static_cast<double>(whole), i};
  }
  std::stable_sort(remainder.begin(), remainder.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t r = 0; assigned < free_items; ++r, ++assigned) ++counts[remainder[r % k].second];
  return counts;
}

/// The channel means of a mode under an imaging condition: darker images lower intensity most, colour
/// opponency less and edge (orientation) contrast least; a viewpoint change rotates orientation energy toward
/// the next orientation channel (45° apart).
inline std::array<double, scene_channels> condition_channels(const ObjectMode& mode, const SceneCondition& condition) {
  std::array<double, scene_channels> c = mode.channels;
  const double f = std::clamp(std::abs(condition.viewpoint) / (std::numbers::pi / 4.0), 0.0, 1.0);
  std::array<double, 4> orientation{};
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t from = condition.viewpoint >= 0.0 ? (k + 3) % 4 : (k + 1) % 4;
    orientation[k] = (1.0 - f) * mode.channels[k] + f * mode.channels[from];
  }
  const double light = condition.lighting;
  for (std::size_t k = 0; k < 4; ++k) c[k] = orientation[k] * (0.7 + 0.3 * light);
  c[4] = mode.channels[4] * light;
  c[5] = mode.channels[5] * (0.4 + 0.6 * light);
  c[6] = mode.channels[6] * (0.4 + 0.6 * light);
  return c;
}

template <class Engine>
SyntheticScene generate_scene_with(const ObjectCatalogue& catalogue, const SceneOptions& options, Engine& rng) {
  const std::size_t catalogue_size = catalogue.objects.size();
  const std::size_t k = 1 + draw_weighted(rng, options.object_count_weights);
  std::vector<std::size_t> all(catalogue_size);
  std::iota(all.begin(), all.end(), std::size_t{0});
  cairn::shuffle(all.begin(), all.end(), rng);
  std::vector<std::size_t> present(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
  std::sort(present.begin(), present.end());

  std::vector<double> shares(k);
  for (std::size_t i = 0; i < k; ++i)
    shares[i] = catalogue.objects[present[i]].salience * std::exp(0.3 * standard_normal(rng));
  const auto counts = split_counts(options.features_per_scene, shares, options.min_features_per_object);

  // Object placement: centres uniform in the image, at least min_object_distance apart when possible.
  std::vector<std::array<double, 2>> centres(k);
  std::vector<double> rotation(k);
  for (std::size_t i = 0; i < k; ++i) {
    std::array<double, 2> c{};
    for (int attempt = 0; attempt < 200; ++attempt) {
      c = {uniform_real(rng, 0.1, 0.9), uniform_real(rng, 0.1, 0.9)};
      bool far = true;
      for (std::size_t j = 0; j < i; ++j) {
        if (std::hypot(c[0] - centres[j][0], c[1] - centres[j][1]) < options.min_object_distance) far = false;
      }
      if (far) break;
    }
    centres[i] = c;
    rotation[i] = uniform_real(rng, 0.0, 2.0 * std::numbers::pi);
  }

  const std::size_t n = options.features_per_scene;
  const std::size_t columns = scene_feature_dimension + (options.spatial ? 2 : 0);
  SyntheticScene scene;
  scene.points.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(columns));
  scene.labels.resize(n);
  scene.objects = present;
  const SceneCondition& condition = options.condition;
  std::size_t row = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const CatalogueObject& object = catalogue.objects[present[i]];
    std::vector<double> mode_weights(object.modes.size());
    for (std::size_t m = 0; m < object.modes.size(); ++m) {
      // Another viewpoint shows the parts in other proportions.
      const double tilt = (m % 2 == 0 ? 1.0 : -1.0) * condition.viewpoint;
      mode_weights[m] = object.modes[m].weight * std::exp(tilt);
    }
    for (std::size_t f = 0; f < counts[i]; ++f, ++row) {
      const ObjectMode& mode = object.modes[draw_weighted(rng, mode_weights)];
      const auto channels = condition_channels(mode, condition);
      const double centre_scale = mode.scale_centre + 1.5 * condition.viewpoint;  // seen from farther away
      const double gain = std::exp(catalogue.contrast_sd * standard_normal(rng));
      std::array<double, scene_channels> variation{};
      for (auto& v : variation) v = mode.spread * standard_normal(rng);
      for (std::size_t ch = 0; ch < scene_channels; ++ch) {
        for (std::size_t s = 0; s < scene_scales; ++s) {
          const double u = (static_cast<double>(s) - centre_scale) / mode.scale_width;
          const double profile = 0.35 + std::exp(-0.5 * u * u);
          const double value = gain * (channels[ch] + variation[ch]) * profile + catalogue.noise * standard_normal(rng);
          scene.points(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(ch * scene_scales + s)) = value;
        }
      }
      if (options.spatial) {
        const double cr = std::cos(rotation[i]);
        const double sr = std::sin(rotation[i]);
        const double ox = object.extent * (cr * mode.offset[0] - sr * mode.offset[1]);
        const double oy = object.extent * (sr * mode.offset[0] + cr * mode.offset[1]);
        const double x = centres[i][0] + ox + 0.6 * object.extent * standard_normal(rng);
        const double y = centres[i][1] + oy + 0.6 * object.extent * standard_normal(rng);
        scene.points(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(scene_feature_dimension)) =
            std::clamp(x, 0.0, 1.0);
        scene.points(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(scene_feature_dimension + 1)) =
            std::clamp(y, 0.0, 1.0);
      }
      scene.labels[row] = present[i];
    }
  }
  if (options.spatial) {
    double weight = options.spatial_weight;
    if (weight == 0.0) {
      // Balance: total variance of the two spatial columns = total variance of the 42 feature columns.
      const auto variance = [&](std::size_t c) {
        const auto column = scene.points.col(static_cast<Eigen::Index>(c));
        const double mean = column.mean();
        return (column.array() - mean).square().sum() / static_cast<double>(n);
      };
      double feature_variance = 0.0;
      for (std::size_t c = 0; c < scene_feature_dimension; ++c) feature_variance += variance(c);
      const double spatial_variance = variance(scene_feature_dimension) + variance(scene_feature_dimension + 1);
      weight = spatial_variance > 0.0 ? std::sqrt(feature_variance / spatial_variance) : 1.0;
    }
    scene.points.rightCols(2) *= weight;
  }
  return scene;
}

}  // namespace detail

inline ObjectCatalogue ObjectCatalogue::paper_like() {
  using detail::scene_mode;
  ObjectCatalogue catalogue;
  //                                        0°    45°   90°   135°  I     BY    RG
  catalogue.objects = {
      {"orange foam cylinder", {scene_mode({0.30, 0.15, 0.30, 0.15, 0.85, 0.70, 0.95}, 2.0, 0.08)}, 1.0, 0.07},
      {"GPS faceplate", {scene_mode({0.75, 0.25, 0.70, 0.25, 0.90, 0.50, 0.15}, 3.5, 0.08)}, 1.0, 0.06},
      {"heat sink",
       {scene_mode({0.80, 0.25, 0.35, 0.25, 0.60, 0.10, 0.10}, 1.8, 0.09, 1.0, {-0.8, 0.0}),
        scene_mode({0.35, 0.25, 0.80, 0.25, 0.55, 0.10, 0.10}, 3.2, 0.09, 1.0, {0.8, 0.0})},
       1.2,
       0.07},
      {"mini tripod",
       {scene_mode({0.20, 0.75, 0.20, 0.70, 0.40, 0.20, 0.20}, 1.5, 0.08, 1.0, {0.0, 1.0}),
        scene_mode({0.60, 0.40, 0.60, 0.40, 0.45, 0.30, 0.15}, 3.2, 0.08, 0.8, {0.0, 0.0}),
        scene_mode({0.20, 0.45, 0.75, 0.45, 0.30, 0.30, 0.20}, 4.5, 0.08, 0.6, {0.0, -1.0})},
       1.0,
       0.06},
      {"web cam",
       {scene_mode({0.40, 0.40, 0.40, 0.40, 0.70, 0.45, 0.30}, 2.5, 0.08, 1.0, {0.0, 0.5}),
        scene_mode({0.45, 0.35, 0.45, 0.35, 0.50, 0.55, 0.40}, 3.5, 0.08, 0.7, {0.0, -0.5})},
       1.0,
       0.05},
      // Three glossy rounded black plastic objects with nearly the same features (the paper's usual merge).
      {"RC car wheel", {scene_mode({0.45, 0.50, 0.45, 0.50, 0.20, 0.12, 0.10}, 2.5, 0.08)}, 1.0, 0.05},
      {"drill battery", {scene_mode({0.52, 0.43, 0.50, 0.43, 0.24, 0.15, 0.12}, 2.8, 0.08)}, 1.0, 0.05},
      {"plastic hook", {scene_mode({0.40, 0.55, 0.40, 0.58, 0.17, 0.10, 0.14}, 2.2, 0.08)}, 0.8, 0.04},
  };
  return catalogue;
}

/// Scene `index` of the set with seed `seed` (the same scene whatever else is generated).
/// O(features_per_scene · 44). Throws cairn::invalid_input for an empty catalogue, object count weights that
/// are negative, all zero or longer than the catalogue, or too few features for the objects.
inline SyntheticScene generate_scene(const ObjectCatalogue& catalogue, const SceneOptions& options, std::uint64_t seed,
                                     std::uint64_t index) {
  detail::validate_scene_options("cairn::generate_scene", catalogue, options);
  auto rng = Rng::stream(seed, index);
  return detail::generate_scene_with(catalogue, options, rng);
}

/// `count` scenes (scene i = generate_scene(catalogue, options, seed, i)), generated in parallel; identical for
/// any thread count. Throws as generate_scene.
inline std::vector<SyntheticScene> generate_scenes(const ObjectCatalogue& catalogue, std::size_t count,
                                                   const SceneOptions& options, std::uint64_t seed) {
  detail::validate_scene_options("cairn::generate_scenes", catalogue, options);
  std::vector<SyntheticScene> scenes(count);
  parallel_for(
      count,
      [&](std::size_t i) {
        auto rng = Rng::stream(seed, i);
        scenes[i] = detail::generate_scene_with(catalogue, options, rng);
      },
      options.threads.count);
  return scenes;
}

/// The number of objects in each scene (the training targets of cairn::train).
inline std::vector<std::size_t> object_counts(const std::vector<SyntheticScene>& scenes) {
  std::vector<std::size_t> counts(scenes.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) counts[i] = scenes[i].object_count();
  return counts;
}

}  // namespace cairn
