// Assigning features to the words of a vocabulary (Rituerto, Andreasson, Murillo, Lilienthal & Guerrero 2016, §3.4,
// eq. 6): the nearest word by the altitude-aware distance d, if that distance is below the matching threshold th_M;
// and the bag-of-words histograms of images, in the surprise component's histogram types.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/nearest_centre.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/core/point_set.hpp"
#include "cairn/surprise/histogram.hpp"
#include "cairn/vocab/altitude.hpp"
#include "cairn/vocab/detail/set_distance_kernel.hpp"
#include "cairn/vocab/features.hpp"
#include "cairn/vocab/vocabulary.hpp"

namespace cairn {

/// The word of a feature that matches no word (its least distance is not below th_M).
inline constexpr std::size_t no_word = std::numeric_limits<std::size_t>::max();

/// A feature's assignment: the nearest word and its distance d (always the nearest, even when not assigned), and
/// `word` = that word if distance < th_M, else no_word.
struct WordAssignment {
  std::size_t word = no_word;
  std::size_t nearest = no_word;                              ///< the nearest word by d (ties to the lower index)
  double distance = std::numeric_limits<double>::infinity();  ///< d to the nearest word
};

/// Options of assign_words.
struct AssignmentOptions {
  double match_threshold = std::numeric_limits<double>::infinity();  ///< th_M: assigned when d < th_M (> 0 or +∞)
  Threads threads{};                                                 ///< the result is identical for any count
};

namespace detail {

inline void check_assignment_options(std::string_view function, const AssignmentOptions& options) {
  if (std::isnan(options.match_threshold) || options.match_threshold < 0.0) {
    throw_invalid(function, "options.match_threshold", options.match_threshold, "must be >= 0 (or +inf)");
  }
  if (options.threads.count < 0)
    throw_invalid(function, "options.threads.count", options.threads.count, "must be >= 0");
}

template <class T>
void check_vocabulary(std::string_view function, const Vocabulary<T>& vocabulary) {
  if (vocabulary.size() == 0) throw_invalid(function, "vocabulary", "has no words");
  if (static_cast<std::size_t>(vocabulary.words.rows()) != vocabulary.size()) {
    throw_invalid(function, "vocabulary.words.rows()", vocabulary.words.rows(),
                  "must equal vocabulary.theta.size() = " + std::to_string(vocabulary.size()));
  }
}

/// Feature rows (already converted to T, d scalars each, at rows[i]) with angles `angle` (reduced) against every
/// word: the least d per row, by the squared-distance kernel and the fused pass of the set distances.
template <class T>
class WordSearch {
 public:
  static constexpr std::size_t block = 64;

  explicit WordSearch(const Vocabulary<T>& vocabulary)
      : vocabulary_(&vocabulary),
        isa_(active_kernel_isa()),
        words_(vocabulary.size()),
        d_(vocabulary.dimension()),
        packed_(pack_centres<T>(words_, d_,
                                [&](std::size_t w, std::size_t k) {
                                  return vocabulary.words(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(k));
                                })),
        panels_(block_count(words_, centre_lanes)) {
    angle_.resize(words_);
    for (std::size_t w = 0; w < words_; ++w) angle_[w] = reduce_angle(vocabulary.theta[w]);
  }

  /// Rows [0, count) (count ≤ block) → out[0 … count). `squared` has room for block × panels·16 values.
  void search(const T* const* rows, const double* angle, std::size_t count, double threshold, T* squared,
              WordAssignment* out) const {
    const std::size_t stride = panels_ * centre_lanes;
    squared_distances_to_centres<T>(isa_, rows, count, d_, packed_.data(), 0, panels_, squared, stride);
    std::vector<double> values(words_);
    for (std::size_t r = 0; r < count; ++r) {
      penalised_squared_row<T>(isa_, squared + r * stride, angle_.data(), words_, angle[r], vocabulary_->penalty,
                               values.data());
      double best = std::numeric_limits<double>::infinity();
      std::size_t best_word = no_word;
      for (std::size_t w = 0; w < words_; ++w) {
        if (values[w] < best) {  // strict: ties go to the lower word
          best = values[w];
          best_word = w;
        }
      }
      out[r].nearest = best_word;
      out[r].distance = std::sqrt(best);
      out[r].word = out[r].distance < threshold ? best_word : no_word;
    }
  }

