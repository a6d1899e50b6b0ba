// Place models for surprise-based landmark detection (Ranganathan & Dellaert, "Bayesian surprise and landmark
// detection", §III-VI): the PlaceModel concept the detector works with, and the incremental EDCM place model whose
// surprise and update cost O(nnz(z) + distinct lengths) instead of the O(W) of a re-fit.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/random.hpp"
#include "cairn/surprise/detail/edcm_concentration.hpp"
#include "cairn/surprise/detail/word_set.hpp"
#include "cairn/surprise/edcm.hpp"
#include "cairn/surprise/histogram.hpp"
#include "cairn/surprise/kl.hpp"

namespace cairn {

/// A model of the place the robot is in, fitted to the measurements taken there so far. The landmark detector needs:
/// - `measurement_type`: what one measurement is (a histogram, a laser area, a tuple of both);
/// - `m.surprise(z)` (const): the divergence, in nats, between the model fitted without z (the current state) and
///   the model fitted with z, without changing the state; it must be safe to call concurrently from several threads;
/// - `m.add(z)`: fit with z — z becomes part of the place;
/// - `m.clear()`: forget every measurement (a new place begins);
/// - `m.sample(rng)` (const): a measurement drawn from the current model, using only `rng` (a cairn::Rng);
/// - `m.size()`: the number of measurements in the place. surprise and sample are called only when size() ≥ 1.
template <class M>
concept PlaceModel = std::copy_constructible<M> && requires(M& m, const M& cm, Rng& rng) {
  typename M::measurement_type;
  requires std::copy_constructible<typename M::measurement_type>;
  { cm.surprise(std::declval<const typename M::measurement_type&>()) } -> std::convertible_to<double>;
  m.add(std::declval<const typename M::measurement_type&>());
  m.clear();
  { cm.sample(rng) } -> std::convertible_to<typename M::measurement_type>;
  { cm.size() } -> std::convertible_to<std::size_t>;
};

/// Options of EdcmPlaceModel.
struct EdcmPlaceOptions {
  /// Which divergence the surprise is (SurpriseDirection). posterior_prior needs pseudo_count > 0: without it a word
  /// never seen at the place has prior probability 0 and the divergence is infinite.
  SurpriseDirection direction = SurpriseDirection::prior_posterior;
  /// ε extra occurrences of every word in every fit (see EdcmOptions::pseudo_count). 0 = Ranganathan & Dellaert.
  double pseudo_count = 0.0;
};

/// The EDCM place model of Ranganathan & Dellaert (§VI.C-D) kept incrementally: it stores the document frequencies
/// c_w (a dense array of W slot indices, and c_w for each of the K words the place has seen), the multiset of
/// histogram lengths and every (histogram, word) incidence, so that the maximum-likelihood fit with or without a
/// measurement z differs only in the words of z and one length: surprise(z) and add(z) cost O(nnz(z) + D + Newton
/// steps · distinct lengths), never O(W) (clear() costs O(K + incidences)). The fits are exactly those of fit_edcm
/// on the same histograms (with the same pseudo-count).
/// sample() draws from the DCM with α = β (Ranganathan & Dellaert's generative model) by the Pólya urn, with the
/// histogram length drawn uniformly from the lengths seen at the place: O(n + t log t) per sample (t fresh draws),
/// independent of W; sample_surprise() scores such a draw without building it, in O(n + t + K/64 + D) plus the
/// posterior's Newton solve. Thread safety: const members may run concurrently; add and clear need exclusive access.
class EdcmPlaceModel {
 public:
  using measurement_type = SparseHistogram;

