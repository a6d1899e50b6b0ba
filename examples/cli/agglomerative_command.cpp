// `cairn agglomerative`: hierarchical clustering with single, complete, average or Ward linkage on a CSV file of
// points; the dendrogram in SciPy's linkage layout, flat clusters by a height threshold or a cluster count, a
// dendrogram SVG; and its step of `cairn demo` on the bundled scene.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <cairn/cluster/agglomerative.hpp>
#include <cairn/core/error.hpp>
#include <cairn/io.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;

struct AgglomerativeCliOptions {
  std::string input, linkage = "single", dendrogram, output, plot;
  std::vector<std::string> exclude;
  std::optional<double> threshold;
  std::optional<std::size_t> clusters;
  int threads = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The dendrogram as U-shaped links: leaves in SciPy's dendrogram order (a depth-first walk, smaller child id
/// first) at x = 0, 1, …, each merge at its height over the mean position of its two children; the cut height as
/// a dashed line when given.
void plot_dendrogram(const std::string& path, const cairn::Dendrogram& d, std::optional<double> cut,
                     std::string title) {
  const std::size_t n = d.points;
  std::vector<double> x(2 * n - 1, 0.0), y(2 * n - 1, 0.0);
  std::size_t next = 0;
  std::vector<std::size_t> stack{2 * n - 2};
  while (!stack.empty()) {  // pre-order: leaves numbered left to right
    const std::size_t id = stack.back();
    stack.pop_back();
    if (id < n) {
      x[id] = static_cast<double>(next++);
      continue;
    }
    stack.push_back(d.merges[id - n].b);
    stack.push_back(d.merges[id - n].a);
  }
  std::vector<double> x0, y0, x1, y1;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    const auto& m = d.merges[r];
    const std::size_t id = n + r;
    x[id] = 0.5 * (x[m.a] + x[m.b]);
    y[id] = m.height;
    for (const std::size_t c : {m.a, m.b}) {  // the two legs
      x0.push_back(x[c]);
      y0.push_back(y[c]);
      x1.push_back(x[c]);
      y1.push_back(m.height);
    }
    x0.push_back(x[m.a]);  // the bar
    y0.push_back(m.height);
    x1.push_back(x[m.b]);
    y1.push_back(m.height);
  }
  cairn::io::SvgPlot plot({.title = std::move(title),
                           .x_label = "points (dendrogram order)",
                           .y_label = "merge height",
                           .width = 900,
                           .height = 540,
                           .grid = false});
  plot.segments(x0, y0, x1, y1, {.label = "merge", .color = "#0072B2", .width = n > 2000 ? 0.3 : 1.0});
  if (cut) plot.horizontal_line(*cut, {.label = "cut", .color = "#cc4444", .width = 1.0, .dashed = true});
  cairn::cli::write_plot(plot, path);
}

void run_agglomerative(const AgglomerativeCliOptions& o) {
  constexpr const char* command = "cairn agglomerative";
  if (o.threshold.has_value() == o.clusters.has_value()) {
    cairn::throw_invalid_input(command, "--threshold/--clusters", "give exactly one of them");
  }
  const auto linkage = cairn::parse_linkage(o.linkage);
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  const auto table = cairn::cli::load_table(o.input, csv, cairn::cli::named_columns(o.exclude, "--exclude"));
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.dendrogram, "--dendrogram");
  cairn::cli::check_output_path(o.plot, "--plot");
  const auto excluded = cairn::cli::column_indices(table, o.exclude, "--exclude");
  const Matrix x = excluded.empty() ? table.matrix() : table.columns_except(excluded);
  if (o.clusters && (*o.clusters == 0 || *o.clusters > static_cast<std::size_t>(x.rows()))) {
    cairn::throw_invalid_input(command, "--clusters", *o.clusters,
                               "must be in 1 ... " + std::to_string(x.rows()) + " (the number of points)");
  }
  const auto start = std::chrono::steady_clock::now();
  const auto d = cairn::agglomerative(x, {linkage, {o.threads}});
  const double seconds = seconds_since(start);
  const auto labels = o.threshold ? cairn::cut_at_height(d, *o.threshold) : cairn::cut_into_clusters(d, *o.clusters);
  std::size_t k = 0;
  for (const auto l : labels) k = std::max(k, l + 1);
  if (!o.dendrogram.empty()) {
    auto file = cairn::cli::open_output(o.dendrogram, "--dendrogram");
    cairn::io::CsvWriter w(file);
    w.header({"a", "b", "height", "size"});
    for (const auto& m : d.merges) w.row(m.a, m.b, m.height, m.size);
    w.flush();
    file.commit();
  }
  if (!o.output.empty()) {
    auto file = cairn::cli::open_output(o.output);
    cairn::io::CsvWriter w(file);
    w.header({"index", "label"});
    for (std::size_t i = 0; i < labels.size(); ++i) w.row(i, labels[i]);
    w.flush();
    file.commit();
  }
  std::optional<double> cut = o.threshold;
  if (!cut && d.points >= 2 && *o.clusters >= 2) {  // between the last kept and the first undone merge
    const std::size_t kept = d.points - *o.clusters;
    cut = kept == 0 ? d.merges[0].height / 2 : 0.5 * (d.merges[kept - 1].height + d.merges[kept].height);
  }
  if (!o.plot.empty() && d.points >= 2) {
    plot_dendrogram(o.plot, d, cut,
                    std::string(cairn::linkage_name(linkage)) + " linkage: " + std::to_string(k) + " clusters");
  }
  nlohmann::json sizes = nlohmann::json::array();
  std::vector<std::size_t> count(k, 0);
  for (const auto l : labels) ++count[l];
  for (const auto c : count) sizes.push_back(c);
  nlohmann::json summary{{"input", o.input},
                         {"points", x.rows()},
                         {"dimension", x.cols()},
                         {"linkage", o.linkage},
                         {"clusters", k},
                         {"sizes", sizes},
                         {"seconds", cairn::cli::seconds_json(seconds)}};
  if (o.threshold) summary["threshold"] = *o.threshold;
  if (!d.merges.empty()) summary["highest_merge"] = d.merges.back().height;
  // With the labels on stdout (--output -), the summary goes to stderr so that the CSV stays clean.
  cairn::cli::print_summary(summary, o.output == "-");
}

