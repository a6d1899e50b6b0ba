// Clustering salient-point features into objects, and training the clusterer from object counts only
// (Mundhenk et al. 2004 §2.3): 80 synthetic training scenes and 83 darker validation scenes from another
// viewpoint, the seven parameters trained on the training counts, then the training and validation error.
//
//   example_density_mst_train [--seed N] [--density inverse_sum|sum_inverse] [--no-spatial] [--write-csv DIR]
//
// --write-csv DIR also writes the scenes as CSV (scene,object,f0..f41[,x,y]) with their counts (scene,count), the
// input of `cairn train --input DIR/train_points.csv --scene-column scene --counts DIR/train_counts.csv ...`.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <cairn/cluster.hpp>
#include <cairn/datasets.hpp>
#include <cairn/measure.hpp>
#include <cairn/cluster/density_mst_training.hpp>
#include <cairn/io/csv.hpp>

namespace {

void write_scenes(const std::filesystem::path& directory, const std::string& name,
                  const std::vector<cairn::SyntheticScene>& scenes) {
  std::ofstream points_file(directory / (name + "_points.csv"));
  cairn::io::CsvWriter points(points_file);
  std::vector<std::string> header{"scene", "object"};
  const auto columns = static_cast<std::size_t>(scenes.front().points.cols());
  for (std::size_t c = 0; c < cairn::scene_feature_dimension; ++c)
    header.push_back(std::string("f").append(std::to_string(c)));
  if (columns > cairn::scene_feature_dimension) {
    header.emplace_back("x");
    header.emplace_back("y");
  }
  points.header(header);
  std::ofstream counts_file(directory / (name + "_counts.csv"));
  cairn::io::CsvWriter counts(counts_file);
  counts.header({"scene", "count"});
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const auto& scene = scenes[s];
    for (Eigen::Index i = 0; i < scene.points.rows(); ++i) {
      points.field(s).field(scene.labels[static_cast<std::size_t>(i)]);
      for (Eigen::Index c = 0; c < scene.points.cols(); ++c) points.field(scene.points(i, c));
      points.end_row();
    }
    counts.row(s, scene.object_count());
  }
}

void print_score(const char* name, const cairn::DensityMstTrainingScore& score, std::size_t scenes) {
  std::cout << std::left << std::setw(11) << name << " mean |clusters - objects| = " << std::fixed
            << std::setprecision(3) << score.mean_count_error << ", exact count in " << score.exact_count_scenes << "/"
            << scenes << " scenes, mean ARI = " << score.mean_adjusted_rand << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 7;
  cairn::DensityKind density = cairn::DensityKind::inverse_sum;
  bool spatial = true;
  std::string csv_directory;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--seed" && a + 1 < argc) {
      seed = std::strtoull(argv[++a], nullptr, 10);
    } else if (arg == "--density" && a + 1 < argc) {
      density = cairn::parse_density_kind(argv[++a]);
    } else if (arg == "--no-spatial") {
      spatial = false;
    } else if (arg == "--write-csv" && a + 1 < argc) {
      csv_directory = argv[++a];
    } else {
      std::cerr << "usage: " << argv[0] << " [--seed N] [--density inverse_sum|sum_inverse] [--no-spatial] "
                << "[--write-csv DIR]\n";
      return 2;
    }
  }

  // The scenes: 1–8 objects from a catalogue of 8, 300 features each, 42 feature dimensions (+ x, y).
  const auto catalogue = cairn::ObjectCatalogue::paper_like();
  cairn::SceneOptions options;
  options.spatial = spatial;
  const auto training_scenes = cairn::generate_scenes(catalogue, 80, options, 2004);
  options.condition = cairn::validation_condition;  // darker, other viewpoint
  const auto validation_scenes = cairn::generate_scenes(catalogue, 83, options, 2005);
  if (!csv_directory.empty()) {
    std::filesystem::create_directories(csv_directory);
    write_scenes(csv_directory, "train", training_scenes);
    write_scenes(csv_directory, "validation", validation_scenes);
    std::cout << "wrote " << csv_directory << "/{train,validation}_{points,counts}.csv\n";
  }

  // One density tree per scene, built once; training only re-prunes them.
  const auto start = std::chrono::steady_clock::now();
  const auto training = cairn::make_density_mst_training_scenes(training_scenes, density);
  const auto validation = cairn::make_density_mst_training_scenes(validation_scenes, density);
  const double tree_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << training.size() << " training and " << validation.size() << " validation scenes ("
            << training_scenes.front().points.cols() << " dims, density " << cairn::to_string(density) << "), trees in "
            << std::setprecision(3) << tree_seconds << " s\n";

  // Train from the counts alone (the labels are only used to report ARI).
  cairn::DensityMstTrainingOptions train_options;
  train_options.seed = seed;
  train_options.progress = [](const cairn::DensityMstTrainingProgress& p) {
    if (p.iteration % 100 == 0) {
      std::cout << "  iteration " << p.iteration << ": " << p.evaluations << " evaluations, best error " << p.best_error
                << "\n";
    }
  };
  const auto train_start = std::chrono::steady_clock::now();
  const auto result = cairn::train_density_mst(training, validation, train_options);
  const double train_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - train_start).count();
  const auto& p = result.parameters;
  std::cout << "trained in " << train_seconds << " s (" << result.evaluations << " evaluations, " << result.restarts
            << " Nelder-Mead runs)\n"
            << "  C1 = " << p.C1 << ", K1 = " << p.K1 << ", L1 = " << p.L1 << ", C2 = " << p.C2 << ", K2 = " << p.K2
            << ", L2 = " << p.L2 << ", min_members = " << p.min_members << "\n";
  print_score("training", result.training, training.size());
  print_score("validation", *result.validation, validation.size());

  // What happened to each validation object (a cluster is a part of an object when it holds >= 20 % of it).
  cairn::SegmentationCounts outcomes;
  for (std::size_t s = 0; s < validation.size(); ++s) {
    const auto clustering = cairn::prune(validation.trees()[s], p);
    outcomes += cairn::count_segmentation_outcomes(validation_scenes[s].labels, clustering.labels);
  }
  std::cout << "validation objects: " << outcomes.total() << ", segmented exactly " << outcomes.exact
            << ", split in two " << outcomes.split_in_two << ", merged " << outcomes.merged
            << ", split in three or more " << outcomes.split_in_three_or_more
            << " (the paper: 125 / 40 / 54 / 4 of 223)\n";
  return 0;
}
