// Evaluating an obstacle/ground point classifier the way Bonin-Font, Ortiz & Oliver (2010, "A visual navigation
// strategy based on inverse perspective transformation", §6.1–6.2, Table 1) do: every image feature
// has a discrepancy D (mm) between its inverse-perspective ground-plane positions in two frames; D > β means
// obstacle. The image splits into four row zones (zone 3 above the horizon: always obstacle; zone 2 where D peaks;
// zone 1 where D grows gradually; zone 0 at the bottom, D ≈ constant). We compare a single cost-optimal β with
// per-zone β and a reject band (zone 1 features with 20 mm ≤ D ≤ 85 mm left unclassified), print the Table-1
// columns, and write the ROC curve as SVG.
//
// The data is synthetic, shaped like the paper's (256×192 image, zones at v = 65, 90, 169). Usage:
//   example_roc_zones [--write-csv FILE] [--svg FILE]
// --write-csv writes the samples (that is how examples/data/roc_discrepancy.csv was made).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>
#include <cairn/io.hpp>
#include <cairn/roc.hpp>

namespace {

struct Features {
  std::vector<double> u, v;
  std::vector<int> zone;
  std::vector<double> discrepancy;      // D in mm, the classifier's score
  std::vector<double> discrepancy_raw;  // D from unrefined matches: a noisier second classifier
  std::vector<int> obstacle;            // ground truth: 1 obstacle, 0 ground
};

int zone_of(double v) { return v < 65 ? 3 : v < 90 ? 2 : v < 169 ? 1 : 0; }

// One synthetic scene pair's worth of SIFT features (several thousand), seeded.
Features synthesize(std::uint64_t seed, std::size_t count) {
  cairn::Rng rng(seed);
  Features f;
  for (std::size_t i = 0; i < count; ++i) {
    const double u = std::round(cairn::uniform_real(rng, 0, 256) * 100) / 100;
    const double v = std::round(cairn::uniform_real(rng, 0, 192) * 100) / 100;
    const int zone = zone_of(v);
    // Above the horizon everything is an obstacle; lower rows hold mostly floor, and only a few obstacle
    // points lie in zone 1 (the paper's Figure 9).
    const double obstacle_share = zone == 3 ? 1.0 : zone == 2 ? 0.55 : zone == 1 ? 0.08 : 0.10;
    const bool obstacle = cairn::uniform01(rng) < obstacle_share;
    double d = 0;
    if (obstacle) {
      // Obstacle points: D grows with their height above the floor, highest just below the horizon (zone 2);
      // at the bottom of the image (zone 0) it stays just above the 21 mm of an obstacle at DST = 1.5 m.
      const double median = zone == 3 ? 160 : zone == 2 ? 110 : zone == 1 ? 130 : 30;
      d = median * std::exp((zone == 0 ? 0.2 : 0.35) * cairn::standard_normal(rng));
    } else if (zone == 1 && cairn::uniform01(rng) < 0.12) {
      d = cairn::uniform_real(rng, 20, 85);  // mismatched floor features: the false positives of zone 1
    } else {
      d = std::abs(3 + 0.04 * (v - 65) + 5 * cairn::standard_normal(rng));  // floor: small, growing with v
    }
    f.u.push_back(u);
    f.v.push_back(v);
    f.zone.push_back(zone);
    f.discrepancy.push_back(std::round(d * 10) / 10);  // 0.1 mm resolution: ties, as in real data
    f.discrepancy_raw.push_back(std::round(std::max(0.0, d + 14 * cairn::standard_normal(rng)) * 10) / 10);
    f.obstacle.push_back(obstacle ? 1 : 0);
  }
  return f;
}

void print_row(const char* name, const cairn::ZoneRow& r) {
  std::printf("%-8s %6.0f %8.4f %8.4f %9.4f %9.4f %9.4f %9.4f %9.4f %8s\n", name, r.samples, r.fp_over_n, r.auc,
              r.fall_out, r.recall, r.fp_after_filter_over_n, r.fall_out_refined, r.recall_refined,
              std::isnan(r.beta) ? "" : (std::isinf(r.beta) ? "all +" : std::to_string(r.beta).substr(0, 6).c_str()));
}

}  // namespace