  /// An empty place over W words. O(W) memory (4 bytes per word).
  /// Throws cairn::invalid_input for W = 0 or W ≥ 2^32, a negative or non-finite pseudo-count, or posterior_prior with
  /// a zero pseudo-count.
  explicit EdcmPlaceModel(std::size_t vocabulary_size, EdcmPlaceOptions options = {})
      : options_(options), word_slot_(checked_vocabulary_size(vocabulary_size), 0) {
    constexpr std::string_view function = "cairn::EdcmPlaceModel";
    if (!(std::isfinite(options.pseudo_count) && options.pseudo_count >= 0)) {
      detail::throw_invalid(function, "options.pseudo_count", options.pseudo_count, "must be finite and >= 0");
    }
    if (options.direction == SurpriseDirection::posterior_prior && options.pseudo_count == 0) {
      detail::throw_invalid(function, "options.pseudo_count", options.pseudo_count,
                            "must be > 0 with SurpriseDirection::posterior_prior (a word never seen at the place "
                            "would make the divergence infinite)");
    }
  }

  [[nodiscard]] std::size_t vocabulary_size() const noexcept { return word_slot_.size(); }
  [[nodiscard]] const EdcmPlaceOptions& options() const noexcept { return options_; }
  /// D, the number of histograms in the place.
  [[nodiscard]] std::size_t size() const noexcept { return lengths_.size(); }
  /// s of the current fit (0 or +∞ at the edges; see boundary()). Meaningful when size() ≥ 1.
  [[nodiscard]] double concentration() const noexcept { return s_; }
  [[nodiscard]] EdcmBoundary boundary() const noexcept { return boundary_; }
  /// c_w, the number of histograms of the place that hold word w. O(1).
  [[nodiscard]] std::size_t document_frequency(std::size_t word) const { return frequency(word_slot_.at(word)); }

  /// The current fit as an EdcmModel (s and the W word shares). O(W).
  [[nodiscard]] EdcmModel model() const {
    EdcmModel m{s_, Eigen::VectorXd(static_cast<Eigen::Index>(word_slot_.size()))};
    const double total = adjusted_incidences();
    for (std::size_t w = 0; w < word_slot_.size(); ++w) {
      m.word_shares[static_cast<Eigen::Index>(w)] =
          (static_cast<double>(frequency(word_slot_[w])) + options_.pseudo_count) / total;
    }
    return m;
  }

  /// The surprise of z in nats: the divergence (options().direction) between the EDCM fitted to the place and the
  /// EDCM fitted to the place plus z, for histograms of z's length (edcm_kl_divergence). O(nnz(z) + D + Newton steps ·
  /// distinct lengths). Throws cairn::invalid_input when the place is empty, or for a histogram over another W, a
  /// bad count or word index, or an all-zero histogram.
  template <Histogram H>
  [[nodiscard]] double surprise(const H& z) const {
    constexpr std::string_view function = "cairn::EdcmPlaceModel::surprise";
    require_measurements(function);
    const std::size_t n = check_histogram(z, function, "z", {.vocabulary_size = word_slot_.size()});
    WordProfile profile(lengths_.size());
    for_each_word(z, [&](std::size_t w, std::size_t) { profile.add(frequency(word_slot_[w])); });
    return divergence(n, profile);
  }

  /// surprise for the library's own sparse histogram (what sample() returns), whose entries are valid by
  /// construction: only W and n ≥ 1 are checked.
  [[nodiscard]] double surprise(const SparseHistogram& z) const {
    constexpr std::string_view function = "cairn::EdcmPlaceModel::surprise";
    require_measurements(function);
    if (z.vocabulary_size() != word_slot_.size()) {
      detail::throw_invalid(function, "z.vocabulary_size()", z.vocabulary_size(),
                            "must equal the model's vocabulary size W = " + std::to_string(word_slot_.size()));
    }
    if (z.nonzeros() == 0) detail::throw_invalid(function, "z", "must not be empty (all counts are zero)");
    WordProfile profile(lengths_.size());
    for (const WordCount& e : z.entries()) profile.add(frequency(word_slot_[e.word]));
    return divergence(z.total_count(), profile);
  }

