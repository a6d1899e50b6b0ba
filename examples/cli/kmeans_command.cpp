// `cairn kmeans` and `cairn choose-k`: k-means (Lloyd 1982; Hamerly 2010; k-means++ of Arthur & Vassilvitskii 2007)
// on a CSV file of points, and the choice of K by the Calinski–Harabasz index with the silhouette and Davies–Bouldin
// indices beside it (Peng & Bhanu's rule: the highest Calinski–Harabasz index); and their step of `cairn demo`.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <cairn/cluster/choose_k.hpp>
#include <cairn/cluster/kmeans.hpp>
#include <cairn/core/error.hpp>
#include <cairn/io.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;
using cairn::cli::json_number;

/// The point matrix of a table: every column except those named in `exclude` (names or 0-based numbers).
Matrix points_of(const cairn::io::CsvTable& table, const std::vector<std::string>& exclude) {
  const auto excluded = cairn::cli::column_indices(table, exclude, "--exclude");
  if (excluded.empty()) return table.matrix();
  return table.columns_except(excluded);
}

cairn::KMeansAlgorithm parse_algorithm(const std::string& text) {
  if (text == "lloyd") return cairn::KMeansAlgorithm::lloyd;
  if (text == "hamerly") return cairn::KMeansAlgorithm::hamerly;
  cairn::throw_invalid_input("cairn kmeans", "--algorithm", "\"" + text + "\"", "must be lloyd or hamerly");
}

const char* algorithm_name(cairn::KMeansAlgorithm algorithm) {
  return algorithm == cairn::KMeansAlgorithm::lloyd ? "lloyd" : "hamerly";
}

nlohmann::json centres_json(const cairn::KMeansCentres& centres) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index c = 0; c < centres.rows(); ++c) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < centres.cols(); ++j) row.push_back(json_number(centres(c, j)));
    rows.push_back(row);
  }
  return rows;
}

/// The first two coordinates coloured by cluster, the centres as crosses. One-dimensional points on y = 0.
void plot_kmeans(const std::string& path, const Matrix& x, const cairn::KMeansResult& r, std::string title,
                 std::string x_label, std::string y_label) {
  const auto n = static_cast<std::size_t>(x.rows());
  std::vector<double> px(n), py(n);
  for (std::size_t i = 0; i < n; ++i) {
    px[i] = x(static_cast<Eigen::Index>(i), 0);
    py[i] = x.cols() > 1 ? x(static_cast<Eigen::Index>(i), 1) : 0.0;
  }
  cairn::io::SvgPlot plot({.title = std::move(title),
                           .x_label = std::move(x_label),
                           .y_label = std::move(y_label),
                           .width = 720,
                           .height = 540});
  plot.scatter_groups(px, py, r.labels, "cluster ");
  for (Eigen::Index c = 0; c < r.centres.rows(); ++c) {
    plot.marker(r.centres(c, 0), r.centres.cols() > 1 ? r.centres(c, 1) : 0.0, c == 0 ? "centres" : "",
                {.color = "black", .radius = 5.0});
  }
  cairn::cli::write_plot(plot, path);
}

/// Column names left after --exclude, for the plot's axes.
std::vector<std::string> kept_names(const cairn::io::CsvTable& table, const std::vector<std::string>& exclude) {
  const auto excluded = cairn::cli::column_indices(table, exclude, "--exclude");
  std::vector<std::string> names;
  for (std::size_t c = 0; c < table.cols; ++c) {
    if (std::find(excluded.begin(), excluded.end(), c) == excluded.end()) names.push_back(table.names[c]);
  }
  return names;
}

struct KMeansCliOptions {
  std::string input, init = "k-means++", output, plot, algorithm = "hamerly";
  std::vector<std::string> exclude;
  std::size_t k = 0;
  std::size_t restarts = 1;
  std::size_t max_iterations = 300;
  double tolerance = 1e-4;
  std::uint64_t seed = 0;
  int threads = 0;
  CLI::Option* k_option = nullptr;
};

/// The points file with the --exclude columns skipped unread (they may hold text).
cairn::io::CsvTable load_points(const std::string& input, const std::vector<std::string>& exclude) {
  cairn::io::CsvOptions csv;
  csv.skipped_columns = exclude;
  return cairn::cli::load_table(input, csv, cairn::cli::named_columns(exclude, "--exclude"));
}