int main(int argc, char** argv) {
  std::string csv_path;
  std::string svg_path = "roc_zones.svg";
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string option = argv[a];
    if (option == "--write-csv") csv_path = argv[a + 1];
    if (option == "--svg") svg_path = argv[a + 1];
  }
  const Features f = synthesize(1, 3000);
  if (!csv_path.empty()) {
    std::ofstream out(csv_path);
    cairn::io::write_csv_columns(out, {"u", "v", "zone", "discrepancy_mm", "discrepancy_raw_mm", "obstacle"},
                                 {f.u, f.v, f.zone, f.discrepancy, f.discrepancy_raw, f.obstacle});
    std::printf("wrote %zu features to %s\n", f.u.size(), csv_path.c_str());
  }

  // Overall performance (the paper's §6.1): AUC with its uncertainty, the cost-optimal β with δ = 0.5.
  const auto delong = cairn::delong(f.discrepancy, f.obstacle);
  const auto ci = cairn::delong_ci(f.discrepancy, f.obstacle);  // 95 %: ConfidenceOptions{.level = 0.95}
  const auto beta = cairn::best_threshold(f.discrepancy, f.obstacle, {.delta = 0.5});
  std::printf("%zu features, %zu obstacle, %zu ground\n", f.u.size(), delong.positives, delong.negatives);
  std::printf("AUC %.4f (DeLong SE %.4f, 95%% CI %.4f-%.4f; Hanley-McNeil SE %.4f)\n", delong.auc,
              delong.standard_error, ci.lower, ci.upper, cairn::hanley_mcneil_se(f.discrepancy, f.obstacle));
  std::printf("cost-optimal beta = %.1f mm (FP + 0.5 FN = %.1f): recall %.4f, fall-out %.4f\n", beta.threshold,
              beta.objective, beta.recall, beta.fall_out);
  const auto compare = cairn::delong_test(f.discrepancy, f.discrepancy_raw, f.obstacle);
  std::printf("refined vs raw matches: AUC %.4f vs %.4f, z = %.2f, p = %.2g\n\n", compare.auc1, compare.auc2, compare.z,
              compare.p_value);

  // Refinement (the paper's §6.2) against its common single β = 21 mm: zone 3 all obstacle, zone 0 β = 21 mm,
  // zones 1 and 2 by the cost rule, and zone 1's reject band [20, 85] mm.
  const cairn::ZoneOptions options{.delta = 0.5,
                                   .single_beta = 21.0,
                                   .rules = {{.zone = 0, .threshold = cairn::ZoneThreshold::fixed, .beta = 21.0},
                                             {.zone = 1, .reject = cairn::RejectBand{20.0, 85.0}},
                                             {.zone = 3, .threshold = cairn::ZoneThreshold::all_positive}}};
  const auto report = cairn::zone_report(f.discrepancy, f.obstacle, f.zone, options);
  std::printf("Table 1 columns (unique beta = %.1f mm, no refinement | zone beta + reject band):\n",
              report.single_beta);
  std::printf("%-8s %6s %8s %8s %9s %9s %9s %9s %9s %8s\n", "zone", "Nbr", "FP/Nbr", "AUC", "FallOut", "Recall",
              "FPAF/Nbr", "FallOutR", "RecallR", "beta");
  for (const auto& row : report.zones) print_row(("zone " + std::to_string(row.zone)).c_str(), row);
  print_row("overall", report.overall);
  std::printf("unclassified by the band: %.0f ground, %.0f obstacle features\n\n",
              report.overall.unclassified_negatives, report.overall.unclassified_positives);

  // The ROC plot: the curve, the chance diagonal, the chosen β.
  const auto curve = cairn::roc_curve(f.discrepancy, f.obstacle, {.drop_collinear = true});
  cairn::io::SvgPlot plot({.title = "Obstacle classifier on synthetic discrepancies",
                           .x_label = "fall-out",
                           .y_label = "recall",
                           .width = 560,
                           .height = 520,
                           .x_range = std::pair{0.0, 1.0},
                           .y_range = std::pair{0.0, 1.0},
                           .legend_position = cairn::io::LegendPosition::bottom_right});
  const std::vector<double> diagonal{0.0, 1.0};
  plot.line(diagonal, diagonal, {.label = "chance", .color = "#999999", .dashed = true});
  char label[96];
  std::snprintf(label, sizeof label, "D > beta (AUC = %.4f)", cairn::auc(curve));
  plot.line(curve.fall_out, curve.recall, {.label = label});
  std::snprintf(label, sizeof label, "beta = %.1f mm", beta.threshold);
  plot.marker(beta.fall_out, beta.recall, label);
  plot.write(svg_path);
  std::printf("ROC curve (%zu vertices) written to %s\n", curve.size(), svg_path.c_str());
  return 0;
}
