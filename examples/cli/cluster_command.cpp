// `cairn tree` and `cairn cluster`: the density tree and the density-MST clusterer of Mundhenk et al. 2004 on a
// CSV file of points (one row per point), and the clusterer's part of `cairn demo` on the bundled scenes.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/cluster/density_mst.hpp>
#include <cairn/cluster/density_mst_clusterer.hpp>
#include <cairn/core/error.hpp>
#include <cairn/io.hpp>
#include <cairn/measure/pair_counting.hpp>

#include "cli_support.hpp"
#include "density_mst_json.hpp"
#include "registry.hpp"

namespace {

using Matrix = cairn::io::CsvTable::RowMajorMatrix;
using FloatMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The precision of the tree's distances: double (default) or float (the table converted once; the float kernels).
enum class Precision { single, double_precision };

Precision parse_precision(const std::string& text, const std::string& command) {
  if (text == "double") return Precision::double_precision;
  if (text == "float") return Precision::single;
  cairn::throw_invalid_input(command, "--precision", "\"" + text + "\"", "must be float or double");
}

const char* to_string(Precision precision) { return precision == Precision::single ? "float" : "double"; }

/// The density tree of `x` under Euclidean distance with the density `kind`, in `precision`. With float the table
/// is converted to float first; a value beyond float's range is an error naming its point and coordinate.
cairn::DensityTree build_tree(const Matrix& x, cairn::DensityKind kind, Precision precision, int threads,
                              const std::string& command) {
  const cairn::DensityTreeOptions options{.threads = {threads}};
  if (precision == Precision::double_precision) return cairn::make_density_tree(x, kind, cairn::Euclidean{}, options);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      if (std::abs(x(i, k)) > static_cast<double>(std::numeric_limits<float>::max())) {
        cairn::throw_invalid_input(command, "points[" + std::to_string(i) + "][" + std::to_string(k) + "]", x(i, k),
                                   "does not fit in float (--precision float)");
      }
    }
  }
  const FloatMatrix xf = x.cast<float>();
  return cairn::make_density_tree(xf, kind, cairn::Euclidean{}, options);
}

/// The point matrix of a table: every column except those named in `exclude` (names or 0-based numbers).
Matrix feature_matrix(const cairn::io::CsvTable& table, const std::vector<std::string>& exclude) {
  const std::vector<std::size_t> excluded = cairn::cli::column_indices(table, exclude, "--exclude");
  if (excluded.empty()) return table.matrix();
  return table.columns_except(excluded);
}

std::string format_fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Writes CSV to `path`, or to stdout when `path` is empty.
template <class Write>
void write_csv_to(const std::string& path, Write&& write) {
  auto file = cairn::cli::open_output(path.empty() ? std::string("-") : path);
  cairn::io::CsvWriter writer(file);
  write(writer);
  writer.flush();
  file.commit();
}

/// The first two coordinates coloured by label, with the tree's edges: kept edges dark, cut edges dashed.
/// One-dimensional points are drawn on the line y = 0.
void plot_clustering(const std::string& path, const Matrix& x, const cairn::DensityTree& tree,
                     const cairn::DensityMstClustering& clustering, std::string title, std::string x_label,
                     std::string y_label) {
  const std::size_t n = static_cast<std::size_t>(x.rows());
  std::vector<double> px(n), py(n);
  for (std::size_t i = 0; i < n; ++i) {
    px[i] = x(static_cast<Eigen::Index>(i), 0);
    py[i] = x.cols() > 1 ? x(static_cast<Eigen::Index>(i), 1) : 0.0;
  }
  std::vector<double> kx0, ky0, kx1, ky1, cx0, cy0, cx1, cy1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = tree.parent[i];
    if (p == cairn::DensityTree::no_parent) continue;
    const bool cut = clustering.cut_pass[i] != 0;
    (cut ? cx0 : kx0).push_back(px[i]);
    (cut ? cy0 : ky0).push_back(py[i]);
    (cut ? cx1 : kx1).push_back(px[p]);
    (cut ? cy1 : ky1).push_back(py[p]);
  }
  cairn::io::SvgPlot plot({.title = std::move(title),
                           .x_label = std::move(x_label),
                           .y_label = std::move(y_label),
                           .width = 720,
                           .height = 540});
  if (!kx0.empty()) plot.segments(kx0, ky0, kx1, ky1, {.label = "tree edge", .color = "#999999", .width = 0.8});
  if (!cx0.empty()) {
    plot.segments(cx0, cy0, cx1, cy1, {.label = "cut edge", .color = "#cc4444", .width = 0.8, .dashed = true});
  }
  plot.scatter_groups(px, py, clustering.labels, "cluster ");
  cairn::cli::write_plot(plot, path);
}

