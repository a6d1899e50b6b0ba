// Local reinforcement learning (Peng & Bhanu 1998, §4 and Fig. 5): the inputs are projected on their first
// principal components ("eigen inputs"), partitioned by k-means with K chosen by the Calinski–Harabasz index, and one
// small network of Bernoulli units per region learns, from a reward, which parameters suit the inputs of its region.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/cluster/choose_k.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/reduce/pca.hpp"
#include "cairn/reinforce/codec.hpp"
#include "cairn/reinforce/network.hpp"
#include "cairn/reinforce/update.hpp"

namespace cairn {

/// Row-major double matrix: one input per row (the layout k-means reads without a copy).
using InputMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The map from raw features to the networks' inputs: optional z-scoring of each feature, projection on the first
/// principal components, then each component scaled to [0, 1] by its training minimum and maximum (Peng & Bhanu,
/// §5.1: "these inputs are normalized to lie between 0 and 1"). New inputs may fall slightly outside [0, 1].
struct InputProjection {
  Eigen::RowVectorXd feature_mean;   ///< 1 × d, subtracted first (zeros without z-scoring)
  Eigen::RowVectorXd feature_scale;  ///< 1 × d, divides next (ones without z-scoring; 1 for a constant feature)
  bool project = true;               ///< false: no PCA, the (scaled) features themselves
  Pca pca;                           ///< the fitted PCA (when project)
  Eigen::RowVectorXd low;            ///< 1 × c, training minimum of each component
  Eigen::RowVectorXd range;          ///< 1 × c, training maximum − minimum (1 for a constant component)

  [[nodiscard]] Eigen::Index feature_count() const noexcept { return feature_mean.size(); }
  [[nodiscard]] Eigen::Index input_count() const noexcept { return low.size(); }

