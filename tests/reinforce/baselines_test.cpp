// Peng & Bhanu's baselines: search_parameters (exhaustive when small, seeded random draws plus coordinate ascent
// otherwise) on hand-made rewards; case-based learning stores the best parameters of the sample nearest each centre
// (checked by brute force); the global network is one region over every sample and learns a shared best parameter;
// fixed choices decode and check their indices.
#include <cairn/reinforce.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::testing::invalid_input_message;

namespace {

Eigen::MatrixXd three_blobs(std::size_t per_blob, std::uint64_t seed, std::vector<std::size_t>& blob) {
  cairn::Rng rng(seed);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(3 * per_blob), 2);
  const double centres[3][2] = {{0, 0}, {10, 0}, {0, 10}};
  blob.clear();
  for (std::size_t b = 0; b < 3; ++b) {
    for (std::size_t i = 0; i < per_blob; ++i) {
      const auto row = static_cast<Eigen::Index>(b * per_blob + i);
      for (Eigen::Index j = 0; j < 2; ++j) x(row, j) = centres[b][j] + 0.5 * cairn::standard_normal(rng);
      blob.push_back(b);
    }
  }
  return x;
}

}  // namespace

TEST_CASE("search_parameters: exhaustive over a small codec finds the hand-made optimum", "[reinforce][baselines]") {
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("a", 2, 0.0, 1.0),
                                     cairn::ParameterGroup::linear("b", 3, 10.0, 2.0)});  // 4 × 8 = 32 combinations
  // Peak at a = 2 (index 2), b = 20 (index 5); a tie elsewhere at the same height is found later in the order.
  const auto reward = [](std::span<const double> v) {
    if (v[0] == 3.0 && v[1] == 24.0) return 0.9;
    return 0.9 - 0.1 * std::fabs(v[0] - 2.0) - 0.02 * std::fabs(v[1] - 20.0);
  };
  const auto result = cairn::search_parameters(codec, reward);
  CHECK(result.exhaustive);
  CHECK(result.evaluations == 32);
  CHECK(result.indices == std::vector<std::size_t>{2, 5});  // the first of the two 0.9s in lexicographic order
  CHECK(result.reward == Approx(0.9));
}

TEST_CASE("search_parameters: seeded draws then coordinate ascent on a large codec", "[reinforce][baselines]") {
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("a", 8, 0.0, 1.0),
                                     cairn::ParameterGroup::linear("b", 8, 0.0, 1.0),
                                     cairn::ParameterGroup::linear("c", 8, 0.0, 1.0)});  // 2^24 combinations
  // Separable: coordinate ascent reaches the optimum (17, 200, 99) from any start.
  const auto reward = [](std::span<const double> v) {
    return 1.0 - (std::fabs(v[0] - 17.0) + std::fabs(v[1] - 200.0) + std::fabs(v[2] - 99.0)) / 765.0;
  };
  const cairn::ParameterSearchOptions options{.random_draws = 50, .max_rounds = 3, .seed = 5};
  const auto result = cairn::search_parameters(codec, reward, options);
  CHECK_FALSE(result.exhaustive);
  CHECK(result.indices == std::vector<std::size_t>{17, 200, 99});
  CHECK(result.reward == 1.0);
  // 50 draws, one improving round of 3 × 255 and a final round that improves nothing.
  CHECK(result.evaluations == 50 + 2 * 3 * 255);
  const auto again = cairn::search_parameters(codec, reward, options);
  CHECK(again.evaluations == result.evaluations);
  // Rewards outside [0, 1] are rejected.
  CHECK(invalid_input_message([&] {
          (void)cairn::search_parameters(
              codec, [](std::span<const double>) { return 2.0; }, options);
        }) == "cairn::search_parameters: reward = 2: must be in [0, 1]");
}

TEST_CASE("case-based learning: the best parameters of the sample nearest each centre", "[reinforce][baselines]") {
  std::vector<std::size_t> blob;
  const Eigen::MatrixXd x = three_blobs(20, 3, blob);
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("p", 3, 0.0, 1.0)});
  // Each sample's best value depends on the sample itself (its index mod 8): the case decides.
  const cairn::RewardFunction reward = [](std::size_t i, std::span<const double> p) {
    return 1.0 - std::fabs(p[0] - static_cast<double>(i % 8)) / 8.0;
  };
  const cairn::CaseBasedModel model =
      cairn::train_case_based(x, codec, reward, {.partition = {.components = 2, .k_max = 5}, .seed = 2});
  REQUIRE(model.region_count() == 3);
  const cairn::InputMatrix inputs = model.projection.apply(x);
  for (std::size_t k = 0; k < 3; ++k) {
    // Brute force: the training row nearest centre k.
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
      const double d = (inputs.row(i) - model.centres.row(Eigen::Index(k))).squaredNorm();
      if (d < best) {
        best = d;
        nearest = static_cast<std::size_t>(i);
      }
    }
    CHECK(model.cases[k] == nearest);
    CHECK(model.best[k].exhaustive);
    CHECK(model.best[k].indices == std::vector<std::size_t>{nearest % 8});
    CHECK(model.best[k].reward == 1.0);
  }
  // A new input gets its nearest centre's parameters.
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const std::size_t k = model.region_of(x.row(i));
    CHECK(model.choose(x.row(i)) == std::vector<double>{static_cast<double>(model.cases[k] % 8)});
  }
  // The same regions as the local learner with the same partition options and seed.
  const cairn::LocalModel local = cairn::train_local_networks(
      x, codec, reward, {.partition = {.components = 2, .k_max = 5}, .sweeps = 1, .seed = 2});
  CHECK(local.centres == model.centres);
  // Identical for 2 threads.
  const auto two = cairn::train_case_based(x, codec, reward,
                                           {.partition = {.components = 2, .k_max = 5}, .seed = 2, .threads = {2}});
  CHECK(two.cases == model.cases);
  CHECK(invalid_input_message([&] { (void)model.choose(Eigen::RowVector3d(1, 2, 3)); }) ==
        "cairn::CaseBasedModel::region_of: features.cols() = 3: must equal the trained feature count = 2");
}

