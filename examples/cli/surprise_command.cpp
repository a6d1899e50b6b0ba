// `cairn surprise`: surprise-based landmark detection on a series of bag-of-words histograms (Ranganathan & Dellaert,
// "Bayesian surprise and landmark detection": EDCM place models, KL surprise, expected surprise, smoothed maxima),
// `cairn surprise route` to generate a synthetic route with its true boundaries, and the surprise step of `cairn demo`.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/datasets/routes.hpp>
#include <cairn/io.hpp>
#include <cairn/surprise.hpp>

#include "cli_support.hpp"
#include "histogram_csv.hpp"
#include "registry.hpp"

namespace {

using cairn::cli::json_number;
using nlohmann::json;

struct SurpriseCliOptions {
  std::string input, output, plot;
  bool sparse = false;
  std::size_t vocabulary_size = 0;
  std::size_t window = 5;
  std::size_t samples = 100;
  std::uint64_t seed = 0;
  std::string direction = "prior-posterior";
  std::string units = "nats";
  double pseudo_count = 0.0;
  std::size_t min_place = 3;
  double threshold_factor = 1.0;
  int threads = 0;
};

struct RouteCliOptions {
  std::string output, truth;
  std::size_t vocabulary_size = 500, places = 5, visits = 10, tokens = 120;
  double clutter = 0.15;
  std::uint64_t seed = 0;
};

cairn::SurpriseDirection parse_direction(const std::string& text) {
  if (text == "prior-posterior") return cairn::SurpriseDirection::prior_posterior;
  if (text == "posterior-prior") return cairn::SurpriseDirection::posterior_prior;
  cairn::throw_invalid_input("cairn surprise", "--direction", "\"" + text + "\"",
                             "must be prior-posterior or posterior-prior");
}

cairn::SurpriseUnits parse_units(const std::string& text) {
  if (text == "nats") return cairn::SurpriseUnits::nats;
  if (text == "bits") return cairn::SurpriseUnits::bits;
  cairn::throw_invalid_input("cairn surprise", "--units", "\"" + text + "\"", "must be nats or bits");
}

/// OUT.csv: index,surprise,expected,smoothed,landmark (NaN for the first step, which has no prior).
void write_series_csv(const std::string& path, const cairn::LandmarkSeries& series) {
  std::vector<double> index, surprise, expected, smoothed, landmark;
  for (const auto& step : series.steps) {
    index.push_back(static_cast<double>(step.index));
    surprise.push_back(step.surprise);
    expected.push_back(step.expected);
    smoothed.push_back(step.smoothed);
    landmark.push_back(step.is_landmark ? 1.0 : 0.0);
  }
  auto out = cairn::cli::open_output(path);
  cairn::io::write_csv_columns(out, {"index", "surprise", "expected", "smoothed", "landmark"},
                               {index, surprise, expected, smoothed, landmark});
  out.commit();
}

/// The plot of Ranganathan & Dellaert's Figs. 5b and 7b: actual and expected surprise on a log axis, landmarks marked
/// (and the smoothed surprise the decisions use). Values ≤ 0 or not finite cannot sit on a log axis and are skipped.
void write_series_plot(const std::string& path, const cairn::LandmarkSeries& series, std::size_t window,
                       const std::string& units, const std::vector<std::size_t>& boundaries = {}) {
  const auto positive = [&](auto member) {
    std::pair<std::vector<double>, std::vector<double>> xy;
    for (const auto& step : series.steps) {
      const double v = step.*member;
      if (std::isfinite(v) && v > 0) xy.first.push_back(static_cast<double>(step.index)), xy.second.push_back(v);
    }
    return xy;
  };
  cairn::io::SvgPlot plot({.title = "Surprise along the route",
                           .x_label = "measurement",
                           .y_label = "KL divergence (" + units + ", log scale)",
                           .width = 820,
                           .height = 460,
                           .legend_position = cairn::io::LegendPosition::outside_right,
                           .y_log = true});
  const auto actual = positive(&cairn::SurpriseStep::surprise);
  const auto expected = positive(&cairn::SurpriseStep::expected);
  const auto smoothed = positive(&cairn::SurpriseStep::smoothed);
  for (const std::size_t b : boundaries) {
    plot.vertical_line(static_cast<double>(b), {.color = "#BBBBBB", .width = 1, .dashed = true});
  }
  if (!actual.first.empty()) plot.line(actual.first, actual.second, {.label = "actual", .width = 1.0});
  if (!expected.first.empty()) {
    plot.line(expected.first, expected.second, {.label = "expected", .width = 1.2, .dashed = true});
  }
  if (!smoothed.first.empty()) {
    plot.line(smoothed.first, smoothed.second,
              {.label = "smoothed (w = " + std::to_string(window) + ")", .width = 1.2});
  }
  std::vector<double> lx, ly;
  for (const std::size_t l : series.landmarks) {
    const double v = series.steps[l].smoothed;
    if (std::isfinite(v) && v > 0) lx.push_back(static_cast<double>(l)), ly.push_back(v);
  }
  if (!lx.empty()) plot.scatter(lx, ly, {.label = "landmark", .color = "#000000", .radius = 4});
  cairn::cli::write_plot(plot, path);
}

void run_surprise(const SurpriseCliOptions& o) {
  constexpr const char* command = "cairn surprise";
  if (o.input.empty()) cairn::throw_invalid_input(command, "--input", "is required");
  const auto direction = parse_direction(o.direction);
  const auto units = parse_units(o.units);
  const cairn::SparseHistogramSet histograms = cairn::cli::load_histograms(
      o.input, o.sparse ? cairn::cli::HistogramCsvLayout::triples : cairn::cli::HistogramCsvLayout::dense,
      o.vocabulary_size);
  const std::size_t W = histograms.vocabulary_size();
  if (histograms.size() == 0 || W == 0) cairn::throw_invalid_input(command, "--input", "holds no histograms");
  const cairn::EdcmPlaceModel model(W, {.direction = direction, .pseudo_count = o.pseudo_count});
  const cairn::LandmarkDetectorOptions options{.window = o.window,
                                               .samples = o.samples,
                                               .seed = o.seed,
                                               .min_place_measurements = o.min_place,
                                               .threshold_factor = o.threshold_factor,
                                               .units = units,
                                               .threads = o.threads};
  const cairn::LandmarkSeries series = cairn::detect_landmarks(model, histograms, options);
  if (!o.output.empty()) write_series_csv(o.output, series);
  if (!o.plot.empty()) write_series_plot(o.plot, series, o.window, o.units);
  json out;
  out["histograms"] = histograms.size();
  out["vocabulary_size"] = W;
  out["direction"] = o.direction;
  out["units"] = o.units;
  out["window"] = o.window;
  out["samples"] = o.samples;
  out["seed"] = o.seed;
  out["pseudo_count"] = o.pseudo_count;
  out["min_place_measurements"] = o.min_place;
  out["threshold_factor"] = o.threshold_factor;
  out["landmarks"] = series.landmarks;
  out["landmark_count"] = series.landmarks.size();
  cairn::cli::print_json(out);
}

/// A route's histograms as `row,word,count` triples.
void write_route_triples(const std::string& path, const cairn::HistogramRoute& route) {
  auto out = cairn::cli::open_output(path);
  cairn::io::CsvWriter writer(out);
  writer.header({"row", "word", "count"});
  for (Eigen::Index r = 0; r < route.histograms.rows(); ++r) {
    for (Eigen::SparseMatrix<int, Eigen::RowMajor>::InnerIterator it(route.histograms, r); it; ++it) {
      writer.row(static_cast<long long>(r), static_cast<long long>(it.index()), static_cast<long long>(it.value()));
    }
  }
  writer.flush();
  out.commit();
}

/// The per-step truth: step,segment,gateway,boundary.
void write_route_truth(const std::string& path, const cairn::HistogramRoute& route) {
  std::vector<double> step, segment, gateway, boundary(route.segment.size(), 0.0);
  for (std::size_t t = 0; t < route.segment.size(); ++t) {
    step.push_back(static_cast<double>(t));
    segment.push_back(static_cast<double>(route.segment[t]));
    gateway.push_back(route.in_gateway[t] ? 1.0 : 0.0);
  }
  for (const std::size_t b : route.boundaries) boundary[b] = 1.0;
  auto out = cairn::cli::open_output(path, "--truth");
  cairn::io::write_csv_columns(out, {"step", "segment", "gateway", "boundary"}, {step, segment, gateway, boundary});
  out.commit();
}

cairn::HistogramRouteOptions demo_route_options() {
  return {.vocabulary_size = 500,
          .places = 5,
          .visits = 10,
          .min_steps = 12,
          .max_steps = 24,
          .gateway_steps = 2,
          .words_per_place = 60,
          .concentration = 30.0,
          .tokens = 120,
          .clutter = 0.15,
          .seed = 2026};
}

const cairn::cli::RegisterCommand registration{
    40, [](CLI::App& app) {
      auto o = std::make_shared<SurpriseCliOptions>();
      auto r = std::make_shared<RouteCliOptions>();
      auto* cmd =
          app.add_subcommand("surprise",
                             "Landmarks in a series of bag-of-words histograms by Bayesian surprise: EDCM place "
                             "models, KL surprise against the expected surprise (Ranganathan & Dellaert)");
      cairn::cli::add_input(cmd, o->input,
                            "CSV of histograms in route order: one histogram per row, or with --sparse row,word,count "
                            "triples",
                            false);
      cmd->add_flag("--sparse", o->sparse, "--input holds row,word,count triples");
      cmd->add_option("--vocabulary-size", o->vocabulary_size,
                      "W for --sparse input (default: 1 + the largest word index)");
      cmd->add_option("--window", o->window, "Width of the moving average of the surprise (5)");
      cmd->add_option("--samples", o->samples, "Measurements sampled for each expected surprise (100)");
      cairn::cli::add_seed(cmd, o->seed, "Seed of the sampling (results are the same for any thread count)");
      cmd->add_option("--direction", o->direction,
                      "prior-posterior (KL(q||p), Ranganathan & Dellaert) or posterior-prior (Itti & Baldi; needs "
                      "--pseudo-count > 0)");
      cmd->add_option("--pseudo-count", o->pseudo_count, "Extra occurrences of every word in every fit (0)");
      cmd->add_option("--min-place", o->min_place, "Measurements a place needs before a landmark (3)");
      cmd->add_option("--threshold-factor", o->threshold_factor,
                      "A landmark's smoothed surprise must exceed this times the expected surprise (1)");
      cmd->add_option("--units", o->units, "nats or bits");
      cairn::cli::add_threads(cmd, o->threads, "Threads for the expected surprise (0 = all)");
      cairn::cli::add_output(cmd, o->output, "Write index,surprise,expected,smoothed,landmark as CSV");
      cmd->add_option("--plot", o->plot, "Write actual and expected surprise (log scale) with the landmarks as SVG");

      auto* route =
          cmd->add_subcommand("route", "Write a synthetic route of histograms (row,word,count) and its truth");
      cairn::cli::add_output(route, r->output, "CSV of row,word,count triples")->required();
      route->add_option("--truth", r->truth, "CSV of step,segment,gateway,boundary");
      route->add_option("--vocabulary-size", r->vocabulary_size, "W (500)");
      route->add_option("--places", r->places, "Distinct places (5)");
      route->add_option("--visits", r->visits, "Places visited, consecutive ones different (10)");
      route->add_option("--tokens", r->tokens, "Mean histogram length (120)");
      route->add_option("--clutter", r->clutter, "Share of tokens drawn from every word (0.15)");
      cairn::cli::add_seed(route, r->seed, "Seed of the route");
      route->callback([r] {
        auto options = demo_route_options();
        options.vocabulary_size = r->vocabulary_size;
        options.places = r->places;
        options.visits = r->visits;
        options.tokens = r->tokens;
        options.clutter = r->clutter;
        options.seed = r->seed;
        if (options.words_per_place > options.vocabulary_size) options.words_per_place = options.vocabulary_size;
        const auto generated = cairn::make_histogram_route(options);
        write_route_triples(r->output, generated);
        if (!r->truth.empty()) write_route_truth(r->truth, generated);
        cairn::cli::print_json({{"steps", generated.histograms.rows()},
                                {"vocabulary_size", options.vocabulary_size},
                                {"boundaries", generated.boundaries},
                                {"visits", generated.visits}});
      });
      cmd->require_subcommand(0, 1);
      cmd->callback([o, route] {
        if (route->parsed()) return;
        run_surprise(*o);
      });
    }};

const cairn::cli::RegisterDemo demo{
    40, "Surprise: landmarks along a route of bag-of-words histograms (Ranganathan & Dellaert)",
    [](cairn::cli::DemoContext& ctx) {
      const auto route = cairn::make_histogram_route(demo_route_options());
      const std::size_t steps = static_cast<std::size_t>(route.histograms.rows());
      const std::size_t tolerance = 3;
      ctx.out << "route: " << steps << " histograms over W = 500 words, " << route.visits.size()
              << " visits of 5 places, " << route.boundaries.size() << " gateways (true landmarks)\n";
      const auto run = [&](const char* name, cairn::EdcmPlaceOptions model, cairn::LandmarkDetectorOptions options) {
        auto series = cairn::detect_landmarks(cairn::EdcmPlaceModel(500, model), route.histograms, options);
        const auto match = cairn::match_landmarks(series.landmarks, route.boundaries, steps, tolerance);
        ctx.out << name << ": " << series.landmarks.size() << " landmarks; within " << tolerance
                << " steps of a gateway: " << match.true_positives << ", missed: " << match.false_negatives
                << ", false positives: " << match.false_positives << "\n";
        return series;
      };
      (void)run("paper's rule (prior-posterior, threshold 1 x expected, window 5, N = 50)", {},
                {.window = 5, .samples = 50, .seed = 1});
      const cairn::LandmarkDetectorOptions options{.window = 5, .samples = 50, .seed = 1, .threshold_factor = 2};
      const auto series = run("tuned (posterior-prior, pseudo-count 0.2, threshold 2 x expected)",
                              {.direction = cairn::SurpriseDirection::posterior_prior, .pseudo_count = 0.2}, options);
      const std::string csv = cairn::cli::output_path(ctx.output_dir, "surprise.csv");
      const std::string svg = cairn::cli::output_path(ctx.output_dir, "surprise.svg");
      const std::string triples = cairn::cli::output_path(ctx.output_dir, "surprise_route.csv");
      write_series_csv(csv, series);
      write_series_plot(svg, series, options.window, "nats", route.boundaries);
      write_route_triples(triples, route);
      ctx.out << "series: " << csv << ", plot: " << svg << ", route: " << triples << " (cairn surprise --input "
              << triples << " --sparse)\n";
    }};

}  // namespace
