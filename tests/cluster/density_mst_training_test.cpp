// Tests for include/cairn/cluster/density_mst_training.hpp: training the density-MST parameters from object counts
// (Mundhenk et al. 2004 §2.3) and from labels (adjusted Rand index), on small separable scenes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cairn/cluster/density_mst_training.hpp"
#include "cairn/datasets.hpp"
#include "cairn/core/random.hpp"
#include "support/catch.hpp"
#include "support/messages.hpp"

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Blobs {
  std::vector<Matrix> scenes;
  std::vector<std::size_t> counts;
  std::vector<std::vector<std::size_t>> labels;
};

/// Scenes of k = 1 + (s mod max_k) round blobs in the plane (centres on a circle of radius 12, `per_blob` points
/// each). With the default sd 0.5 they are well separated: any sensible parameter set separates them.
Blobs separable_scenes(std::size_t count, std::size_t max_k, std::size_t per_blob, std::uint64_t seed,
                       double sd = 0.5) {
  Blobs out;
  for (std::size_t s = 0; s < count; ++s) {
    auto rng = cairn::Rng::stream(seed, s);
    const std::size_t k = 1 + s % max_k;
    Matrix points(static_cast<Eigen::Index>(k * per_blob), 2);
    std::vector<std::size_t> labels(k * per_blob);
    for (std::size_t b = 0; b < k; ++b) {
      const double angle = 2.0 * std::numbers::pi * static_cast<double>(b) / static_cast<double>(max_k);
      const double cx = 12.0 * std::cos(angle) + 3.0 * static_cast<double>(s);
      const double cy = 12.0 * std::sin(angle);
      for (std::size_t i = 0; i < per_blob; ++i) {
        const auto row = static_cast<Eigen::Index>(b * per_blob + i);
        points(row, 0) = cx + sd * cairn::standard_normal(rng);
        points(row, 1) = cy + sd * cairn::standard_normal(rng);
        labels[b * per_blob + i] = b;
      }
    }
    out.scenes.push_back(std::move(points));
    out.counts.push_back(k);
    out.labels.push_back(std::move(labels));
  }
  return out;
}

cairn::DensityMstTrainingOptions small_budget(std::uint64_t seed) {
  cairn::DensityMstTrainingOptions options;
  options.seed = seed;
  options.max_evaluations = 300;
  options.initial_samples = 24;
  return options;
}

bool same_parameters(const cairn::DensityMstParameters& a, const cairn::DensityMstParameters& b) {
  return a.C1 == b.C1 && a.K1 == b.K1 && a.L1 == b.L1 && a.C2 == b.C2 && a.K2 == b.K2 && a.L2 == b.L2 &&
         a.min_members == b.min_members && a.passes == b.passes && a.density == b.density;
}

}  // namespace

TEST_CASE("train_density_mst recovers the object count on separable scenes", "[train]") {
  const auto data = separable_scenes(8, 4, 12, 11);
  const auto validation_data = separable_scenes(6, 4, 12, 99);
  for (const auto density : {cairn::DensityKind::inverse_sum, cairn::DensityKind::sum_inverse}) {
    INFO("density " << cairn::to_string(density));
    const auto training = cairn::make_density_mst_training_scenes(data.scenes, data.counts, density);
    const auto validation =
        cairn::make_density_mst_training_scenes(validation_data.scenes, validation_data.counts, density);
    const auto result = cairn::train_density_mst(training, validation, small_budget(3));
    CHECK(result.training_error == 0.0);
    CHECK(result.training.mean_count_error == 0.0);
    CHECK(result.training.exact_count_scenes == data.scenes.size());
    CHECK(result.training.clusters_found == data.counts);
    REQUIRE(result.validation.has_value());
    CHECK(result.validation->mean_count_error == 0.0);
    CHECK(result.validation->clusters_found == validation_data.counts);
    CHECK(result.parameters.density == density);
    CHECK(result.parameters.passes == 2);
    CHECK(result.evaluations <= 300);
    // The trained parameters reproduce the counts through the public prune() as well.
    for (std::size_t s = 0; s < training.size(); ++s) {
      CHECK(cairn::prune(training.trees()[s], result.parameters).cluster_count == data.counts[s]);
    }
  }
}