  /// Adds z to the place (the fit with z becomes the current one). O(nnz(z) + Newton steps · distinct lengths),
  /// amortised. Throws as surprise (except for the empty place).
  template <Histogram H>
  void add(const H& z) {
    constexpr std::string_view function = "cairn::EdcmPlaceModel::add";
    const std::size_t n = check_histogram(z, function, "z", {.vocabulary_size = word_slot_.size()});
    for_each_word(z, [&](std::size_t w, std::size_t) {
      std::uint32_t& slot = word_slot_[w];
      if (slot == 0) {  // the place's first histogram with word w
        slot_word_.push_back(static_cast<std::uint32_t>(w));
        slot_frequency_.push_back(0);
        slot = static_cast<std::uint32_t>(slot_word_.size());
      }
      ++slot_frequency_[slot - 1];
      incidences_.push_back(slot - 1);
    });
    lengths_.push_back(n);
    length_runs_.insert(n);
    while (log_ratio_.size() <= lengths_.size()) {  // c_w ≤ D
      const double c = static_cast<double>(log_ratio_.size()) + options_.pseudo_count;
      log_ratio_.push_back(c > 0 ? std::log(c / (c + 1.0)) : 0.0);
    }
    const detail::ConcentrationSolution solution = detail::solve_concentration(
        length_runs_.runs(), adjusted_incidences(), start_guess(), max_iterations, tolerance);
    s_ = solution.s;
    boundary_ = boundary_of(solution.boundary);
    // F over the place's lengths at the posterior solves' first iterate (the same for every surprise until the next
    // add), so that each of them saves one pass over the distinct lengths.
    start_sum_ = detail::concentration_sum(std::exp(std::log(start_guess())), length_runs_.runs());
  }

  /// Forgets every measurement. O(K + incidences) for the K words the place has seen.
  void clear() noexcept {
    for (const std::uint32_t w : slot_word_) word_slot_[w] = 0;
    slot_word_.clear();
    slot_frequency_.clear();
    incidences_.clear();
    lengths_.clear();
    length_runs_.clear();
    s_ = 1.0;
    boundary_ = EdcmBoundary::none;
    start_sum_ = {};
  }

  /// A histogram drawn from DCM(β) of the current fit by the Pólya urn (draw k takes a fresh word with probability
  /// s/(s + k), from the shares π_w = (c_w + ε)/(U + Wε), else repeats one of the k words drawn so far), its
  /// length drawn uniformly from the place's lengths. Uses only `engine`, in this order: the length; for each draw
  /// k ≥ 1 whether it is fresh; the word of each fresh draw; for each repeat which earlier draw it copies. (The fresh
  /// indicators do not depend on which words were drawn, so taking them first is the same urn.) sample_surprise
  /// reads the same numbers up to the fresh words. O(n + t log t) for t fresh draws, independent of W.
  /// Throws cairn::invalid_input when the place is empty.
  template <class Engine>
  [[nodiscard]] SparseHistogram sample(Engine& engine) const {
    require_measurements("cairn::EdcmPlaceModel::sample");
    const std::size_t n = draw_length(engine);
    // The urn as a restaurant: `tables` holds the word and count of each fresh draw, `seat` the table of each draw.
    constexpr std::uint32_t repeat = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> seat(n, repeat);
    std::uint32_t fresh = 0;
    open_tables(n, engine, [&](std::size_t k) { seat[k] = fresh++; });
    std::vector<WordCount> tables(fresh);
    for (WordCount& t : tables) t.word = draw_word(engine).word;
    for (std::size_t k = 0; k < n; ++k) {
      if (seat[k] == repeat) seat[k] = seat[static_cast<std::size_t>(uniform_index(engine, k))];
      ++tables[seat[k]].count;
    }
    // Fresh draws of the same word are one entry.
    std::sort(tables.begin(), tables.end(), [](const WordCount& a, const WordCount& b) { return a.word < b.word; });
    std::vector<WordCount> entries;
    entries.reserve(tables.size());
    for (const WordCount& t : tables) {
      if (!entries.empty() && entries.back().word == t.word) {
        entries.back().count += t.count;
      } else {
        entries.push_back(t);
      }
    }
    return SparseHistogram(word_slot_.size(), std::move(entries));
  }

