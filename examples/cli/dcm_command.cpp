// `cairn dcm fit`: the maximum-likelihood Dirichlet-compound-multinomial (multivariate Pólya) model of a set of
// bag-of-words histograms, by Newton's method or Minka's fixed point (Minka 2000, "Estimating a Dirichlet
// distribution", §3), or its exponential-family approximation, the EDCM (Elkan 2006, "Clustering documents with an
// exponential-family approximation of the Dirichlet compound multinomial distribution"), printed as JSON with the
// convergence report.
#include <CLI/CLI.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <cairn/surprise/dcm.hpp>
#include <cairn/surprise/edcm.hpp>

#include "cli_support.hpp"
#include "histogram_csv.hpp"
#include "registry.hpp"

namespace {

using nlohmann::json;

struct DcmFitCliOptions {
  std::string input;
  bool sparse = false;
  std::string method = "newton";
  std::size_t vocabulary_size = 0;
  double pseudo_count = 0.0;
  std::size_t max_iterations = cairn::DcmFitOptions{}.max_iterations;
  double tolerance = cairn::DcmFitOptions{}.tolerance;
};

const char* boundary_name(cairn::EdcmBoundary boundary) {
  switch (boundary) {
    case cairn::EdcmBoundary::none:
      return "none";
    case cairn::EdcmBoundary::single_word:
      return "single-word";
    case cairn::EdcmBoundary::no_repeats:
      return "no-repeats";
  }
  return "unknown";
}

// The EDCM fit (β_w = c_w / H(s), s by Newton): its iteration limit is its own (Newton steps on the scalar s), so
// --max-iterations and --tolerance of the DCM fits do not apply.
void run_edcm(const cairn::SparseHistogramSet& histograms, const DcmFitCliOptions& o) {
  const cairn::EdcmFit fit = cairn::fit_edcm(histograms, {.pseudo_count = o.pseudo_count});
  const std::vector<double> beta(fit.beta.data(), fit.beta.data() + fit.beta.size());
  cairn::cli::print_json({{"method", "edcm"},
                          {"beta", cairn::cli::json_array(beta)},
                          {"s", cairn::cli::json_number(fit.s)},
                          {"iterations", fit.iterations},
                          {"log_likelihood", cairn::cli::json_number(fit.log_likelihood)},
                          {"converged", fit.converged},
                          {"boundary", boundary_name(fit.boundary)},
                          {"last_change", cairn::cli::json_number(fit.last_change)},
                          {"pseudo_count", o.pseudo_count},
                          {"histograms", histograms.size()},
                          {"vocabulary_size", histograms.vocabulary_size()}});
}

void run_fit(const DcmFitCliOptions& o) {
  if (o.input.empty()) cairn::throw_invalid_input("cairn dcm fit", "--input", "is required");
  const auto layout = o.sparse ? cairn::cli::HistogramCsvLayout::triples : cairn::cli::HistogramCsvLayout::dense;
  const cairn::SparseHistogramSet histograms = cairn::cli::load_histograms(o.input, layout, o.vocabulary_size);
  if (o.method == "edcm") {
    run_edcm(histograms, o);
    return;
  }
  if (o.pseudo_count != 0.0) {
    cairn::throw_invalid_input("cairn dcm fit", "--pseudo-count", o.pseudo_count, "applies to --method edcm only");
  }
  cairn::DcmFitOptions options{.max_iterations = o.max_iterations, .tolerance = o.tolerance};
  if (o.method == "newton") {
    options.method = cairn::DcmFitMethod::newton;
  } else if (o.method == "fixed-point") {
    options.method = cairn::DcmFitMethod::fixed_point;
  } else {
    cairn::throw_invalid_input("cairn dcm fit", "--method", "\"" + o.method + "\"",
                               "must be newton, fixed-point or edcm");
  }
  const cairn::DcmFit fit = cairn::fit_dcm(histograms, options);
  const std::vector<double> alpha(fit.alpha.data(), fit.alpha.data() + fit.alpha.size());
  cairn::cli::print_json(
      {{"method", cairn::to_string(fit.method)},
       {"alpha", cairn::cli::json_array(alpha)},
       {"precision", cairn::cli::json_number(fit.precision)},
       {"iterations", fit.iterations},
       {"log_likelihood", cairn::cli::json_number(fit.log_likelihood)},
       {"log_likelihood_without_coefficient", cairn::cli::json_number(fit.log_likelihood_without_coefficient)},
       {"converged", fit.converged},
       {"status", cairn::to_string(fit.status)},
       {"last_change", cairn::cli::json_number(fit.last_change)},
       {"histograms", histograms.size()},
       {"vocabulary_size", histograms.vocabulary_size()},
       {"unseen_words", fit.unseen_words}});
}

const cairn::cli::RegisterCommand registration{
    60, [](CLI::App& app) {
      auto* dcm = app.add_subcommand(
          "dcm", "Dirichlet-compound-multinomial (multivariate Polya) models of bag-of-words histograms (Minka 2000)");
      dcm->require_subcommand(1);
      auto o = std::make_shared<DcmFitCliOptions>();
      auto* fit =
          dcm->add_subcommand("fit", "Maximum-likelihood alpha of histograms; JSON with the convergence report");
      cairn::cli::add_input(fit, o->input, "CSV file: one histogram per row, a column per word (header optional)",
                            false);
      fit->add_flag("--sparse", o->sparse, "The file holds triples row,word,count (0-based row and word)");
      fit->add_option("--method", o->method,
                      "newton (default), fixed-point, or edcm (Elkan 2006: prints beta and s instead of alpha)");
      fit->add_option("--pseudo-count", o->pseudo_count,
                      "With --method edcm: extra occurrences of every word, so unseen words keep beta > 0 (0)");
      fit->add_option("--vocabulary-size", o->vocabulary_size,
                      "W, when more words exist than the file shows (words never seen get alpha = 0)");
      fit->add_option("--max-iterations", o->max_iterations, "Iteration limit (10000)");
      fit->add_option("--tolerance", o->tolerance, "Stop when max_w |change of alpha_w| / alpha_w < this (1e-10)");
      fit->callback([o] { run_fit(*o); });
    }};

}  // namespace
