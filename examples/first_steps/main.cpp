// First steps with cairn from C++: cluster the points of a CSV file with the density-MST clusterer, then evaluate
// a score column against a label column with the ROC tools — the two things `cairn cluster` and `cairn roc` do.
// Usage: example_first_steps [POINTS.csv] [SCORES.csv SCORE_COLUMN LABEL_COLUMN]
// (defaults: the bundled examples/data/scene_1.csv, and roc_discrepancy.csv with discrepancy_mm and obstacle).
#include <cairn/cairn.hpp>
#include <cairn/io.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#ifndef CAIRN_SOURCE_DIR  // the build defines it; elsewhere, run from the source tree
#define CAIRN_SOURCE_DIR "."
#endif

int main(int argc, char** argv) try {
  const std::string data = CAIRN_SOURCE_DIR "/examples/data/";
  const std::string points_csv = argc > 1 ? argv[1] : data + "scene_1.csv";
  const std::string scores_csv = argc > 4 ? argv[2] : data + "roc_discrepancy.csv";
  const std::string score_column = argc > 4 ? argv[3] : "discrepancy_mm";
  const std::string label_column = argc > 4 ? argv[4] : "obstacle";

  // 1. Cluster: every column is a coordinate (a header row is detected); the clusterer takes the table's
  //    row-major matrix as it is, one point per row.
  const cairn::io::CsvTable points = cairn::io::read_csv(points_csv);
  cairn::DensityMstClusterer clusterer;  // default parameters
  const auto& clustering = clusterer.fit(points.matrix());
  const auto name = [](const std::string& path) { return std::filesystem::path(path).filename().string(); };
  std::printf("%s: %zu points in %zu dimensions -> %zu clusters\n", name(points_csv).c_str(), points.rows, points.cols,
              clustering.cluster_count);
  for (std::size_t k = 0; k < clustering.cluster_count; ++k) {
    std::printf("  cluster %zu: %zu points\n", k, clustering.clusters[k].size);
  }

  // 2. Evaluate a score: labels 0/1 (or -1/+1); higher scores mean positive unless told otherwise.
  const cairn::io::CsvTable table = cairn::io::read_csv(scores_csv);
  const auto scores = table.column_values(table.column(score_column));
  const auto labels = table.column_values(table.column(label_column));
  const cairn::RocSummary roc = cairn::roc_summary(scores, cairn::binary_labels(labels, 1.0), {.delta = 0.5});
  std::printf("%s: %zu positive, %zu negative samples\n", name(scores_csv).c_str(), roc.positives, roc.negatives);
  std::printf("  AUC %.4f, 95%% CI [%.4f, %.4f] (DeLong)\n", roc.auc, roc.delong_ci->lower, roc.delong_ci->upper);
  std::printf("  cost-optimal threshold (FP + 0.5 FN): %s > %g: recall %.3f, fall-out %.3f\n", score_column.c_str(),
              roc.best.threshold, roc.best.recall, roc.best.fall_out);
  return 0;
} catch (const std::exception& e) {
  // Bad input (a missing file, a non-numeric cell, one class only) arrives here with a message that names the
  // function, the argument and the value.
  std::fprintf(stderr, "example_first_steps: %s\n", e.what());
  return 2;
}
