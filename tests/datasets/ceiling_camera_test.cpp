// Tests for include/cairn/datasets/ceiling_camera.hpp: the synthetic ceiling-camera sequences (objects seen from a
// moving camera, tracked into sets, descriptors that change with the altitude angle) used to evaluate the vocabulary.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <set>
#include <vector>

#include "cairn/datasets/ceiling_camera.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;

TEST_CASE("make_ceiling_world: objects, parts, the look-alikes' shifted appearance", "[ceiling_camera]") {
  const cairn::CeilingWorldOptions options{.round_ceiling_lamps = 3,
                                           .halogen_lamps = 2,
                                           .wall_lights = 1,
                                           .windows = 1,
                                           .lamp_lookalikes = 2,
                                           .signs = 0,
                                           .parts = 2,
                                           .descriptor_size = 16,
                                           .variants = 1,
                                           .instance_spread = 0.0,
                                           .patch_size = 4,
                                           .seed = 5};
  const auto world = cairn::make_ceiling_world(options);
  REQUIRE(world.objects.size() == 9);
  // Parts: 2 per object, 4 for the window.
  CHECK(world.part_object.size() == 8 * 2 + 4);
  CHECK(world.part_base.rows() == 20);
  CHECK(world.part_base.cols() == 16);
  CHECK(world.patch_projection.rows() == 16);
  for (const auto& o : world.objects) {
    CHECK(o.x >= 0);
    CHECK(o.x <= 24);
    const bool wall = o.kind == cairn::CeilingObjectKind::wall_light || o.kind == cairn::CeilingObjectKind::window;
    CHECK(o.height == (wall ? 1.2 : 2.0));
  }
  // Without instance spread, every look-alike part p is the round lamp's part p seen lookalike_shift lower:
  // base_lookalike = base_lamp + shift · change_lamp, change equal.
  std::vector<std::size_t> lamp_parts, lookalike_parts;
  for (std::size_t q = 0; q < world.part_object.size(); ++q) {
    const auto kind = world.objects[world.part_object[q]].kind;
    if (kind == cairn::CeilingObjectKind::round_ceiling_lamp) lamp_parts.push_back(q);
    if (kind == cairn::CeilingObjectKind::lamp_lookalike) lookalike_parts.push_back(q);
  }
  REQUIRE(lamp_parts.size() == 6);
  REQUIRE(lookalike_parts.size() == 4);
  for (std::size_t p = 0; p < 2; ++p) {
    const auto lamp = static_cast<Eigen::Index>(lamp_parts[p]);
    const auto alike = static_cast<Eigen::Index>(lookalike_parts[p]);
    CHECK((world.part_change.row(alike) - world.part_change.row(lamp)).norm() == Approx(0.0).margin(1e-12));
    CHECK((world.part_base.row(alike) - world.part_base.row(lamp) - 0.5 * world.part_change.row(lamp)).norm() ==
          Approx(0.0).margin(1e-12));
    // Two lamps share a part's appearance; different parts differ.
    CHECK((world.part_base.row(lamp) - world.part_base.row(static_cast<Eigen::Index>(lamp_parts[p + 2]))).norm() ==
          Approx(0.0).margin(1e-12));
  }
  CHECK((world.part_base.row(0) - world.part_base.row(1)).norm() > 0.3);

  // With two variants: look-alike i is variant i mod 2 and mimics a round lamp of that variant.
  auto two = options;
  two.variants = 2;
  two.round_ceiling_lamps = 8;
  const auto w2 = cairn::make_ceiling_world(two);
  std::size_t matched = 0;
  for (std::size_t q = 0; q < w2.part_object.size(); ++q) {
    const auto& alike = w2.objects[w2.part_object[q]];
    if (alike.kind != cairn::CeilingObjectKind::lamp_lookalike) continue;
    for (std::size_t r = 0; r < w2.part_object.size(); ++r) {
      const auto& lamp = w2.objects[w2.part_object[r]];
      if (lamp.kind != cairn::CeilingObjectKind::round_ceiling_lamp || lamp.variant != alike.variant) continue;
      const auto qi = static_cast<Eigen::Index>(q), ri = static_cast<Eigen::Index>(r);
      if ((w2.part_change.row(qi) - w2.part_change.row(ri)).norm() < 1e-12) {
        CHECK((w2.part_base.row(qi) - w2.part_base.row(ri) - 0.5 * w2.part_change.row(ri)).norm() ==
              Approx(0.0).margin(1e-12));
        ++matched;
        break;
      }
    }
  }
  CHECK(matched == 4);  // both parts of both look-alikes (variants 0 and 1; 8 lamps cover both variants here)
}