const cairn::cli::RegisterCommand registration{
    41, [](CLI::App& app) {
      auto o = std::make_shared<AgglomerativeCliOptions>();
      auto* cmd = app.add_subcommand(
          "agglomerative",
          "Hierarchical clustering (single, complete, average, Ward linkage) as SciPy's linkage; flat clusters by "
          "--threshold or --clusters; prints a JSON summary");
      cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
      cairn::cli::add_exclude(cmd, o->exclude);
      cmd->add_option("--linkage", o->linkage, "single, complete, average or ward")->capture_default_str();
      cmd->add_option("--threshold", o->threshold,
                      "Keep every merge at height <= T (SciPy's fcluster criterion 'distance')");
      cmd->add_option("--clusters", o->clusters, "Exactly K clusters: undo the last K - 1 merges");
      cmd->add_option("--dendrogram", o->dendrogram, "CSV file a,b,height,size (SciPy's linkage matrix)");
      cairn::cli::add_output(cmd, o->output, "CSV file index,label");
      cmd->add_option("--plot", o->plot, "SVG file: the dendrogram, with the cut");
      cairn::cli::add_threads(cmd, o->threads, "Threads for the distances (0 = all; results do not depend on it)");
      cmd->callback([o] { run_agglomerative(*o); });
    }};

/// `cairn demo`: average linkage on the image positions of the bundled scene 1, cut into as many clusters as the
/// scene has objects.
const cairn::cli::RegisterDemo demo{
    41, "Agglomerative clustering (average linkage)", [](cairn::cli::DemoContext& ctx) {
      const auto counts = cairn::cli::load_table((ctx.data_dir / "scene_counts.csv").string());
      const auto objects =
          static_cast<std::size_t>(counts.column_values(counts.column("count"))[0]);  // scene 1 is the first row
      const auto table = cairn::cli::load_table((ctx.data_dir / "scene_1.csv").string());
      const Matrix x = table.matrix().leftCols(2);
      const auto d = cairn::agglomerative(x, {cairn::Linkage::average, {1}});
      const auto labels = cairn::cut_into_clusters(d, objects);
      std::vector<std::size_t> sizes(objects, 0);
      for (const auto l : labels) ++sizes[l];
      ctx.out << "scene_1 (x, y): " << x.rows() << " points, average linkage, highest merge " << d.merges.back().height
              << ", cut into " << objects << " clusters of sizes";
      for (const auto s : sizes) ctx.out << " " << s;
      const std::size_t kept = d.points - objects;
      const double cut = 0.5 * (d.merges[kept - 1].height + d.merges[kept].height);
      const std::string svg = cairn::cli::output_path(ctx.output_dir, "dendrogram_scene_1.svg");
      plot_dendrogram(svg, d, cut, "scene_1: average linkage, " + std::to_string(objects) + " clusters");
      ctx.out << "\nplot: " << svg << "\n";
    }};

}  // namespace
