// `cairn roc` and `cairn roc compare`: ROC/AUC analysis of a score column against a label column as Bonin-Font,
// Ortiz & Oliver (2010, "A visual navigation strategy based on inverse perspective transformation", §6.1–6.2,
// eqs. 17–18, Table 1) evaluate their obstacle classifier: AUC with its uncertainty, the cost-optimal β of
// FP + δ·FN, per-zone refinement; and the ROC step of `cairn demo` on the bundled synthetic discrepancy data.
#include <CLI/CLI.hpp>

#include <algorithm>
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
  std::optional<std::string> positive;
  std::string direction = "auto";
  double delta = 0.5;
  double max_fpr = 1.0;
  bool max_fpr_given = false;
  std::size_t bootstrap = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> reject;  // ZONE:LO:HI
};

struct CompareCliOptions {
  std::string input, score, score2, label, plot;
  std::optional<std::string> positive;
  std::string direction = "auto";
};

void require_option(const std::string& value, const char* option) {
  if (value.empty()) cairn::throw_invalid_input(cairn::cli::command(), option, "is required");
}

double median_of(std::vector<double> v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
  const double upper = v[n / 2];
  if (n % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}

/// --direction higher|lower, or auto as pROC decides it: lower scores are positive only when the median score
/// of the negatives is above that of the positives; auto says on stderr which it chose (unless --quiet).
cairn::ScoreDirection choose_direction(const std::string& text, const std::vector<double>& scores,
                                       const std::vector<double>& labels, const std::string& score_name) {
  if (text == "higher") return cairn::ScoreDirection::higher_is_positive;
  if (text == "lower") return cairn::ScoreDirection::lower_is_positive;
  if (text != "auto") {
    cairn::throw_invalid_input(cairn::cli::command(), "--direction", "\"" + cairn::cli::escape_for_message(text) + "\"",
                               "must be auto, higher or lower");
  }
  std::vector<double> positive, negative;
  for (std::size_t i = 0; i < scores.size() && i < labels.size(); ++i) {
    (labels[i] == 1.0 ? positive : negative).push_back(scores[i]);
  }
  if (positive.empty() || negative.empty()) return cairn::ScoreDirection::higher_is_positive;
  const double mp = median_of(positive), mn = median_of(negative);
  const bool lower = mn > mp;
  cairn::cli::note_when_done("--direction auto: " + std::string(lower ? "lower" : "higher") + " " + score_name +
                             " means positive (median " + cairn::detail::format_value(mp) + " over the positives, " +
                             cairn::detail::format_value(mn) + " over the negatives); give --direction to choose");
  return lower ? cairn::ScoreDirection::lower_is_positive : cairn::ScoreDirection::higher_is_positive;
}

std::vector<long long> zone_ids(const std::vector<double>& column, const std::string& name) {
  std::vector<long long> ids(column.size());
  for (std::size_t i = 0; i < column.size(); ++i) {
    const double z = column[i];
    if (!(std::isfinite(z) && z == std::trunc(z) && std::fabs(z) < 9.0e15)) {
      cairn::throw_invalid_input("cairn roc", "--zone column \"" + name + "\" row " + std::to_string(i + 1), z,
                                 "zone ids must be whole numbers");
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

/// Reads the columns a ROC command uses, and only those (the label as text: it may hold words).
cairn::io::CsvTable load_roc_table(const std::string& input, const std::vector<cairn::cli::NamedColumn>& used,
                                   const std::string& label) {
  cairn::io::CsvOptions options;
  for (const auto& u : used) {
    if (!u.name.empty()) options.used_columns.push_back(u.name);
  }
  options.used_columns.push_back(label);
  options.text_columns = {label};
  auto named = used;
  named.push_back({label, "--label"});
  return cairn::cli::load_table(input, options, named);
}

void run_roc(const RocCliOptions& o) {
  require_option(o.input, "--input");
  require_option(o.score, "--score");
  require_option(o.label, "--label");
  const auto table =
      load_roc_table(o.input, {{o.score, "--score"}, {o.weight, "--weight"}, {o.zone, "--zone"}}, o.label);
  cairn::cli::check_output_path(o.output, "--output");
  cairn::cli::check_output_path(o.plot, "--plot");
  const auto scores = cairn::cli::column_by_name(table, o.score, "--score");
  const auto l =
      cairn::cli::binary_labels_of(table, cairn::cli::column_index(table, o.label, "--label"), "--label", o.positive);
  const std::optional<std::vector<double>> weights =
      o.weight.empty() ? std::nullopt : std::optional(cairn::cli::column_by_name(table, o.weight, "--weight"));
  if (!o.zone.empty()) (void)cairn::cli::column_index(table, o.zone, "--zone");
  if (o.zone.empty() && !o.reject.empty())
    cairn::throw_invalid_input(cairn::cli::command(), "--reject", "needs --zone");
  const auto direction = choose_direction(o.direction, scores, l, "--score " + o.score);
  {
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
    out["direction"] = direction == cairn::ScoreDirection::lower_is_positive ? "lower" : "higher";
    out["best_threshold"] = {{"threshold", json_number(best.threshold)},
                             {"delta", o.delta},
                             {"fp", count_json(best.confusion.false_positives)},
                             {"fn", count_json(best.confusion.false_negatives)},
                             {"recall", json_number(best.recall)},
                             {"fall_out", json_number(best.fall_out)}};
    if (o.bootstrap > 0) {
      const cairn::BootstrapOptions b{.level = 0.95, .replicates = o.bootstrap, .seed = o.seed, .direction = direction};
      const auto ci = weights ? cairn::bootstrap_auc_ci(scores, l, *weights, b) : cairn::bootstrap_auc_ci(scores, l, b);
      out["auc_ci_bootstrap"] = ci_json(ci.lower, ci.upper, ci.level);
      out["auc_ci_bootstrap"]["replicates"] = o.bootstrap;
      out["auc_ci_bootstrap"]["seed"] = o.seed;
      out["auc_ci_bootstrap"]["standard_error"] = ci.standard_error;
    }
    if (!o.zone.empty()) {
      const auto ids = zone_ids(cairn::cli::column_by_name(table, o.zone, "--zone"), o.zone);
      cairn::ZoneOptions zone_options{.delta = o.delta, .direction = direction};
      for (const auto& text : o.reject) {
        zone_options.rules.push_back(parse_reject(text));
        if (std::find(ids.begin(), ids.end(), zone_options.rules.back().zone) == ids.end()) {
          std::vector<long long> zones(ids);
          std::sort(zones.begin(), zones.end());
          zones.erase(std::unique(zones.begin(), zones.end()), zones.end());
          std::string listed;
          for (std::size_t k = 0; k < zones.size() && k < 20; ++k) listed += (k ? ", " : "") + std::to_string(zones[k]);
          if (zones.size() > 20) listed += ", ...";
          cairn::throw_invalid_input(cairn::cli::command(), "--reject", "\"" + text + "\"",
                                     "zone " + std::to_string(zone_options.rules.back().zone) +
                                         " does not occur in the --zone column \"" + o.zone + "\" (zones: " + listed +
                                         ")");
        }
      }
      const auto report = weights ? cairn::zone_report(scores, l, ids, *weights, zone_options)
                                  : cairn::zone_report(scores, l, ids, zone_options);
      json zones;
      zones["single_beta"] = json_number(report.single_beta);
      zones["delta"] = report.delta;
      zones["rows"] = json::array();
      for (const auto& row : report.zones) zones["rows"].push_back(zone_row_json(row, false));
      zones["overall"] = zone_row_json(report.overall, true);
      out["zones"] = zones;
    }
    if (!o.output.empty()) write_curve_csv(o.output, *summary.curve);
    if (!o.plot.empty()) write_plot(o.plot, {{&*summary.curve, "AUC = " + fixed(auc, 4)}}, &best, o.delta);
    // With the curve on stdout (--output -), the summary goes to stderr so that the CSV stays clean.
    cairn::cli::print_summary(out, o.output == "-");
  }
}

void run_compare(const CompareCliOptions& o) {
  require_option(o.input, "--input");
  require_option(o.score, "--score");
  require_option(o.score2, "--score2");
  require_option(o.label, "--label");
  const auto table = load_roc_table(o.input, {{o.score, "--score"}, {o.score2, "--score2"}}, o.label);
  cairn::cli::check_output_path(o.plot, "--plot");
  const auto scores1 = cairn::cli::column_by_name(table, o.score, "--score");
  const auto scores2 = cairn::cli::column_by_name(table, o.score2, "--score2");
  const auto l =
      cairn::cli::binary_labels_of(table, cairn::cli::column_index(table, o.label, "--label"), "--label", o.positive);
  // One direction for both scores (the paired test compares them under the same rule): auto from --score.
  const auto direction = choose_direction(o.direction, scores1, l, "--score " + o.score);
  {
    const auto test = cairn::delong_test(scores1, scores2, l, {.direction = direction});
    if (!o.plot.empty()) {
      const auto c1 = cairn::roc_curve(scores1, l, {.direction = direction});
      const auto c2 = cairn::roc_curve(scores2, l, {.direction = direction});
      write_plot(
          o.plot,
          {{&c1, o.score + ": AUC = " + fixed(test.auc1, 4)}, {&c2, o.score2 + ": AUC = " + fixed(test.auc2, 4)}},
          nullptr, 0.0);
    }
    cairn::cli::print_json({{"auc1", test.auc1},
                            {"auc2", test.auc2},
                            {"z", json_number(test.z)},
                            {"p_value", test.p_value},
                            {"n", scores1.size()},
                            {"direction", direction == cairn::ScoreDirection::lower_is_positive ? "lower" : "higher"}});
  }
}

void add_label_options(CLI::App* cmd, std::optional<std::string>& positive, std::string& direction) {
  cmd->add_option("--positive", positive,
                  "Label of the positive class, a number or a word (\"malignant\"); default: labels must be 0/1 or "
                  "-1/+1");
  cmd->add_option("--direction", direction,
                  "auto (as pROC: from the medians of the two classes, said on stderr), higher (high scores are "
                  "positive) or lower")
      ->capture_default_str();
  cmd->add_flag_callback(
      "--lower-is-positive", [&direction] { direction = "lower"; }, "Same as --direction lower (the older spelling)");
}

const cairn::cli::RegisterCommand registration{
    20, [](CLI::App& app) {
      auto o = std::make_shared<RocCliOptions>();
      auto c = std::make_shared<CompareCliOptions>();
      auto* roc = app.add_subcommand(
          "roc",
          "ROC curve, AUC with DeLong / Hanley-McNeil uncertainty, cost-optimal threshold min FP + delta FN and "
          "per-zone refinement (Bonin-Font, Ortiz & Oliver 2010, eqs. 17-18, Table 1)");
      cairn::cli::add_input(roc, o->input, "CSV file, one row per sample; only the named columns are read", false);
      roc->add_option("--score", o->score, "Score column (name or 0-based number)");
      roc->add_option("--label", o->label, "Label column: 0/1, -1/+1, or any values with --positive");
      roc->add_option("--weight", o->weight, "Sample weight column (finite, >= 0)");
      roc->add_option("--zone", o->zone, "Zone id column (integers): per-zone beta and the Table-1 columns");
      add_label_options(roc, o->positive, o->direction);
      roc->add_option("--delta", o->delta,
                      "Cost of a false negative against a false positive: min FP + delta FN (0.5)");
      roc->add_option_function<double>(
          "--max-fpr",
          [p = o.get()](double value) {
            p->max_fpr = value;
            p->max_fpr_given = true;
          },
          "Also report the partial AUC over fall-out [0, F], McClish-standardised (as scikit-learn's max_fpr)");
      roc->add_option("--bootstrap", o->bootstrap,
                      "Stratified bootstrap replicates for a percentile CI, 0 (none) ... 1000000")
          ->check(cairn::cli::count_in("--bootstrap", 0, cairn::cli::max_bootstrap_replicates));
      cairn::cli::add_seed(roc, o->seed, "Seed of the bootstrap (results are the same for any thread count)");
      roc->add_option("--reject", o->reject,
                      "With --zone: ZONE:LO:HI, scores in [LO, HI] of that zone stay unclassified (repeatable)")
          ->expected(1)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      cairn::cli::add_output(roc, o->output,
                             "Write the curve as CSV threshold,fall_out,recall,precision (the JSON summary then on "
                             "stderr when it is standard output)");
      roc->add_option("--plot", o->plot, "Write the curve as SVG");

      auto* compare = roc->add_subcommand("compare", "Paired DeLong test of two score columns on the same samples");
      cairn::cli::add_input(compare, c->input, "CSV file; only the named columns are read", false);
      compare->add_option("--score", c->score, "First score column");
      compare->add_option("--score2", c->score2, "Second score column");
      compare->add_option("--label", c->label, "Label column: 0/1, -1/+1, or any values with --positive");
      add_label_options(compare, c->positive, c->direction);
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