  /// The inputs of the rows of `features` (m × d): m × c. O(m·d·c). Throws cairn::invalid_input when features has
  /// not d columns or holds a non-finite value (naming `function`).
  template <class Derived>
  [[nodiscard]] InputMatrix apply(const Eigen::MatrixBase<Derived>& features,
                                  std::string_view function = "cairn::InputProjection::apply") const {
    detail::require_reduction_columns(function, "features", features, feature_count(), "the trained feature count");
    Eigen::MatrixXd scaled = features.template cast<double>();
    scaled.rowwise() -= feature_mean;
    scaled.array().rowwise() /= feature_scale.array();
    InputMatrix inputs = project ? InputMatrix(scaled * pca.components.transpose()) : InputMatrix(scaled);
    inputs.rowwise() -= low;
    inputs.array().rowwise() /= range.array();
    return inputs;
  }
};

/// How the inputs are prepared and partitioned (shared by the local learner and case-based learning).
struct PartitionOptions {
  std::size_t components = 4;  ///< principal components kept (Peng & Bhanu: 4); 0 = no PCA, the features as inputs
  bool standardize = true;     ///< z-score each feature before the PCA (features in different units)
  std::size_t k_min = 2;       ///< smallest K tried (≥ 2)
  std::size_t k_max = 8;       ///< largest K tried (≥ k_min, ≤ n − 1); K maximises the Calinski–Harabasz index
  std::size_t restarts = 10;   ///< k-means++ restarts per K (the least inertia wins)
};

/// One progress report: region `region` finished sweep `sweep` (1-based) with this mean reward over its samples.
struct LocalProgress {
  std::size_t region = 0;
  std::size_t sweep = 0;
  std::size_t samples = 0;
  double mean_reward = 0.0;
};

/// Options of cairn::train_local_networks. The defaults are Peng & Bhanu's (1998, §5.1) local runs.
struct LocalLearnerOptions {
  PartitionOptions partition{};
  std::size_t hidden = 3;        ///< hidden Bernoulli units per network (Peng & Bhanu: 3 local, 8 global)
  bool input_to_output = false;  ///< links from the inputs straight to the outputs (Peng & Bhanu: none)
  /// The update: Peng & Bhanu's eq. 7 with α = 0.2, γ = 0.85, δ = 0.005 (ReinforceRule::williams for Williams').
  ReinforceOptions reinforce{
      .rule = ReinforceRule::trace_eligibility, .learning_rate = 0.2, .trace_decay = 0.85, .weight_decay = 0.005};
  double initial_weight_scale = 0.1;  ///< initial weights uniform in ±scale, from the region's stream (≥ 0)
  std::size_t sweeps = 150;           ///< N: at most this many sweeps through a region's samples (≥ 1)
  double reward_threshold = 1.0;      ///< R_th: a region stops once a sweep's mean reward reaches it (in (0, 1])
  std::uint64_t seed = 0;             ///< k-means uses it; region k's network draws from Rng::stream(seed, k)
  Threads threads{};                  ///< regions train in parallel; results are identical for any count
};

/// The reward callback by row: reward(sample, parameters) for the training input in row `sample`, with the parameter
/// values the network chose (decoded by the codec), must return a number in [0, 1]. The form to use when the reward
/// needs more than the features (the image behind row `sample`, say).
using RewardFunction = std::function<double(std::size_t sample, std::span<const double> parameters)>;
/// The reward callback by input: reward(features, parameters) with the training row's raw features (its d values as
/// doubles, in column order, valid during the call) and the decoded parameter values, must return a number in
/// [0, 1] — Peng & Bhanu's (1998, Fig. 5) "reward(input, parameters)". Every learner that takes a RewardFunction
/// also takes this form and gives the same model when the two rewards agree. Pass a lambda with explicit parameter
/// types (a generic `[](auto, auto)` lambda fits both forms and is ambiguous).
using FeatureRewardFunction =
    std::function<double(std::span<const double> features, std::span<const double> parameters)>;
/// The progress callback (never called concurrently: calls from parallel regions are serialised).
using ProgressFunction = std::function<void(const LocalProgress&)>;

/// The training of one region.
struct RegionTraining {
  std::vector<std::size_t> samples;  ///< training rows in the region, ascending
  std::vector<double> mean_reward;   ///< mean reward of each sweep (the learning curve, Peng & Bhanu's Fig. 7)
  bool reached_threshold = false;    ///< stopped because a sweep's mean reward reached R_th
};

namespace detail {

/// One feature row as a 1 × d matrix: a row vector as it is, a column vector transposed; other shapes rejected.
template <class Derived>
Eigen::MatrixXd as_feature_row(std::string_view function, const Eigen::MatrixBase<Derived>& features) {
  if (features.rows() != 1 && features.cols() == 1) return features.transpose().template cast<double>();
  if (features.rows() != 1) throw_invalid(function, "features.rows()", features.rows(), "must be 1");
  return features.template cast<double>();
}

/// The training features as a row-major double matrix (one contiguous row per sample, for FeatureRewardFunction).
template <class Derived>
InputMatrix feature_rows(const Eigen::MatrixBase<Derived>& features) {
  return features.template cast<double>();
}

/// The by-row reward that hands row `sample` of `rows` to a by-input reward. Both must outlive the result.
inline RewardFunction reward_of_rows(const InputMatrix& rows, const FeatureRewardFunction& reward) {
  return [&rows, &reward](std::size_t sample, std::span<const double> parameters) {
    const auto row = rows.row(static_cast<Eigen::Index>(sample));
    return reward(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())), parameters);
  };
}

/// The row of `centres` nearest to `x` in squared Euclidean distance (the first of equals).
inline std::size_t nearest_centre_row(const InputMatrix& centres, const Eigen::RowVectorXd& x) {
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < centres.rows(); ++k) {
    const double d = (centres.row(k) - x).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<std::size_t>(k);
    }
  }
  return best;
}
}  // namespace detail

/// A trained set of networks, one per region of the input space, and the route to them.
struct LocalModel {
  InputProjection projection;
  InputMatrix centres;                     ///< K × c region centres in input space (one network per row)
  std::vector<BernoulliNetwork> networks;  ///< the trained networks, one per region
  ParameterCodec codec;                    ///< decodes a network's output bits
  std::vector<RegionTraining> regions;     ///< per region: samples and learning curve
  std::vector<KScore> k_scores;            ///< the scores of every K tried (empty for one global network)

