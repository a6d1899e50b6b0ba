// `cairn train`: train the density-MST clusterer's seven parameters from the number of objects in each scene
// (Mundhenk et al. 2004, §2.3). Points come as one CSV with a scene column; counts as a CSV scene,count.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/cluster/density_mst_training.hpp>
#include <cairn/io.hpp>

#include "cli_support.hpp"
#include "density_mst_json.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;

struct TrainCommandOptions {
  std::string input;
  std::string scene_column;
  std::string counts;
  std::string validation;
  std::string validation_counts;
  std::string label_column;
  std::vector<std::string> exclude;
  std::string density = "inverse_sum";
  std::string objective = "count";
  std::uint64_t seed = 0;
  std::size_t max_evaluations = 1500;
  int passes = 2;
  int threads = 0;
  std::string output;
  std::string scene_output;
};

/// A scene id: an integer value of the scene column (exact in a double).
long long scene_id(double value, const std::string& file, const std::string& column, std::size_t row) {
  if (!(std::abs(value) < 9007199254740992.0) || value != std::floor(value)) {
    cairn::throw_invalid_input("cairn train", file + " data row " + std::to_string(row + 1) + " column " + column,
                               value, "a scene id must be an integer");
  }
  return static_cast<long long>(value);
}

/// Scenes of one points file: features per scene (every column except the scene, label and excluded columns),
/// scene ids ascending, and the labels when a label column is named.
struct SceneFile {
  std::vector<long long> ids;
  std::vector<Matrix> points;
  std::vector<std::vector<std::size_t>> labels;
  std::size_t rows = 0;
  std::size_t dimension = 0;
};

SceneFile read_scene_file(const std::string& path, const TrainCommandOptions& o) {
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  auto named = cairn::cli::named_columns(o.exclude, "--exclude");
  named.push_back({o.scene_column, "--scene-column"});
  named.push_back({o.label_column, "--label-column"});
  const auto table = cairn::cli::load_table(path, csv, named);
  const std::size_t scene_col = cairn::cli::column_index(table, o.scene_column, "--scene-column");
  std::vector<std::size_t> excluded{scene_col};
  std::size_t label_col = table.cols;
  if (!o.label_column.empty()) {
    label_col = cairn::cli::column_index(table, o.label_column, "--label-column");
    excluded.push_back(label_col);
  }
  for (const auto& c : cairn::cli::column_indices(table, o.exclude, "--exclude")) excluded.push_back(c);
  const Matrix features = table.columns_except(excluded);
  std::map<long long, std::vector<std::size_t>> rows_of;
  for (std::size_t r = 0; r < table.rows; ++r) {
    rows_of[scene_id(table(r, scene_col), path, table.names[scene_col], r)].push_back(r);
  }
  SceneFile out;
  out.rows = table.rows;
  out.dimension = static_cast<std::size_t>(features.cols());
  for (const auto& [id, rows] : rows_of) {
    Matrix x(static_cast<Eigen::Index>(rows.size()), features.cols());
    std::vector<std::size_t> labels;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      x.row(static_cast<Eigen::Index>(i)) = features.row(static_cast<Eigen::Index>(rows[i]));
      if (label_col < table.cols) {
        const double v = table(rows[i], label_col);
        if (!(v >= 0.0 && v < 9007199254740992.0) || v != std::floor(v)) {
          cairn::throw_invalid_input(
              "cairn train", path + " data row " + std::to_string(rows[i] + 1) + " column " + table.names[label_col], v,
              "a label must be a non-negative integer");
        }
        labels.push_back(static_cast<std::size_t>(v));
      }
    }
    out.ids.push_back(id);
    out.points.push_back(std::move(x));
    if (label_col < table.cols) out.labels.push_back(std::move(labels));
  }
  return out;
}

