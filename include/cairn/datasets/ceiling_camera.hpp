// Synthetic ceiling-camera sequences for the enhanced visual vocabulary, modelled on the data of Rituerto et al.
// (2016, §4.1.1): a camera pointing up on a moving robot sees lamps, halogen spots, wall lights and windows; every
// key-point is tracked over frames (with drop-outs and clutter) and its descriptor changes with the altitude angle θ.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/core/random.hpp"

namespace cairn {

/// What a scene element is. The first four are the annotated objects of Rituerto et al. (2016, Fig. 3); the
/// others are unannotated: look-alikes (their appearance at θ is a round lamp's at θ − lookalike_shift, so only the
/// altitude tells them apart) and signs.
enum class CeilingObjectKind : std::uint8_t {
  round_ceiling_lamp,
  halogen_lamp,
  wall_light,
  window,
  lamp_lookalike,
  sign
};

/// Kinds 0 … 3 are the annotated objects: their object label is the kind's number.
inline constexpr std::size_t annotated_ceiling_objects = 4;

/// The kind's name ("round ceiling lamp", …).
[[nodiscard]] constexpr std::string_view ceiling_object_name(CeilingObjectKind kind) noexcept {
  switch (kind) {
    case CeilingObjectKind::round_ceiling_lamp:
      return "round ceiling lamp";
    case CeilingObjectKind::halogen_lamp:
      return "halogen lamp";
    case CeilingObjectKind::wall_light:
      return "wall light";
    case CeilingObjectKind::window:
      return "window";
    case CeilingObjectKind::lamp_lookalike:
      return "lamp look-alike";
    case CeilingObjectKind::sign:
      return "sign";
  }
  return "unknown";
}

/// Options of make_ceiling_world.
struct CeilingWorldOptions {
  double width = 24, depth = 12;  ///< m, the floor the robot drives on
  std::size_t round_ceiling_lamps = 10, halogen_lamps = 12, wall_lights = 8, windows = 4;
  std::size_t lamp_lookalikes = 14, signs = 8;
  double ceiling_height = 2.0;  ///< m above the camera: lamps, halogen spots, look-alikes, signs, clutter
  double wall_height = 1.2;     ///< m above the camera: wall lights and windows (seen at lower θ)
  std::size_t parts = 2;        ///< key-points per object (a window has twice as many, spread over its frame)
  std::size_t descriptor_size = 32;
  /// Appearance variants (models) of every kind: each object is one of them at random, so one kind's key-points fall
  /// into several classes (as lamps of different models do). Look-alike variant v mimics round-lamp variant v.
  std::size_t variants = 3;
  /// How much the key-points of two instances of one kind differ (norm of the offset, before normalisation).
  double instance_spread = 0.1;
  /// How fast a key-point's descriptor changes with θ (norm of the change per radian, before normalisation).
  double appearance_change = 0.5;
  double lookalike_shift = 0.5;  ///< rad: a look-alike at θ looks like a round lamp at θ − shift
  std::size_t patch_size = 0;    ///< side of the gray-level patch of every feature; 0 = no patches
  std::uint64_t seed = 0;
};

/// One scene element of the world.
struct CeilingObject {
  CeilingObjectKind kind = CeilingObjectKind::sign;
  double x = 0, y = 0, height = 0;  ///< m; height above the camera
  std::size_t variant = 0;          ///< which of the kind's appearance variants
};

/// A world: its objects and the appearance model of their key-points.
struct CeilingWorld {
  CeilingWorldOptions options;
  std::vector<CeilingObject> objects;
  /// Key-point q (a part of an object): where it is, whose it is, and its appearance desc(θ) = base + (π/2 − θ) ·
  /// change (+ noise, normalised to unit length when observed).
  std::vector<std::array<double, 3>> part_position;  ///< x, y, height
  std::vector<std::size_t> part_object;              ///< index into objects
  Eigen::MatrixXd part_base, part_change;            ///< parts × descriptor_size
  Eigen::VectorXd common;                            ///< shared by every descriptor (they are not independent)
  Eigen::MatrixXd patch_projection;                  ///< patch_size² × descriptor_size (empty without patches)
};

/// Options of make_ceiling_camera_sequence.
struct CeilingCameraOptions {
  std::size_t waypoints = 12;    ///< the route joins this many uniform random points of the floor by straight legs
  double step = 0.3;             ///< m travelled between frames
  double min_altitude = 0.6;     ///< rad: the camera sees key-points with θ >= this (a wide-angle lens)
  double detection = 0.9;        ///< probability that a visible, untracked key-point is detected in a frame
  double drop_out = 0.1;         ///< probability per frame that a track is lost (its key-point starts a new set later)
  double noise = 0.1;            ///< norm of one observation's descriptor noise (before normalisation)
  double clutter = 0.5;          ///< mean new clutter key-points (unique scene points) per frame
  double clutter_length = 3;     ///< mean frames a clutter key-point is tracked
  std::size_t min_set_size = 2;  ///< tracks shorter than this are dropped
  double pixel_noise = 8;        ///< gray-level noise of the patches
  std::uint64_t seed = 0;
};

/// A tracked sequence: one row per feature, features of one set contiguous and in frame order, sets in order of their
/// first frame.
struct CeilingCameraSequence {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> descriptors;  ///< features × size, unit rows
  std::vector<double> theta;             ///< altitude angle of each feature, rad, in [min_altitude, π/2]
  std::vector<std::size_t> set;          ///< tracked set of each feature, 0 … sets − 1
  std::vector<std::size_t> set_offsets;  ///< sets + 1 entries: set s is features [set_offsets[s], set_offsets[s + 1])
  std::vector<std::size_t> frame;        ///< frame of each feature
  /// Annotated object of each feature: the kind's number for kinds 0 … 3, noise_label for look-alikes, signs and
  /// clutter (what a person labelling the four object kinds would leave unlabelled).
  std::vector<cluster_label> object;
  /// The scene element of each feature (index into CeilingWorld::objects), noise_label for clutter.
  std::vector<std::size_t> instance;
  /// Gray levels in [0, 255], features × patch_size² (0 columns without patches): a fixed random linear image of the
  /// noiseless-plus-noise descriptor plus pixel noise, so patches of alike features look alike.
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> patches;
  std::vector<std::array<double, 3>> poses;  ///< x, y, heading of the camera at each frame
  [[nodiscard]] std::size_t sets() const noexcept { return set_offsets.empty() ? 0 : set_offsets.size() - 1; }
  [[nodiscard]] std::size_t frames() const noexcept { return poses.size(); }
};

namespace detail {

inline Eigen::VectorXd random_unit_vector(std::size_t size, Rng& rng) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = standard_normal(rng);
  return v / v.norm();
}

/// Poisson deviate with a small mean (Knuth's product of uniforms).
inline std::size_t small_poisson(double mean, Rng& rng) {
  const double limit = std::exp(-mean);
  std::size_t k = 0;
  double product = uniform01(rng);
  while (product > limit) {
    ++k;
    product *= uniform01(rng);
  }
  return k;
}

inline double altitude_angle(double dx, double dy, double height) { return std::atan2(height, std::hypot(dx, dy)); }

}  // namespace detail