  [[nodiscard]] std::size_t region_count() const noexcept { return networks.size(); }

  /// The region of one raw feature row: the nearest centre (Euclidean, ties to the lower region). O(d·c + K·c).
  /// Throws cairn::invalid_input when the row has not feature_count() values or a non-finite one.
  template <class Derived>
  [[nodiscard]] std::size_t region_of(const Eigen::MatrixBase<Derived>& features) const {
    return nearest(row_inputs(features, "cairn::LocalModel::region_of"));
  }

  /// The greedy output bits (p > ½ at every unit) of the network of the row's region.
  template <class Derived>
  [[nodiscard]] std::vector<std::uint8_t> choose_bits(const Eigen::MatrixBase<Derived>& features) const {
    const Eigen::RowVectorXd x = row_inputs(features, "cairn::LocalModel::choose_bits");
    return networks[nearest(x)].greedy(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())));
  }
  /// The parameter values chosen for one raw feature row (the greedy bits decoded). Same checks as region_of.
  template <class Derived>
  [[nodiscard]] std::vector<double> choose(const Eigen::MatrixBase<Derived>& features) const {
    return codec.decode(choose_bits(features));
  }
  /// The parameter indices chosen for one raw feature row.
  template <class Derived>
  [[nodiscard]] std::vector<std::size_t> choose_indices(const Eigen::MatrixBase<Derived>& features) const {
    return codec.indices(choose_bits(features));
  }

  /// The network inputs of one raw feature row (a 1 × d row or a d-vector).
  template <class Derived>
  [[nodiscard]] Eigen::RowVectorXd row_inputs(const Eigen::MatrixBase<Derived>& features,
                                              std::string_view function = "cairn::LocalModel::row_inputs") const {
    return projection.apply(detail::as_feature_row(function, features), function).row(0);
  }

 private:
  [[nodiscard]] std::size_t nearest(const Eigen::RowVectorXd& x) const {
    return detail::nearest_centre_row(centres, x);
  }
};