TEST_CASE("train_density_mst recovers the object count on separable generated scenes (darker validation too)",
          "[train]") {
  // Four clearly different single-mode objects with little variation: 60 features per scene, 1–4 objects.
  cairn::ObjectCatalogue catalogue;
  catalogue.noise = 0.01;
  catalogue.contrast_sd = 0.02;
  for (std::size_t o = 0; o < 4; ++o) {
    cairn::CatalogueObject object;
    object.name = "object " + std::to_string(o);
    cairn::ObjectMode mode;
    mode.channels.fill(0.1);
    mode.channels[o] = 1.0;
    mode.channels[4 + o % 3] = 0.8;
    mode.spread = 0.02;
    object.modes = {mode};
    catalogue.objects.push_back(object);
  }
  cairn::SceneOptions options;
  options.features_per_scene = 60;
  options.object_count_weights = {1.0, 1.0, 1.0, 1.0};
  const auto train_scenes = cairn::generate_scenes(catalogue, 8, options, 31);
  options.condition = cairn::validation_condition;
  const auto validation_scenes = cairn::generate_scenes(catalogue, 6, options, 32);
  const auto training = cairn::make_density_mst_training_scenes(train_scenes);
  const auto validation = cairn::make_density_mst_training_scenes(validation_scenes);
  CHECK(training.labelled());
  CHECK(training.expected_counts() == cairn::object_counts(train_scenes));
  const auto result = cairn::train_density_mst(training, validation, small_budget(9));
  CHECK(result.training_error == 0.0);
  CHECK(result.training.clusters_found == cairn::object_counts(train_scenes));
  CHECK(result.training.mean_adjusted_rand == 1.0);
  REQUIRE(result.validation.has_value());
  CHECK(result.validation->clusters_found == cairn::object_counts(validation_scenes));
  CHECK(result.validation->mean_adjusted_rand == 1.0);
}

TEST_CASE("train_density_mst with the adjusted Rand objective separates labelled scenes perfectly", "[train]") {
  const auto data = separable_scenes(6, 3, 10, 5);
  const auto training = cairn::make_labelled_density_mst_training_scenes(data.scenes, data.labels);
  CHECK(training.expected_counts() == data.counts);
  auto options = small_budget(8);
  options.objective = cairn::DensityMstTrainingObjective::adjusted_rand;
  const auto result = cairn::train_density_mst(training, options);
  CHECK(result.training_error == 0.0);
  CHECK(result.training.mean_adjusted_rand == 1.0);
  CHECK(result.training.mean_count_error == 0.0);
}