void run_kmeans(const KMeansCliOptions& o) {
  const auto table = load_points(o.input, o.exclude);
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.plot, "--plot");
  const Matrix x = points_of(table, o.exclude);
  const cairn::KMeansOptions options{.max_iterations = o.max_iterations,
                                     .tolerance = o.tolerance,
                                     .restarts = o.restarts,
                                     .algorithm = parse_algorithm(o.algorithm),
                                     .seed = o.seed,
                                     .threads = {o.threads}};
  cairn::KMeansResult r;
  if (o.init == "k-means++") {
    if (o.k_option->count() == 0) {
      cairn::throw_invalid_input("cairn kmeans", "--k", "is required with --init k-means++");
    }
    r = cairn::kmeans(x, o.k, options);
  } else {
    const auto centres_table = cairn::cli::load_table(o.init);
    const Matrix centres = centres_table.matrix();
    if (o.k_option->count() > 0 && static_cast<std::size_t>(centres.rows()) != o.k) {
      cairn::throw_invalid_input(
          "cairn kmeans", "--k", o.k,
          "must equal the rows of --init \"" + o.init + "\" = " + std::to_string(centres.rows()));
    }
    r = cairn::kmeans(x, centres, options);
  }
  {
    auto file = cairn::cli::open_output(cairn::cli::is_stdout(o.output) ? std::string("-") : o.output, "--output");
    cairn::io::CsvWriter writer(file);
    writer.header({"index", "label"});
    for (std::size_t i = 0; i < r.labels.size(); ++i) writer.row(i, r.labels[i]);
    writer.flush();
    file.commit();
  }
  if (!o.plot.empty()) {
    const auto names = kept_names(table, o.exclude);
    plot_kmeans(
        o.plot, x, r,
        "k-means, k = " + std::to_string(r.centres.rows()) + ": " + std::filesystem::path(o.input).filename().string(),
        names.empty() ? "" : names[0], names.size() > 1 ? names[1] : "");
  }
  std::vector<std::size_t> sizes(static_cast<std::size_t>(r.centres.rows()), 0);
  for (const auto label : r.labels) ++sizes[label];
  const nlohmann::json summary{{"input", o.input},
                               {"points", x.rows()},
                               {"dimension", x.cols()},
                               {"k", r.centres.rows()},
                               {"init", o.init},
                               {"algorithm", algorithm_name(r.algorithm)},
                               {"inertia", json_number(r.inertia)},
                               {"iterations", r.iterations},
                               {"converged", r.converged},
                               {"restart", r.restart},
                               {"sizes", sizes},
                               {"centres", centres_json(r.centres)}};
  // With the labels on stdout, the summary goes to stderr so that the CSV stays clean.
  cairn::cli::print_summary(summary, cairn::cli::is_stdout(o.output));
}

struct ChooseKCliOptions {
  std::string input;
  std::vector<std::string> exclude;
  std::size_t k_min = 2, k_max = 10, restarts = 1;
  std::uint64_t seed = 0;
  bool no_silhouette = false;
  int threads = 0;
};

nlohmann::json choose_k_json(const cairn::ChooseKResult& r) {
  nlohmann::json scores = nlohmann::json::array();
  for (const auto& s : r.scores) {
    scores.push_back({{"k", s.k},
                      {"clusters", s.clusters},
                      {"inertia", json_number(s.inertia)},
                      {"calinski_harabasz", json_number(s.calinski_harabasz)},
                      {"silhouette", json_number(s.silhouette)},
                      {"davies_bouldin", json_number(s.davies_bouldin)}});
  }
  return {{"scores", scores}, {"chosen_k", r.chosen_k}, {"rule", "highest calinski_harabasz"}};
}

void run_choose_k(const ChooseKCliOptions& o) {
  const auto table = load_points(o.input, o.exclude);
  const Matrix x = points_of(table, o.exclude);
  const auto r = cairn::choose_k(x, {.k_min = o.k_min,
                                     .k_max = o.k_max,
                                     .kmeans = {.restarts = o.restarts, .seed = o.seed, .threads = {o.threads}},
                                     .silhouette = !o.no_silhouette});
  nlohmann::json summary = choose_k_json(r);
  summary["input"] = o.input;
  summary["points"] = x.rows();
  summary["dimension"] = x.cols();
  cairn::cli::print_json(summary);
}

