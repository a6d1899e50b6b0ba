// `cairn reinforce train` and `cairn reinforce demo`: Peng & Bhanu's (1998) local reinforcement learning — one
// network of Bernoulli units per k-means region of the inputs, trained by REINFORCE from a reward — on CSV files of
// features and of tabulated rewards, with one global network and simple case-based learning beside it; and the
// segmentation experiment at a small size (also the step of `cairn demo`).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <cairn/core/error.hpp>
#include <cairn/io.hpp>
#include <cairn/reinforce.hpp>

#include "../reinforce_segmentation/experiment.hpp"
#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;
using cairn::cli::json_number;
constexpr const char* train_command = "cairn reinforce train";

struct TrainCliOptions {
  std::string input, rewards, method = "local", output, test, test_rewards;
  std::size_t k_min = 2, k_max = 8;
  std::size_t sweeps = 0;  // 0: the method's default (local 150, global 600)
  std::uint64_t seed = 0;
  int threads = 0;
};

/// The reward table: n rows × 2^b columns in [0, 1]; returns b.
std::size_t reward_bits(const Matrix& rewards, const std::string& option, Eigen::Index rows,
                        const std::string& rows_option) {
  if (rewards.rows() != rows) {
    cairn::throw_invalid_input(train_command, option + " rows", rewards.rows(),
                               "must equal the rows of " + rows_option + " = " + std::to_string(rows));
  }
  const auto columns = static_cast<std::size_t>(rewards.cols());
  std::size_t bits = 0;
  while ((std::size_t{1} << bits) < columns) ++bits;
  if (columns < 2 || (std::size_t{1} << bits) != columns || bits > 20) {
    cairn::throw_invalid_input(train_command, option + " columns", columns,
                               "must be a power of two 2^b, 2 <= 2^b <= 2^20 (one per parameter index)");
  }
  for (Eigen::Index i = 0; i < rewards.rows(); ++i) {
    for (Eigen::Index j = 0; j < rewards.cols(); ++j) {
      const double r = rewards(i, j);
      if (!(r >= 0.0 && r <= 1.0)) {
        cairn::throw_invalid_input(train_command,
                                   option + " row " + std::to_string(i + 1) + " column " + std::to_string(j + 1), r,
                                   "rewards must be in [0, 1]");
      }
    }
  }
  return bits;
}

struct Scores {
  double mean = 0.0, oracle = 0.0;
  std::vector<std::size_t> choices;
};

template <class Choose>
Scores score_rows(const Matrix& features, const Matrix& rewards, Choose&& choose) {
  Scores s;
  for (Eigen::Index i = 0; i < features.rows(); ++i) {
    const auto choice = static_cast<std::size_t>(std::lround(choose(features.row(i))[0]));
    s.choices.push_back(choice);
    s.mean += rewards(i, static_cast<Eigen::Index>(choice));
    s.oracle += rewards.row(i).maxCoeff();
  }
  s.mean /= static_cast<double>(features.rows());
  s.oracle /= static_cast<double>(features.rows());
  return s;
}