TEST_CASE("train_density_mst is reproducible for a seed and identical for 1 and 2 threads", "[train]") {
  // Overlapping blobs so that the optimum is not reached at once and the search runs its whole budget.
  // 8 scenes of 120–480 points in blocks of >= 256 points: six blocks, so two threads really share the work.
  const auto data = separable_scenes(8, 4, 120, 21, 4.0);
  const auto training = cairn::make_density_mst_training_scenes(
      data.scenes, data.counts, cairn::DensityKind::inverse_sum, cairn::Euclidean{}, cairn::Threads{1});
  auto options = small_budget(42);
  options.max_evaluations = 150;
  options.target_error = -1.0;  // never stop early
  options.block_nodes = 256;
  std::vector<double> trace;
  options.progress = [&](const cairn::DensityMstTrainingProgress& p) { trace.push_back(p.best_error); };
  options.threads = cairn::Threads{1};
  const auto one = cairn::train_density_mst(training, options);
  const auto trace_one = trace;
  trace.clear();
  options.threads = cairn::Threads{2};
  const auto two = cairn::train_density_mst(training, options);
  const auto trace_two = trace;
  trace.clear();
  options.threads = cairn::Threads{1};
  const auto again = cairn::train_density_mst(training, options);

  CHECK(one.evaluations == 150);
  CHECK(same_parameters(one.parameters, two.parameters));
  CHECK(same_parameters(one.parameters, again.parameters));
  CHECK(one.training_error == two.training_error);
  CHECK(one.iterations == two.iterations);
  CHECK(one.restarts == two.restarts);
  CHECK(one.training.clusters_found == two.training.clusters_found);
  CHECK(trace_one == trace_two);
  CHECK(trace_two == trace);

  // The progress trace never gets worse and ends at the result.
  REQUIRE(!trace_one.empty());
  for (std::size_t i = 1; i < trace_one.size(); ++i) CHECK(trace_one[i] <= trace_one[i - 1]);
  CHECK(trace_one.back() == one.training_error);

  // The parallel grain changes nothing but speed.
  options.progress = nullptr;
  options.block_nodes = 1;  // one scene per block
  const auto fine = cairn::train_density_mst(training, options);
  options.block_nodes = 1000000;  // one block
  const auto coarse = cairn::train_density_mst(training, options);
  CHECK(same_parameters(fine.parameters, one.parameters));
  CHECK(same_parameters(coarse.parameters, one.parameters));
  CHECK(fine.evaluations == coarse.evaluations);

  // Scenes built by hand from the same trees (checked by the constructor) train the same.
  const cairn::DensityMstTrainingScenes by_hand(training.trees(), training.expected_counts());
  const auto hand = cairn::train_density_mst(by_hand, options);
  CHECK(same_parameters(hand.parameters, one.parameters));
  CHECK(hand.evaluations == one.evaluations);
  CHECK(hand.stop == cairn::NelderMeadStop::max_evaluations);

  // The trees are identical for any thread count too.
  const auto parallel = cairn::make_density_mst_training_scenes(
      data.scenes, data.counts, cairn::DensityKind::inverse_sum, cairn::Euclidean{}, cairn::Threads{2});
  for (std::size_t s = 0; s < training.size(); ++s) {
    CHECK(training.trees()[s].parent == parallel.trees()[s].parent);
    CHECK(training.trees()[s].edge_length == parallel.trees()[s].edge_length);
  }
}

TEST_CASE("evaluate_density_mst_parameters: hand-checkable extremes", "[train]") {
  const auto data = separable_scenes(4, 4, 5, 2);  // k = 1, 2, 3, 4 blobs of 5 points: n = 5, 10, 15, 20
  const auto scenes = cairn::make_density_mst_training_scenes(data.scenes, data.counts);

  // Never cut: one cluster per scene; mean |1 − k| = (0 + 1 + 2 + 3) / 4.
  cairn::DensityMstParameters never = cairn::DensityMstParameters::paper();
  never.C1 = never.C2 = 1e9;
  never.L1 = never.L2 = cairn::DensityMstParameters::no_limit;
  const auto one_cluster = cairn::evaluate_density_mst_parameters(scenes, never);
  CHECK(one_cluster.clusters_found == std::vector<std::size_t>{1, 1, 1, 1});
  CHECK(one_cluster.mean_count_error == 1.5);
  CHECK(one_cluster.exact_count_scenes == 1);
  CHECK(std::isnan(one_cluster.mean_adjusted_rand));  // unlabelled

  // Hard length 0: every edge (all lengths > 0) is cut; n clusters; mean |n − k| = (4 + 8 + 12 + 16) / 4.
  cairn::DensityMstParameters always = never;
  always.L1 = 0.0;
  const auto singletons = cairn::evaluate_density_mst_parameters(scenes, always);
  CHECK(singletons.clusters_found == std::vector<std::size_t>{5, 10, 15, 20});
  CHECK(singletons.mean_count_error == 10.0);
  CHECK(singletons.exact_count_scenes == 0);

  SECTION("labelled scenes report the mean ARI: 1 cluster per scene gives ARI 1 only for the 1-blob scene") {
    const auto labelled = cairn::make_labelled_density_mst_training_scenes(data.scenes, data.labels);
    const auto score = cairn::evaluate_density_mst_parameters(labelled, never);
    CHECK(score.mean_adjusted_rand == Approx(0.25).margin(1e-15));  // (1 + 0 + 0 + 0) / 4
  }
}

