// Synthetic scenes for the segmentation experiment: one object (a filled octagon, like Peng & Bhanu's stop sign)
// roughly in the centre of a 64 × 64 grey image, under five conditions whose best segmentation parameters differ,
// with its ground-truth mask; and a handful of global image statistics as features.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>

#include "phoenix.hpp"

namespace reinforce_segmentation {

/// The imaging conditions. Each calls for other segmentation parameters.
enum class SceneKind {
  clear,         ///< good contrast, little noise: most settings work
  haze,          ///< low contrast: the object's histogram mode overlaps the background's (needs little smoothing,
                 ///< a low peak-to-valley ratio)
  grain,         ///< strong sensor noise: spurious histogram peaks (needs wide smoothing, a high ratio)
  uneven_light,  ///< a strong illumination ramp across the background: its intensities run through the object's
  distant,       ///< a small, noisy object among bright clutter (splitmin and height decide whether it survives)
};

inline constexpr std::array<SceneKind, 5> scene_kinds{SceneKind::clear, SceneKind::haze, SceneKind::grain,
                                                      SceneKind::uneven_light, SceneKind::distant};

inline std::string scene_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::clear:
      return "clear";
    case SceneKind::haze:
      return "haze";
    case SceneKind::grain:
      return "grain";
    case SceneKind::uneven_light:
      return "uneven light";
    case SceneKind::distant:
      return "distant";
  }
  return "?";
}

struct Scene {
  SceneKind kind = SceneKind::clear;
  GreyImage image;
  std::vector<std::uint8_t> mask;  ///< 1 on the object
};

namespace detail {

inline bool inside_octagon(double dx, double dy, double radius) {
  const double ax = std::fabs(dx), ay = std::fabs(dy);
  return ax <= radius && ay <= radius && ax + ay <= radius * 1.4142135623730951;  // regular, apothem = radius
}

inline std::uint8_t to_pixel(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace detail

/// One seeded scene of the given kind, `size` × `size` pixels.
inline Scene make_scene(SceneKind kind, std::uint64_t seed, int size = 64) {
  cairn::Rng rng(seed);
  Scene scene;
  scene.kind = kind;
  scene.image.width = scene.image.height = size;
  const auto n = static_cast<std::size_t>(size * size);
  scene.image.pixels.assign(n, 0);
  scene.mask.assign(n, 0);
  const double s = size / 64.0;
  const auto u = [&](double lo, double hi) { return cairn::uniform_real(rng, lo, hi); };
  const auto g = [&] { return cairn::standard_normal(rng); };

  // legend: the brightness step of the sign's lettering (a bar across its middle) over the sign's body.
  double background = 0.0, object = 0.0, noise = 0.0, ramp = 0.0, radius = 0.0, legend = 0.0;
  switch (kind) {
    case SceneKind::clear:
      background = u(50, 90), object = background + u(90, 130), noise = u(3, 6), radius = u(11, 16) * s,
      legend = u(40, 60);
      break;
    case SceneKind::haze:
      background = u(100, 130), object = background + u(14, 20), noise = u(3, 4.5), radius = u(12, 17) * s,
      legend = u(8, 12);
      break;
    case SceneKind::grain:
      background = u(60, 90), object = background + u(80, 100), noise = u(20, 26), radius = u(11, 16) * s,
      legend = u(40, 60);
      break;
    case SceneKind::uneven_light:
      background = u(30, 50), ramp = u(150, 190), object = background + ramp * u(0.45, 0.55), noise = u(3, 5),
      radius = u(11, 15) * s, legend = u(30, 45);
      break;
    case SceneKind::distant:
      background = u(70, 100), object = background + u(90, 110), noise = u(12, 16), radius = u(4.0, 5.0) * s,
      legend = u(15, 25);
      break;
  }
  const double cx = size / 2.0 + u(-6, 6) * s, cy = size / 2.0 + u(-6, 6) * s;
  struct Blob {
    double x, y, r, v;
  };
  std::vector<Blob> clutter;
  if (kind == SceneKind::distant) {
    const int count = 3 + static_cast<int>(cairn::uniform_index(rng, 3));
    while (static_cast<int>(clutter.size()) < count) {
      const Blob b{u(4, size - 4.0), u(4, size - 4.0), u(2.0, 3.0) * s, object + u(-15, 15)};
      if (std::hypot(b.x - cx, b.y - cy) > radius + b.r + 4) clutter.push_back(b);
    }
  }
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const auto i = static_cast<std::size_t>(y * size + x);
      double v = background + ramp * (x + 0.5) / size;
      for (const Blob& b : clutter) {
        if (std::hypot(x + 0.5 - b.x, y + 0.5 - b.y) <= b.r) v = b.v;
      }
      if (detail::inside_octagon(x + 0.5 - cx, y + 0.5 - cy, radius)) {
        const bool lettering = std::fabs(y + 0.5 - cy) < 0.25 * radius && std::fabs(x + 0.5 - cx) < 0.7 * radius;
        v = lettering ? object + legend : object;
        scene.mask[i] = 1;
      }
      scene.image.pixels[i] = detail::to_pixel(v + noise * g());
    }
  }
  return scene;
}