const cairn::cli::RegisterCommand registration{
    40, [](CLI::App& app) {
      {
        auto o = std::make_shared<KMeansCliOptions>();
        auto* cmd = app.add_subcommand(
            "kmeans",
            "k-means clustering (k-means++ or given centres; Lloyd or Hamerly): writes index,label and a "
            "JSON summary with inertia, iterations, converged, centres");
        cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
        cairn::cli::add_exclude(cmd, o->exclude);
        o->k_option =
            cmd->add_option("--k", o->k, "Number of clusters (required with k-means++; with CENTRES.csv, its rows)");
        cmd->add_option("--init", o->init, "k-means++, or a CSV of initial centres (one row per centre)")
            ->capture_default_str();
        cmd->add_option("--restarts", o->restarts, "k-means++ runs; the least inertia wins")->capture_default_str();
        cmd->add_option("--max-iterations", o->max_iterations, "Iterations per run at most")->capture_default_str();
        cmd->add_option("--tolerance", o->tolerance,
                        "Stop when the squared centre shifts sum to <= T x the mean feature variance (0: only when "
                        "no label changes)")
            ->capture_default_str();
        cmd->add_option("--algorithm", o->algorithm, "lloyd or hamerly (the same labels; hamerly skips distances)")
            ->capture_default_str();
        cairn::cli::add_seed(cmd, o->seed, "Seed of the k-means++ draws");
        cairn::cli::add_output(cmd, o->output,
                               "CSV file index,label (default: standard output, the JSON summary then on stderr)");
        cmd->add_option("--plot", o->plot, "SVG file: the first two coordinates coloured by cluster, with the centres");
        cairn::cli::add_threads(cmd, o->threads);
        cmd->callback([o] { run_kmeans(*o); });
      }
      {
        auto o = std::make_shared<ChooseKCliOptions>();
        auto* cmd = app.add_subcommand("choose-k",
                                       "k-means for K = k-min ... k-max, scored by the Calinski-Harabasz, silhouette "
                                       "and Davies-Bouldin indices; the chosen K has the highest Calinski-Harabasz");
        cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
        cairn::cli::add_exclude(cmd, o->exclude);
        cmd->add_option("--k-min", o->k_min, "Smallest K (>= 2)")->capture_default_str();
        cmd->add_option("--k-max", o->k_max, "Largest K (<= points - 1)")->capture_default_str();
        cmd->add_option("--restarts", o->restarts, "k-means++ runs per K")->capture_default_str();
        cairn::cli::add_seed(cmd, o->seed, "Seed of the k-means++ draws (the same for every K)");
        cmd->add_flag("--no-silhouette", o->no_silhouette, "Skip the O(n^2) silhouette");
        cairn::cli::add_threads(cmd, o->threads);
        cmd->callback([o] { run_choose_k(*o); });
      }
    }};

/// `cairn demo`: choose K on the bundled scene_1 (two objects) and cluster it with k-means.
const cairn::cli::RegisterDemo demo{
    40, "k-means and choosing K (Calinski-Harabasz)", [](cairn::cli::DemoContext& ctx) {
      const auto table = cairn::cli::load_table((ctx.data_dir / "scene_1.csv").string());
      const Matrix x = table.matrix();
      const auto choice = cairn::choose_k(x, {.k_min = 2, .k_max = 6, .kmeans = {.restarts = 4, .seed = 1}});
      ctx.out << "scene_1: " << x.rows() << " points x " << x.cols() << " dims (2 objects)\n";
      for (const auto& s : choice.scores) {
        ctx.out << "  K = " << s.k << ": Calinski-Harabasz " << s.calinski_harabasz << ", silhouette " << s.silhouette
                << ", Davies-Bouldin " << s.davies_bouldin << "\n";
      }
      const auto& r = choice.clustering;
      ctx.out << "chosen K = " << choice.chosen_k << " (highest Calinski-Harabasz); k-means inertia " << r.inertia
              << " after " << r.iterations << " iterations" << (r.converged ? "" : " (not converged)") << "\n";
      const std::string svg = cairn::cli::output_path(ctx.output_dir, "kmeans_scene_1.svg");
      plot_kmeans(svg, x, r, "scene_1: k-means, K = " + std::to_string(choice.chosen_k), table.names[0],
                  table.names[1]);
      ctx.out << "plot: " << svg << "\n";
    }};

}  // namespace
