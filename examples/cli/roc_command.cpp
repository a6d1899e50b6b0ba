// `cairn roc` and `cairn roc compare`: ROC/AUC analysis of a score column against a label column as Bonin-Font,
// Ortiz & Oliver (2010, "A visual navigation strategy based on inverse perspective transformation", §6.1–6.2,
// eqs. 17–18, Table 1) evaluate their obstacle classifier: AUC with its uncertainty, the cost-optimal β of
// FP + δ·FN, per-zone refinement; and the ROC step of `cairn demo` on the bundled synthetic discrepancy data.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <cairn/io.hpp>
#include <cairn/roc.hpp>

#include "cli_support.hpp"
#include "registry.hpp"

namespace {

using cairn::cli::json_number;
using nlohmann::json;

struct RocCliOptions {
  std::string input, score, label, weight, zone, output, plot;
  double positive = 1.0;
  bool positive_given = false;
  bool lower_is_positive = false;
  double delta = 0.5;
  double max_fpr = 1.0;
  bool max_fpr_given = false;
  std::size_t bootstrap = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> reject;  // ZONE:LO:HI
};

struct CompareCliOptions {
  std::string input, score, score2, label, plot;
  double positive = 1.0;
  bool positive_given = false;
  bool lower_is_positive = false;
};

cairn::ScoreDirection direction_of(bool lower_is_positive) {
  return lower_is_positive ? cairn::ScoreDirection::lower_is_positive : cairn::ScoreDirection::higher_is_positive;
}

void require_option(const std::string& value, const char* command, const char* option) {
  if (value.empty()) cairn::throw_invalid_input(command, option, "is required");
}

/// Calls run(labels) with the label column as the library should see it: numeric 0/1 (or −1/+1) by default,
/// or "equal to --positive" when that option was given.
template <class Run>
void with_labels(const std::vector<double>& labels, bool positive_given, double positive, Run&& run) {
  for (std::size_t i = 0; !positive_given && i < labels.size(); ++i) {
    const double v = labels[i];
    if (v != 0.0 && v != 1.0 && v != -1.0) {
      cairn::throw_invalid_input("cairn roc", "--label row " + std::to_string(i + 1), v,
                                 "labels must be 0/1 (or -1/+1); name the positive value with --positive VALUE");
    }
  }
  if (positive_given) {
    run(cairn::binary_labels(labels, positive));
  } else {
    run(labels);
  }
}

std::vector<long long> zone_ids(const std::vector<double>& column, const std::string& name) {
  std::vector<long long> ids(column.size());
  for (std::size_t i = 0; i < column.size(); ++i) {
    const double z = column[i];
    if (!(std::isfinite(z) && z == std::trunc(z) && std::fabs(z) < 9.0e15)) {
      cairn::throw_invalid_input("cairn roc", "--zone column \"" + name + "\" row " + std::to_string(i + 1), z,
                                 "zone ids must be integers");
    }
    ids[i] = static_cast<long long>(z);
  }
  return ids;
}

/// "--reject 1:20:85" → zone 1, band [20, 85].
cairn::ZoneRule parse_reject(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ':');) parts.push_back(part);
  if (parts.size() != 3) cairn::throw_invalid_input("cairn roc", "--reject", "\"" + text + "\"", "must be ZONE:LO:HI");
  cairn::ZoneRule rule;
  try {
    std::size_t used = 0;
    rule.zone = std::stoll(parts[0], &used);
    if (used != parts[0].size()) throw std::invalid_argument("zone");
  } catch (const std::exception&) {
    cairn::throw_invalid_input("cairn roc", "--reject", "\"" + text + "\"", "ZONE must be an integer");
  }
  rule.reject = cairn::RejectBand{cairn::cli::parse_double_or_inf(parts[1], "--reject LO"),
                                  cairn::cli::parse_double_or_inf(parts[2], "--reject HI")};
  return rule;
}

/// A count for JSON: an integer when it is one (unweighted data), else the sum of weights as it is.
json count_json(double value) {
  if (value == std::trunc(value) && std::fabs(value) < 9.0e15) return static_cast<long long>(value);
  return value;
}