  [[nodiscard]] std::size_t buffer_size() const noexcept { return block * panels_ * centre_lanes; }
  [[nodiscard]] std::size_t dimension() const noexcept { return d_; }

 private:
  const Vocabulary<T>* vocabulary_;
  kernel_isa isa_;
  std::size_t words_;
  std::size_t d_;
  std::vector<T> packed_;
  std::size_t panels_;
  std::vector<double> angle_;
};

/// The batch: point view of n descriptors, their angles, in blocks of 64 in parallel.
template <class T, class View, class AngleAt>
std::vector<WordAssignment> assign_view(const Vocabulary<T>& vocabulary, const View& view, const AngleAt& angle_at,
                                        const AssignmentOptions& options) {
  const std::size_t n = view.size();
  std::vector<WordAssignment> out(n);
  if (n == 0) return out;
  const WordSearch<T> search(vocabulary);
  const std::size_t d = search.dimension();
  constexpr std::size_t block = WordSearch<T>::block;
  parallel_for(
      block_count(n, block),
      [&](std::size_t b) {
        const std::size_t i0 = b * block, i1 = std::min(n, i0 + block);
        std::vector<T> rows_data((i1 - i0) * d);
        std::vector<const T*> rows(i1 - i0);
        std::vector<double> angle(i1 - i0);
        for (std::size_t i = i0; i < i1; ++i) {
          T* row = rows_data.data() + (i - i0) * d;
          for (std::size_t k = 0; k < d; ++k) row[k] = static_cast<T>(view.coordinate(i, k));
          rows[i - i0] = row;
          angle[i - i0] = reduce_angle(angle_at(i));
        }
        std::vector<T> squared(search.buffer_size());
        search.search(rows.data(), angle.data(), i1 - i0, options.match_threshold, squared.data(), out.data() + i0);
      },
      options.threads.count);
  return out;
}

}  // namespace detail

/// The words of n features: row i of `descriptors` (any cairn point set with coordinates, converted to T) seen at
/// altitude theta[i] goes to the word w minimising d = ‖descriptor − word_w‖ · f(|θ_i − θ_w|) (f the vocabulary's
/// penalty; ties to the lower word), assigned when that least d < options.match_threshold.
/// The squared descriptor distances come from the SIMD kernel chosen at run time (core/detail/nearest_centre.hpp);
/// f is applied to every feature–word pair in one vectorised pass (docs/vocab.md, "Computing the distances").
/// Complexity O(n·W·d). Deterministic: identical for any thread count (and to assign_word). Thread safety: reentrant.
/// Throws cairn::invalid_input for a vocabulary without words, descriptors of another dimension than the words',
/// non-finite coordinates or θ, theta of another size, or a NaN or negative threshold.
template <class T, class S, class Theta>
std::vector<WordAssignment> assign_words(const Vocabulary<T>& vocabulary, const S& descriptors, const Theta& theta,
                                         const AssignmentOptions& options = {}) {
  constexpr std::string_view function = "cairn::assign_words";
  static_assert(CoordinatePointSet<S>, "cairn::assign_words: descriptors must be a cairn point set with coordinates");
  detail::check_vocabulary(function, vocabulary);
  detail::check_assignment_options(function, options);
  const auto view = cairn::points(descriptors);
  const std::size_t n = view.size();
  detail::require_same_size(function, "theta", static_cast<std::size_t>(std::ranges::size(theta)), "descriptors", n);
  if (n == 0) return {};
  detail::validate_points(function, "descriptors", view);
  if (view.dimension() != vocabulary.dimension()) {
    detail::throw_invalid(function, "descriptors dimension", view.dimension(),
                          "must equal the vocabulary's dimension " + std::to_string(vocabulary.dimension()));
  }
  std::vector<double> angles;
  angles.reserve(n);
  for (const auto& t : theta) angles.push_back(static_cast<double>(t));
  detail::require_all_finite(function, "theta", angles, n);
  return detail::assign_view(
      vocabulary, view, [&](std::size_t i) { return angles[i]; }, options);
}

/// assign_words for every feature of a store (in store order). Throws as assign_words.
template <class T, DescriptorScalar U>
std::vector<WordAssignment> assign_words(const Vocabulary<T>& vocabulary, const FeatureStore<U>& store,
                                         const AssignmentOptions& options = {}) {
  return assign_words(vocabulary, store.descriptors(), store.theta(), options);
}

/// The assignment of one feature: the same answer as assign_words gives for it. O(W·d) (the words are packed for
/// the kernel on each call: batch many features with assign_words). Throws as assign_words.
template <class T, Point P>
WordAssignment assign_word(const Vocabulary<T>& vocabulary, const P& descriptor, double theta,
                           double match_threshold = std::numeric_limits<double>::infinity()) {
  const std::vector<P> one{descriptor};
  const double angles[1] = {theta};
  AssignmentOptions options;
  options.match_threshold = match_threshold;
  options.threads.count = 1;
  return assign_words(vocabulary, one, std::span<const double>(angles, 1), options).front();
}

/// The dense bag-of-words histograms of `images` images: row m counts, for each word, the features of image m
/// (image_of_feature[i]) assigned to it; unassigned features count nowhere. A cairn::HistogramSet (one histogram
/// per row) for the surprise component. O(n + images·W). Throws cairn::invalid_input for sizes that disagree, an
/// image ≥ images, or a word ≥ vocabulary_size.
using BagOfWords = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

namespace detail {
template <class F>
void for_each_assigned(std::string_view function, std::span<const WordAssignment> assignments,
                       std::span<const std::size_t> image_of_feature, std::size_t images, std::size_t vocabulary_size,
                       F&& f) {
  require_same_size(function, "image_of_feature", image_of_feature.size(), "assignments", assignments.size());
  if (vocabulary_size == 0) throw_invalid(function, "vocabulary_size", vocabulary_size, "must be at least 1");
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    if (image_of_feature[i] >= images) {
      throw_invalid(function, "image_of_feature[" + std::to_string(i) + "]", image_of_feature[i],
                    "must be < images = " + std::to_string(images));
    }
    const std::size_t w = assignments[i].word;
    if (w == no_word) continue;
    if (w >= vocabulary_size) {
      throw_invalid(function, "assignments[" + std::to_string(i) + "].word", w,
                    "must be < vocabulary_size = " + std::to_string(vocabulary_size));
    }
    f(image_of_feature[i], w);
  }
}
}  // namespace detail