/// A world of `options`' objects at uniform random positions, with the appearance model of their key-points.
/// Objects of one kind and variant share a key-point appearance (instances differ by instance_spread); look-alikes
/// share the round lamps' with the θ shift. O(objects · parts · descriptor_size). Deterministic in options.seed.
/// Throws cairn::invalid_input for a non-positive or non-finite size, height or shift, descriptor_size < 2, parts = 0,
/// negative spread or change, or no object at all.
inline CeilingWorld make_ceiling_world(const CeilingWorldOptions& options = {}) {
  constexpr std::string_view function = "cairn::make_ceiling_world";
  const auto positive = [&](std::string_view name, double v) {
    if (!(std::isfinite(v) && v > 0)) detail::throw_invalid(function, name, v, "must be finite and > 0");
  };
  positive("options.width", options.width);
  positive("options.depth", options.depth);
  positive("options.ceiling_height", options.ceiling_height);
  positive("options.wall_height", options.wall_height);
  positive("options.lookalike_shift", options.lookalike_shift);
  const auto non_negative = [&](std::string_view name, double v) {
    if (!(std::isfinite(v) && v >= 0)) detail::throw_invalid(function, name, v, "must be finite and >= 0");
  };
  non_negative("options.instance_spread", options.instance_spread);
  non_negative("options.appearance_change", options.appearance_change);
  if (options.descriptor_size < 2) {
    detail::throw_invalid(function, "options.descriptor_size", options.descriptor_size, "must be >= 2");
  }
  if (options.parts == 0) detail::throw_invalid(function, "options.parts", options.parts, "must be >= 1");
  if (options.variants == 0) detail::throw_invalid(function, "options.variants", options.variants, "must be >= 1");
  const std::array<std::size_t, 6> counts{options.round_ceiling_lamps, options.halogen_lamps,
                                          options.wall_lights,         options.windows,
                                          options.lamp_lookalikes,     options.signs};
  std::size_t total = 0;
  for (const std::size_t c : counts) total += c;
  if (total == 0) detail::throw_invalid(function, "options", "no object: every count is 0");

  Rng rng(options.seed);
  CeilingWorld world;
  world.options = options;
  const std::size_t size = options.descriptor_size;
  const auto n = static_cast<Eigen::Index>(size);
  world.common = detail::random_unit_vector(size, rng);
  // One appearance per kind, variant and part index: base = normalise(0.8 common + 0.6 random), change along a random
  // direction; windows have 2 · parts parts.
  const std::size_t kinds = counts.size() * options.variants;  // (kind, variant) pairs, kind-major
  const std::size_t max_parts = 2 * options.parts;
  std::vector<Eigen::VectorXd> kind_base(kinds * max_parts), kind_change(kinds * max_parts);
  for (std::size_t k = 0; k < kinds; ++k) {
    for (std::size_t p = 0; p < max_parts; ++p) {
      Eigen::VectorXd b = 0.8 * world.common + 0.6 * detail::random_unit_vector(size, rng);
      kind_base[k * max_parts + p] = b / b.norm();
      kind_change[k * max_parts + p] = options.appearance_change * detail::random_unit_vector(size, rng);
    }
  }
  for (std::size_t v = 0; v < options.variants; ++v) {
    const std::size_t lamp = static_cast<std::size_t>(CeilingObjectKind::round_ceiling_lamp) * options.variants + v;
    const std::size_t lookalike = static_cast<std::size_t>(CeilingObjectKind::lamp_lookalike) * options.variants + v;
    for (std::size_t p = 0; p < max_parts; ++p) {
      kind_change[lookalike * max_parts + p] = kind_change[lamp * max_parts + p];
      kind_base[lookalike * max_parts + p] =
          kind_base[lamp * max_parts + p] + options.lookalike_shift * kind_change[lamp * max_parts + p];
    }
  }

  std::vector<Eigen::VectorXd> bases, changes;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const auto kind = static_cast<CeilingObjectKind>(k);
    const bool on_wall = kind == CeilingObjectKind::wall_light || kind == CeilingObjectKind::window;
    const std::size_t parts = kind == CeilingObjectKind::window ? max_parts : options.parts;
    const double spread = kind == CeilingObjectKind::window ? 0.6 : 0.15;  // m, parts around the centre
    for (std::size_t i = 0; i < counts[k]; ++i) {
      CeilingObject object{kind, uniform_real(rng, 0.0, options.width), uniform_real(rng, 0.0, options.depth),
                           on_wall ? options.wall_height : options.ceiling_height, 0};
      const std::size_t index = world.objects.size();
      // Look-alike i takes variant i mod variants, so every round-lamp variant has its look-alikes.
      object.variant = kind == CeilingObjectKind::lamp_lookalike
                           ? i % options.variants
                           : static_cast<std::size_t>(uniform_index(rng, options.variants));
      const std::size_t appearance = k * options.variants + object.variant;
      world.objects.push_back(object);
      for (std::size_t p = 0; p < parts; ++p) {
        world.part_position.push_back({object.x + uniform_real(rng, -spread, spread),
                                       object.y + uniform_real(rng, -spread, spread), object.height});
        world.part_object.push_back(index);
        Eigen::VectorXd offset = detail::random_unit_vector(size, rng) * options.instance_spread;
        bases.push_back(kind_base[appearance * max_parts + p] + offset);
        changes.push_back(kind_change[appearance * max_parts + p]);
      }
    }
  }
  world.part_base.resize(static_cast<Eigen::Index>(bases.size()), n);
  world.part_change.resize(static_cast<Eigen::Index>(bases.size()), n);
  for (std::size_t q = 0; q < bases.size(); ++q) {
    world.part_base.row(static_cast<Eigen::Index>(q)) = bases[q].transpose();
    world.part_change.row(static_cast<Eigen::Index>(q)) = changes[q].transpose();
  }
  if (options.patch_size > 0) {
    const auto pixels = static_cast<Eigen::Index>(options.patch_size * options.patch_size);
    world.patch_projection.resize(pixels, n);
    for (Eigen::Index r = 0; r < pixels; ++r) {
      for (Eigen::Index c = 0; c < n; ++c) world.patch_projection(r, c) = standard_normal(rng);
    }
  }
  return world;
}

