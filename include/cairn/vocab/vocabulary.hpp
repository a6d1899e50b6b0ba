// The enhanced visual vocabulary (Rituerto, Andreasson, Murillo, Lilienthal & Guerrero 2016, §3.3): k-means inside
// each class of tracked sets on the descriptors only, k_i = ⌈K · features_i / features_total⌉ words for class i,
// each word with the mean altitude of its features; and the plain k-means vocabulary of the same size as baseline.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "cairn/cluster/kmeans.hpp"
#include "cairn/core/detail/int128.hpp"
#include "cairn/core/error.hpp"
#include "cairn/core/parallel.hpp"
#include "cairn/vocab/altitude.hpp"
#include "cairn/vocab/classes.hpp"
#include "cairn/vocab/features.hpp"

namespace cairn {

/// How a word's altitude is averaged from its features' θ.
enum class AngleMean {
  circular,    ///< atan2(Σ sin θ, Σ cos θ) reduced to [0, 2π): consistent with differences wrapped to [0, π]
  arithmetic,  ///< Σ θ / n, as the paper's "average altitude" (the same for angles within a half-turn of each other
               ///< up to rounding; wrong across 0 = 2π)
};

/// Options of build_vocabulary and build_kmeans_vocabulary.
struct VocabularyOptions {
  std::size_t words = 1000;  ///< K, the total number of words asked for (≥ 1; the paper: 3000)
  AngleMean angle_mean = AngleMean::circular;
  KMeansOptions kmeans{};     ///< per-class k-means (seed, iterations, restarts, threads)
  AltitudePenalty penalty{};  ///< kept with the vocabulary: the d that assignment uses
};

/// How a vocabulary was made, saved with it (the file format records every field).
struct VocabularyParameters {
  std::size_t words = 0;      ///< K asked for (the vocabulary may hold up to one more word per class)
  bool enhanced = true;       ///< false for the plain k-means baseline (then the class options are unused)
  SetClassOptions classes{};  ///< the options that made the classes (threads not recorded)
  AngleMean angle_mean = AngleMean::circular;
  std::uint64_t seed = 0;  ///< the k-means seed
};

/// A vocabulary: W words, each a descriptor (row w of `words`), an altitude and the class it was made in.
template <class T = float>
struct Vocabulary {
  using scalar = T;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> words;  ///< W × d
  std::vector<double> theta;                                                ///< W mean altitudes, radians
  std::vector<std::size_t> word_class;                                      ///< W classes, 0 … class_count − 1
  std::size_t class_count = 0;
  std::size_t non_paired_class = SetClasses::no_class;  ///< the class of the non-paired sets, or no_class
  AltitudePenalty penalty{};                            ///< the f of the distance d used to assign features
  VocabularyParameters parameters{};                    ///< how it was made

