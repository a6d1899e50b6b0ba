// `cairn reduce`: PCA or FastICA (Hyvärinen 1999) of a CSV file of points (one row per point) to C components —
// the reduction Mundhenk et al. 2004 (§2.1) apply to 42 saliency features before clustering — and its step of
// `cairn demo` on a bundled scene.
// GCC 12 with -march=native on AVX-512 reports a false -Wmaybe-uninitialized inside Eigen 3.4's GEMM packing
// (gemm_pack_rhs, _mm512_extractf64x4_pd), instantiated by the FastICA/PCA products; the warning is in Eigen.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/core/error.hpp>
#include <cairn/io.hpp>
#include <cairn/reduce.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using cairn::cli::json_number;
using nlohmann::json;
using Matrix = cairn::io::CsvTable::RowMajorMatrix;

struct ReduceCliOptions {
  std::string input, output, model, method = "pca", algorithm = "symmetric", contrast = "logcosh";
  std::vector<std::string> exclude;
  std::size_t components = 0;
  bool whiten = false;
  std::uint64_t seed = 0;
  double alpha = 1.0;
  std::size_t max_iterations = 200;
  double tolerance = 1e-4;
  int threads = 0;
};

constexpr const char* command = "cairn reduce";

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(json_number(m(i, k)));
    rows.push_back(row);
  }
  return rows;
}

json vector_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(json_number(v(k)));
  return out;
}

cairn::IcaAlgorithm parse_algorithm(const std::string& text) {
  if (text == "symmetric" || text == "parallel") return cairn::IcaAlgorithm::symmetric;
  if (text == "deflation") return cairn::IcaAlgorithm::deflation;
  cairn::throw_invalid_input(command, "--algorithm", "\"" + text + "\"", "must be symmetric or deflation");
}

cairn::IcaContrast parse_contrast(const std::string& text) {
  if (text == "logcosh") return cairn::IcaContrast::logcosh;
  if (text == "exp") return cairn::IcaContrast::exp;
  if (text == "cube") return cairn::IcaContrast::cube;
  cairn::throw_invalid_input(command, "--contrast", "\"" + text + "\"", "must be logcosh, exp or cube");
}

void write_rows(const std::string& path, const Eigen::MatrixXd& y, const std::string& prefix) {
  std::vector<std::string> names;
  for (Eigen::Index k = 0; k < y.cols(); ++k) names.push_back(prefix + std::to_string(k + 1));
  if (path.empty() || path == "-") {
    cairn::io::write_csv(std::cout, names, y);
    return;
  }
  auto out = cairn::cli::open_output(path);
  cairn::io::write_csv(out, names, y);
  out.commit();
}

void write_model(const std::string& path, const json& model) {
  if (path.empty()) return;
  auto out = cairn::cli::open_output(path, "--model");
  out << model.dump(2) << '\n';
  out.commit();
}

void run_reduce(const ReduceCliOptions& o) {
  if (o.method != "pca" && o.method != "ica")
    cairn::throw_invalid_input(command, "--method", "\"" + o.method + "\"", "must be pca or ica");
  cairn::io::CsvOptions csv;
  csv.skipped_columns = o.exclude;  // excluded columns may hold text: they are not read
  const auto table = cairn::cli::load_table(o.input, csv, cairn::cli::named_columns(o.exclude, "--exclude"));
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.model, "--model");
  const auto excluded = cairn::cli::column_indices(table, o.exclude, "--exclude");
  const Matrix x = excluded.empty() ? Matrix(table.matrix()) : table.columns_except(excluded);
  json summary{{"method", o.method}, {"samples", x.rows()}, {"dimension", x.cols()}};
  json model{{"method", o.method}};
  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixXd y;
  if (o.method == "pca") {
    const auto pca = cairn::fit_pca(x, {.components = o.components, .whiten = o.whiten});
    y = pca.transform(x);
    summary["components"] = pca.component_count();
    summary["iterations"] = 0;  // PCA is direct: one eigen-decomposition
    summary["converged"] = true;
    summary["whiten"] = o.whiten;
    summary["explained_variance"] = vector_json(pca.explained_variance);
    summary["explained_variance_ratio"] = vector_json(pca.explained_variance_ratio);
    summary["total_explained_variance_ratio"] = json_number(pca.explained_variance_ratio.sum());
    model["whiten"] = o.whiten;
    model["mean"] = vector_json(pca.mean.transpose());
    model["components"] = matrix_json(pca.components);
    model["explained_variance"] = vector_json(pca.explained_variance);
    model["singular_values"] = vector_json(pca.singular_values);
  } else {
    if (o.whiten) {
      cairn::throw_invalid_input(command, "--whiten",
                                 "applies to --method pca only (FastICA always whitens by PCA first; its sources "
                                 "have unit variance)");
    }
    cairn::FastIcaOptions options;
    options.components = o.components;
    options.algorithm = parse_algorithm(o.algorithm);
    options.contrast = parse_contrast(o.contrast);
    options.alpha = o.alpha;
    options.max_iterations = o.max_iterations;
    options.tolerance = o.tolerance;
    options.seed = o.seed;
    options.threads = cairn::Threads{o.threads};
    const auto ica = cairn::fit_fastica(x, options);
    y = ica.transform(x);
    summary["components"] = ica.component_count();
    summary["iterations"] = ica.iterations;
    summary["converged"] = ica.converged;
    summary["last_change"] = json_number(ica.last_change);
    summary["algorithm"] = o.algorithm == "parallel" ? "symmetric" : o.algorithm;
    summary["contrast"] = o.contrast;
    summary["seed"] = o.seed;
    model["mean"] = vector_json(ica.mean.transpose());
    model["components"] = matrix_json(ica.components);
    model["mixing"] = matrix_json(ica.mixing);
    model["whitening"] = matrix_json(ica.whitening);
    model["unmixing"] = matrix_json(ica.unmixing);
    if (!ica.converged) {
      std::cerr << "cairn reduce: warning: FastICA stopped at --max-iterations " << o.max_iterations
                << " without converging (last change " << ica.last_change << " >= --tolerance " << o.tolerance << ")\n";
    }
  }
  summary["seconds"] =
      cairn::cli::seconds_json(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  write_rows(o.output, y, o.method == "pca" ? "pc" : "ic");
  write_model(o.model, model);
  // With the rows on stdout, the summary goes to stderr so that the CSV stays clean.
  cairn::cli::print_summary(summary, cairn::cli::is_stdout(o.output));
}

