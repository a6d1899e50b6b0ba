// cairn::train_local_networks: K is the argmax of the Calinski–Harabasz index computed directly over k-means of the
// projected inputs, inputs are routed to the nearest centre, results are identical for 1 and 2 threads, training
// raises the reward on a toy problem whose best parameter differs per region, the loop stops at R_th, and bad input
// (an empty K range, inputs of the wrong width, rewards outside [0, 1] or NaN) is rejected.
#include <cairn/cluster/kmeans.hpp>
#include <cairn/measure/validity_indices.hpp>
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

/// Three well-separated Gaussian blobs of `per_blob` points in 3-d; blob b's inputs want parameter index 2·b − … the
/// targets below.
struct Toy {
  Eigen::MatrixXd features;
  std::vector<std::size_t> blob;
};

Toy toy_blobs(std::size_t per_blob, std::uint64_t seed) {
  cairn::Rng rng(seed);
  Toy toy;
  toy.features.resize(static_cast<Eigen::Index>(3 * per_blob), 3);
  const double centres[3][3] = {{0, 0, 0}, {8, 1, -2}, {-3, 9, 4}};
  for (std::size_t b = 0; b < 3; ++b) {
    for (std::size_t i = 0; i < per_blob; ++i) {
      const auto row = static_cast<Eigen::Index>(b * per_blob + i);
      for (Eigen::Index j = 0; j < 3; ++j) toy.features(row, j) = centres[b][j] + 0.4 * cairn::standard_normal(rng);
      toy.blob.push_back(b);
    }
  }
  return toy;
}

/// One parameter of 2 bits: values 0, 1, 2, 3.
cairn::ParameterCodec toy_codec() { return cairn::ParameterCodec({cairn::ParameterGroup::linear("p", 2, 0.0, 1.0)}); }

constexpr double toy_target[3] = {3.0, 0.0, 2.0};

/// 1 at the blob's target value, falling by 0.3 per step away from it.
cairn::RewardFunction toy_reward(const Toy& toy) {
  return [&toy](std::size_t i, std::span<const double> p) {
    return std::max(0.0, 1.0 - 0.3 * std::fabs(p[0] - toy_target[toy.blob[i]]));
  };
}

cairn::LocalLearnerOptions toy_options(int threads = 1) {
  cairn::LocalLearnerOptions options;
  options.partition = {.components = 2, .k_min = 2, .k_max = 6, .restarts = 4};
  options.sweeps = 60;
  options.seed = 7;
  options.threads = {threads};
  return options;
}

}  // namespace

TEST_CASE("local learner: K is the argmax of the Calinski-Harabasz index over the range", "[reinforce][local]") {
  const Toy toy = toy_blobs(30, 1);
  auto options = toy_options();
  options.sweeps = 1;
  const cairn::LocalModel model = cairn::train_local_networks(toy.features, toy_codec(), toy_reward(toy), options);
  const cairn::InputMatrix inputs = model.projection.apply(toy.features);
  REQUIRE(model.k_scores.size() == 5);
  double best = -1.0;
  std::size_t argmax = 0;
  for (std::size_t k = 2; k <= 6; ++k) {
    const auto clustering = cairn::kmeans(inputs, k, {.restarts = 4, .seed = 7, .threads = {1}});
    const double ch = cairn::calinski_harabasz(inputs, clustering.labels);
    CHECK(model.k_scores[k - 2].k == k);
    CHECK(model.k_scores[k - 2].calinski_harabasz == Approx(ch).epsilon(1e-12));
    if (ch > best) {
      best = ch;
      argmax = k;
    }
  }
  CHECK(model.region_count() == argmax);
  CHECK(argmax == 3);  // three separated blobs
  // Each region holds exactly one blob.
  for (const auto& region : model.regions) {
    REQUIRE(!region.samples.empty());
    for (const std::size_t i : region.samples) CHECK(toy.blob[i] == toy.blob[region.samples.front()]);
  }
}