json confusion_json(const cairn::Confusion& c) {
  return {{"tp", count_json(c.true_positives)},
          {"fp", count_json(c.false_positives)},
          {"tn", count_json(c.true_negatives)},
          {"fn", count_json(c.false_negatives)}};
}

json zone_row_json(const cairn::ZoneRow& r, bool overall) {
  json row;
  if (!overall) row["zone"] = r.zone;
  row["n"] = count_json(r.samples);
  row["positives"] = count_json(r.positives);
  row["negatives"] = count_json(r.negatives);
  row["auc"] = json_number(r.auc);
  row["fp_over_n"] = json_number(r.fp_over_n);
  row["fall_out"] = json_number(r.fall_out);
  row["recall"] = json_number(r.recall);
  if (!overall) row["beta"] = json_number(r.beta);
  row["fp_after_filter_over_n"] = json_number(r.fp_after_filter_over_n);
  row["fall_out_refined"] = json_number(r.fall_out_refined);
  row["recall_refined"] = json_number(r.recall_refined);
  row["unclassified"] = count_json(r.unclassified_positives + r.unclassified_negatives);
  row["single"] = confusion_json(r.single);
  row["refined"] = confusion_json(r.refined);
  return row;
}

/// One curve for the plot: its vertices and the legend text.
struct PlotCurve {
  const cairn::RocCurve* curve;
  std::string label;
};

std::string short_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

void write_plot(const std::string& path, const std::vector<PlotCurve>& curves, const cairn::ThresholdChoice* chosen,
                double delta) {
  cairn::io::SvgPlot plot({.title = "ROC curve",
                           .x_label = "fall-out (false positive rate)",
                           .y_label = "recall (true positive rate)",
                           .width = 560,
                           .height = 520,
                           .x_range = std::pair{0.0, 1.0},
                           .y_range = std::pair{0.0, 1.0},
                           .legend_position = cairn::io::LegendPosition::bottom_right});
  const std::vector<double> diagonal{0.0, 1.0};
  plot.line(diagonal, diagonal, {.label = "chance", .color = "#999999", .dashed = true});
  for (const auto& c : curves) plot.line(c.curve->fall_out, c.curve->recall, {.label = c.label});
  if (chosen != nullptr) {
    std::string label = "beta = ";
    label += short_number(chosen->threshold);
    label += " (min FP + " + short_number(delta) + " FN)";
    plot.marker(chosen->fall_out, chosen->recall, label);
  }
  cairn::cli::write_plot(plot, path);
}

/// ROC.csv: one row per vertex, columns threshold,fall_out,recall,precision.
void write_curve_csv(const std::string& path, const cairn::RocCurve& curve) {
  std::vector<double> precision(curve.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const double predicted = curve.true_positives[k] + curve.false_positives[k];
    precision[k] = predicted > 0.0 ? curve.true_positives[k] / predicted : 1.0;
  }
  auto out = cairn::cli::open_output(path);
  cairn::io::write_csv_columns(out, {"threshold", "fall_out", "recall", "precision"},
                               {curve.thresholds, curve.fall_out, curve.recall, precision});
  out.commit();
}

json ci_json(double lower, double upper, double level) {
  return {{"lower", json_number(lower)}, {"upper", json_number(upper)}, {"level", level}};
}