struct TreeOptions {
  std::string input;
  std::vector<std::string> exclude;
  std::string density = "inverse_sum";
  std::string precision = "double";
  std::string output;
  int threads = 0;
};

void run_tree(const TreeOptions& o) {
  const auto kind = cairn::parse_density_kind(o.density, "cairn tree");
  const auto precision = parse_precision(o.precision, "cairn tree");
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  const auto table = cairn::cli::load_table(o.input, csv, cairn::cli::named_columns(o.exclude, "--exclude"));
  cairn::cli::check_output_path(o.output, "--output");
  const Matrix x = feature_matrix(table, o.exclude);
  const auto tree = build_tree(x, kind, precision, o.threads, "cairn tree");
  write_csv_to(o.output, [&](cairn::io::CsvWriter& w) {
    w.header({"index", "density", "parent", "edge_length", "subtree_size"});
    for (std::size_t i = 0; i < tree.size(); ++i) {
      const long long parent =
          tree.parent[i] == cairn::DensityTree::no_parent ? -1 : static_cast<long long>(tree.parent[i]);
      w.row(i, tree.density[i], parent, tree.edge_length[i], tree.subtree_size[i]);
    }
  });
}

struct ClusterOptions {
  std::string input;
  std::vector<std::string> exclude;
  std::string params;
  std::string C1, K1, L1, C2, K2, L2, min_members, density;
  std::string precision = "double";
  int passes = 2;
  CLI::Option* passes_option = nullptr;
  std::string output;
  std::string plot;
  int threads = 0;
  bool standardize = false;
  std::string truth;
  std::string preset = "default";
};

cairn::DensityMstParameters cluster_parameters(const ClusterOptions& o) {
  cairn::DensityMstParameters p;
  if (o.preset == "paper") {
    p = cairn::DensityMstParameters::paper();
  } else if (o.preset != "default") {
    cairn::throw_invalid_input(cairn::cli::command(), "--preset",
                               "\"" + cairn::cli::escape_for_message(o.preset) + "\"",
                               "must be default or paper" + cairn::cli::did_you_mean(o.preset, {"default", "paper"}));
  }
  if (!o.params.empty()) p = cairn::cli::read_density_mst_parameters(o.params, p);
  const auto set = [](const std::string& text, double& target, const char* flag) {
    if (!text.empty()) target = cairn::cli::parse_double_or_inf(text, flag);
  };
  set(o.C1, p.C1, "--C1");
  set(o.K1, p.K1, "--K1");
  set(o.L1, p.L1, "--L1");
  set(o.C2, p.C2, "--C2");
  set(o.K2, p.K2, "--K2");
  set(o.L2, p.L2, "--L2");
  set(o.min_members, p.min_members, "--min-members");
  if (o.passes_option != nullptr && o.passes_option->count() > 0) p.passes = o.passes;
  if (!o.density.empty()) p.density = cairn::parse_density_kind(o.density, "cairn cluster");
  cairn::validate(p, "cairn cluster");
  return p;
}

/// Z-scores every column of `x` in place (population standard deviation, as scikit-learn's StandardScaler); a
/// constant column becomes 0. Returns the names of the constant columns.
std::vector<std::size_t> standardize_columns(Matrix& x) {
  std::vector<std::size_t> constant;
  const double n = static_cast<double>(x.rows());
  for (Eigen::Index k = 0; k < x.cols(); ++k) {
    const double mean = x.col(k).sum() / n;
    const double variance = (x.col(k).array() - mean).square().sum() / n;
    const double sd = std::sqrt(variance);
    if (!(sd > 0.0) || !std::isfinite(sd)) {
      x.col(k).setZero();
      constant.push_back(static_cast<std::size_t>(k));
    } else {
      x.col(k) = (x.col(k).array() - mean) / sd;
    }
  }
  return constant;
}