TEST_CASE("local learner: the inputs are the PCA scores scaled to [0, 1]", "[reinforce][local]") {
  const Toy toy = toy_blobs(20, 2);
  const cairn::LocalModel model = cairn::train_local_networks(
      toy.features, toy_codec(), toy_reward(toy), {.partition = {.components = 2, .k_max = 4}, .sweeps = 1});
  const cairn::InputMatrix inputs = model.projection.apply(toy.features);
  REQUIRE(inputs.cols() == 2);
  for (Eigen::Index k = 0; k < 2; ++k) {
    CHECK(inputs.col(k).minCoeff() == Approx(0.0).margin(1e-12));
    CHECK(inputs.col(k).maxCoeff() == Approx(1.0).epsilon(1e-12));
  }
  // The projection by hand: z-score, the first two components, min-max.
  Eigen::MatrixXd z = toy.features.rowwise() - toy.features.colwise().mean();
  for (Eigen::Index j = 0; j < 3; ++j) z.col(j) /= std::sqrt(z.col(j).squaredNorm() / double(z.rows() - 1));
  const cairn::Pca pca = cairn::fit_pca(z, {.components = 2});
  Eigen::MatrixXd scores = pca.transform(z);
  for (Eigen::Index k = 0; k < 2; ++k) {
    const double lo = scores.col(k).minCoeff(), hi = scores.col(k).maxCoeff();
    scores.col(k) = (scores.col(k).array() - lo) / (hi - lo);
  }
  CHECK((scores - Eigen::MatrixXd(inputs)).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("local learner: a new input goes to the nearest centre", "[reinforce][local]") {
  const Toy toy = toy_blobs(25, 3);
  const cairn::LocalModel model = cairn::train_local_networks(
      toy.features, toy_codec(), toy_reward(toy), {.partition = {.components = 2, .k_max = 5}, .sweeps = 1});
  // Training rows: their own region.
  for (std::size_t k = 0; k < model.region_count(); ++k) {
    for (const std::size_t i : model.regions[k].samples) {
      CHECK(model.region_of(toy.features.row(static_cast<Eigen::Index>(i))) == k);
    }
  }
  // New rows anywhere: the brute-force nearest centre in input space.
  cairn::Rng rng(99);
  for (int t = 0; t < 200; ++t) {
    Eigen::RowVector3d row;
    for (Eigen::Index j = 0; j < 3; ++j) row(j) = cairn::uniform_real(rng, -6.0, 12.0);
    const Eigen::RowVectorXd x = model.row_inputs(row);
    std::size_t nearest = 0;
    for (Eigen::Index k = 1; k < model.centres.rows(); ++k) {
      if ((model.centres.row(k) - x).squaredNorm() < (model.centres.row(Eigen::Index(nearest)) - x).squaredNorm()) {
        nearest = static_cast<std::size_t>(k);
      }
    }
    CHECK(model.region_of(row) == nearest);
    CHECK(model.region_of(Eigen::Vector3d(row.transpose())) == nearest);  // a column vector is accepted too
  }
}

TEST_CASE("local learner: training raises the reward where each region wants another parameter", "[reinforce][local]") {
  const Toy toy = toy_blobs(20, 4);
  auto options = toy_options();
  options.sweeps = 80;
  const cairn::LocalModel model = cairn::train_local_networks(toy.features, toy_codec(), toy_reward(toy), options);
  REQUIRE(model.region_count() == 3);
  for (const auto& region : model.regions) {
    REQUIRE(region.mean_reward.size() >= 10);
    const auto& curve = region.mean_reward;
    double early = 0.0, late = 0.0;
    for (std::size_t s = 0; s < 5; ++s) early += curve[s] / 5.0;
    for (std::size_t s = curve.size() - 5; s < curve.size(); ++s) late += curve[s] / 5.0;
    CHECK(late > early + 0.1);
  }
  // The greedy choice of every training input is its blob's best value (reward 1).
  double total = 0.0;
  for (Eigen::Index i = 0; i < toy.features.rows(); ++i) {
    const auto values = model.choose(toy.features.row(i));
    REQUIRE(values.size() == 1);
    CHECK(values[0] == toy_target[toy.blob[static_cast<std::size_t>(i)]]);
    total += toy_reward(toy)(static_cast<std::size_t>(i), values);
  }
  CHECK(total / static_cast<double>(toy.features.rows()) == 1.0);
}

TEST_CASE("local learner: identical for 1 and 2 threads, and seeded", "[reinforce][local]") {
  const Toy toy = toy_blobs(20, 5);
  const auto run = [&](int threads, std::uint64_t seed) {
    auto options = toy_options(threads);
    options.sweeps = 20;
    options.seed = seed;
    return cairn::train_local_networks(toy.features, toy_codec(), toy_reward(toy), options);
  };
  const cairn::LocalModel one = run(1, 7), two = run(2, 7), other = run(1, 8);
  REQUIRE(one.region_count() == two.region_count());
  CHECK(one.centres == two.centres);
  bool differs = false;
  for (std::size_t k = 0; k < one.region_count(); ++k) {
    CHECK(one.regions[k].samples == two.regions[k].samples);
    CHECK(one.regions[k].mean_reward == two.regions[k].mean_reward);
    const auto a = one.networks[k].weights(), b = two.networks[k].weights();
    CHECK(std::vector<double>(a.begin(), a.end()) == std::vector<double>(b.begin(), b.end()));
    if (k < other.region_count()) {
      const auto c = other.networks[k].weights();
      differs = differs || std::vector<double>(a.begin(), a.end()) != std::vector<double>(c.begin(), c.end());
    }
  }
  CHECK(differs);  // another seed, other draws
}

TEST_CASE("local learner: progress hears every sweep; the loop stops once the mean reward reaches R_th",
          "[reinforce][local]") {
  const Toy toy = toy_blobs(15, 6);
  std::vector<cairn::LocalProgress> reports;  // the learner serialises the calls
  auto options = toy_options(2);
  options.sweeps = 7;
  const auto model = cairn::train_local_networks(
      toy.features, toy_codec(), [](std::size_t, std::span<const double>) { return 0.5; }, options,
      [&](const cairn::LocalProgress& p) { reports.push_back(p); });
  CHECK(reports.size() == 7 * model.region_count());
  std::vector<std::size_t> sweeps_per_region(model.region_count(), 0);
  for (const auto& p : reports) {
    CHECK(p.mean_reward == 0.5);
    REQUIRE(p.region < model.region_count());
    CHECK(p.samples == model.regions[p.region].samples.size());
    CHECK(p.sweep == ++sweeps_per_region[p.region]);  // each region's sweeps in order
  }
  for (const auto& region : model.regions) {
    CHECK(region.mean_reward.size() == 7);
    CHECK_FALSE(region.reached_threshold);
  }
  options.reward_threshold = 0.5;  // reached in the first sweep
  const auto stopped = cairn::train_local_networks(
      toy.features, toy_codec(), [](std::size_t, std::span<const double>) { return 0.5; }, options);
  for (const auto& region : stopped.regions) {
    CHECK(region.mean_reward.size() == 1);
    CHECK(region.reached_threshold);
  }
}

/// The training row whose features are exactly `features` (the rows of the toy are distinct), or rows() if none.
template <class Matrix>
Eigen::Index row_with_features(const Matrix& rows, std::span<const double> features) {
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    bool same = static_cast<std::size_t>(rows.cols()) == features.size();
    for (Eigen::Index j = 0; same && j < rows.cols(); ++j) {
      same = static_cast<double>(rows(i, j)) == features[static_cast<std::size_t>(j)];
    }
    if (same) return i;
  }
  return rows.rows();
}

TEST_CASE("local learner: the reward by input gets each training row's features and gives the by-row model",
          "[reinforce][local]") {
  const Toy toy = toy_blobs(20, 5);
  auto options = toy_options(1);
  options.sweeps = 15;
  // By input: the callback sees the raw features of a training row (never the projected inputs); it finds the row
  // and answers what the by-row reward answers for it.
  std::vector<std::size_t> calls(static_cast<std::size_t>(toy.features.rows()), 0);
  bool all_found = true;
  const auto by_row = toy_reward(toy);
  const cairn::FeatureRewardFunction by_input = [&](std::span<const double> features, std::span<const double> p) {
    const Eigen::Index i = row_with_features(toy.features, features);
    if (i == toy.features.rows()) {
      all_found = false;
      return 0.0;
    }
    ++calls[static_cast<std::size_t>(i)];
    return by_row(static_cast<std::size_t>(i), p);
  };
  const cairn::LocalModel a = cairn::train_local_networks(toy.features, toy_codec(), by_row, options);
  const cairn::LocalModel b = cairn::train_local_networks(toy.features, toy_codec(), by_input, options);
  CHECK(all_found);
  REQUIRE(a.region_count() == b.region_count());
  CHECK(a.centres == b.centres);
  for (std::size_t k = 0; k < a.region_count(); ++k) {
    CHECK(a.regions[k].samples == b.regions[k].samples);
    CHECK(a.regions[k].mean_reward == b.regions[k].mean_reward);
    const auto wa = a.networks[k].weights(), wb = b.networks[k].weights();
    CHECK(std::vector<double>(wa.begin(), wa.end()) == std::vector<double>(wb.begin(), wb.end()));
    // every sample of the region asked once per sweep the region ran
    for (const std::size_t i : b.regions[k].samples) CHECK(calls[i] == b.regions[k].mean_reward.size());
  }
  // Float features in column-major order: the callback gets the row's values as doubles; 2 threads, same model.
  const Eigen::MatrixXf narrow = toy.features.cast<float>();
  options.threads = {2};
  const cairn::FeatureRewardFunction float_by_input = [&](std::span<const double> features, std::span<const double> p) {
    const Eigen::Index i = row_with_features(narrow, features);
    return i == narrow.rows() ? 0.0 : by_row(static_cast<std::size_t>(i), p);
  };
  const cairn::LocalModel c = cairn::train_local_networks(narrow, toy_codec(), by_row, options);
  const cairn::LocalModel d = cairn::train_local_networks(narrow, toy_codec(), float_by_input, options);
  REQUIRE(c.region_count() == d.region_count());
  for (std::size_t k = 0; k < c.region_count(); ++k) CHECK(c.regions[k].mean_reward == d.regions[k].mean_reward);
  CHECK(d.regions[0].mean_reward.back() > 0.0);
  // Bad rewards and an empty callback are rejected as for the by-row form.
  options.sweeps = 2;
  const cairn::FeatureRewardFunction too_big = [](std::span<const double>, std::span<const double>) { return 1.5; };
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, toy_codec(), too_big, options);
        }).find("cairn::train_local_networks: reward(sample ") == 0);
  const cairn::FeatureRewardFunction not_a_number = [](std::span<const double>, std::span<const double>) {
    return std::nan("");
  };
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, toy_codec(), not_a_number, options);
        }).find("= nan: must be in [0, 1]") != std::string::npos);
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, toy_codec(), cairn::FeatureRewardFunction{}, options);
        }) == "cairn::train_local_networks: reward: must not be empty");
}