  /// surprise(sample(engine)) without building the sample: the EDCM surprise depends on a histogram only through its
  /// length and its distinct words, and the urn's distinct words are those of its fresh draws, so this draws the
  /// length, the fresh indicators and the fresh words exactly as sample() does (the same numbers from `engine`) and
  /// skips the repeats, the counts and the sorting. Equal to surprise(sample(e)) for a copy e of the engine, to
  /// the last bit (both sum by counts of counts). O(n + t + K/64 + D) for t fresh draws and K words seen at the
  /// place, plus the posterior's Newton solve; no allocation for places of ≤ 4096 words and ≤ 511 histograms (the
  /// ε part, with a pseudo-count, uses a small hash set). Thread-safe (const). Throws cairn::invalid_input when the
  /// place is empty.
  template <class Engine>
  [[nodiscard]] double sample_surprise(Engine& engine) const {
    require_measurements("cairn::EdcmPlaceModel::sample_surprise");
    const std::size_t n = draw_length(engine);
    std::size_t fresh = 0;
    open_tables(n, engine, [&](std::size_t) { ++fresh; });
    // Words of the place are told apart by their slot (a bit each), others (the ε part) by a hash set.
    detail::ScratchBuffer<std::uint64_t, 64> seen(slot_word_.size() / 64 + 1, 0);
    std::optional<detail::WordSet> unseen;
    WordProfile profile(lengths_.size());
    for (std::size_t t = 0; t < fresh; ++t) {
      const Draw d = draw_word(engine);
      if (d.slot != 0) {
        const std::uint32_t k = d.slot - 1;
        std::uint64_t& bits = seen[k / 64];
        const std::uint64_t bit = std::uint64_t{1} << (k % 64);
        if ((bits & bit) == 0) {
          bits |= bit;
          profile.add(slot_frequency_[k]);
        }
      } else {
        if (!unseen) unseen.emplace(fresh - t);
        if (unseen->insert(static_cast<std::uint32_t>(d.word))) profile.add(0);
      }
    }
    return divergence(n, profile);
  }

 private:
  /// W checked before the W-slot array is allocated (a W of 2^62 would otherwise throw std::length_error or
  /// bad_alloc instead of naming the argument).
  static std::size_t checked_vocabulary_size(std::size_t vocabulary_size) {
    constexpr std::string_view function = "cairn::EdcmPlaceModel";
    if (vocabulary_size == 0) detail::throw_invalid(function, "vocabulary_size", vocabulary_size, "must be >= 1");
    if (vocabulary_size > std::numeric_limits<std::uint32_t>::max()) {
      detail::throw_invalid(function, "vocabulary_size", vocabulary_size, "must be < 2^32");
    }
    return vocabulary_size;
  }
  static constexpr std::size_t max_iterations = 200;
  static constexpr double tolerance = 1e-14;

  static EdcmBoundary boundary_of(detail::ConcentrationBoundary b) noexcept {
    return b == detail::ConcentrationBoundary::zero       ? EdcmBoundary::single_word
           : b == detail::ConcentrationBoundary::infinite ? EdcmBoundary::no_repeats
                                                          : EdcmBoundary::none;
  }

  /// Counts of counts of a histogram's distinct words: m_c = how many of them the place's histograms hold c times
  /// (c = 0 … D). The surprise needs nothing else of the words, and sums over c do not depend on the words' order.
  class WordProfile {
   public:
    explicit WordProfile(std::size_t histograms) : words_(histograms + 1, 0) {}
    void add(std::uint32_t document_frequency) noexcept {
      ++words_[document_frequency];
      ++distinct_;
    }
    [[nodiscard]] std::size_t distinct() const noexcept { return distinct_; }
    [[nodiscard]] std::size_t size() const noexcept { return words_.size(); }
    [[nodiscard]] std::uint32_t operator[](std::size_t c) const noexcept { return words_[c]; }

   private:
    detail::ScratchBuffer<std::uint32_t, 512> words_;
    std::size_t distinct_ = 0;
  };

  /// n, drawn uniformly from the place's lengths.
  template <class Engine>
  [[nodiscard]] std::size_t draw_length(Engine& engine) const {
    return lengths_[static_cast<std::size_t>(uniform_index(engine, lengths_.size()))];
  }