void run_train(const TrainCliOptions& o) {
  if (o.method != "local" && o.method != "global" && o.method != "cbl") {
    cairn::throw_invalid_input(train_command, "--method", "\"" + o.method + "\"", "must be local, global or cbl");
  }
  if (o.test.empty() != o.test_rewards.empty()) {
    cairn::throw_invalid_input(train_command, o.test.empty() ? "--test-rewards" : "--test",
                               "needs the other of --test and --test-rewards");
  }
  const Matrix features = cairn::cli::load_table(o.input).matrix();
  const Matrix rewards = cairn::cli::load_table(o.rewards).matrix();
  const std::size_t bits = reward_bits(rewards, "--rewards", features.rows(), "--input");
  const cairn::ParameterCodec codec({cairn::ParameterGroup::linear("index", bits, 0.0, 1.0)});
  const cairn::RewardFunction reward = [&](std::size_t i, std::span<const double> p) {
    return rewards(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(std::lround(p[0])));
  };
  const std::size_t components = std::min<std::size_t>(
      4, static_cast<std::size_t>(std::min(features.cols(), features.rows() > 0 ? features.rows() : 1)));
  const cairn::PartitionOptions partition{.components = components, .k_min = o.k_min, .k_max = o.k_max};
  const auto report = [](const cairn::LocalProgress& p) {
    if (p.sweep % 10 == 0 || p.sweep == 1) {
      std::cerr << "region " << p.region << " sweep " << p.sweep << ": mean reward " << p.mean_reward << "\n";
    }
  };

  nlohmann::json summary{{"method", o.method},
                         {"input", o.input},
                         {"samples", features.rows()},
                         {"features", features.cols()},
                         {"bits", bits}};
  Scores train, test;
  Matrix test_features, test_rewards;
  if (!o.test.empty()) {
    test_features = cairn::cli::load_table(o.test).matrix();
    test_rewards = cairn::cli::load_table(o.test_rewards).matrix();
    const std::size_t test_bits = reward_bits(test_rewards, "--test-rewards", test_features.rows(), "--test");
    if (test_bits != bits) {
      cairn::throw_invalid_input(train_command, "--test-rewards columns", test_rewards.cols(),
                                 "must equal the columns of --rewards = " + std::to_string(rewards.cols()));
    }
    if (test_features.cols() != features.cols()) {
      cairn::throw_invalid_input(train_command, "--test columns", test_features.cols(),
                                 "must equal the columns of --input = " + std::to_string(features.cols()));
    }
  }
  const auto finish = [&](const auto& model, std::size_t regions, std::size_t sweeps) {
    const auto choose = [&](const auto& row) { return model.choose(row); };
    train = score_rows(features, rewards, choose);
    summary["regions"] = regions;
    summary["mean_reward"] = json_number(train.mean);
    summary["oracle_reward"] = json_number(train.oracle);
    summary["sweeps"] = sweeps;
    if (!o.test.empty()) {
      test = score_rows(test_features, test_rewards, choose);
      summary["test_mean_reward"] = json_number(test.mean);
      summary["test_oracle_reward"] = json_number(test.oracle);
    }
  };
  if (o.method == "cbl") {
    const auto model = cairn::train_case_based(features, codec, reward,
                                               {.partition = partition,
                                                .search = {.exhaustive_limit = std::size_t{1} << 20},
                                                .seed = o.seed,
                                                .threads = {o.threads}});
    finish(model, model.region_count(), 0);
  } else {
    const bool local = o.method == "local";
    const std::size_t sweeps = o.sweeps > 0 ? o.sweeps : (local ? 150 : 600);
    const auto model =
        local ? cairn::train_local_networks(
                    features, codec, reward,
                    {.partition = partition, .sweeps = sweeps, .seed = o.seed, .threads = {o.threads}}, report)
              : cairn::train_global_network(features, codec, reward,
                                            {.components = components, .sweeps = sweeps, .seed = o.seed}, report);
    std::size_t ran = 0;
    for (const auto& region : model.regions) ran = std::max(ran, region.mean_reward.size());
    finish(model, model.region_count(), ran);
  }
  if (!o.output.empty()) {
    auto file = cairn::cli::open_output(o.output);
    cairn::io::CsvWriter writer(file);
    writer.header({"index", "choice", "reward"});
    for (std::size_t i = 0; i < train.choices.size(); ++i) {
      writer.row(i, train.choices[i],
                 rewards(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(train.choices[i])));
    }
    writer.flush();
    file.commit();
  }
  cairn::cli::print_json(summary);
}

nlohmann::json experiment_json(const reinforce_segmentation::ExperimentResult& r) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& m : r.methods) {
    methods.push_back({{"method", m.name},
                       {"test_mean_reward", json_number(m.test_reward)},
                       {"train_mean_reward", json_number(m.train_reward)}});
  }
  return {{"train_scenes", r.sizes.train},
          {"test_scenes", r.sizes.test},
          {"image_size", r.sizes.image_size},
          {"regions", r.regions},
          {"methods", methods}};
}