/// The `count` scenes of a data set: kinds in turn (scene i has kind i mod 5), each from its own seeded stream.
inline std::vector<Scene> make_scenes(std::size_t count, std::uint64_t seed, int size = 64) {
  std::vector<Scene> scenes;
  scenes.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const SceneKind kind = scene_kinds[i % scene_kinds.size()];
    scenes.push_back(make_scene(kind, cairn::Rng::stream(seed, i)(), size));
  }
  return scenes;
}

/// The number of features image_features returns.
inline constexpr std::size_t feature_count = 9;

/// Global statistics of an image: mean; standard deviation; the 10th, 50th and 90th percentiles; the mean absolute
/// difference of horizontal and of vertical neighbours (grain); the difference of the right and left thirds' means
/// (an illumination ramp); the histogram entropy in bits.
inline std::array<double, feature_count> image_features(const GreyImage& image) {
  const std::size_t n = image.pixels.size();
  std::array<std::size_t, 256> histogram{};
  double sum = 0.0, squares = 0.0;
  for (const auto p : image.pixels) {
    ++histogram[p];
    sum += p;
    squares += double(p) * p;
  }
  const double mean = sum / static_cast<double>(n);
  const double sd = std::sqrt(std::max(0.0, squares / static_cast<double>(n) - mean * mean));
  const auto percentile = [&](double q) {
    const auto target = static_cast<std::size_t>(q * static_cast<double>(n));
    std::size_t seen = 0;
    for (std::size_t v = 0; v < 256; ++v) {
      seen += histogram[v];
      if (seen > target) return static_cast<double>(v);
    }
    return 255.0;
  };
  double dx = 0.0, dy = 0.0, left = 0.0, right = 0.0;
  const int w = image.width, h = image.height;
  const auto at = [&](int x, int y) { return static_cast<double>(image.pixels[static_cast<std::size_t>(y * w + x)]); };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) dx += std::fabs(at(x + 1, y) - at(x, y));
      if (y + 1 < h) dy += std::fabs(at(x, y + 1) - at(x, y));
      if (3 * x < w) left += at(x, y);
      if (3 * x >= 2 * w) right += at(x, y);
    }
  }
  const double third = static_cast<double>(h) * static_cast<double>(w) / 3.0;
  double entropy = 0.0;
  for (const auto c : histogram) {
    if (c == 0) continue;
    const double f = static_cast<double>(c) / static_cast<double>(n);
    entropy -= f * std::log2(f);
  }
  return {mean,
          sd,
          percentile(0.1),
          percentile(0.5),
          percentile(0.9),
          dx / static_cast<double>((w - 1) * h),
          dy / static_cast<double>(w * (h - 1)),
          (right - left) / third,
          entropy};
}

}  // namespace reinforce_segmentation