inline BagOfWords bag_of_words(std::span<const WordAssignment> assignments,
                               std::span<const std::size_t> image_of_feature, std::size_t images,
                               std::size_t vocabulary_size) {
  BagOfWords h = BagOfWords::Zero(static_cast<Eigen::Index>(images), static_cast<Eigen::Index>(vocabulary_size));
  detail::for_each_assigned(
      "cairn::bag_of_words", assignments, image_of_feature, images, vocabulary_size,
      [&](std::size_t m, std::size_t w) { ++h(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(w)); });
  return h;
}

/// bag_of_words as a cairn::SparseHistogramSet (only the non-zero counts). O(n log n + images). Throws as
/// bag_of_words.
inline SparseHistogramSet sparse_bag_of_words(std::span<const WordAssignment> assignments,
                                              std::span<const std::size_t> image_of_feature, std::size_t images,
                                              std::size_t vocabulary_size) {
  std::vector<HistogramTriple> triples;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  detail::for_each_assigned("cairn::sparse_bag_of_words", assignments, image_of_feature, images, vocabulary_size,
                            [&](std::size_t m, std::size_t w) { pairs.emplace_back(m, w); });
  std::sort(pairs.begin(), pairs.end());
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t j = i;
    while (j < pairs.size() && pairs[j] == pairs[i]) ++j;
    triples.push_back({pairs[i].first, pairs[i].second, j - i});
    i = j;
  }
  return SparseHistogramSet::from_triples(triples, images, vocabulary_size);
}

}  // namespace cairn
