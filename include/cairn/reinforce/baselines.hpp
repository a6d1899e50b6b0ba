// The baselines Peng & Bhanu (1998, §5.1) compare local reinforcement learning with: one global network trained on
// every input, simple case-based learning (the best parameters of the sample nearest each region's centre, found by
// search), and fixed default parameters.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/random.hpp"
#include "cairn/reinforce/codec.hpp"
#include "cairn/reinforce/local_learner.hpp"

namespace cairn {

/// Options of cairn::train_global_network: Peng & Bhanu's global network (4 → 8 → 20, α = 0.1, 600 sweeps).
struct GlobalNetworkOptions {
  std::size_t components = 4;  ///< principal components of the features (0 = the features as inputs)
  bool standardize = true;     ///< z-score each feature before the PCA
  std::size_t hidden = 8;
  bool input_to_output = false;
  ReinforceOptions reinforce{
      .rule = ReinforceRule::trace_eligibility, .learning_rate = 0.1, .trace_decay = 0.85, .weight_decay = 0.005};
  double initial_weight_scale = 0.1;
  std::size_t sweeps = 600;
  double reward_threshold = 1.0;
  std::uint64_t seed = 0;  ///< the network draws from Rng::stream(seed, 0)
};

/// One network for every input (Peng & Bhanu's global learning): the loop of cairn::train_local_networks with one
/// region holding all n samples. Returns a LocalModel of one region (its centre the inputs' mean; k_scores empty).
/// Complexity: the PCA, then per sweep n reward calls and O(n · network weights). Runs on the calling thread.
/// Throws cairn::invalid_input as train_local_networks (fewer than 2 samples, bad options, a reward outside [0, 1]).
template <class Derived>
[[nodiscard]] LocalModel train_global_network(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const RewardFunction& reward, const GlobalNetworkOptions& options = {},
                                              const ProgressFunction& progress = {}) {
  constexpr std::string_view function = "cairn::train_global_network";
  if (!reward) detail::throw_invalid(function, "reward", "must not be empty");
  const LocalLearnerOptions learner{.partition = {.components = options.components, .standardize = options.standardize},
                                    .hidden = options.hidden,
                                    .input_to_output = options.input_to_output,
                                    .reinforce = options.reinforce,
                                    .initial_weight_scale = options.initial_weight_scale,
                                    .sweeps = options.sweeps,
                                    .reward_threshold = options.reward_threshold,
                                    .seed = options.seed,
                                    .threads = {1}};
  detail::check_learner_options(function, learner);
  LocalModel model{
      .projection = detail::fit_input_projection(function, features, options.components, options.standardize),
      .centres = {},
      .networks = {},
      .codec = codec,
      .regions = {},
      .k_scores = {}};
  const InputMatrix inputs = model.projection.apply(features, function);
  model.centres = inputs.colwise().mean();
  const std::vector<std::size_t> labels(static_cast<std::size_t>(inputs.rows()), 0);
  detail::train_regions(function, model, inputs, labels, reward, progress, learner);
  return model;
}

/// train_global_network with the reward given the sample's raw features, `reward(features, parameters)` (as for
/// train_local_networks' FeatureRewardFunction overload); otherwise the same.
template <class Derived>
[[nodiscard]] LocalModel train_global_network(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const FeatureRewardFunction& reward,
                                              const GlobalNetworkOptions& options = {},
                                              const ProgressFunction& progress = {}) {
  if (!reward) detail::throw_invalid("cairn::train_global_network", "reward", "must not be empty");
  const InputMatrix rows = detail::feature_rows(features);
  return train_global_network(features, codec, detail::reward_of_rows(rows, reward), options, progress);
}

/// How case-based learning searches the parameter indices of one case.
struct ParameterSearchOptions {
  /// Exhaustive search when the codec has at most this many index combinations (Π 2^bits_g), else the seeded search.
  std::size_t exhaustive_limit = 4096;
  std::size_t random_draws = 1000;  ///< seeded search: uniformly drawn index combinations first
  std::size_t max_rounds = 4;       ///< then rounds of coordinate ascent (every index of every group in turn)
  std::uint64_t seed = 0;           ///< case k draws from Rng::stream(seed, k)
};

/// The best parameters found for one sample.
struct ParameterSearchResult {
  std::vector<std::size_t> indices;  ///< one per codec group
  double reward = 0.0;               ///< the reward of those indices
  std::size_t evaluations = 0;       ///< reward calls made
  bool exhaustive = false;           ///< every combination was tried
};

/// Searches the codec's index combinations for the highest reward of `evaluate(parameters)` (values decoded by the
/// codec; must be in [0, 1]). Exhaustive (in lexicographic index order, the first best kept) when the number of
/// combinations is at most options.exhaustive_limit; otherwise `random_draws` uniform draws, then coordinate ascent
/// from the best draw (for each group, every index with the others fixed, an improvement kept) until a round
/// improves nothing or `max_rounds` rounds. O(evaluations · cost of evaluate). Deterministic for a seed.
/// Throws cairn::invalid_input for a reward outside [0, 1] or NaN, or random_draws = 0 when the search is not
/// exhaustive.
template <class Evaluate>
[[nodiscard]] ParameterSearchResult search_parameters(const ParameterCodec& codec, Evaluate&& evaluate,
                                                      const ParameterSearchOptions& options = {},
                                                      std::uint64_t stream = 0) {
  constexpr std::string_view function = "cairn::search_parameters";
  const std::size_t groups = codec.group_count();
  std::vector<double> values(groups);
  ParameterSearchResult result;
  const auto score = [&](const std::vector<std::size_t>& indices) {
    for (std::size_t g = 0; g < groups; ++g) values[g] = codec.value(g, indices[g]);
    const double r = static_cast<double>(evaluate(std::span<const double>(values)));
    ++result.evaluations;
    if (!(r >= 0.0 && r <= 1.0)) detail::throw_invalid(function, "reward", r, "must be in [0, 1]");
    return r;
  };
  double combinations = 1.0;
  for (const auto& group : codec.groups()) combinations *= static_cast<double>(group.index_count());
  std::vector<std::size_t> indices(groups, 0);
  result.reward = -1.0;
  if (combinations <= static_cast<double>(options.exhaustive_limit)) {
    result.exhaustive = true;
    for (;;) {
      const double r = score(indices);
      if (r > result.reward) {
        result.reward = r;
        result.indices = indices;
      }
      std::size_t g = groups;  // next combination, the last group fastest
      while (g > 0) {
        --g;
        if (++indices[g] < codec.groups()[g].index_count()) break;
        indices[g] = 0;
        if (g == 0) return result;
      }
    }
  }
  detail::require(options.random_draws >= 1, function, "options.random_draws", options.random_draws,
                  "must be at least 1 when the search is not exhaustive");
  Rng rng = Rng::stream(options.seed, stream);
  for (std::size_t draw = 0; draw < options.random_draws; ++draw) {
    for (std::size_t g = 0; g < groups; ++g) indices[g] = uniform_index(rng, codec.groups()[g].index_count());
    const double r = score(indices);
    if (r > result.reward) {
      result.reward = r;
      result.indices = indices;
    }
  }
  for (std::size_t round = 0; round < options.max_rounds; ++round) {
    bool improved = false;
    for (std::size_t g = 0; g < groups; ++g) {
      indices = result.indices;
      const std::size_t start = indices[g];
      for (std::size_t i = 0; i < codec.groups()[g].index_count(); ++i) {
        if (i == start) continue;
        indices[g] = i;
        const double r = score(indices);
        if (r > result.reward) {
          result.reward = r;
          result.indices = indices;
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return result;
}

/// Options of cairn::train_case_based.
struct CaseBasedOptions {
  PartitionOptions partition{};  ///< the same projection and partition as the local learner
  ParameterSearchOptions search{};
  std::uint64_t seed = 0;  ///< k-means seed (the same as the local learner's for the same regions)
  Threads threads{};       ///< regions searched in parallel; results identical for any count
};

/// A case-based model: per region, the parameters found best for its representative case.
struct CaseBasedModel {
  InputProjection projection;
  InputMatrix centres;  ///< K × c region centres in input space
  ParameterCodec codec;
  std::vector<std::size_t> cases;           ///< per region: the training row nearest its centre
  std::vector<ParameterSearchResult> best;  ///< per region: the search's result for that case
  std::vector<KScore> k_scores;

  [[nodiscard]] std::size_t region_count() const noexcept { return cases.size(); }
  /// The region of one raw feature row (nearest centre). Throws cairn::invalid_input for a row of the wrong width.
  template <class Derived>
  [[nodiscard]] std::size_t region_of(const Eigen::MatrixBase<Derived>& features) const {
    return detail::nearest_centre_row(centres, row(features, "cairn::CaseBasedModel::region_of"));
  }
  /// The stored parameter indices of the row's region.
  template <class Derived>
  [[nodiscard]] std::vector<std::size_t> choose_indices(const Eigen::MatrixBase<Derived>& features) const {
    return best[region_of(features)].indices;
  }
  /// The stored parameter values of the row's region.
  template <class Derived>
  [[nodiscard]] std::vector<double> choose(const Eigen::MatrixBase<Derived>& features) const {
    const auto indices = choose_indices(features);
    std::vector<double> values(indices.size());
    for (std::size_t g = 0; g < indices.size(); ++g) values[g] = codec.value(g, indices[g]);
    return values;
  }

 private:
  template <class Derived>
  [[nodiscard]] Eigen::RowVectorXd row(const Eigen::MatrixBase<Derived>& features, std::string_view function) const {
    return projection.apply(detail::as_feature_row(function, features), function).row(0);
  }
};

/// Simple case-based learning (Peng & Bhanu 1998, §5.1 (3)): the projection and k-means partition of
/// train_local_networks (same options, same seed: the same regions), then for each region the training sample
/// nearest its centre and, by search_parameters, the parameters with the highest reward for that sample; a new input
/// gets the parameters of its nearest centre. `reward(sample, parameters)` as for train_local_networks.
/// Deterministic for a seed and any thread count (region k's search uses stream k of options.search.seed).
/// Complexity: the partition, then per region the search's evaluations. Thread safety: `reward` is called
/// concurrently for different regions. Throws cairn::invalid_input as train_local_networks and search_parameters.
template <class Derived>
[[nodiscard]] CaseBasedModel train_case_based(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const RewardFunction& reward, const CaseBasedOptions& options = {}) {
  constexpr std::string_view function = "cairn::train_case_based";
  if (!reward) detail::throw_invalid(function, "reward", "must not be empty");
  detail::require(options.threads.count >= 0, function, "options.threads", options.threads.count, "must be >= 0");
  CaseBasedModel model{.projection = detail::fit_input_projection(function, features, options.partition.components,
                                                                  options.partition.standardize),
                       .centres = {},
                       .codec = codec,
                       .cases = {},
                       .best = {},
                       .k_scores = {}};
  const InputMatrix inputs = model.projection.apply(features, function);
  detail::InputPartition partition =
      detail::partition_inputs(function, inputs, options.partition, options.seed, options.threads);
  model.centres = std::move(partition.centres);
  model.k_scores = std::move(partition.scores);
  const std::size_t regions = static_cast<std::size_t>(model.centres.rows());
  model.cases.assign(regions, std::numeric_limits<std::size_t>::max());
  std::vector<double> nearest(regions, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < partition.labels.size(); ++i) {
    const std::size_t k = partition.labels[i];
    const double d =
        (inputs.row(static_cast<Eigen::Index>(i)) - model.centres.row(static_cast<Eigen::Index>(k))).squaredNorm();
    if (d < nearest[k]) {
      nearest[k] = d;
      model.cases[k] = i;
    }
  }
  model.best.assign(regions, {});
  parallel_for(
      regions,
      [&](std::size_t k) {
        if (model.cases[k] == std::numeric_limits<std::size_t>::max()) return;  // an empty region
        const std::size_t sample = model.cases[k];
        model.best[k] = search_parameters(
            codec, [&](std::span<const double> parameters) { return reward(sample, parameters); }, options.search, k);
      },
      options.threads.count);
  return model;
}

/// train_case_based with the reward given the case's raw features, `reward(features, parameters)` (as for
/// train_local_networks' FeatureRewardFunction overload); otherwise the same.
template <class Derived>
[[nodiscard]] CaseBasedModel train_case_based(const Eigen::MatrixBase<Derived>& features, const ParameterCodec& codec,
                                              const FeatureRewardFunction& reward,
                                              const CaseBasedOptions& options = {}) {
  if (!reward) detail::throw_invalid("cairn::train_case_based", "reward", "must not be empty");
  const InputMatrix rows = detail::feature_rows(features);
  return train_case_based(features, codec, detail::reward_of_rows(rows, reward), options);
}

/// Fixed parameters for every input (Peng & Bhanu's "no learning" baseline: the segmenter's defaults).
struct FixedChoice {
  ParameterCodec codec;
  std::vector<std::size_t> indices;  ///< one per codec group

  /// The fixed parameter values (whatever the input).
  [[nodiscard]] std::vector<double> choose() const {
    std::vector<double> values(indices.size());
    for (std::size_t g = 0; g < indices.size(); ++g) values[g] = codec.value(g, indices[g]);
    return values;
  }
};

/// A FixedChoice of the given indices. Throws cairn::invalid_input unless there is one index per group, each below
/// the group's index count.
[[nodiscard]] inline FixedChoice fixed_choice(const ParameterCodec& codec, std::vector<std::size_t> indices) {
  constexpr std::string_view function = "cairn::fixed_choice";
  detail::require_same_size(function, "indices", indices.size(), "codec.groups()", codec.group_count());
  for (std::size_t g = 0; g < indices.size(); ++g) {
    detail::require(indices[g] < codec.groups()[g].index_count(), function, "indices[" + std::to_string(g) + "]",
                    indices[g], "must be below 2^bits = " + std::to_string(codec.groups()[g].index_count()));
  }
  return {codec, std::move(indices)};
}

}  // namespace cairn
