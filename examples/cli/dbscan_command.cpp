// `cairn dbscan`: DBSCAN (Ester, Kriegel, Sander and Xu 1996) on a CSV file of points, labelled as scikit-learn
// labels them; and its step of `cairn demo` on the bundled scene.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <cairn/cluster/dbscan.hpp>
#include <cairn/core/error.hpp>
#include <cairn/io.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;

struct DbscanCliOptions {
  std::string input, output, plot;
  std::vector<std::string> exclude;
  double epsilon = 0.5;
  std::size_t min_points = 5;
  int threads = 0;
};

Matrix points_of(const cairn::io::CsvTable& table, const std::vector<std::string>& exclude) {
  const auto excluded = cairn::cli::column_indices(table, exclude, "--exclude");
  return excluded.empty() ? table.matrix() : table.columns_except(excluded);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// index,label rows, noise as −1 (scikit-learn's convention).
void write_labels(std::ostream& out, const std::vector<cairn::cluster_label>& labels) {
  cairn::io::CsvWriter writer(out);
  writer.header({"index", "label"});
  for (std::size_t i = 0; i < labels.size(); ++i) {
    writer.row(i, cairn::is_noise(labels[i]) ? -1LL : static_cast<long long>(labels[i]));
  }
  writer.flush();
}

/// The first two coordinates (one-dimensional points on y = 0), clusters coloured, noise as small grey dots.
void plot_dbscan(const std::string& path, const Matrix& x, const cairn::DbscanResult& r, std::string title,
                 std::string x_label, std::string y_label) {
  std::vector<double> cx, cy, nx, ny;
  std::vector<std::size_t> group;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double px = x(i, 0), py = x.cols() > 1 ? x(i, 1) : 0.0;
    const auto label = r.labels[static_cast<std::size_t>(i)];
    if (cairn::is_noise(label)) {
      nx.push_back(px);
      ny.push_back(py);
    } else {
      cx.push_back(px);
      cy.push_back(py);
      group.push_back(label);
    }
  }
  cairn::io::SvgPlot plot({.title = std::move(title),
                           .x_label = std::move(x_label),
                           .y_label = std::move(y_label),
                           .width = 720,
                           .height = 540});
  if (!nx.empty()) plot.scatter(nx, ny, {.label = "noise", .color = "#aaaaaa", .radius = 1.5});
  if (!cx.empty()) plot.scatter_groups(cx, cy, group, "cluster ");
  cairn::cli::write_plot(plot, path);
}

nlohmann::json summary_json(const DbscanCliOptions& o, const Matrix& x, const cairn::DbscanResult& r, double seconds) {
  nlohmann::json sizes = nlohmann::json::array();
  std::vector<std::size_t> count(r.clusters, 0);
  for (const auto label : r.labels) {
    if (!cairn::is_noise(label)) ++count[label];
  }
  for (const auto c : count) sizes.push_back(c);
  return {{"input", o.input},
          {"points", x.rows()},
          {"dimension", x.cols()},
          {"eps", o.epsilon},
          {"min_points", o.min_points},
          {"clusters", r.clusters},
          {"noise", r.noise},
          {"core_points", r.core_points},
          {"sizes", sizes},
          {"seconds", cairn::cli::seconds_json(seconds)}};
}

void run_dbscan(const DbscanCliOptions& o) {
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  const auto table = cairn::cli::load_table(o.input, csv, cairn::cli::named_columns(o.exclude, "--exclude"));
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.plot, "--plot");
  const Matrix x = points_of(table, o.exclude);
  const auto start = std::chrono::steady_clock::now();
  const auto r = cairn::dbscan(x, {o.epsilon, o.min_points, {o.threads}});
  const double seconds = seconds_since(start);
  if (!o.output.empty()) {
    auto file = cairn::cli::open_output(o.output);
    write_labels(file, r.labels);
    file.commit();
  }
  if (!o.plot.empty()) {
    plot_dbscan(o.plot, x, r,
                "DBSCAN eps = " + std::to_string(o.epsilon) + ", min_points = " + std::to_string(o.min_points) + ": " +
                    std::to_string(r.clusters) + " clusters, " + std::to_string(r.noise) + " noise",
                table.names.empty() ? "" : table.names[0], table.names.size() > 1 ? table.names[1] : "");
  }
  // With the labels on stdout (--output -), the summary goes to stderr so that the CSV stays clean.
  cairn::cli::print_summary(summary_json(o, x, r, seconds), o.output == "-");
}

const cairn::cli::RegisterCommand registration{
    40, [](CLI::App& app) {
      auto o = std::make_shared<DbscanCliOptions>();
      auto* cmd = app.add_subcommand("dbscan",
                                     "DBSCAN (Ester et al. 1996): clusters of core points, border points and noise "
                                     "(labels as scikit-learn's); prints a JSON summary");
      cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
      cairn::cli::add_exclude(cmd, o->exclude);
      cmd->add_option("--eps", o->epsilon, "Neighbourhood radius: Euclidean distance <= eps (>= 0)")
          ->required()
          ->capture_default_str();
      cmd->add_option("--min-points", o->min_points,
                      "Core point: at least this many points within eps, itself included (>= 1)")
          ->required()
          ->capture_default_str();
      cairn::cli::add_output(cmd, o->output, "CSV file index,label (noise = -1)");
      cmd->add_option("--plot", o->plot, "SVG file: the first two coordinates coloured by cluster, noise in grey");
      cairn::cli::add_threads(cmd, o->threads);
      cmd->callback([o] { run_dbscan(*o); });
    }};

/// `cairn demo`: DBSCAN on the first two columns (the image position) of the bundled scene 1.
const cairn::cli::RegisterDemo demo{
    40, "DBSCAN (Ester et al. 1996)", [](cairn::cli::DemoContext& ctx) {
      const auto table = cairn::cli::load_table((ctx.data_dir / "scene_1.csv").string());
      const Matrix all = table.matrix();
      const Matrix x = all.leftCols(2);
      const cairn::DbscanOptions options{0.4, 8, {1}};
      const auto r = cairn::dbscan(x, options);
      ctx.out << "scene_1 (x, y): " << x.rows() << " points, eps = " << options.epsilon
              << ", min_points = " << options.min_points << ": " << r.clusters << " clusters, " << r.noise << " noise, "
              << r.core_points << " core points\n";
      const std::string svg = cairn::cli::output_path(ctx.output_dir, "dbscan_scene_1.svg");
      plot_dbscan(svg, x, r, "scene_1: DBSCAN, " + std::to_string(r.clusters) + " clusters", table.names[0],
                  table.names[1]);
      ctx.out << "plot: " << svg << "\n";
    }};

}  // namespace