  [[nodiscard]] std::size_t size() const noexcept { return theta.size(); }
  [[nodiscard]] std::size_t dimension() const noexcept { return static_cast<std::size_t>(words.cols()); }
};

/// k_i = ⌈K · n_i / N⌉ for classes of n_i features (N = Σ n_i), clamped to [1, n_i] (eq. 5 of Rituerto et al. 2016;
/// computed in integers, so exact). The total may exceed K by up to the number of classes (every k_i is rounded
/// up). O(classes). Throws cairn::invalid_input for K = 0, no classes, or a class without features.
inline std::vector<std::size_t> words_per_class(std::span<const std::size_t> features_per_class, std::size_t K) {
  constexpr std::string_view function = "cairn::words_per_class";
  if (K == 0) detail::throw_invalid(function, "K", K, "must be at least 1");
  detail::require_non_empty(function, "features_per_class", features_per_class.size());
  std::size_t total = 0;
  for (std::size_t c = 0; c < features_per_class.size(); ++c) {
    if (features_per_class[c] == 0) {
      detail::throw_invalid(function, "features_per_class[" + std::to_string(c) + "]", 0, "must be at least 1");
    }
    total += features_per_class[c];
  }
  std::vector<std::size_t> k(features_per_class.size());
  for (std::size_t c = 0; c < k.size(); ++c) {
    const std::size_t n = features_per_class[c];
    // ⌈K·n / N⌉ in 128 bits: K·n can pass 2^64 only for absurd sizes, but costs nothing to rule out
    const detail::uint128 product = static_cast<detail::uint128>(K) * n;
    const auto rounded = static_cast<std::size_t>((product + total - 1) / total);
    k[c] = std::clamp<std::size_t>(rounded, 1, n);
  }
  return k;
}

namespace detail {

inline double mean_angle(std::span<const double> angles, AngleMean mean) {
  if (mean == AngleMean::arithmetic) {
    double sum = 0.0;
    for (const double a : angles) sum += a;
    return sum / static_cast<double>(angles.size());
  }
  double s = 0.0, c = 0.0;
  for (const double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  return reduce_angle(std::atan2(s, c));
}

inline void check_vocabulary_options(std::string_view function, const VocabularyOptions& options) {
  if (options.words == 0) throw_invalid(function, "options.words", options.words, "must be at least 1");
  const auto m = static_cast<int>(options.angle_mean);
  if (m < 0 || m > 1) throw_invalid(function, "options.angle_mean", m, "must be circular or arithmetic");
}

/// Appends k words made by k-means of the features `members` (indices into the store) to `out`, class `cls`.
template <class T>
void add_class_words(const FeatureStore<T>& store, std::span<const std::size_t> members, std::size_t k, std::size_t cls,
                     const VocabularyOptions& options, std::vector<T>& words, std::vector<double>& theta,
                     std::vector<std::size_t>& word_class) {
  const std::size_t d = store.dimension();
  const std::size_t n = members.size();
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(static_cast<Eigen::Index>(n),
                                                                      static_cast<Eigen::Index>(d));
  for (std::size_t i = 0; i < n; ++i) {
    const T* row = store.descriptor_data(members[i]);
    for (std::size_t j = 0; j < d; ++j) x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j];
  }
  KMeansOptions kmeans_options = options.kmeans;
  kmeans_options.weights = {};
  const KMeansResult result = kmeans(x, k, kmeans_options);
  std::vector<std::vector<double>> angles(k);
  for (std::size_t i = 0; i < n; ++i) angles[result.labels[i]].push_back(store.theta(members[i]));
  for (std::size_t w = 0; w < k; ++w) {
    for (std::size_t j = 0; j < d; ++j) {
      words.push_back(static_cast<T>(result.centres(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(j))));
    }
    // a centre k-means leaves without members (possible only with duplicate points) keeps the class's mean altitude
    std::vector<double> all;
    if (angles[w].empty()) {
      for (const std::size_t f : members) all.push_back(store.theta(f));
    }
    theta.push_back(mean_angle(angles[w].empty() ? std::span<const double>(all) : std::span<const double>(angles[w]),
                               options.angle_mean));
    word_class.push_back(cls);
  }
}

template <class T>
Vocabulary<T> finish_vocabulary(std::size_t d, std::vector<T>&& words, std::vector<double>&& theta,
                                std::vector<std::size_t>&& word_class, std::size_t classes, std::size_t non_paired,
                                const VocabularyOptions& options, const SetClasses* set_classes) {
  Vocabulary<T> v;
  const auto W = static_cast<Eigen::Index>(theta.size());
  v.words = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      words.data(), W, static_cast<Eigen::Index>(d));
  v.theta = std::move(theta);
  v.word_class = std::move(word_class);
  v.class_count = classes;
  v.non_paired_class = non_paired;
  v.penalty = options.penalty;
  v.parameters.words = options.words;
  v.parameters.enhanced = set_classes != nullptr;
  if (set_classes != nullptr) v.parameters.classes = set_classes->options;
  v.parameters.classes.threads = {};
  v.parameters.angle_mean = options.angle_mean;
  v.parameters.seed = options.kmeans.seed;
  return v;
}

}  // namespace detail