/// The expected count of every scene of `scenes`, from a CSV scene,count (columns named so, or the first two).
std::vector<std::size_t> read_counts(const std::string& path, const SceneFile& scenes) {
  const auto table = cairn::cli::load_table(path);
  const auto column_or = [&](const char* name, std::size_t fallback) {
    for (std::size_t c = 0; c < table.cols; ++c) {
      if (table.names[c] == name) return c;
    }
    if (table.has_header || fallback >= table.cols) {
      cairn::throw_invalid_input("cairn train", path, std::string("has no column \"") + name + "\"",
                                 "the counts file needs columns scene,count");
    }
    return fallback;
  };
  const std::size_t scene_col = column_or("scene", 0);
  const std::size_t count_col = column_or("count", 1);
  std::map<long long, std::size_t> count_of;
  for (std::size_t r = 0; r < table.rows; ++r) {
    const long long id = scene_id(table(r, scene_col), path, "scene", r);
    const double v = table(r, count_col);
    if (!(v >= 1.0 && v < 9007199254740992.0) || v != std::floor(v)) {
      cairn::throw_invalid_input("cairn train", path + " data row " + std::to_string(r + 1) + " column count", v,
                                 "an object count must be an integer >= 1");
    }
    if (!count_of.emplace(id, static_cast<std::size_t>(v)).second) {
      cairn::throw_invalid_input("cairn train", path + " scene", id, "appears twice");
    }
  }
  std::vector<std::size_t> counts;
  for (const long long id : scenes.ids) {
    const auto it = count_of.find(id);
    if (it == count_of.end())
      cairn::throw_invalid_input("cairn train", path + " scene", id, "has no count (the points file has it)");
    counts.push_back(it->second);
    count_of.erase(it);
  }
  if (!count_of.empty()) {
    cairn::throw_invalid_input("cairn train", path + " scene", count_of.begin()->first,
                               "has a count but no points in the points file");
  }
  return counts;
}

cairn::DensityMstTrainingScenes prepare(const SceneFile& file, const std::vector<std::size_t>& counts,
                                        cairn::DensityKind kind, int threads) {
  if (file.labels.empty()) {
    return cairn::make_density_mst_training_scenes(file.points, counts, kind, cairn::Euclidean{},
                                                   cairn::Threads{threads});
  }
  return cairn::make_density_mst_training_scenes(file.points, counts, file.labels, kind, cairn::Euclidean{},
                                                 cairn::Threads{threads});
}

nlohmann::json score_json(const cairn::DensityMstTrainingScore& score, std::size_t scene_count) {
  nlohmann::json out{{"mean_count_error", score.mean_count_error},
                     {"exact_count_scenes", score.exact_count_scenes},
                     {"scenes", scene_count}};
  if (!std::isnan(score.mean_adjusted_rand)) out["mean_adjusted_rand"] = score.mean_adjusted_rand;
  return out;
}

void run_train(const TrainCommandOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto kind = cairn::parse_density_kind(o.density, "cairn train");
  if (o.validation.empty() != o.validation_counts.empty()) {
    cairn::throw_invalid_input("cairn train", o.validation.empty() ? "--validation-counts" : "--validation",
                               "needs the other of --validation / --validation-counts");
  }
  cairn::DensityMstTrainingOptions options;
  if (o.objective == "count") {
    options.objective = cairn::DensityMstTrainingObjective::object_count;
  } else if (o.objective == "ari") {
    if (o.label_column.empty()) {
      cairn::throw_invalid_input("cairn train", "--objective", o.objective, "needs --label-column");
    }
    options.objective = cairn::DensityMstTrainingObjective::adjusted_rand;
  } else {
    cairn::throw_invalid_input("cairn train", "--objective", o.objective, "must be count or ari");
  }
  const SceneFile training_file = read_scene_file(o.input, o);
  std::optional<SceneFile> validation_file;
  const auto training_counts = read_counts(o.counts, training_file);
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.scene_output, "--scene-output");
  const auto training = prepare(training_file, training_counts, kind, o.threads);
  std::optional<cairn::DensityMstTrainingScenes> validation;
  std::size_t validation_scenes = 0;
  if (!o.validation.empty()) {
    validation_file = read_scene_file(o.validation, o);
    const SceneFile& file = *validation_file;
    if (file.dimension != training_file.dimension) {
      cairn::throw_invalid_input("cairn train", o.validation + " feature columns", file.dimension,
                                 "must equal the training file's " + std::to_string(training_file.dimension));
    }
    validation = prepare(file, read_counts(o.validation_counts, file), kind, o.threads);
    validation_scenes = file.ids.size();
  }
  const double tree_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  options.seed = o.seed;
  options.max_evaluations = o.max_evaluations;
  options.passes = o.passes;
  options.threads = cairn::Threads{o.threads};
  cairn::cli::Progress progress("evaluation", o.max_evaluations);
  if (progress.active()) {
    options.progress = [&progress](const cairn::DensityMstTrainingProgress& p) {
      progress.update(p.evaluations, "best error " + cairn::detail::format_value(p.best_error));
    };
  }
  const auto train_start = std::chrono::steady_clock::now();
  const auto result = validation ? cairn::train_density_mst(training, *validation, options)
                                 : cairn::train_density_mst(training, options);
  const double train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - train_start).count();
  progress.finish();
  if (!o.output.empty()) cairn::cli::write_density_mst_parameters(o.output, result.parameters);
  if (!o.scene_output.empty()) {
    auto file = cairn::cli::open_output(o.scene_output, "--scene-output");
    cairn::io::CsvWriter w(file);
    w.header({"set", "scene", "expected", "found"});
    for (std::size_t s = 0; s < training_file.ids.size(); ++s) {
      w.row("training", training_file.ids[s], training.expected_counts()[s], result.training.clusters_found[s]);
    }
    if (validation) {
      for (std::size_t s = 0; s < validation_file->ids.size(); ++s) {
        w.row("validation", validation_file->ids[s], validation->expected_counts()[s],
              result.validation->clusters_found[s]);
      }
    }
    w.flush();
    file.commit();
  }

  nlohmann::json summary{
      {"input", o.input},
      {"scenes", training_file.ids.size()},
      {"points", training_file.rows},
      {"dimension", training_file.dimension},
      {"objective", o.objective},
      {"seed", o.seed},
      {"training_error", result.training_error},
      {"training", score_json(result.training, training_file.ids.size())},
      {"parameters", cairn::cli::density_mst_parameters_to_json(result.parameters)},
      {"evaluations", result.evaluations},
      {"iterations", result.iterations},
      {"restarts", result.restarts},
      {"stop", std::string(cairn::to_string(result.stop))},
      {"seconds",
       {{"trees", cairn::cli::seconds_json(tree_seconds)}, {"training", cairn::cli::seconds_json(train_seconds)}}}};
  if (result.validation) summary["validation"] = score_json(*result.validation, validation_scenes);
  if (!o.output.empty()) summary["output"] = o.output;
  cairn::cli::print_json(summary);
}