namespace detail {

/// Fits the projection (z-scoring, PCA to `components`, min–max scaling) to the training features.
template <class Derived>
InputProjection fit_input_projection(std::string_view function, const Eigen::MatrixBase<Derived>& features,
                                     std::size_t components, bool standardize) {
  Eigen::MatrixXd x = reduction_matrix(function, "features", features.derived(), 2);
  const Eigen::Index n = x.rows(), d = x.cols();
  if (components > static_cast<std::size_t>(std::min(n, d))) {
    throw_invalid(function, "options.components", components,
                  "must be <= min(samples, features) = " + std::to_string(std::min(n, d)));
  }
  InputProjection projection;
  projection.project = components > 0;
  projection.feature_mean = standardize ? Eigen::RowVectorXd(x.colwise().mean()) : Eigen::RowVectorXd::Zero(d);
  projection.feature_scale = Eigen::RowVectorXd::Ones(d);
  if (standardize) {
    for (Eigen::Index j = 0; j < d; ++j) {
      const double sd =
          std::sqrt((x.col(j).array() - projection.feature_mean(j)).square().sum() / static_cast<double>(n - 1));
      if (sd > 0.0) projection.feature_scale(j) = sd;
    }
  }
  x.rowwise() -= projection.feature_mean;
  x.array().rowwise() /= projection.feature_scale.array();
  Eigen::MatrixXd scores = x;
  if (projection.project) {
    projection.pca = fit_pca(x, {.components = components});
    scores = projection.pca.transform(x);
  }
  projection.low = scores.colwise().minCoeff();
  projection.range = scores.colwise().maxCoeff() - projection.low;
  for (Eigen::Index k = 0; k < projection.range.size(); ++k) {
    if (!(projection.range(k) > 1e-12 * std::max(1.0, std::fabs(projection.low(k))))) projection.range(k) = 1.0;
  }
  return projection;
}

/// The regions: k-means of the inputs with K = argmax Calinski–Harabasz over [k_min, k_max].
struct InputPartition {
  InputMatrix centres;
  std::vector<std::size_t> labels;
  std::vector<KScore> scores;
};

inline InputPartition partition_inputs(std::string_view function, const InputMatrix& inputs,
                                       const PartitionOptions& options, std::uint64_t seed, Threads threads) {
  const std::size_t n = static_cast<std::size_t>(inputs.rows());
  require(options.k_min >= 2, function, "options.partition.k_min", options.k_min, "must be at least 2");
  if (options.k_max < options.k_min) {
    throw_invalid(
        function, "options.partition.k_max", options.k_max,
        "must be at least options.partition.k_min = " + std::to_string(options.k_min) + " (the range of K is empty)");
  }
  if (options.k_max + 1 > n) {
    throw_invalid(function, "options.partition.k_max", options.k_max,
                  "must be at most the number of samples - 1 = " + std::to_string(n - 1));
  }
  require(options.restarts >= 1, function, "options.partition.restarts", options.restarts, "must be at least 1");
  ChooseKResult chosen = choose_k(inputs, {.k_min = options.k_min,
                                           .k_max = options.k_max,
                                           .kmeans = {.restarts = options.restarts, .seed = seed, .threads = threads},
                                           .silhouette = false});
  InputPartition partition;
  partition.centres = chosen.clustering.centres;
  partition.labels.assign(chosen.clustering.labels.begin(), chosen.clustering.labels.end());
  partition.scores = std::move(chosen.scores);
  return partition;
}

inline void check_learner_options(std::string_view function, const LocalLearnerOptions& options) {
  require(options.sweeps >= 1, function, "options.sweeps", options.sweeps, "must be at least 1");
  require(options.reward_threshold > 0.0 && options.reward_threshold <= 1.0, function, "options.reward_threshold",
          options.reward_threshold, "must be in (0, 1]");
  require(std::isfinite(options.initial_weight_scale) && options.initial_weight_scale >= 0.0, function,
          "options.initial_weight_scale", options.initial_weight_scale, "must be finite and >= 0");
  require(options.threads.count >= 0, function, "options.threads", options.threads.count, "must be >= 0");
}

/// Peng & Bhanu's Fig. 5 loop for every region, regions in parallel: sweep the region's samples in order, sample
/// the network, decode, ask the reward, update; stop after `sweeps` sweeps or when a sweep's mean reaches R_th.
inline void train_regions(std::string_view function, LocalModel& model, const InputMatrix& inputs,
                          const std::vector<std::size_t>& labels, const RewardFunction& reward,
                          const ProgressFunction& progress, const LocalLearnerOptions& options) {
  const std::size_t regions = static_cast<std::size_t>(model.centres.rows());
  const NetworkShape shape{.inputs = static_cast<std::size_t>(inputs.cols()),
                           .hidden = options.hidden,
                           .outputs = model.codec.output_count(),
                           .input_to_output = options.input_to_output};
  model.regions.assign(regions, {});
  for (std::size_t i = 0; i < labels.size(); ++i) model.regions[labels[i]].samples.push_back(i);
  model.networks.assign(regions, BernoulliNetwork(shape));
  [[maybe_unused]] const ReinforceLearner prototype(BernoulliNetwork(shape), options.reinforce);  // checks options
  std::mutex progress_mutex;
  parallel_for(
      regions,
      [&](std::size_t k) {
        RegionTraining& region = model.regions[k];
        Rng rng = Rng::stream(options.seed, k);
        BernoulliNetwork network(shape);
        network.randomize(rng, options.initial_weight_scale);
        ReinforceLearner learner(std::move(network), options.reinforce);
        NetworkActivity activity(shape);
        std::vector<double> parameters(model.codec.group_count());
        if (region.samples.empty()) {
          model.networks[k] = learner.network();
          return;
        }
        for (std::size_t sweep = 0; sweep < options.sweeps; ++sweep) {
          double total = 0.0;
          for (const std::size_t i : region.samples) {
            const auto x = inputs.row(static_cast<Eigen::Index>(i));
            learner.sample(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), rng, activity);
            model.codec.decode(activity.output, parameters);
            const double r = reward(i, parameters);
            if (!(r >= 0.0 && r <= 1.0)) {
              throw_invalid(function, "reward(sample " + std::to_string(i) + ")", r, "must be in [0, 1]");
            }
            learner.update(activity, r);
            total += r;
          }
          const double mean = total / static_cast<double>(region.samples.size());
          region.mean_reward.push_back(mean);
          if (progress) {
            std::lock_guard lock(progress_mutex);
            progress({k, sweep + 1, region.samples.size(), mean});
          }
          if (mean >= options.reward_threshold) {
            region.reached_threshold = true;
            break;
          }
        }
        model.networks[k] = learner.network();
      },
      options.threads.count);
}

}  // namespace detail