TEST_CASE("global network: one region over every sample learns the shared best parameter", "[reinforce][baselines]") {
  std::vector<std::size_t> blob;
  const Eigen::MatrixXd x = three_blobs(15, 4, blob);
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("p", 2, 0.0, 1.0)});
  const cairn::RewardFunction reward = [](std::size_t, std::span<const double> p) { return p[0] == 1.0 ? 1.0 : 0.2; };
  const cairn::LocalModel model =
      cairn::train_global_network(x, codec, reward, {.components = 2, .sweeps = 40, .seed = 3});
  REQUIRE(model.region_count() == 1);
  CHECK(model.regions[0].samples.size() == 45);
  CHECK(model.k_scores.empty());
  CHECK(model.networks[0].shape().hidden == 8);
  const auto& curve = model.regions[0].mean_reward;
  REQUIRE(curve.size() == 40);
  CHECK(curve.back() > curve.front());
  for (Eigen::Index i = 0; i < x.rows(); ++i) CHECK(model.choose(x.row(i)) == std::vector<double>{1.0});
  CHECK(invalid_input_message([&] {
          (void)cairn::train_global_network(x, codec, reward, {.components = 2, .sweeps = 0});
        }) == "cairn::train_global_network: options.sweeps = 0: must be at least 1");
}

TEST_CASE("global network and case-based learning: the reward by input gives the by-row model",
          "[reinforce][baselines]") {
  std::vector<std::size_t> blob;
  const Eigen::MatrixXd x = three_blobs(12, 5, blob);
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("p", 3, 0.0, 1.0)});
  const cairn::RewardFunction by_row = [](std::size_t i, std::span<const double> p) {
    return 1.0 - std::fabs(p[0] - static_cast<double>(i % 8)) / 8.0;
  };
  // The callback finds its training row by its features (the rows are distinct).
  const auto row_of = [&x](std::span<const double> features) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      bool same = static_cast<std::size_t>(x.cols()) == features.size();
      for (Eigen::Index j = 0; same && j < x.cols(); ++j) same = x(i, j) == features[static_cast<std::size_t>(j)];
      if (same) return static_cast<std::size_t>(i);
    }
    return std::numeric_limits<std::size_t>::max();
  };
  bool all_found = true;
  const cairn::FeatureRewardFunction by_input = [&](std::span<const double> features, std::span<const double> p) {
    const std::size_t i = row_of(features);
    if (i == std::numeric_limits<std::size_t>::max()) {
      all_found = false;
      return 0.0;
    }
    return by_row(i, p);
  };
  const cairn::GlobalNetworkOptions global{.components = 2, .sweeps = 10, .seed = 3};
  const auto ga = cairn::train_global_network(x, codec, by_row, global);
  const auto gb = cairn::train_global_network(x, codec, by_input, global);
  CHECK(all_found);
  CHECK(ga.regions[0].mean_reward == gb.regions[0].mean_reward);
  const auto wa = ga.networks[0].weights(), wb = gb.networks[0].weights();
  CHECK(std::vector<double>(wa.begin(), wa.end()) == std::vector<double>(wb.begin(), wb.end()));
  const cairn::CaseBasedOptions cases{.partition = {.components = 2, .k_max = 5}, .seed = 2};
  const auto ca = cairn::train_case_based(x, codec, by_row, cases);
  const auto cb = cairn::train_case_based(x, codec, by_input, cases);
  CHECK(all_found);
  CHECK(ca.cases == cb.cases);
  REQUIRE(ca.best.size() == cb.best.size());
  for (std::size_t k = 0; k < ca.best.size(); ++k) {
    CHECK(ca.best[k].indices == cb.best[k].indices);
    CHECK(ca.best[k].reward == cb.best[k].reward);
  }
  CHECK(invalid_input_message([&] {
          (void)cairn::train_global_network(x, codec, cairn::FeatureRewardFunction{}, global);
        }) == "cairn::train_global_network: reward: must not be empty");
  CHECK(invalid_input_message([&] {
          (void)cairn::train_case_based(x, codec, cairn::FeatureRewardFunction{}, cases);
        }) == "cairn::train_case_based: reward: must not be empty");
}

TEST_CASE("fixed choice: the same decoded parameters for every input", "[reinforce][baselines]") {
  const cairn::ParameterCodec codec = cairn::phoenix_codec();
  const cairn::FixedChoice fixed = cairn::fixed_choice(codec, {4, 9, 15, 9});
  const auto values = fixed.choose();
  REQUIRE(values.size() == 4);
  CHECK(values[0] == 9.0);                                                 // hsmooth = 1 + 2·4
  CHECK(values[1] == Approx(std::exp(std::log(100.0) + 0.05 * 9) + 0.5));  // maxmin
  CHECK(values[2] == 39.0);                                                // splitmin = 9 + 2·15
  CHECK(values[3] == 19.0);                                                // height = 1 + 2·9
  CHECK(invalid_input_message([&] {
          (void)cairn::fixed_choice(codec, {1, 2, 3});
        }) == "cairn::fixed_choice: indices.size() = 3: must equal codec.groups().size() = 4");
  CHECK(invalid_input_message([&] {
          (void)cairn::fixed_choice(codec, {1, 2, 32, 0});
        }) == "cairn::fixed_choice: indices[2] = 32: must be below 2^bits = 32");
}