  /// Calls fresh(k) for each draw k < n of the urn that takes a fresh word: draw 0 always, draw k ≥ 1 with
  /// probability s/(s + k) (one uniform each; none at the edges s = 0, every draw at s = ∞).
  template <class Engine, class Fresh>
  void open_tables(std::size_t n, Engine& engine, Fresh&& fresh) const {
    if (n == 0) return;
    fresh(std::size_t{0});
    if (s_ == 0.0) return;
    if (std::isinf(s_)) {
      for (std::size_t k = 1; k < n; ++k) fresh(k);
      return;
    }
    for (std::size_t k = 1; k < n; ++k) {
      if (uniform01(engine) * (s_ + static_cast<double>(k)) < s_) fresh(k);
    }
  }

  /// A drawn word and its slot + 1 among the place's words (0 for a word the place has not seen).
  struct Draw {
    std::size_t word;
    std::uint32_t slot;
  };

  /// A word drawn from π_w = (c_w + ε)/(U + Wε): uniform over the incidence list, or (with probability Wε/(U + Wε))
  /// uniform over the vocabulary.
  template <class Engine>
  [[nodiscard]] Draw draw_word(Engine& engine) const {
    const double eps_mass = options_.pseudo_count * static_cast<double>(word_slot_.size());
    if (eps_mass > 0 && uniform01(engine) * adjusted_incidences() < eps_mass) {
      const auto w = static_cast<std::size_t>(uniform_index(engine, word_slot_.size()));
      return {w, word_slot_[w]};
    }
    const std::uint32_t k = incidences_[static_cast<std::size_t>(uniform_index(engine, incidences_.size()))];
    return {slot_word_[k], k + 1};
  }

  /// c_w for a word's slot + 1 (0: the place has not seen it).
  [[nodiscard]] std::uint32_t frequency(std::uint32_t slot) const noexcept {
    return slot == 0 ? 0 : slot_frequency_[slot - 1];
  }

  /// The divergence for a measurement of length n with the distinct words `z`.
  [[nodiscard]] double divergence(std::size_t n, const WordProfile& z) const {
    const double eps = options_.pseudo_count;
    // Σ over the words of z of c′_w = c_w + ε, of the prior and posterior categorical terms, grouped by c_w.
    const double prior_total = adjusted_incidences();
    const auto nnz = static_cast<double>(z.distinct());
    std::uint64_t seen_mass = 0;
    double prior_terms = 0, posterior_terms = 0;
    bool unseen = false;
    for (std::size_t count = 0; count < z.size(); ++count) {
      const std::uint32_t words = z[count];
      if (words == 0) continue;
      seen_mass += static_cast<std::uint64_t>(words) * count;
      const double c = static_cast<double>(count) + eps;
      if (c > 0) {
        const double log_ratio = log_ratio_[count];  // ln(c′_w / (c′_w + 1))
        prior_terms += static_cast<double>(words) * (c * log_ratio);
        posterior_terms -= static_cast<double>(words) * ((c + 1.0) * log_ratio);
      } else {
        unseen = true;
      }
    }
    const double prior_mass = static_cast<double>(seen_mass) + nnz * eps;
    const double posterior_total = prior_total + nnz;
    const double log_growth = std::log1p(nnz / prior_total);  // ln(U′_p / U′_q)
    const detail::ConcentrationSolution posterior = solve_posterior(n, posterior_total);
    if (options_.direction == SurpriseDirection::prior_posterior) {
      // Σ_{w∈z} π^q ln(π^q/π^p) + (rest of π^q) ln(U′_p/U′_q), with π^q_w/π^p_w = c′_w U′_p / ((c′_w + 1) U′_q).
      const double categorical = std::max(0.0, (prior_terms + prior_mass * log_growth) / prior_total +
                                                   (prior_total - prior_mass) / prior_total * log_growth);
      return detail::edcm_distinct_words(s_, n) * categorical +
             detail::edcm_concentration_divergence(s_, posterior.s, n);
    }
    if (unseen) return std::numeric_limits<double>::infinity();  // unreachable with ε > 0
    // Σ_{w∈z} π^p ln(π^p/π^q) + (rest of π^p) ln(U′_q/U′_p), with π^p_w/π^q_w = (c′_w + 1) U′_q / (c′_w U′_p).
    const double posterior_mass = prior_mass + nnz;
    const double categorical = std::max(0.0, (posterior_terms - posterior_mass * log_growth) / posterior_total -
                                                 (posterior_total - posterior_mass) / posterior_total * log_growth);
    return detail::edcm_distinct_words(posterior.s, n) * categorical +
           detail::edcm_concentration_divergence(posterior.s, s_, n);
  }