TEST_CASE("train_density_mst searches L up to +inf and keeps the parameters inside the bounds", "[train]") {
  const auto data = separable_scenes(5, 3, 8, 17);
  const auto training = cairn::make_density_mst_training_scenes(data.scenes, data.counts);
  auto options = small_budget(4);
  options.bounds.C_min = 1.0;
  options.bounds.C_max = 2.0;
  options.bounds.K_min = 0.0;
  options.bounds.K_max = 0.5;
  options.bounds.min_members_min = 2.0;
  options.bounds.min_members_max = 4.0;
  options.target_error = -1.0;
  options.max_evaluations = 60;
  const auto result = cairn::train_density_mst(training, options);
  const auto& p = result.parameters;
  CHECK((p.C1 >= 1.0 && p.C1 <= 2.0 && p.C2 >= 1.0 && p.C2 <= 2.0));
  CHECK((p.K1 >= 0.0 && p.K1 <= 0.5 && p.K2 >= 0.0 && p.K2 <= 0.5));
  CHECK((p.min_members >= 2.0 && p.min_members <= 4.0));
  // L is searched as ℓ/L in [0, inverse_length_max], ℓ the mean edge length of the training trees (computed
  // here from the trees): no L below ℓ / 1 can come out, and L = +inf can. The search above ends at L = +inf on
  // these separable scenes, where "L >= ℓ" holds whatever ℓ is; so the bound is tested with a start point below
  // it and a single evaluation: the start point is moved into the box, L1 = 0.5ℓ onto the bound ℓ, while
  // L2 = 3ℓ, inside the box, comes back unchanged.
  double edge_sum = 0.0;
  std::size_t edges = 0;
  for (const auto& tree : training.trees()) {
    for (std::size_t i = 0; i < tree.size(); ++i) {
      if (tree.parent[i] == cairn::DensityTree::no_parent) continue;
      edge_sum += tree.edge_length[i];
      ++edges;
    }
  }
  const double mean_edge = edge_sum / static_cast<double>(edges);
  CHECK((std::isinf(p.L1) || p.L1 >= mean_edge * (1.0 - 1e-12)));
  CHECK((std::isinf(p.L2) || p.L2 >= mean_edge * (1.0 - 1e-12)));
  {
    auto below = options;
    below.max_evaluations = 1;
    cairn::DensityMstParameters start;
    start.C1 = start.C2 = 1.5;
    start.K1 = start.K2 = 0.25;
    start.min_members = 3.0;
    start.L1 = 0.5 * mean_edge;
    start.L2 = 3.0 * mean_edge;
    below.initial = start;
    const auto r = cairn::train_density_mst(training, below);
    CHECK(r.evaluations == 1);
    CHECK(r.parameters.L1 == Approx(mean_edge).epsilon(1e-12));
    CHECK(r.parameters.L2 == Approx(3.0 * mean_edge).epsilon(1e-12));
    CHECK(r.training_error == cairn::evaluate_density_mst_parameters(training, r.parameters).mean_count_error);
  }

  SECTION("explicit length bounds: L >= length_scale / inverse_length_max") {
    auto bounded = options;
    bounded.bounds.length_scale = 3.0;
    bounded.bounds.inverse_length_max = 0.25;  // L in [12, +inf]
    const auto r = cairn::train_density_mst(training, bounded);
    CHECK(r.parameters.L1 >= 12.0);
    CHECK(r.parameters.L2 >= 12.0);
    // With one evaluation, a start point at L = 1 comes out at the bound.
    bounded.max_evaluations = 1;
    cairn::DensityMstParameters start = cairn::DensityMstParameters::paper();
    start.C1 = start.C2 = 1.5;
    start.K1 = start.K2 = 0.25;
    start.min_members = 3.0;
    start.L1 = 1.0;
    start.L2 = 24.0;
    bounded.initial = start;
    const auto one = cairn::train_density_mst(training, bounded);
    CHECK(one.parameters.L1 == Approx(12.0));
    CHECK(one.parameters.L2 == Approx(24.0));
  }

  SECTION("a start point with L = +inf is scored as such") {
    // With only one evaluation allowed the result is the start point itself, mapped into the box.
    auto one = options;
    one.max_evaluations = 1;
    cairn::DensityMstParameters start = cairn::DensityMstParameters::paper();
    start.C1 = 1.5;
    start.K1 = 0.25;
    start.C2 = 1.25;
    start.K2 = 0.5;
    start.min_members = 2.0;
    start.L1 = start.L2 = cairn::DensityMstParameters::no_limit;
    one.initial = start;
    const auto r = cairn::train_density_mst(training, one);
    CHECK(r.evaluations == 1);
    CHECK(std::isinf(r.parameters.L1));
    CHECK(std::isinf(r.parameters.L2));
    CHECK(r.parameters.C1 == Approx(1.5));
    CHECK(r.parameters.K1 == Approx(0.25));
    CHECK(r.parameters.C2 == Approx(1.25));
    CHECK(r.parameters.K2 == Approx(0.5));
    CHECK(r.parameters.min_members == Approx(2.0));
    CHECK(r.training_error == cairn::evaluate_density_mst_parameters(training, r.parameters).mean_count_error);
  }
}