TEST_CASE("make_ceiling_camera_sequence: tracked sets, angles, labels, determinism", "[ceiling_camera]") {
  const auto world = cairn::make_ceiling_world({.patch_size = 3, .seed = 1});
  const cairn::CeilingCameraOptions options{.waypoints = 6, .seed = 2};
  const auto s = cairn::make_ceiling_camera_sequence(world, options);
  const auto n = static_cast<std::size_t>(s.descriptors.rows());
  REQUIRE(n > 100);
  CHECK(s.descriptors.cols() == 32);
  REQUIRE(s.theta.size() == n);
  REQUIRE(s.set.size() == n);
  REQUIRE(s.frame.size() == n);
  REQUIRE(s.object.size() == n);
  REQUIRE(s.instance.size() == n);
  CHECK(s.patches.rows() == static_cast<Eigen::Index>(n));
  CHECK(s.patches.cols() == 9);
  CHECK(s.patches.minCoeff() >= 0);
  CHECK(s.patches.maxCoeff() <= 255);
  REQUIRE(s.sets() > 10);
  CHECK(s.set_offsets.front() == 0);
  CHECK(s.set_offsets.back() == n);
  std::set<cairn::cluster_label> objects;
  std::size_t clutter_sets = 0, repeated_instances = 0;
  std::set<std::size_t> instances_seen;
  for (std::size_t set = 0; set < s.sets(); ++set) {
    const std::size_t begin = s.set_offsets[set], end = s.set_offsets[set + 1];
    CHECK(end - begin >= 2);                                                // min_set_size
    if (set > 0) CHECK(s.frame[begin] >= s.frame[s.set_offsets[set - 1]]);  // sets in order of their first frame
    for (std::size_t i = begin; i < end; ++i) {
      CHECK(s.set[i] == set);
      CHECK(s.instance[i] == s.instance[begin]);               // one scene element per set
      if (i > begin) CHECK(s.frame[i] == s.frame[i - 1] + 1);  // a track has no gaps: a lost track ends its set
    }
    if (s.instance[begin] == cairn::noise_label) ++clutter_sets;
    if (s.instance[begin] != cairn::noise_label && !instances_seen.insert(s.instance[begin]).second) {
      ++repeated_instances;
    }
  }
  CHECK(clutter_sets > 0);
  CHECK(repeated_instances > 0);  // the same element seen again starts another set
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(s.theta[i] >= 0.6);
    CHECK(s.theta[i] <= std::numbers::pi / 2);
    CHECK(s.descriptors.row(static_cast<Eigen::Index>(i)).norm() == Approx(1.0).epsilon(1e-5));
    objects.insert(s.object[i]);
    if (s.instance[i] == cairn::noise_label) {
      CHECK(s.object[i] == cairn::noise_label);
    } else {
      const auto kind = static_cast<std::size_t>(world.objects[s.instance[i]].kind);
      CHECK(s.object[i] == (kind < 4 ? kind : cairn::noise_label));
    }
  }
  CHECK(objects.count(0) == 1);
  CHECK(objects.count(cairn::noise_label) == 1);
  CHECK(s.frames() > 50);

  // The same seeds give the same sequence; another seed another one.
  const auto again = cairn::make_ceiling_camera_sequence(world, options);
  CHECK(again.descriptors == s.descriptors);
  CHECK(again.theta == s.theta);
  CHECK(again.set == s.set);
  CHECK(again.patches == s.patches);
  const auto other = cairn::make_ceiling_camera_sequence(world, {.waypoints = 6, .seed = 3});
  CHECK(other.theta != s.theta);
}