void run_cluster(const ClusterOptions& o) {
  const auto p = cluster_parameters(o);
  const auto precision = parse_precision(o.precision, "cairn cluster");
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  std::vector<std::string> exclude = o.exclude;
  if (!o.truth.empty()) {
    csv.text_columns = {o.truth};  // labels may be words
    exclude.push_back(o.truth);
  }
  auto named = cairn::cli::named_columns(o.exclude, "--exclude");
  named.push_back({o.truth, "--truth"});
  const auto table = cairn::cli::load_table(o.input, csv, named);
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.plot, "--plot");
  std::vector<std::size_t> truth;
  if (!o.truth.empty()) truth = cairn::cli::label_codes(table, cairn::cli::column_index(table, o.truth, "--truth"));
  Matrix x = feature_matrix(table, exclude);
  std::vector<std::size_t> constant;
  if (o.standardize) constant = standardize_columns(x);
  const auto start = std::chrono::steady_clock::now();
  const auto tree = build_tree(x, p.density, precision, o.threads, "cairn cluster");
  const double tree_seconds = seconds_since(start);
  const auto prune_start = std::chrono::steady_clock::now();
  auto clustering = cairn::prune(tree, p);
  const double prune_seconds = seconds_since(prune_start);
  cairn::summarize(clustering, x);

  write_csv_to(o.output, [&](cairn::io::CsvWriter& w) {
    w.header({"index", "label"});
    for (std::size_t i = 0; i < clustering.labels.size(); ++i) w.row(i, clustering.labels[i]);
  });
  if (!o.plot.empty()) {
    std::vector<std::string> names;
    const auto excluded = cairn::cli::column_indices(table, exclude, "--exclude");
    for (std::size_t c = 0; c < table.cols; ++c) {
      if (std::find(excluded.begin(), excluded.end(), c) == excluded.end()) names.push_back(table.names[c]);
    }
    plot_clustering(
        o.plot, x, tree, clustering,
        std::to_string(clustering.cluster_count) + " clusters: " + std::filesystem::path(o.input).filename().string(),
        names.empty() ? "" : names[0], names.size() > 1 ? names[1] : "");
  }

  nlohmann::json sizes = nlohmann::json::array(), roots = nlohmann::json::array();
  for (const auto& c : clustering.clusters) {
    sizes.push_back(c.size);
    roots.push_back(c.root);
  }
  nlohmann::json summary{{"input", o.input},
                         {"points", x.rows()},
                         {"dimension", x.cols()},
                         {"clusters", clustering.cluster_count},
                         {"sizes", sizes},
                         {"roots", roots},
                         {"passes_run", clustering.passes_run},
                         {"precision", to_string(precision)},
                         {"parameters", cairn::cli::density_mst_parameters_to_json(p)},
                         {"standardized", o.standardize},
                         {"preset", o.preset},
                         {"seconds",
                          {{"tree", cairn::cli::seconds_json(tree_seconds)},
                           {"prune", cairn::cli::seconds_json(prune_seconds)},
                           {"total", cairn::cli::seconds_json(tree_seconds + prune_seconds)}}}};
  if (o.standardize && !constant.empty()) summary["constant_columns"] = constant;
  if (!o.truth.empty()) {
    summary["truth"] = {
        {"column", o.truth},
        {"classes", *std::max_element(truth.begin(), truth.end()) + 1},
        {"adjusted_rand_index", cairn::cli::json_number(cairn::adjusted_rand_index(truth, clustering.labels))}};
  }
  // With the labels on stdout, the summary goes to stderr so that the CSV stays clean.
  cairn::cli::print_summary(summary, cairn::cli::is_stdout(o.output));
}