/// Local reinforcement learning (Peng & Bhanu 1998): fits the input projection to `features` (n × d, one training
/// input per row; z-scoring, PCA to options.partition.components, scaling to [0, 1]), partitions the inputs by
/// k-means with the K of [k_min, k_max] that maximises the Calinski–Harabasz index (cairn::choose_k), and trains one
/// network of Bernoulli units (inputs → options.hidden → codec.output_count()) per region by the loop of their Fig. 5:
/// sweep the region's samples in order; for each, sample the network, decode its bits with `codec`, ask
/// `reward(sample, parameters)` and update the weights (options.reinforce); stop after options.sweeps sweeps or when
/// a sweep's mean reward reaches options.reward_threshold. `progress` (may be empty) hears of every sweep. (The
/// overload below takes a FeatureRewardFunction, `reward(features, parameters)`, instead.)
///
/// Deterministic: region k draws from Rng::stream(options.seed, k), so the result is identical for any thread
/// count. Complexity: PCA O(n·d² + d³), k-means for every K, then per sweep one reward call and O(network weights)
/// per sample. Thread safety: `reward` is called concurrently for samples of different regions (it must be safe
/// to call so; each call gets its own sample); `progress` calls are serialised.
/// Throws cairn::invalid_input for fewer than 3 samples or non-finite features, options.partition.components >
/// min(n, d), an empty K range (k_max < k_min), k_min < 2, k_max > n − 1, sweeps = 0, a reward threshold outside
/// (0, 1], reinforce options out of range, and a reward outside [0, 1] or NaN (naming the sample).
template <class Derived>
[[nodiscard]] LocalModel train_local_networks(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const RewardFunction& reward, const LocalLearnerOptions& options = {},
                                              const ProgressFunction& progress = {}) {
  constexpr std::string_view function = "cairn::train_local_networks";
  if (!reward) detail::throw_invalid(function, "reward", "must not be empty");
  detail::check_learner_options(function, options);
  LocalModel model{.projection = detail::fit_input_projection(function, features, options.partition.components,
                                                              options.partition.standardize),
                   .centres = {},
                   .networks = {},
                   .codec = codec,
                   .regions = {},
                   .k_scores = {}};
  const InputMatrix inputs = model.projection.apply(features, function);
  detail::InputPartition partition =
      detail::partition_inputs(function, inputs, options.partition, options.seed, options.threads);
  model.centres = std::move(partition.centres);
  model.k_scores = std::move(partition.scores);
  detail::train_regions(function, model, inputs, partition.labels, reward, progress, options);
  return model;
}

/// train_local_networks with the reward given the sample's input: `reward(features, parameters)` receives the
/// training row's d raw features (as doubles) instead of its index; everything else — options, determinism,
/// thread safety, complexity, exceptions — as the by-row form, and the same model when the rewards agree. Keeps a
/// row-major double copy of `features` (n·d doubles) during training.
template <class Derived>
[[nodiscard]] LocalModel train_local_networks(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const FeatureRewardFunction& reward,
                                              const LocalLearnerOptions& options = {},
                                              const ProgressFunction& progress = {}) {
  if (!reward) detail::throw_invalid("cairn::train_local_networks", "reward", "must not be empty");
  const InputMatrix rows = detail::feature_rows(features);
  return train_local_networks(features, codec, detail::reward_of_rows(rows, reward), options, progress);
}

}  // namespace cairn