TEST_CASE("make_ceiling_camera_sequence: the descriptor follows the altitude angle", "[ceiling_camera]") {
  // Without noise, a feature's descriptor is exactly normalise(base + (pi/2 - theta) change) of its part; features of
  // one set seen at different angles differ, the more the farther apart the angles.
  const auto world = cairn::make_ceiling_world({.lamp_lookalikes = 0, .signs = 0, .seed = 4});
  const auto s = cairn::make_ceiling_camera_sequence(world, {.drop_out = 0, .noise = 0, .clutter = 0, .seed = 4});
  REQUIRE(s.sets() > 0);
  std::size_t checked = 0;
  for (std::size_t set = 0; set < s.sets(); ++set) {
    const std::size_t begin = s.set_offsets[set], end = s.set_offsets[set + 1];
    if (end - begin < 3) continue;
    const auto a = s.descriptors.row(static_cast<Eigen::Index>(begin)).cast<double>();
    double widest = -1, distance_at_widest = 0, nearest = 10, distance_at_nearest = 0;
    for (std::size_t i = begin + 1; i < end; ++i) {
      const double gap = std::fabs(s.theta[i] - s.theta[begin]);
      const double d = (s.descriptors.row(static_cast<Eigen::Index>(i)).cast<double>() - a).norm();
      if (gap > widest) widest = gap, distance_at_widest = d;
      if (gap < nearest) nearest = gap, distance_at_nearest = d;
    }
    if (widest > 2 * nearest + 0.05) {
      CHECK(distance_at_widest > distance_at_nearest);
      ++checked;
    }
  }
  CHECK(checked > 3);
}

TEST_CASE("ceiling camera: bad input", "[ceiling_camera]") {
  CHECK(invalid_input_message([] { (void)cairn::make_ceiling_world({.width = 0}); }) ==
        "cairn::make_ceiling_world: options.width = 0: must be finite and > 0");
  CHECK(invalid_input_message([] { (void)cairn::make_ceiling_world({.descriptor_size = 1}); }) ==
        "cairn::make_ceiling_world: options.descriptor_size = 1: must be >= 2");
  CHECK(invalid_input_message([] {
          (void)cairn::make_ceiling_world({.round_ceiling_lamps = 0,
                                           .halogen_lamps = 0,
                                           .wall_lights = 0,
                                           .windows = 0,
                                           .lamp_lookalikes = 0,
                                           .signs = 0});
        }) == "cairn::make_ceiling_world: options: no object: every count is 0");
  const auto world = cairn::make_ceiling_world();
  CHECK(invalid_input_message([&] { (void)cairn::make_ceiling_camera_sequence(world, {.waypoints = 1}); }) ==
        "cairn::make_ceiling_camera_sequence: options.waypoints = 1: must be >= 2");
  CHECK(invalid_input_message([&] { (void)cairn::make_ceiling_camera_sequence(world, {.drop_out = 1.5}); }) ==
        "cairn::make_ceiling_camera_sequence: options.drop_out = 1.5: must be in [0, 1]");
  CHECK(invalid_input_message([&] {
          (void)cairn::make_ceiling_camera_sequence(world, {.min_altitude = std::nan("")});
        }) == "cairn::make_ceiling_camera_sequence: options.min_altitude = nan: must be in (0, pi/2)");
  CHECK(invalid_input_message([] { (void)cairn::make_ceiling_camera_sequence(cairn::CeilingWorld{}); }) ==
        "cairn::make_ceiling_camera_sequence: world: has no key-points: make it with cairn::make_ceiling_world");
}

TEST_CASE("make_ceiling_camera_sequence: patches do not change the descriptors", "[ceiling_camera]") {
  const auto with = cairn::make_ceiling_camera_sequence(cairn::make_ceiling_world({.patch_size = 4, .seed = 9}),
                                                        {.waypoints = 4, .seed = 9});
  const auto without =
      cairn::make_ceiling_camera_sequence(cairn::make_ceiling_world({.seed = 9}), {.waypoints = 4, .seed = 9});
  CHECK(with.descriptors == without.descriptors);
  CHECK(with.patches.cols() == 16);
  CHECK(without.patches.size() == 0);
}