const cairn::cli::RegisterCommand registration{
    30, [](CLI::App& app) {
      {
        auto o = std::make_shared<TreeOptions>();
        auto* cmd = app.add_subcommand("tree",
                                       "Density tree (Mundhenk et al. 2004): each point's density, parent (nearest "
                                       "denser point), edge length and subtree size");
        cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
        cairn::cli::add_exclude(cmd, o->exclude);
        cmd->add_option("--density", o->density, "Density policy: inverse_sum (the paper's eq. 1.1) or sum_inverse")
            ->capture_default_str();
        cmd->add_option("--precision", o->precision,
                        "Precision of the tree's distances: double, or float (the table converted to float; faster)")
            ->capture_default_str();
        cairn::cli::add_output(cmd, o->output,
                               "CSV file index,density,parent,edge_length,subtree_size (default: standard output)");
        cairn::cli::add_threads(cmd, o->threads,
                                "Threads for the O(n^2) passes (0 = all; results do not depend on it)");
        cmd->callback([o] { run_tree(*o); });
      }
      {
        auto o = std::make_shared<ClusterOptions>();
        auto* cmd = app.add_subcommand("cluster",
                                       "Density-MST clustering (Mundhenk et al. 2004): prune the density tree "
                                       "into clusters; writes index,label and a JSON summary");
        cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
        cairn::cli::add_exclude(cmd, o->exclude);
        cmd->add_option("--params", o->params,
                        "Parameters JSON (keys C1 K1 L1 C2 K2 L2 min_members passes density), "
                        "e.g. from cairn train --output; flags override it");
        cmd->add_option("--C1", o->C1, "Pass 1 soft length: cut when l - mean > C1 * sd (default 1.5)");
        cmd->add_option("--K1", o->K1, "Pass 1 soft size: new cluster needs >= mean_D + K1 * sd_D members (default 1)");
        cmd->add_option("--L1", o->L1, "Pass 1 hard length: always cut longer edges (default inf)");
        cmd->add_option("--C2", o->C2, "Pass 2+ soft length, per pass-1 cluster (default 4)");
        cmd->add_option("--K2", o->K2, "Pass 2+ soft size (default 0.5)");
        cmd->add_option("--L2", o->L2, "Pass 2+ hard length (default inf)");
        cmd->add_option("--min-members", o->min_members, "Minimum members of a soft cut's new cluster (default 10)");
        o->passes_option = cmd->add_option("--passes", o->passes, "Pruning passes, 1 ... 1000 (default 2)")
                               ->check(cairn::cli::count_in("--passes", 1, cairn::cli::max_passes));
        cmd->add_option("--density", o->density, "Density policy: inverse_sum (default) or sum_inverse");
        cmd->add_option("--precision", o->precision,
                        "Precision of the tree's distances: double, or float (the table converted to float; faster)")
            ->capture_default_str();
        cairn::cli::add_output(cmd, o->output,
                               "CSV file index,label (default: standard output, the JSON summary then on stderr)");
        cmd->add_option("--plot", o->plot,
                        "SVG file: the first two coordinates coloured by label, with the tree's edges");
        cairn::cli::add_threads(cmd, o->threads, "Threads for the tree (0 = all; results do not depend on it)");
        cmd->add_flag("--standardize", o->standardize,
                      "Z-score every used column (subtract its mean, divide by its standard deviation) first");
        cmd->add_option("--truth", o->truth,
                        "Label column (numbers or text) to score the clusters against: the summary gets its adjusted "
                        "Rand index; the column is not a feature");
        cmd->add_option("--preset", o->preset,
                        "default (the library's defaults) or paper (the values of Mundhenk et al. 2004); flags and "
                        "--params override it")
            ->capture_default_str();
        cmd->callback([o] { run_cluster(*o); });
      }
    }};

/// `cairn demo`: cluster the bundled scenes (examples/data/scene_*.csv, counts in scene_counts.csv) with the
/// default parameters and compare the clusters found with the objects in each scene.
const cairn::cli::RegisterDemo demo{
    30, "Density-MST clusterer (Mundhenk et al. 2004)", [](cairn::cli::DemoContext& ctx) {
      const auto counts = cairn::cli::load_table((ctx.data_dir / "scene_counts.csv").string());
      const auto scene_ids = counts.column_values(counts.column("scene"));
      const auto objects = counts.column_values(counts.column("count"));
      const cairn::DensityMstParameters p;
      ctx.out << "Defaults C1=" << p.C1 << " K1=" << p.K1 << " C2=" << p.C2 << " K2=" << p.K2
              << " min_members=" << p.min_members << " passes=" << p.passes << " (L1 = L2 = inf)\n";
      double total_error = 0;
      for (std::size_t s = 0; s < scene_ids.size(); ++s) {
        const std::string name = "scene_" + std::to_string(static_cast<long long>(scene_ids[s]));
        const auto table = cairn::cli::load_table((ctx.data_dir / (name + ".csv")).string());
        const Matrix x = table.matrix();
        const auto start = std::chrono::steady_clock::now();
        cairn::DensityMstClusterer clusterer(p);
        const auto& c = clusterer.fit(x, {.threads = {1}});
        const double ms = 1e3 * seconds_since(start);
        const auto one_pass =
            cairn::prune(clusterer.tree(), {.C1 = p.C1, .K1 = p.K1, .min_members = p.min_members, .passes = 1});
        std::ostringstream sizes;
        for (const auto& cluster : c.clusters) sizes << (sizes.tellp() > 0 ? " " : "") << cluster.size;
        ctx.out << name << ": " << x.rows() << " points x " << x.cols() << " dims, " << objects[s] << " objects, "
                << c.cluster_count << " clusters found (" << one_pass.cluster_count << " after pass 1), sizes "
                << sizes.str() << ", " << format_fixed(ms, 2) << " ms\n";
        total_error += std::abs(static_cast<double>(c.cluster_count) - objects[s]);
        const std::string svg = cairn::cli::output_path(ctx.output_dir, "cluster_" + name + ".svg");
        plot_clustering(svg, x, clusterer.tree(), c,
                        name + ": " + std::to_string(c.cluster_count) + " clusters, " +
                            std::to_string(static_cast<long long>(objects[s])) + " objects",
                        table.names[0], table.names[1]);
      }
      ctx.out << "mean |clusters - objects| = " << format_fixed(total_error / static_cast<double>(scene_ids.size()), 2)
              << "; plots: " << cairn::cli::output_path(ctx.output_dir, "cluster_scene_*.svg") << "\n";
    }};

}  // namespace