TEST_CASE("the search map: L = ℓ/(z·inverse_length_max), min_members log-uniform, C and K linear", "[train]") {
  cairn::detail::DensityMstParameterMap map{-1.0, 8.0, 0.0,  2.0, 0.5,
                                            3.0,  2.0, 32.0, 2,   cairn::DensityKind::sum_inverse};
  CHECK(std::isinf(map.length(0.0)));       // z = 0: no hard cut
  CHECK(map.length(1.0) == 6.0);            // the smallest L: ℓ / inverse_length_max = 3 / 0.5
  CHECK(map.length(0.25) == Approx(24.0));  // 3 / (0.25 · 0.5)
  CHECK(map.length_coordinate(24.0) == Approx(0.25));
  CHECK(map.length_coordinate(1.0) == 1.0);  // below the smallest L: onto the bound
  CHECK(map.length_coordinate(cairn::DensityMstParameters::no_limit) == 0.0);
  CHECK(map.members(0.0) == 2.0);
  CHECK(map.members(1.0) == Approx(32.0));
  CHECK(map.members(0.5) == Approx(8.0));  // √(2 · 32)
  CHECK(map.members_coordinate(8.0) == Approx(0.5));
  CHECK(map.members_coordinate(1.0) == 0.0);
  const std::vector<double> z{0.5, 0.25, 0.5, 1.0, 0.0, 0.0, 0.5};
  const auto p = map.parameters(z);
  CHECK(p.C1 == Approx(3.5));  // −1 + 9 · 0.5
  CHECK(p.K1 == Approx(0.5));
  CHECK(p.L1 == Approx(12.0));
  CHECK(p.C2 == Approx(8.0));
  CHECK(p.K2 == Approx(0.0));
  CHECK(std::isinf(p.L2));
  CHECK(p.min_members == Approx(8.0));
  CHECK(p.passes == 2);
  CHECK(p.density == cairn::DensityKind::sum_inverse);
  const auto back = map.coordinates(p);
  REQUIRE(back.size() == z.size());
  for (std::size_t k = 0; k < z.size(); ++k) CHECK(back[k] == Approx(z[k]).margin(1e-12));
}

TEST_CASE("train_density_mst terminates on degenerate scenes: one point, all points equal", "[train]") {
  std::vector<Matrix> scenes{Matrix::Constant(1, 3, 2.0), Matrix::Constant(6, 3, -1.0)};
  const std::vector<std::size_t> one_each{1, 1};
  auto options = small_budget(1);
  const auto easy = cairn::train_density_mst(scenes, one_each, options);
  CHECK(easy.training_error == 0.0);
  CHECK(easy.training.clusters_found == std::vector<std::size_t>{1, 1});
  // Two objects expected among identical points: no edge can be cut (all lengths 0), so every parameter set
  // scores |1 − 2| on the second scene; the search spends its budget on a flat objective and stops.
  const std::vector<std::size_t> impossible{1, 2};
  options.max_evaluations = 80;
  const auto flat = cairn::train_density_mst(scenes, impossible, options);
  CHECK(flat.training_error == 0.5);
  CHECK(flat.evaluations <= 80);
}