TEST_CASE("local learner: bad input is rejected", "[reinforce][local]") {
  const Toy toy = toy_blobs(10, 7);
  const auto codec = toy_codec();
  const auto reward = toy_reward(toy);
  cairn::LocalLearnerOptions options;
  options.partition = {.components = 2, .k_min = 4, .k_max = 3};
  CHECK(invalid_input_message([&] { (void)cairn::train_local_networks(toy.features, codec, reward, options); }) ==
        "cairn::train_local_networks: options.partition.k_max = 3: must be at least options.partition.k_min = 4 "
        "(the range of K is empty)");
  options.partition = {.components = 2, .k_min = 2, .k_max = 30};
  CHECK(invalid_input_message([&] { (void)cairn::train_local_networks(toy.features, codec, reward, options); }) ==
        "cairn::train_local_networks: options.partition.k_max = 30: must be at most the number of samples - 1 = 29");
  options.partition = {.components = 5, .k_max = 3};
  CHECK(invalid_input_message([&] { (void)cairn::train_local_networks(toy.features, codec, reward, options); }) ==
        "cairn::train_local_networks: options.components = 5: must be <= min(samples, features) = 3");
  options.partition = {.components = 2, .k_max = 3};
  options.sweeps = 0;
  CHECK(invalid_input_message([&] { (void)cairn::train_local_networks(toy.features, codec, reward, options); }) ==
        "cairn::train_local_networks: options.sweeps = 0: must be at least 1");
  options.sweeps = 2;
  const auto constant = [](double r) { return [r](std::size_t, std::span<const double>) { return r; }; };
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, codec, constant(1.5), options);
        }).find("reward(sample ") != std::string::npos);
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, codec, constant(std::nan("")), options);
        }).find("= nan: must be in [0, 1]") != std::string::npos);
  CHECK(invalid_input_message([&] {
          (void)cairn::train_local_networks(toy.features, codec, constant(-0.1), options);
        }).find("must be in [0, 1]") != std::string::npos);
  Eigen::MatrixXd with_nan = toy.features;
  with_nan(3, 1) = std::nan("");
  CHECK_THROWS_AS(cairn::train_local_networks(with_nan, codec, reward, options), cairn::invalid_input);

  const auto model = cairn::train_local_networks(toy.features, codec, reward, options);
  const Eigen::RowVector2d narrow(1.0, 2.0);
  CHECK(invalid_input_message([&] { (void)model.choose(narrow); }) ==
        "cairn::LocalModel::choose_bits: features.cols() = 2: must equal the trained feature count = 3");
  CHECK(invalid_input_message([&] {
          (void)model.region_of(Eigen::RowVector3d(1.0, std::nan(""), 0.0));
        }).find("must be finite") != std::string::npos);
}