/// A camera sequence through `world`: the route, the key-points seen at every frame, tracked into sets.
/// A visible key-point (θ >= min_altitude) that is not tracked is detected with probability `detection`; a tracked one
/// stays tracked with probability 1 − drop_out while visible, else its set ends (a later detection starts a new set —
/// the same scene point in several sets, as with a real tracker). Clutter key-points are unique points of the ceiling
/// near the camera, each with its own appearance, tracked for a geometric number of frames. Each observation's
/// descriptor is desc(θ) + noise, normalised to unit length.
/// O(frames · parts + features · descriptor_size). Deterministic in options.seed (and the world).
/// Throws cairn::invalid_input for waypoints < 2, a step, noise or clutter length that is not finite and > 0 (>= 0 for
/// noise), probabilities outside [0, 1], min_altitude outside (0, π/2), or a negative clutter rate.
inline CeilingCameraSequence make_ceiling_camera_sequence(const CeilingWorld& world,
                                                          const CeilingCameraOptions& options = {}) {
  constexpr std::string_view function = "cairn::make_ceiling_camera_sequence";
  if (options.waypoints < 2) detail::throw_invalid(function, "options.waypoints", options.waypoints, "must be >= 2");
  if (!(std::isfinite(options.step) && options.step > 0)) {
    detail::throw_invalid(function, "options.step", options.step, "must be finite and > 0");
  }
  if (!(options.min_altitude > 0 && options.min_altitude < std::numbers::pi / 2)) {
    detail::throw_invalid(function, "options.min_altitude", options.min_altitude, "must be in (0, pi/2)");
  }
  const auto probability = [&](std::string_view name, double v) {
    if (!(v >= 0 && v <= 1)) detail::throw_invalid(function, name, v, "must be in [0, 1]");
  };
  probability("options.detection", options.detection);
  probability("options.drop_out", options.drop_out);
  if (!(std::isfinite(options.noise) && options.noise >= 0)) {
    detail::throw_invalid(function, "options.noise", options.noise, "must be finite and >= 0");
  }
  if (!(std::isfinite(options.clutter) && options.clutter >= 0 && options.clutter <= 50)) {
    detail::throw_invalid(function, "options.clutter", options.clutter, "must be in [0, 50]");
  }
  if (!(std::isfinite(options.clutter_length) && options.clutter_length >= 1)) {
    detail::throw_invalid(function, "options.clutter_length", options.clutter_length, "must be finite and >= 1");
  }
  if (!(std::isfinite(options.pixel_noise) && options.pixel_noise >= 0)) {
    detail::throw_invalid(function, "options.pixel_noise", options.pixel_noise, "must be finite and >= 0");
  }
  if (world.part_base.rows() == 0 || world.part_base.cols() < 2) {
    detail::throw_invalid(function, "world", "has no key-points: make it with cairn::make_ceiling_world");
  }
  const CeilingWorldOptions& w = world.options;
  const std::size_t size = static_cast<std::size_t>(world.part_base.cols());
  Rng rng(options.seed);
  Rng pixel_rng = Rng::stream(options.seed, 1);  // its own stream: the descriptors do not depend on patch_size
  CeilingCameraSequence out;

  // The route: straight legs between waypoints, one frame every `step` metres.
  std::vector<std::array<double, 2>> points(options.waypoints);
  for (auto& p : points) p = {uniform_real(rng, 0.0, w.width), uniform_real(rng, 0.0, w.depth)};
  double carried = 0;  // distance already walked into the current leg
  for (std::size_t leg = 0; leg + 1 < points.size(); ++leg) {
    const double dx = points[leg + 1][0] - points[leg][0], dy = points[leg + 1][1] - points[leg][1];
    const double length = std::hypot(dx, dy), heading = std::atan2(dy, dx);
    double s = carried;
    for (; s < length; s += options.step) {
      out.poses.push_back({points[leg][0] + dx * s / length, points[leg][1] + dy * s / length, heading});
    }
    carried = s - length;
  }
  if (out.poses.empty()) out.poses.push_back({points[0][0], points[0][1], 0.0});

  // Tracks: the key-point (a part, or a clutter point) and the (frame, θ) of each observation.
  struct Track {
    std::size_t part = 0;  // part index, or clutter index
    bool clutter = false;
    std::vector<std::pair<std::size_t, double>> observations;
  };
  std::vector<Track> tracks;
  const std::size_t parts = static_cast<std::size_t>(world.part_base.rows());
  std::vector<std::size_t> active(parts, noise_label);  // the part's open track
  struct ClutterPoint {
    double x, y;
    std::size_t track, frames_left;
  };
  std::vector<ClutterPoint> clutter;
  std::vector<Eigen::VectorXd> clutter_base, clutter_change;
  const double visible_radius = w.ceiling_height / std::tan(options.min_altitude);
  const double keep = 1.0 - 1.0 / options.clutter_length;  // geometric track length with this mean
  for (std::size_t t = 0; t < out.poses.size(); ++t) {
    const double cx = out.poses[t][0], cy = out.poses[t][1];
    for (std::size_t q = 0; q < parts; ++q) {
      const auto& p = world.part_position[q];
      const double theta = detail::altitude_angle(p[0] - cx, p[1] - cy, p[2]);
      const bool visible = theta >= options.min_altitude;
      if (!visible) {
        active[q] = noise_label;
      } else if (active[q] != noise_label) {
        if (uniform01(rng) < options.drop_out) {
          active[q] = noise_label;
        } else {
          tracks[active[q]].observations.emplace_back(t, theta);
        }
      } else if (uniform01(rng) < options.detection) {
        active[q] = tracks.size();
        tracks.push_back({q, false, {{t, theta}}});
      }
    }
    // Clutter: continue the living points, then start new ones within the visible disc.
    std::vector<ClutterPoint> alive;
    for (ClutterPoint& c : clutter) {
      const double theta = detail::altitude_angle(c.x - cx, c.y - cy, w.ceiling_height);
      if (c.frames_left == 0 || theta < options.min_altitude) continue;
      tracks[c.track].observations.emplace_back(t, theta);
      --c.frames_left;
      alive.push_back(c);
    }
    clutter = std::move(alive);
    const std::size_t born = detail::small_poisson(options.clutter, rng);
    for (std::size_t b = 0; b < born; ++b) {
      const double r = visible_radius * std::sqrt(uniform01(rng)), a = uniform_real(rng, 0.0, 2 * std::numbers::pi);
      ClutterPoint c{cx + r * std::cos(a), cy + r * std::sin(a), tracks.size(), 0};
      while (uniform01(rng) < keep) ++c.frames_left;
      Eigen::VectorXd base = 0.8 * world.common + 0.6 * detail::random_unit_vector(size, rng);
      clutter_base.push_back(base / base.norm());
      clutter_change.push_back(w.appearance_change * detail::random_unit_vector(size, rng));
      tracks.push_back(
          {clutter_base.size() - 1, true, {{t, detail::altitude_angle(c.x - cx, c.y - cy, w.ceiling_height)}}});
      clutter.push_back(c);
    }
  }

  // Observations -> features, set by set (tracks are already in order of their first frame).
  std::size_t features = 0;
  for (const Track& track : tracks) {
    if (track.observations.size() >= options.min_set_size) features += track.observations.size();
  }
  const auto dim = static_cast<Eigen::Index>(size);
  out.descriptors.resize(static_cast<Eigen::Index>(features), dim);
  const std::size_t pixels = w.patch_size * w.patch_size;
  out.patches.resize(static_cast<Eigen::Index>(pixels > 0 ? features : 0), static_cast<Eigen::Index>(pixels));
  out.set_offsets.push_back(0);
  std::size_t row = 0;
  Eigen::VectorXd x(dim);
  for (const Track& track : tracks) {
    if (track.observations.size() < options.min_set_size || track.observations.empty()) continue;
    const std::size_t set = out.set_offsets.size() - 1;
    for (const auto& [frame, theta] : track.observations) {
      const double lowering = std::numbers::pi / 2 - theta;
      if (track.clutter) {
        x = clutter_base[track.part] + lowering * clutter_change[track.part];
      } else {
        const auto q = static_cast<Eigen::Index>(track.part);
        x = (world.part_base.row(q) + lowering * world.part_change.row(q)).transpose();
      }
      for (Eigen::Index i = 0; i < dim; ++i) {
        x(i) += options.noise * standard_normal(rng) / std::sqrt(static_cast<double>(size));
      }
      x /= x.norm();
      const auto r = static_cast<Eigen::Index>(row);
      out.descriptors.row(r) = x.transpose().cast<float>();
      if (pixels > 0) {
        const Eigen::VectorXd image = world.patch_projection * x;
        for (Eigen::Index k = 0; k < image.size(); ++k) {
          const double gray = 128.0 + 50.0 * image(k) + options.pixel_noise * standard_normal(pixel_rng);
          out.patches(r, k) = static_cast<float>(std::clamp(gray, 0.0, 255.0));
        }
      }
      out.theta.push_back(theta);
      out.set.push_back(set);
      out.frame.push_back(frame);
      if (track.clutter) {
        out.object.push_back(noise_label);
        out.instance.push_back(noise_label);
      } else {
        const std::size_t instance = world.part_object[track.part];
        const auto kind = static_cast<std::size_t>(world.objects[instance].kind);
        out.object.push_back(kind < annotated_ceiling_objects ? kind : noise_label);
        out.instance.push_back(instance);
      }
      ++row;
    }
    out.set_offsets.push_back(row);
  }
  return out;
}

}  // namespace cairn