TEST_CASE("train_density_mst, DensityMstTrainingScenes and make_density_mst_training_scenes reject bad input",
          "[train]") {
  const auto data = separable_scenes(3, 2, 5, 1);
  const std::vector<Matrix> no_scenes;
  const std::vector<std::size_t> no_counts;
  CHECK_THROWS_WITH(cairn::make_density_mst_training_scenes(no_scenes, no_counts),
                    Catch::Contains("cairn::make_density_mst_training_scenes") && Catch::Contains("scenes") &&
                        Catch::Contains("no scenes"));
  const std::vector<std::size_t> two_counts{1, 2};
  CHECK_THROWS_WITH(cairn::make_density_mst_training_scenes(data.scenes, two_counts),
                    Catch::Contains("expected_counts.size() = 2") && Catch::Contains("scenes.size() = 3"));
  const std::vector<std::size_t> zero_count{1, 0, 1};
  CHECK_THROWS_WITH(cairn::make_density_mst_training_scenes(data.scenes, zero_count),
                    Catch::Contains("expected_counts[1] = 0"));
  std::vector<std::vector<std::size_t>> short_labels = data.labels;
  short_labels[2].pop_back();
  CHECK_THROWS_WITH(cairn::make_labelled_density_mst_training_scenes(data.scenes, short_labels),
                    Catch::Contains("labels[2].size() = 4") && Catch::Contains("scenes[2].size() = 5"));
  CHECK_THROWS_AS(cairn::train_density_mst(data.scenes, two_counts), cairn::invalid_input);

  const auto training = cairn::make_density_mst_training_scenes(data.scenes, data.counts);
  // Scenes are checked once, when made: hand-built ones by their constructor.
  using Scenes = cairn::DensityMstTrainingScenes;
  CHECK(cairn::testing::invalid_input_message([] { Scenes({}, {}); }) ==
        "cairn::DensityMstTrainingScenes: trees: must not be empty (no scenes)");
  CHECK(cairn::testing::invalid_input_message([&] {
          Scenes(training.trees(), {1, 2});
        }) == "cairn::DensityMstTrainingScenes: expected_counts.size() = 2: must equal trees.size() = 3");
  CHECK(cairn::testing::invalid_input_message([&] {
          Scenes(training.trees(), {0, 1, 2});
        }) ==
        "cairn::DensityMstTrainingScenes: expected_counts[0] = 0: must be >= 1 (a clustering has at least one "
        "cluster)");
  CHECK(cairn::testing::invalid_input_message([&] {
          Scenes(training.trees(), data.counts, cairn::DensityKind::inverse_sum, short_labels);
        }) == "cairn::DensityMstTrainingScenes: labels[2].size() = 4: must equal trees[2].size() = 5");
  CHECK(cairn::testing::invalid_input_message([&] {
          Scenes(training.trees(), data.counts, cairn::DensityKind::inverse_sum, {data.labels[0]});
        }) == "cairn::DensityMstTrainingScenes: labels.size() = 1: must equal trees.size() = 3");
  CHECK(cairn::testing::invalid_input_message([&] {
          Scenes(training.trees(), data.counts, static_cast<cairn::DensityKind>(7));
        }) == "cairn::DensityMstTrainingScenes: density = 7: is not a DensityKind");
  auto broken = training.trees();
  broken[1].order[0] = broken[1].order[1];
  CHECK_THROWS_WITH(Scenes(broken, data.counts),
                    Catch::Contains("cairn::DensityMstTrainingScenes") && Catch::Contains("appears twice"));
  std::vector<Matrix> with_empty = data.scenes;
  with_empty[1].resize(0, 2);
  std::vector<std::vector<std::size_t>> labels_with_empty = data.labels;
  labels_with_empty[1].clear();
  CHECK_THROWS_AS(cairn::make_labelled_density_mst_training_scenes(with_empty, labels_with_empty),
                  cairn::invalid_input);  // the empty scene, rejected by the tree builder

  // Labels kept for reporting while the counts come from elsewhere; the labels are checked against the scenes.
  const std::vector<std::size_t> other_counts{2, 2, 2};
  const auto counted = cairn::make_density_mst_training_scenes(data.scenes, other_counts, data.labels);
  CHECK(counted.labelled());
  CHECK(counted.expected_counts() == other_counts);
  CHECK(counted.labels() == data.labels);
  CHECK_THROWS_WITH(cairn::make_density_mst_training_scenes(data.scenes, other_counts, short_labels),
                    Catch::Contains("cairn::make_density_mst_training_scenes") &&
                        Catch::Contains("labels[2].size() = 4") && Catch::Contains("scenes[2].size() = 5"));

  // Validation scenes of another density policy would be scored with parameters that do not describe them.
  const auto other_density =
      cairn::make_density_mst_training_scenes(data.scenes, data.counts, cairn::DensityKind::sum_inverse);
  CHECK(cairn::testing::invalid_input_message([&] { cairn::train_density_mst(training, other_density); }) ==
        "cairn::train_density_mst: validation.density() = sum_inverse: must equal training.density() = inverse_sum");
  cairn::DensityMstParameters sum_inverse_parameters;
  sum_inverse_parameters.density = cairn::DensityKind::sum_inverse;
  CHECK(cairn::testing::invalid_input_message(
            [&] { cairn::evaluate_density_mst_parameters(training, sum_inverse_parameters); }) ==
        "cairn::evaluate_density_mst_parameters: parameters.density = sum_inverse: must equal "
        "scenes.density() = inverse_sum (the trees were built with it)");

  cairn::DensityMstTrainingOptions options;
  options.objective = cairn::DensityMstTrainingObjective::adjusted_rand;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options),
                    Catch::Contains("options.objective") && Catch::Contains("labelled"));
  options = {};
  options.bounds.C_min = 3.0;
  options.bounds.C_max = 2.0;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("options.bounds.C_max = 2"));
  options = {};
  options.bounds.K_max = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("options.bounds.K_max = nan"));
  options = {};
  options.bounds.inverse_length_max = 0.0;
  CHECK_THROWS_AS(cairn::train_density_mst(training, options), cairn::invalid_input);
  options = {};
  options.max_evaluations = 0;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("options.max_evaluations = 0"));
  options = {};
  options.block_nodes = 0;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("options.block_nodes = 0"));
  options = {};
  options.passes = 0;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("options.passes = 0"));
  options = {};
  cairn::DensityMstParameters bad_start;
  bad_start.C1 = std::numeric_limits<double>::infinity();
  options.initial = bad_start;
  CHECK_THROWS_WITH(cairn::train_density_mst(training, options), Catch::Contains("parameters.C1 = inf"));
  // The start point's passes and density are not trained: a start point that disagrees is rejected.
  cairn::DensityMstParameters three_passes = cairn::DensityMstParameters::paper();
  three_passes.passes = 3;
  options.initial = three_passes;
  CHECK(cairn::testing::invalid_input_message([&] { cairn::train_density_mst(training, options); }) ==
        "cairn::train_density_mst: options.initial->passes = 3: must equal options.passes = 2 (passes are not "
        "trained)");
  options.passes = 3;
  CHECK_NOTHROW(cairn::train_density_mst(training, options));
  options = {};
  options.initial = sum_inverse_parameters;
  CHECK(cairn::testing::invalid_input_message([&] { cairn::train_density_mst(training, options); }) ==
        "cairn::train_density_mst: options.initial->density = sum_inverse: must equal training.density() = "
        "inverse_sum (the trees were built with it)");
  CHECK_NOTHROW(cairn::train_density_mst(other_density, options));
  cairn::DensityMstParameters bad;
  bad.min_members = -1.0;
  CHECK_THROWS_WITH(cairn::evaluate_density_mst_parameters(training, bad),
                    Catch::Contains("cairn::evaluate_density_mst_parameters") && Catch::Contains("min_members = -1"));
}