void run_roc(const RocCliOptions& o) {
  constexpr const char* command = "cairn roc";
  require_option(o.input, command, "--input");
  require_option(o.score, command, "--score");
  require_option(o.label, command, "--label");
  const auto table = cairn::cli::load_table(o.input);
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.plot, "--plot");
  const auto scores = cairn::cli::column_by_name(table, o.score);
  const auto labels = cairn::cli::column_by_name(table, o.label);
  const std::optional<std::vector<double>> weights =
      o.weight.empty() ? std::nullopt : std::optional(cairn::cli::column_by_name(table, o.weight));
  const auto direction = direction_of(o.lower_is_positive);

  with_labels(labels, o.positive_given, o.positive, [&](const auto& l) {
    // One ranking for every figure (cairn::roc_summary); the curve only when it is written.
    const cairn::RocSummaryOptions summary_options{
        .direction = direction,
        .level = 0.95,
        .delta = o.delta,
        .max_fall_out = o.max_fpr_given ? std::optional(o.max_fpr) : std::nullopt,
        .curve = !o.output.empty() || !o.plot.empty()};
    const cairn::RocSummary summary = weights ? cairn::roc_summary(scores, l, *weights, summary_options)
                                              : cairn::roc_summary(scores, l, summary_options);
    const double auc = summary.auc;
    const cairn::ThresholdChoice& best = summary.best;
    const std::size_t positives = summary.positives;
    const std::size_t negatives = summary.negatives;

    json out;
    out["n"] = scores.size();
    out["positives"] = positives;
    out["negatives"] = negatives;
    out["auc"] = auc;
    // Hanley–McNeil and DeLong are defined for counts: with --weight they describe the unweighted AUC.
    if (weights) {
      out["positive_weight"] = summary.positive_weight;
      out["negative_weight"] = summary.negative_weight;
      out["auc_unweighted"] = summary.auc_unweighted;
    }
    out["auc_se_hanley_mcneil"] = summary.hanley_mcneil.standard_error;
    out["auc_ci_hanley_mcneil"] =
        ci_json(summary.hanley_mcneil.lower, summary.hanley_mcneil.upper, summary.hanley_mcneil.level);
    if (summary.delong) {
      out["auc_var_delong"] = summary.delong->variance;
      out["auc_ci_delong"] = ci_json(summary.delong_ci->lower, summary.delong_ci->upper, summary.delong_ci->level);
    } else {
      out["auc_var_delong"] = nullptr;  // DeLong needs at least 2 samples of each class
      out["auc_ci_delong"] = nullptr;
    }
    if (summary.partial) {
      out["partial_auc"] = summary.partial->standardized;
      out["partial_auc_raw"] = summary.partial->area;
      out["max_fpr"] = o.max_fpr;
    }
    out["average_precision"] = summary.average_precision;
    out["best_threshold"] = {{"threshold", json_number(best.threshold)}, {"delta", o.delta},
                             {"fp", best.confusion.false_positives},     {"fn", best.confusion.false_negatives},
                             {"recall", json_number(best.recall)},       {"fall_out", json_number(best.fall_out)}};
    if (o.bootstrap > 0) {
      const cairn::BootstrapOptions b{.level = 0.95, .replicates = o.bootstrap, .seed = o.seed, .direction = direction};
      const auto ci = weights ? cairn::bootstrap_auc_ci(scores, l, *weights, b) : cairn::bootstrap_auc_ci(scores, l, b);
      out["auc_ci_bootstrap"] = ci_json(ci.lower, ci.upper, ci.level);
      out["auc_ci_bootstrap"]["replicates"] = o.bootstrap;
      out["auc_ci_bootstrap"]["seed"] = o.seed;
      out["auc_ci_bootstrap"]["standard_error"] = ci.standard_error;
    }
    if (!o.zone.empty()) {
      const auto ids = zone_ids(cairn::cli::column_by_name(table, o.zone), o.zone);
      cairn::ZoneOptions zone_options{.delta = o.delta, .direction = direction};
      for (const auto& text : o.reject) zone_options.rules.push_back(parse_reject(text));
      const auto report = weights ? cairn::zone_report(scores, l, ids, *weights, zone_options)
                                  : cairn::zone_report(scores, l, ids, zone_options);
      json zones;
      zones["single_beta"] = json_number(report.single_beta);
      zones["delta"] = report.delta;
      zones["rows"] = json::array();
      for (const auto& row : report.zones) zones["rows"].push_back(zone_row_json(row, false));
      zones["overall"] = zone_row_json(report.overall, true);
      out["zones"] = zones;
    } else if (!o.reject.empty()) {
      cairn::throw_invalid_input(command, "--reject", "needs --zone");
    }
    if (!o.output.empty()) write_curve_csv(o.output, *summary.curve);
    if (!o.plot.empty()) write_plot(o.plot, {{&*summary.curve, "AUC = " + fixed(auc, 4)}}, &best, o.delta);
    cairn::cli::print_json(out);
  });
}