const cairn::cli::RegisterCommand registration{
    35, [](CLI::App& app) {
      auto o = std::make_shared<TrainCommandOptions>();
      auto* cmd = app.add_subcommand("train",
                                     "Train the density-MST parameters from object counts (Mundhenk et al. "
                                     "2004 §2.3); progress on stderr, a JSON summary on stdout");
      cairn::cli::add_input(cmd, o->input, "CSV of training points, one row per feature, with a scene column");
      cmd->add_option("--scene-column", o->scene_column, "Column holding each row's scene id (name or 0-based number)")
          ->required();
      cmd->add_option("--counts", o->counts, "CSV scene,count: the number of objects in each training scene")
          ->required();
      cmd->add_option("--validation", o->validation, "CSV of validation points (same columns)");
      cmd->add_option("--validation-counts", o->validation_counts, "CSV scene,count for the validation scenes");
      cmd->add_option("--label-column", o->label_column,
                      "Column of object labels (left out of the features): ARI reported, and --objective ari possible");
      cairn::cli::add_exclude(cmd, o->exclude, "Further columns to leave out of the features (they may hold text)");
      cmd->add_option("--density", o->density, "Density policy: inverse_sum (the paper's eq. 1.1) or sum_inverse")
          ->capture_default_str();
      cmd->add_option("--objective", o->objective,
                      "count (mean |clusters - objects|) or ari (1 - mean ARI, needs labels)")
          ->capture_default_str();
      cairn::cli::add_seed(cmd, o->seed, "Seed of the search (results do not depend on the threads)");
      cmd->add_option("--max-evaluations", o->max_evaluations,
                      "Objective evaluations, 1 ... 10000000 (each re-prunes every scene)")
          ->capture_default_str()
          ->check(cairn::cli::count_in("--max-evaluations", 1, cairn::cli::max_evaluations));
      cmd->add_option("--passes", o->passes, "Pruning passes, 1 ... 1000 (not trained)")
          ->capture_default_str()
          ->check(cairn::cli::count_in("--passes", 1, cairn::cli::max_passes));
      cairn::cli::add_threads(cmd, o->threads);
      cairn::cli::add_output(cmd, o->output, "Write the trained parameters as JSON (for cairn cluster --params)");
      cmd->add_option("--scene-output", o->scene_output, "Write CSV set,scene,expected,found (clusters per scene)");
      cmd->callback([o] { run_train(*o); });
    }};

}  // namespace