const cairn::cli::RegisterCommand registration{
    50, [](CLI::App& app) {
      auto o = std::make_shared<ReduceCliOptions>();
      auto* cmd = app.add_subcommand("reduce",
                                     "Feature reduction: PCA, or FastICA (Hyvarinen 1999) after PCA whitening, to C "
                                     "components; writes the transformed rows and a JSON summary");
      cairn::cli::add_input(cmd, o->input, "CSV of points, one row per point (header optional)");
      cairn::cli::add_exclude(cmd, o->exclude);
      cmd->add_option("--method", o->method, "pca or ica")->capture_default_str();
      cmd->add_option("--components", o->components, "Number of components C (0 = min(n, d))")->capture_default_str();
      cmd->add_flag("--whiten", o->whiten, "PCA: scale every component to unit variance");
      cairn::cli::add_seed(cmd, o->seed, "ICA: seed of the initial unmixing matrix");
      cmd->add_option("--algorithm", o->algorithm, "ICA: symmetric (all at once) or deflation (one by one)")
          ->capture_default_str();
      cmd->add_option("--contrast", o->contrast, "ICA: logcosh, exp or cube")->capture_default_str();
      cmd->add_option("--alpha", o->alpha, "ICA: alpha of the logcosh contrast, in [1, 2]")->capture_default_str();
      cmd->add_option("--max-iterations", o->max_iterations, "ICA: iteration limit")->capture_default_str();
      cmd->add_option("--tolerance", o->tolerance, "ICA: convergence tolerance")->capture_default_str();
      cairn::cli::add_threads(cmd, o->threads, "ICA: threads (0 = all; results do not depend on it)");
      cairn::cli::add_output(cmd, o->output,
                             "CSV of the transformed rows pc1..pcC or ic1..icC (default: standard output, the JSON "
                             "summary then on stderr)");
      cmd->add_option("--model", o->model, "JSON file of the model: mean and matrices");
      cmd->callback([o] { run_reduce(*o); });
    }};

/// `cairn demo`: the 12 feature columns of a bundled scene reduced to 4 independent components and to 4 principal
/// components.
const cairn::cli::RegisterDemo demo{
    50, "Feature reduction: PCA and FastICA (Hyvarinen 1999; Mundhenk et al. 2004, §2.1)",
    [](cairn::cli::DemoContext& ctx) {
      const auto table = cairn::cli::load_table((ctx.data_dir / "scene_1.csv").string());
      const std::vector<std::size_t> spatial{0, 1};
      const Matrix x = table.columns_except(spatial);
      const auto pca = cairn::fit_pca(x, {.components = 4});
      ctx.out << "scene_1: " << x.rows() << " points x " << x.cols() << " features\n";
      std::ostringstream ratios;
      for (Eigen::Index k = 0; k < pca.component_count(); ++k)
        ratios << (k ? " " : "") << std::round(1000.0 * pca.explained_variance_ratio(k)) / 10.0 << "%";
      ctx.out << "PCA, 4 components: explained variance " << ratios.str() << " (total "
              << std::round(1000.0 * pca.explained_variance_ratio.sum()) / 10.0 << "%)\n";
      const auto start = std::chrono::steady_clock::now();
      const auto ica = cairn::fit_fastica(x, {.components = 4, .seed = 1});
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ctx.out << "FastICA, 4 components (symmetric, logcosh, seed 1): "
              << (ica.converged ? "converged" : "NOT converged") << " in " << ica.iterations << " iterations, "
              << std::round(ms * 100.0) / 100.0 << " ms\n";
      const Eigen::MatrixXd s = ica.transform(x);
      const std::string path = cairn::cli::output_path(ctx.output_dir, "reduce_scene_1_ica.csv");
      auto out = cairn::cli::open_output(path);
      cairn::io::write_csv(out, {"ic1", "ic2", "ic3", "ic4"}, s);
      out.commit();
      ctx.out << "sources: " << path
              << " (cairn reduce --input scene_1.csv --exclude x,y --method ica --components 4)\n";
    }};

}  // namespace