void run_compare(const CompareCliOptions& o) {
  constexpr const char* command = "cairn roc compare";
  require_option(o.input, command, "--input");
  require_option(o.score, command, "--score");
  require_option(o.score2, command, "--score2");
  require_option(o.label, command, "--label");
  const auto table = cairn::cli::load_table(o.input);
  cairn::cli::check_output_path(o.plot, "--plot");
  const auto scores1 = cairn::cli::column_by_name(table, o.score);
  const auto scores2 = cairn::cli::column_by_name(table, o.score2);
  const auto labels = cairn::cli::column_by_name(table, o.label);
  const auto direction = direction_of(o.lower_is_positive);
  with_labels(labels, o.positive_given, o.positive, [&](const auto& l) {
    const auto test = cairn::delong_test(scores1, scores2, l, {.direction = direction});
    if (!o.plot.empty()) {
      const auto c1 = cairn::roc_curve(scores1, l, {.direction = direction});
      const auto c2 = cairn::roc_curve(scores2, l, {.direction = direction});
      write_plot(
          o.plot,
          {{&c1, o.score + ": AUC = " + fixed(test.auc1, 4)}, {&c2, o.score2 + ": AUC = " + fixed(test.auc2, 4)}},
          nullptr, 0.0);
    }
    cairn::cli::print_json({{"auc1", test.auc1}, {"auc2", test.auc2}, {"z", json_number(test.z)}, {"p", test.p_value}});
  });
}

void add_label_options(CLI::App* cmd, double& positive, bool& positive_given, bool& lower_is_positive) {
  cmd->add_option_function<double>(
      "--positive",
      [&positive, &positive_given](double value) {
        positive = value;
        positive_given = true;
      },
      "Label value of the positive class (default 1; then labels must be 0/1 or -1/+1)");
  cmd->add_flag("--lower-is-positive", lower_is_positive, "Low scores mean positive (classify s < beta)");
}

const cairn::cli::RegisterCommand registration{
    20, [](CLI::App& app) {
      auto o = std::make_shared<RocCliOptions>();
      auto c = std::make_shared<CompareCliOptions>();
      auto* roc = app.add_subcommand(
          "roc",
          "ROC curve, AUC with DeLong / Hanley-McNeil uncertainty, cost-optimal threshold min FP + delta FN and "
          "per-zone refinement (Bonin-Font, Ortiz & Oliver 2010, eqs. 17-18, Table 1)");
      roc->add_option("--input", o->input, "CSV file (\"-\" = stdin), one row per sample");
      roc->add_option("--score", o->score,
                      "Score column (name or 0-based number); high = positive unless --lower-is-positive");
      roc->add_option("--label", o->label, "Label column (numeric)");
      roc->add_option("--weight", o->weight, "Sample weight column (finite, >= 0)");
      roc->add_option("--zone", o->zone, "Zone id column (integers): per-zone beta and the Table-1 columns");
      add_label_options(roc, o->positive, o->positive_given, o->lower_is_positive);
      roc->add_option("--delta", o->delta,
                      "Cost of a false negative against a false positive: min FP + delta FN (0.5)");
      roc->add_option_function<double>(
          "--max-fpr",
          [p = o.get()](double value) {
            p->max_fpr = value;
            p->max_fpr_given = true;
          },
          "Also report the partial AUC over fall-out [0, F], McClish-standardised (as scikit-learn's max_fpr)");
      roc->add_option("--bootstrap", o->bootstrap, "Stratified bootstrap replicates for a percentile CI (0 = none)");
      roc->add_option("--seed", o->seed, "Seed of the bootstrap (results are the same for any thread count)");
      roc->add_option("--reject", o->reject,
                      "With --zone: ZONE:LO:HI, scores in [LO, HI] of that zone stay unclassified (repeatable)")
          ->expected(1)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      roc->add_option("--output", o->output, "Write the curve as CSV: threshold,fall_out,recall,precision");
      roc->add_option("--plot", o->plot, "Write the curve as SVG");

      auto* compare = roc->add_subcommand("compare", "Paired DeLong test of two score columns on the same samples");
      compare->add_option("--input", c->input, "CSV file (\"-\" = stdin)");
      compare->add_option("--score", c->score, "First score column");
      compare->add_option("--score2", c->score2, "Second score column");
      compare->add_option("--label", c->label, "Label column (numeric)");
      add_label_options(compare, c->positive, c->positive_given, c->lower_is_positive);
      compare->add_option("--plot", c->plot, "Write both curves as SVG");
      compare->callback([c] { run_compare(*c); });
      roc->require_subcommand(0, 1);
      roc->callback([o, compare] {
        if (compare->parsed()) return;
        run_roc(*o);
      });
    }};