/// The enhanced vocabulary: for each class i of `classes` (from classify_sets on the same store's sets), k-means
/// on the descriptors of its features (options.kmeans, descriptors only) into k_i = words_per_class words; each word
/// keeps the mean altitude (options.angle_mean) of the features k-means put in it. Words are ordered by class, then
/// by k-means centre. Floating-point descriptors only (k-means needs means).
/// Complexity: Σ_i O(iterations · n_i · k_i · d). Deterministic for a given options.kmeans.seed, for any thread count.
/// Thread safety: reentrant. Throws cairn::invalid_input for an empty store, classes of another size than the
/// store's sets, a class index out of range, K = 0, or bad k-means options.
template <class T>
requires std::is_floating_point_v<T> Vocabulary<T> build_vocabulary(const FeatureStore<T>& store,
                                                                    const SetClasses& classes,
                                                                    const VocabularyOptions& options = {}) {
  constexpr std::string_view function = "cairn::build_vocabulary";
  if (store.size() == 0) detail::throw_invalid(function, "store", "has no features");
  detail::check_vocabulary_options(function, options);
  detail::require_same_size(function, "classes.class_of_set", classes.class_of_set.size(), "store sets",
                            store.set_count());
  std::vector<std::vector<std::size_t>> members(classes.class_count);
  const auto offsets = store.offsets();
  for (std::size_t s = 0; s < store.set_count(); ++s) {
    const std::size_t c = classes.class_of_set[s];
    if (c >= classes.class_count) {
      detail::throw_invalid(function, "classes.class_of_set[" + std::to_string(s) + "]", c,
                            "must be < classes.class_count = " + std::to_string(classes.class_count));
    }
    for (std::size_t f = offsets[s]; f < offsets[s + 1]; ++f) members[c].push_back(f);
  }
  std::vector<std::size_t> counts;
  std::vector<std::size_t> present;  // classes with features (every class of classify_sets has some)
  for (std::size_t c = 0; c < members.size(); ++c) {
    if (!members[c].empty()) {
      counts.push_back(members[c].size());
      present.push_back(c);
    }
  }
  const std::vector<std::size_t> k = words_per_class(counts, options.words);
  std::vector<T> words;
  std::vector<double> theta;
  std::vector<std::size_t> word_class;
  for (std::size_t q = 0; q < present.size(); ++q) {
    detail::add_class_words(store, members[present[q]], k[q], present[q], options, words, theta, word_class);
  }
  return detail::finish_vocabulary<T>(store.dimension(), std::move(words), std::move(theta), std::move(word_class),
                                      classes.class_count, classes.non_paired_class, options, &classes);
}

/// The baseline: plain k-means of every descriptor in the store into options.words words (capped at the number of
/// features), one class, each word with the mean altitude of its features. Complexity and errors as
/// build_vocabulary.
template <class T>
requires std::is_floating_point_v<T> Vocabulary<T> build_kmeans_vocabulary(const FeatureStore<T>& store,
                                                                           const VocabularyOptions& options = {}) {
  constexpr std::string_view function = "cairn::build_kmeans_vocabulary";
  if (store.size() == 0) detail::throw_invalid(function, "store", "has no features");
  detail::check_vocabulary_options(function, options);
  std::vector<std::size_t> all(store.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = f;
  std::vector<T> words;
  std::vector<double> theta;
  std::vector<std::size_t> word_class;
  detail::add_class_words(store, std::span<const std::size_t>(all), std::min(options.words, store.size()), 0, options,
                          words, theta, word_class);
  return detail::finish_vocabulary<T>(store.dimension(), std::move(words), std::move(theta), std::move(word_class), 1,
                                      SetClasses::no_class, options, nullptr);
}

}  // namespace cairn