  void require_measurements(std::string_view function) const {
    if (lengths_.empty()) {
      detail::throw_invalid(function, "size()", 0, "must be >= 1: the place holds no measurement to fit a prior to");
    }
  }

  /// U + W·ε.
  [[nodiscard]] double adjusted_incidences() const noexcept {
    return static_cast<double>(incidences_.size()) + options_.pseudo_count * static_cast<double>(word_slot_.size());
  }

  [[nodiscard]] double start_guess() const noexcept { return std::isfinite(s_) && s_ > 0 ? s_ : 1.0; }

  /// s of the fit with one more histogram of length n and U′ = posterior_total.
  [[nodiscard]] detail::ConcentrationSolution solve_posterior(std::size_t n, double posterior_total) const {
    return detail::solve_concentration(length_runs_.runs(), posterior_total, start_guess(), max_iterations, tolerance,
                                       detail::LengthRun{n, 1}, &start_sum_);
  }

  EdcmPlaceOptions options_;
  // The K words the place has seen get slots 0 … K − 1 in order of appearance.
  std::vector<std::uint32_t> word_slot_;       // W entries: the word's slot + 1, 0 if the place has not seen it
  std::vector<std::uint32_t> slot_word_;       // the word of each slot
  std::vector<std::uint32_t> slot_frequency_;  // c_w of each slot's word
  std::vector<std::uint32_t> incidences_;      // one slot per (histogram, word) incidence: a draw from c_w / U
  std::vector<std::size_t> lengths_;           // n_d, in arrival order
  std::vector<double> log_ratio_;              // ln((c + ε)/(c + ε + 1)) for c = 0 … D
  detail::LengthMultiset length_runs_;
  double s_ = 1.0;
  EdcmBoundary boundary_ = EdcmBoundary::none;
  detail::ConcentrationTerm start_sum_;  // concentration_sum at start_guess() over length_runs_
};

/// Several sensors at once (Ranganathan & Dellaert §I: "surprises of several sensors add"): one measurement is a
/// std::tuple of one measurement per model, its surprise the sum of the models' surprises (their measurements are
/// taken to be independent given the place); add, clear and sample act on every model, size() is the first's.
template <PlaceModel... Models>
requires(sizeof...(Models) >= 1) class JointPlaceModel {
 public:
  using measurement_type = std::tuple<typename Models::measurement_type...>;

  explicit JointPlaceModel(Models... models) : models_(std::move(models)...) {}

  [[nodiscard]] double surprise(const measurement_type& z) const {
    return std::apply(
        [&](const Models&... m) {
          return [&]<std::size_t... I>(std::index_sequence<I...>) {
            return (0.0 + ... + static_cast<double>(m.surprise(std::get<I>(z))));
          }
          (std::index_sequence_for<Models...>{});
        },
        models_);
  }
  void add(const measurement_type& z) {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (std::get<I>(models_).add(std::get<I>(z)), ...); }
    (std::index_sequence_for<Models...>{});
  }
  void clear() {
    std::apply([](Models&... m) { (m.clear(), ...); }, models_);
  }
  /// One measurement per model, drawn in the order of the models from the same engine.
  template <class Engine>
  [[nodiscard]] measurement_type sample(Engine& engine) const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      measurement_type out;
      ((std::get<I>(out) = std::get<I>(models_).sample(engine)), ...);
      return out;
    }
    (std::index_sequence_for<Models...>{});
  }
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(std::get<0>(models_).size()); }
  /// Model i.
  template <std::size_t I>
  [[nodiscard]] const auto& part() const noexcept {
    return std::get<I>(models_);
  }

 private:
  std::tuple<Models...> models_;
};

}  // namespace cairn