const cairn::cli::RegisterDemo demo{
    20, "ROC/AUC: obstacle points from discrepancies (Bonin-Font et al. 2010, §6)", [](cairn::cli::DemoContext& ctx) {
      const auto table = cairn::cli::load_table((ctx.data_dir / "roc_discrepancy.csv").string());
      const auto d = cairn::cli::column_by_name(table, "discrepancy_mm");
      const auto raw = cairn::cli::column_by_name(table, "discrepancy_raw_mm");
      const auto obstacle = cairn::cli::column_by_name(table, "obstacle");
      const auto zones = zone_ids(cairn::cli::column_by_name(table, "zone"), "zone");
      const auto delong = cairn::delong(d, obstacle);
      const auto ci = cairn::delong_ci(d, obstacle);
      const auto best = cairn::best_threshold(d, obstacle, {.delta = 0.5});
      ctx.out << table.rows << " features (" << delong.positives << " obstacle): AUC " << fixed(delong.auc, 4)
              << ", DeLong 95% CI [" << fixed(ci.lower, 4) << ", " << fixed(ci.upper, 4) << "], AP "
              << fixed(cairn::average_precision(d, obstacle), 4) << "\n";
      ctx.out << "cost-optimal beta (FP + 0.5 FN): " << fixed(best.threshold, 1) << " mm, recall "
              << fixed(best.recall, 4) << ", fall-out " << fixed(best.fall_out, 4) << "\n";
      const auto test = cairn::delong_test(d, raw, obstacle);
      ctx.out << "refined vs raw matches: AUC " << fixed(test.auc1, 4) << " vs " << fixed(test.auc2, 4) << ", DeLong z "
              << fixed(test.z, 2) << "\n";
      const cairn::ZoneOptions options{.delta = 0.5,
                                       .single_beta = 21.0,
                                       .rules = {{.zone = 0, .threshold = cairn::ZoneThreshold::fixed, .beta = 21.0},
                                                 {.zone = 1, .reject = cairn::RejectBand{20.0, 85.0}},
                                                 {.zone = 3, .threshold = cairn::ZoneThreshold::all_positive}}};
      const auto report = cairn::zone_report(d, obstacle, zones, options);
      const auto& all = report.overall;
      ctx.out << "Table 1 (beta 21 mm -> zone beta + reject band 20-85 mm in zone 1): FP/Nbr "
              << fixed(all.fp_over_n, 4) << " -> " << fixed(all.fp_after_filter_over_n, 4) << ", fall-out "
              << fixed(all.fall_out, 4) << " -> " << fixed(all.fall_out_refined, 4) << ", recall "
              << fixed(all.recall, 4) << " -> " << fixed(all.recall_refined, 4) << "\n";
      const auto curve = cairn::roc_curve(d, obstacle, {.drop_collinear = true});
      const std::string svg = cairn::cli::output_path(ctx.output_dir, "roc.svg");
      const std::string csv = cairn::cli::output_path(ctx.output_dir, "roc.csv");
      write_plot(svg, {{&curve, "AUC = " + fixed(delong.auc, 4)}}, &best, 0.5);
      write_curve_csv(csv, curve);
      ctx.out << "curve: " << svg << ", " << csv << "\n";
    }};

}  // namespace
