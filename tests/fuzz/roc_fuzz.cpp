// Structured fuzz target: auc (unweighted and weighted) and roc_curve on random sizes, scores (ties, NaN, ±Inf,
// huge), labels (0/1, sometimes an invalid value) and weights. Property: cairn::invalid_input for empty input,
// non-finite scores, invalid labels or one class; otherwise the AUC of a naive Mann–Whitney count over all
// positive/negative pairs (ties ½), a curve from (0, 0) to (1, 1) with non-decreasing coordinates whose
// trapezoid area is that AUC.
#include <cairn/roc/area.hpp>
#include <cairn/roc/curve.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace {

using cairn_fuzz::check;

bool close(double a, double b, double tolerance) { return std::fabs(a - b) <= tolerance; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cairn_fuzz::Input in(data, size);
  const std::uint8_t mode = in.byte();
  const bool lower = (mode & 1u) != 0;
  const bool weighted = (mode & 2u) != 0;
  const bool wild = (mode & 4u) != 0;  // scores from the edge-case menu (NaN, ±Inf, huge) instead of small ties
  const std::size_t n = in.in_range(0, 300);
  std::vector<double> scores(n), weights(n);
  std::vector<int> labels(n);
  bool valid_labels = true;
  for (std::size_t i = 0; i < n; ++i) {
    scores[i] = wild ? in.value() : static_cast<double>(in.byte() % 16) / 4.0;
    const std::uint8_t l = in.byte();
    labels[i] = l < 250 ? static_cast<int>(l & 1u) : static_cast<int>(l) - 250 + 2;  // 2..7: not a label
    valid_labels = valid_labels && labels[i] <= 1;
    weights[i] = static_cast<double>(in.byte() % 8) / 2.0;
  }
  const cairn::RocOptions options{lower ? cairn::ScoreDirection::lower_is_positive
                                        : cairn::ScoreDirection::higher_is_positive};

  // The naive reference: every positive/negative pair, ψ = 1 when the positive scores better, ½ on a tie.
  bool finite = true;
  std::size_t positives = 0, negatives = 0;
  for (std::size_t i = 0; i < n; ++i) {
    finite = finite && std::isfinite(scores[i]);
    positives += labels[i] == 1;
    negatives += labels[i] == 0;
  }
  long double pairs2 = 0, weighted_pairs = 0, wp = 0, wn = 0;
  if (finite && valid_labels) {
    for (std::size_t i = 0; i < n; ++i) {
      if (labels[i] == 1) wp += weights[i];
      if (labels[i] == 0) wn += weights[i];
      if (labels[i] != 1) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (labels[j] != 0) continue;
        const bool better = lower ? scores[i] < scores[j] : scores[i] > scores[j];
        const int psi2 = better ? 2 : scores[i] == scores[j] ? 1 : 0;
        pairs2 += psi2;
        weighted_pairs += static_cast<long double>(weights[i]) * weights[j] * psi2;
      }
    }
  }
  const bool must_fail = n == 0 || !finite || !valid_labels || positives == 0 || negatives == 0;

  double area = 0;
  const bool ok = cairn_fuzz::documented([&] { area = cairn::auc(scores, labels, options); });
  check(ok != must_fail, ok ? "auc accepted bad input" : "auc refused good input");
  if (ok) {
    const double expected = static_cast<double>(pairs2 / (2.0L * positives * negatives));
    check(close(area, expected, 1e-12), "auc differs from the Mann-Whitney count",
          std::to_string(area) + " vs " + std::to_string(expected));
  }

  cairn::RocCurve curve;
  const cairn::RocCurveOptions curve_options{(mode & 8u) != 0, options.direction};
  const bool curve_ok = cairn_fuzz::documented([&] { curve = cairn::roc_curve(scores, labels, curve_options); });
  check(curve_ok == ok, "roc_curve and auc disagree on whether the input is valid");
  if (curve_ok) {
    const std::size_t k = curve.size();
    check(k >= 2 && curve.fall_out.size() == k && curve.recall.size() == k, "curve of the wrong size");
    check(curve.fall_out.front() == 0 && curve.recall.front() == 0, "curve does not start at (0, 0)");
    check(curve.fall_out.back() == 1 && curve.recall.back() == 1, "curve does not end at (1, 1)");
    for (std::size_t v = 1; v < k; ++v) {
      check(curve.fall_out[v] >= curve.fall_out[v - 1] && curve.recall[v] >= curve.recall[v - 1], "curve not monotone");
    }
    check(close(cairn::auc(curve), area, 1e-9), "trapezoid area of the curve != auc");
  }

  if (weighted) {
    double warea = 0;
    const bool wok = cairn_fuzz::documented([&] { warea = cairn::auc(scores, labels, weights, options); });
    if (must_fail) check(!wok, "weighted auc accepted bad input");
    if (wok) {
      check(wp > 0 && wn > 0, "weighted auc accepted a class of zero total weight");
      const double expected = static_cast<double>(weighted_pairs / (2.0L * wp * wn));
      check(close(warea, expected, 1e-9), "weighted auc differs from the weighted pair count",
            std::to_string(warea) + " vs " + std::to_string(expected));
    } else if (!must_fail) {
      check(wp == 0 || wn == 0, "weighted auc refused good input");
    }
  }
  return 0;
}