struct DemoCliOptions {
  std::string plot = "reinforce_curves.svg";
  std::uint64_t seed = 1;
  int threads = 0;
};

void run_reinforce_demo(const DemoCliOptions& o) {
  const auto result =
      reinforce_segmentation::run_experiment(reinforce_segmentation::ExperimentSizes::quick(), o.seed, o.threads,
                                             [](const std::string& line) { std::cerr << line << "\n"; });
  if (!o.plot.empty()) reinforce_segmentation::write_learning_curves(result, o.plot);
  nlohmann::json summary = experiment_json(result);
  if (!o.plot.empty()) summary["plot"] = o.plot;
  cairn::cli::print_json(summary);
}

const cairn::cli::RegisterCommand registration{
    95, [](CLI::App& app) {
      auto* reinforce = app.add_subcommand(
          "reinforce", "Local reinforcement learning of parameters (Peng & Bhanu 1998): networks of Bernoulli units");
      reinforce->require_subcommand(1);

      auto train = std::make_shared<TrainCliOptions>();
      auto* t = reinforce->add_subcommand(
          "train", "Learn a parameter index per row from FEATURES.csv and a table of rewards (REWARDS.csv)");
      cairn::cli::add_input(t, train->input, "Features CSV: one row per sample");
      t->add_option("--rewards", train->rewards,
                    "Rewards CSV: one row per sample, 2^b columns, the reward in [0, 1] of each parameter index")
          ->required();
      t->add_option("--method", train->method, "local (one network per k-means region), global or cbl")
          ->capture_default_str();
      t->add_option("--k-min", train->k_min, "Smallest K tried")->capture_default_str();
      t->add_option("--k-max", train->k_max, "Largest K tried (K by the Calinski-Harabasz index)")
          ->capture_default_str();
      t->add_option("--sweeps", train->sweeps, "Sweeps through the samples (default: local 150, global 600)");
      cairn::cli::add_seed(t, train->seed, "Seed of k-means and the networks");
      cairn::cli::add_threads(t, train->threads);
      cairn::cli::add_output(t, train->output, "CHOICES.csv: index,choice,reward of the greedy choice per row");
      t->add_option("--test", train->test, "Held-out features CSV to score");
      t->add_option("--test-rewards", train->test_rewards, "Rewards CSV of the held-out rows");
      t->callback([train] { run_train(*train); });

      auto demo = std::make_shared<DemoCliOptions>();
      auto* d = reinforce->add_subcommand(
          "demo", "Peng & Bhanu's segmentation experiment at a small size: JSON summary and learning-curve SVG");
      d->add_option("--plot", demo->plot, "Learning-curve SVG (\"\" = none)")->capture_default_str();
      cairn::cli::add_seed(d, demo->seed, "Seed of the scenes, k-means and networks");
      cairn::cli::add_threads(d, demo->threads);
      d->callback([demo] { run_reinforce_demo(*demo); });
    }};

const cairn::cli::RegisterDemo demo_step{
    95, "Local reinforcement learning of segmentation parameters (Peng & Bhanu 1998)",
    [](cairn::cli::DemoContext& context) {
      const auto result =
          reinforce_segmentation::run_experiment(reinforce_segmentation::ExperimentSizes::quick(), 1, 0);
      const std::string plot = cairn::cli::output_path(context.output_dir, "reinforce_curves.svg");
      reinforce_segmentation::write_learning_curves(result, plot);
      context.out << result.sizes.train << " training and " << result.sizes.test << " test scenes of "
                  << result.sizes.image_size << " x " << result.sizes.image_size << " pixels, K = " << result.regions
                  << " regions by Calinski-Harabasz\n";
      for (const auto& m : result.methods) {
        context.out << "  " << m.name << ": mean test reward " << m.test_reward << "\n";
      }
      context.out << "learning curves: " << plot << "\n";
    }};

}  // namespace
