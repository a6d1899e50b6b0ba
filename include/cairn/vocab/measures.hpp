// Measures of a visual vocabulary (Rituerto et al. 2016, §4.1.2 and §4.5, eqs. 8–12): total and average class
// accuracy, the normalized inverse pixel deviation S′ of the classes, the intra-class set distance, the normalized
// entropy of objects over classes or words, representative classes at th_R and object labelling through them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cairn/core/error.hpp"
#include "cairn/core/labels.hpp"
#include "cairn/measure/contingency.hpp"
#include "cairn/measure/entropy.hpp"
#include "cairn/vocab/detail/measures.hpp"

namespace cairn {

// ---------------------------------------------------------------------------------------------------------------
// Accuracy of classifying features into classes (eqs. 7–8)

/// Options of class_accuracy.
struct ClassAccuracyOptions {
  /// Features the vocabulary assigned to no word (predicted noise_label, distance ≥ th_M) count as wrong (true, the
  /// reading of eq. 7: correct / test features) or are left out of both the numerator and the denominator (false).
  bool count_unassigned = true;
};

/// Total and average class accuracy of a classification of test features into classes.
struct ClassAccuracy {
  double total = 0;    ///< A_Total: correct / features, in [0, 1] (the paper's percentage / 100)
  double average = 0;  ///< A_Average: the mean over the true classes of each class's own accuracy, in [0, 1]
  std::vector<cluster_label> classes;       ///< the true classes that occur, ascending
  std::vector<double> per_class;            ///< accuracy of each of `classes`
  std::vector<std::size_t> class_features;  ///< features of each of `classes` that were scored
  std::size_t correct = 0;                  ///< correctly classified features
  std::size_t features = 0;                 ///< scored features (all, or only the assigned ones)
  std::size_t unassigned = 0;               ///< features assigned to no word (scored or not, by the option)
};

/// A_Total = correct / features and A_Average = mean over true classes c of correct_c / features_c (Rituerto et al.
/// 2016, eqs. 7–8, as fractions). `truth[i]` is the true class of test feature i (the class of the set it was
/// tracked in, from clustering the whole sequence); `predicted[i]` the class of the word it was assigned to, or
/// noise_label when it was assigned to no word. A feature is correct when predicted == truth.
/// O(n log n). Thread-safe (pure). Throws cairn::invalid_input for empty or different-size inputs, a noise_label in
/// `truth`, or (with count_unassigned = false) no assigned feature.
inline ClassAccuracy class_accuracy(std::span<const cluster_label> truth, std::span<const cluster_label> predicted,
                                    ClassAccuracyOptions options = {}) {
  constexpr std::string_view function = "cairn::class_accuracy";
  detail::require_non_empty(function, "truth", truth.size());
  detail::require_same_size(function, "predicted", predicted.size(), "truth", truth.size());
  detail::require_no_noise_label(function, "truth", truth);
  ClassAccuracy result;
  result.classes = detail::distinct_labels(truth);
  result.per_class.assign(result.classes.size(), 0.0);
  result.class_features.assign(result.classes.size(), 0);
  std::vector<std::size_t> correct(result.classes.size(), 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool assigned = !is_noise(predicted[i]);
    if (!assigned) ++result.unassigned;
    if (!assigned && !options.count_unassigned) continue;
    const std::size_t c = detail::label_index(result.classes, truth[i]);
    ++result.class_features[c];
    ++result.features;
    if (predicted[i] == truth[i]) {
      ++correct[c];
      ++result.correct;
    }
  }
  if (result.features == 0) {
    detail::throw_invalid(function, "predicted", "no feature was assigned to a word: no accuracy to measure");
  }
  result.total = static_cast<double>(result.correct) / static_cast<double>(result.features);
  // Classes all of whose features went unassigned (count_unassigned = false) have no accuracy and are left out.
  std::size_t scored_classes = 0;
  double sum = 0;
  for (std::size_t c = 0; c < result.classes.size(); ++c) {
    if (result.class_features[c] == 0) continue;
    result.per_class[c] = static_cast<double>(correct[c]) / static_cast<double>(result.class_features[c]);
    sum += result.per_class[c];
    ++scored_classes;
  }
  result.average = sum / static_cast<double>(scored_classes);
  return result;
}

// ---------------------------------------------------------------------------------------------------------------
// Normalized inverse pixel deviation (eqs. 9–10)

/// Options of normalized_inverse_pixel_deviation.
struct PixelDeviationOptions {
  /// S_max of eq. 10. Unset: the largest S_i over the measured classes (so the worst class has S′ = 0). Set it to
  /// the largest deviation the gray levels allow (127.5 for 0 … 255) to compare S′ across vocabularies; it must be
  /// >= every S_i.
  std::optional<double> max_deviation{};
  /// The standard deviation of eq. 9 with n − 1 (sample) instead of n (population) in the denominator; a class of
  /// one feature then has S_i = 0.
  bool sample_deviation = false;
  /// A class left out (e.g. the "non-paired" class of DBSCAN's noise sets, which gathers unlike sets on purpose).
  std::optional<cluster_label> excluded_class{};
};

/// The pixel deviation S_i of every class and its normalized inverse S′_i = 1 − S_i / S_max.
struct PixelDeviation {
  std::vector<cluster_label> classes;      ///< the measured classes, ascending
  std::vector<double> deviation;           ///< S_i: mean over the pixels of the std of the class's patches there
  std::vector<double> normalized_inverse;  ///< S′_i = 1 − S_i / S_max (1 when S_max = 0)
  std::vector<std::size_t> features;       ///< patches per class
  double max_deviation = 0;                ///< the S_max used
  double mean = 0;                         ///< mean of S′_i over the classes
  double weighted_mean = 0;                ///< mean of S′_i weighted by the classes' features
};

/// S_i = mean over pixels (x, y) of std over the class's features j of I_j(x, y) (Rituerto et al. 2016, eq. 9) and
/// S′_i = 1 − S_i / S_max (eq. 10). `patches` has one row per feature (its gray-level patch, pixels in any fixed
/// order, e.g. 32 × 32 = 1024 columns), `classes[i]` the class of feature i (noise_label: in no class, left out).
/// Higher S′ means patches of a class look more alike.
/// O(n · pixels) time, O(classes · pixels) memory. Thread-safe (pure).
/// Throws cairn::invalid_input for no patches or no pixels, classes.size() != patches.rows(), a non-finite gray
/// level, no class left to measure, or a max_deviation that is not finite, is negative or is below some S_i.
template <class Derived>
PixelDeviation normalized_inverse_pixel_deviation(const Eigen::MatrixBase<Derived>& patches,
                                                  std::span<const cluster_label> classes,
                                                  PixelDeviationOptions options = {}) {
  constexpr std::string_view function = "cairn::normalized_inverse_pixel_deviation";
  const auto n = static_cast<std::size_t>(patches.rows());
  const auto pixels = static_cast<std::size_t>(patches.cols());
  detail::require_non_empty(function, "patches", n);
  detail::require_non_empty(function, "patches.cols()", pixels);
  detail::require(classes.size() == n, function, "classes.size()", classes.size(),
                  "must equal patches.rows() = " + std::to_string(n));
  for (Eigen::Index r = 0; r < patches.rows(); ++r) {
    for (Eigen::Index c = 0; c < patches.cols(); ++c) {
      const auto v = static_cast<double>(patches(r, c));
      if (!std::isfinite(v)) {
        detail::throw_invalid(function, "patches(" + std::to_string(r) + ", " + std::to_string(c) + ")", v,
                              "must be finite");
      }
    }
  }
  const auto measured = [&](std::size_t i) {
    return !is_noise(classes[i]) && !(options.excluded_class && classes[i] == *options.excluded_class);
  };
  PixelDeviation result;
  {
    std::vector<cluster_label> kept;
    for (std::size_t i = 0; i < n; ++i) {
      if (measured(i)) kept.push_back(classes[i]);
    }
    result.classes = detail::distinct_labels(kept);
  }
  if (result.classes.empty()) detail::throw_invalid(function, "classes", "no class to measure");
  const std::size_t k = result.classes.size();
  result.features.assign(k, 0);
  // Two passes (means, then squared deviations) for accuracy with gray levels far from 0.
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(pixels), static_cast<Eigen::Index>(k));
  std::vector<std::size_t> class_of(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!measured(i)) continue;
    class_of[i] = detail::label_index(result.classes, classes[i]);
    ++result.features[class_of[i]];
    mean.col(static_cast<Eigen::Index>(class_of[i])) +=
        patches.row(static_cast<Eigen::Index>(i)).transpose().template cast<double>();
  }
  for (std::size_t c = 0; c < k; ++c) {
    mean.col(static_cast<Eigen::Index>(c)) /= static_cast<double>(result.features[c]);
  }
  Eigen::MatrixXd squares = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
  for (std::size_t i = 0; i < n; ++i) {
    if (!measured(i)) continue;
    const auto c = static_cast<Eigen::Index>(class_of[i]);
    squares.col(c) +=
        (patches.row(static_cast<Eigen::Index>(i)).transpose().template cast<double>() - mean.col(c)).cwiseAbs2();
  }
  result.deviation.assign(k, 0.0);
  for (std::size_t c = 0; c < k; ++c) {
    const std::size_t m = result.features[c];
    const double denominator = options.sample_deviation ? static_cast<double>(m) - 1.0 : static_cast<double>(m);
    if (denominator <= 0) continue;  // one patch, sample deviation: 0
    result.deviation[c] = (squares.col(static_cast<Eigen::Index>(c)) / denominator).cwiseSqrt().mean();
  }
  const double largest = *std::max_element(result.deviation.begin(), result.deviation.end());
  if (options.max_deviation) {
    const double s = *options.max_deviation;
    if (!std::isfinite(s) || s < 0) detail::throw_invalid(function, "options.max_deviation", s, "must be finite, >= 0");
    if (s < largest) {
      detail::throw_invalid(function, "options.max_deviation", s,
                            "must be >= the largest class deviation " + detail::format_value(largest));
    }
    result.max_deviation = s;
  } else {
    result.max_deviation = largest;
  }
  result.normalized_inverse.assign(k, 1.0);
  double sum = 0, weighted = 0;
  std::size_t total = 0;
  for (std::size_t c = 0; c < k; ++c) {
    if (result.max_deviation > 0) result.normalized_inverse[c] = 1.0 - result.deviation[c] / result.max_deviation;
    sum += result.normalized_inverse[c];
    weighted += result.normalized_inverse[c] * static_cast<double>(result.features[c]);
    total += result.features[c];
  }
  result.mean = sum / static_cast<double>(k);
  result.weighted_mean = weighted / static_cast<double>(total);
  return result;
}

// ---------------------------------------------------------------------------------------------------------------
// Intra-class distance (§4.1.2)

/// Options of intra_class_distance.
struct IntraClassDistanceOptions {
  /// A class left out (e.g. DBSCAN's "non-paired" class, whose sets are unlike on purpose).
  std::optional<cluster_label> excluded_class{};
};

/// The mean set distance between the sets of each class.
struct IntraClassDistance {
  std::vector<cluster_label> classes;  ///< the classes of two or more sets, ascending
  std::vector<double> per_class;       ///< mean D(set_i, set_j) over the ordered pairs i ≠ j of the class
  std::vector<std::size_t> sets;       ///< sets per class
  double mean = 0;                     ///< mean of per_class over the classes (0 when no class has two sets)
  double pooled = 0;                  ///< mean over every within-class ordered pair, all classes together (0 when none)
  std::size_t singleton_classes = 0;  ///< classes of one set (no pair: left out)
};

/// The intra-class distance of Rituerto et al. 2016 (§4.1.2): for each class, the mean of the set distances D
/// (eq. 4) between its sets; `mean` averages that over the classes (each class counts once), `pooled` over all the
/// within-class pairs. `set_distances` is the m × m set-distance matrix (asymmetric allowed: both D(i, j) and D(j, i)
/// enter, so the result is that of the mean-symmetrised matrix); `set_classes[i]` the class of set i (noise_label:
/// in no class, left out). Lower is more compact.
/// O(m²). Thread-safe (pure). Throws cairn::invalid_input for an empty or non-square matrix, a size that disagrees,
/// or a non-finite or negative distance between two sets of one class.
template <class Derived>
IntraClassDistance intra_class_distance(const Eigen::MatrixBase<Derived>& set_distances,
                                        std::span<const cluster_label> set_classes,
                                        IntraClassDistanceOptions options = {}) {
  constexpr std::string_view function = "cairn::intra_class_distance";
  const auto m = static_cast<std::size_t>(set_distances.rows());
  detail::require_non_empty(function, "set_distances", m);
  detail::require(set_distances.cols() == set_distances.rows(), function, "set_distances.cols()", set_distances.cols(),
                  "must equal set_distances.rows() = " + std::to_string(m));
  detail::require(set_classes.size() == m, function, "set_classes.size()", set_classes.size(),
                  "must equal set_distances.rows() = " + std::to_string(m));
  IntraClassDistance result;
  std::vector<cluster_label> kept;
  for (const cluster_label c : set_classes) {
    if (!is_noise(c) && !(options.excluded_class && c == *options.excluded_class)) kept.push_back(c);
  }
  const std::vector<cluster_label> all = detail::distinct_labels(kept);
  std::vector<std::vector<std::size_t>> members(all.size());
  for (std::size_t i = 0; i < m; ++i) {
    const cluster_label c = set_classes[i];
    if (is_noise(c) || !detail::contains_label(all, c)) continue;
    members[detail::label_index(all, c)].push_back(i);
  }
  double pooled_sum = 0, mean_sum = 0;
  std::size_t pooled_pairs = 0;
  for (std::size_t c = 0; c < all.size(); ++c) {
    const auto& sets = members[c];
    if (sets.size() < 2) {
      ++result.singleton_classes;
      continue;
    }
    double sum = 0;
    for (const std::size_t i : sets) {
      for (const std::size_t j : sets) {
        if (i == j) continue;
        const auto d = static_cast<double>(set_distances(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        if (!std::isfinite(d) || d < 0) {
          detail::throw_invalid(function, "set_distances(" + std::to_string(i) + ", " + std::to_string(j) + ")", d,
                                "must be finite and >= 0");
        }
        sum += d;
      }
    }
    const std::size_t pairs = sets.size() * (sets.size() - 1);
    result.classes.push_back(all[c]);
    result.sets.push_back(sets.size());
    result.per_class.push_back(sum / static_cast<double>(pairs));
    mean_sum += result.per_class.back();
    pooled_sum += sum;
    pooled_pairs += pairs;
  }
  if (!result.classes.empty()) result.mean = mean_sum / static_cast<double>(result.classes.size());
  if (pooled_pairs > 0) result.pooled = pooled_sum / static_cast<double>(pooled_pairs);
  return result;
}

// ---------------------------------------------------------------------------------------------------------------
// Normalized entropy of objects over classes or words (eq. 11)

/// Options of object_entropy.
struct ObjectEntropyOptions {
  /// n of eq. 11: the number of classes (or words) of the vocabulary, some of which may receive no feature of any
  /// object. 0: the number of distinct classes (words) that occur among the scored features.
  std::size_t categories = 0;
};

/// How the features of each object spread over the classes or words.
struct ObjectEntropy {
  std::vector<cluster_label> objects;  ///< the objects that occur, ascending
  std::vector<double> entropy;         ///< normalized entropy of each object over the n categories, in [0, 1]
  std::vector<std::size_t> features;   ///< scored features of each object
  double mean = 0;                     ///< mean over the objects (each object counts once)
  double weighted_mean = 0;            ///< mean weighted by the objects' features
  std::size_t categories = 0;          ///< the n used
  std::size_t unassigned = 0;          ///< features of some object assigned to no class or word (left out)
};

/// For each object, (−Σ_i f_i log₂ f_i) / log₂ n with f_i the share of the object's features classified into class
/// (or word) i, over the n classes (words) of the vocabulary (Rituerto et al. 2016, eq. 11, Table 1): 0 when every
/// feature of the object lands in one class, 1 when they spread evenly over all n. `objects[i]` is the object of
/// feature i (noise_label: on no labelled object, left out), `assigned[i]` its class or word (noise_label: none, left
/// out and counted in `unassigned`). Built on contingency_table and row_normalized_entropy.
/// O(n log n). Thread-safe (pure). Throws cairn::invalid_input for empty or different-size inputs, no feature with both
/// an object and a class, or options.categories below the number of distinct assigned labels.
inline ObjectEntropy object_entropy(std::span<const cluster_label> objects, std::span<const cluster_label> assigned,
                                    ObjectEntropyOptions options = {}) {
  constexpr std::string_view function = "cairn::object_entropy";
  detail::require_non_empty(function, "objects", objects.size());
  detail::require_same_size(function, "assigned", assigned.size(), "objects", objects.size());
  ObjectEntropy result;
  std::vector<cluster_label> rows, columns;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (is_noise(objects[i])) continue;
    if (is_noise(assigned[i])) {
      ++result.unassigned;
      continue;
    }
    rows.push_back(objects[i]);
    columns.push_back(assigned[i]);
  }
  if (rows.empty()) detail::throw_invalid(function, "objects", "no feature has both an object and a class or word");
  const ContingencyTable table = contingency_table(rows, columns);
  result.categories = options.categories == 0 ? table.columns() : options.categories;
  if (result.categories < table.columns()) {
    detail::throw_invalid(function, "options.categories", options.categories,
                          "must be 0 or >= the " + std::to_string(table.columns()) + " classes or words that occur");
  }
  result.entropy = row_normalized_entropy(table, result.categories);
  result.objects.reserve(table.rows());
  for (const auto label : table.row_labels) result.objects.push_back(static_cast<cluster_label>(label));
  result.features = table.row_sums;
  double sum = 0, weighted = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    sum += result.entropy[r];
    weighted += result.entropy[r] * static_cast<double>(table.row_sums[r]);
  }
  result.mean = sum / static_cast<double>(table.rows());
  result.weighted_mean = weighted / static_cast<double>(table.total);
  return result;
}

// ---------------------------------------------------------------------------------------------------------------
// Representative classes (eq. 12) and object labelling through them (Fig. 9)

/// Options of representative_classes.
struct RepresentativeClassesOptions {
  /// th_R as a fraction (the paper's percentage / 100): class c represents object o when at least this share of
  /// c's key-points lie on o. Above 0.5 a class represents at most one object; below, "multi-object" classes occur.
  double threshold = 0.5;
  /// The share's denominator: all of the class's key-points (false, eq. 12), or only those on some labelled object
  /// (true: key-points on unlabelled background do not dilute the share).
  bool labelled_only = false;
};

/// Which classes represent which objects.
struct RepresentativeClasses {
  std::vector<cluster_label> objects;                        ///< the objects that occur, ascending
  std::vector<std::vector<cluster_label>> of_object;         ///< the representative classes of each object, ascending
  std::vector<cluster_label> classes;                        ///< every class that occurs, ascending
  std::vector<std::vector<cluster_label>> objects_of_class;  ///< the objects each class represents, ascending
  std::size_t representative = 0;                            ///< classes that represent at least one object
  std::size_t multi_object = 0;                              ///< classes that represent two or more objects

  /// The objects class `c` represents (empty for an unknown class or noise_label). O(log classes).
  [[nodiscard]] std::span<const cluster_label> objects_of(cluster_label c) const noexcept {
    if (is_noise(c) || !detail::contains_label(classes, c)) return {};
    return objects_of_class[detail::label_index(classes, c)];
  }
};

/// The representative classes of each object (Rituerto et al. 2016, eq. 12, Fig. 8): class c represents object o
/// when #(c's key-points on o) / #(c's key-points) >= th_R. `objects[i]` is the object of training key-point i
/// (noise_label: on no labelled object), `classes[i]` its class (noise_label: in no class, left out).
/// O(n log n). Thread-safe (pure). Throws cairn::invalid_input for empty or different-size inputs or a threshold
/// outside (0, 1].
inline RepresentativeClasses representative_classes(std::span<const cluster_label> objects,
                                                    std::span<const cluster_label> classes,
                                                    RepresentativeClassesOptions options = {}) {
  constexpr std::string_view function = "cairn::representative_classes";
  detail::require_non_empty(function, "objects", objects.size());
  detail::require_same_size(function, "classes", classes.size(), "objects", objects.size());
  detail::require(std::isfinite(options.threshold) && options.threshold > 0 && options.threshold <= 1, function,
                  "options.threshold", options.threshold, "must be in (0, 1]");
  RepresentativeClasses result;
  result.objects = detail::distinct_labels(objects);
  result.classes = detail::distinct_labels(classes);
  result.of_object.resize(result.objects.size());
  result.objects_of_class.resize(result.classes.size());
  // Counts per (class, object) and per class, in a dense table: classes × (objects + 1), the last column for
  // key-points on no object. Sparse would pay off only with very many objects, which annotated data never has.
  const std::size_t width = result.objects.size() + 1;
  std::vector<std::size_t> counts(result.classes.size() * width, 0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (is_noise(classes[i])) continue;
    const std::size_t c = detail::label_index(result.classes, classes[i]);
    const std::size_t o = is_noise(objects[i]) ? width - 1 : detail::label_index(result.objects, objects[i]);
    ++counts[c * width + o];
  }
  for (std::size_t c = 0; c < result.classes.size(); ++c) {
    std::size_t denominator = 0;
    for (std::size_t o = 0; o + 1 < width; ++o) denominator += counts[c * width + o];
    if (!options.labelled_only) denominator += counts[c * width + width - 1];
    if (denominator == 0) continue;
    for (std::size_t o = 0; o + 1 < width; ++o) {
      const double share = static_cast<double>(counts[c * width + o]) / static_cast<double>(denominator);
      if (counts[c * width + o] > 0 && share >= options.threshold) {
        result.objects_of_class[c].push_back(result.objects[o]);
        result.of_object[o].push_back(result.classes[c]);
      }
    }
    if (!result.objects_of_class[c].empty()) ++result.representative;
    if (result.objects_of_class[c].size() >= 2) ++result.multi_object;
  }
  return result;
}

/// Detections of one object by labelling key-points through representative classes.
struct ObjectDetection {
  cluster_label object = 0;
  std::size_t true_positives = 0;   ///< key-points on the object labelled with it
  std::size_t false_positives = 0;  ///< key-points not on the object labelled with it
  std::size_t false_negatives = 0;  ///< key-points on the object not labelled with it
  /// TP / (TP + FP); 1 when no key-point was labelled with the object (no false claim made).
  double precision = 1;
  /// TP / (TP + FN); 1 when no test key-point lies on the object.
  double recall = 1;
};

/// Precision and recall of object labelling, per object and over all objects.
struct ObjectLabelling {
  std::vector<ObjectDetection> objects;  ///< one per object of the RepresentativeClasses, in its order
  double precision = 1;  ///< pooled over the objects (micro average): ΣTP / Σ(TP + FP); 1 when nothing is labelled
  double recall = 1;     ///< ΣTP / Σ(TP + FN); 1 when no test key-point lies on any object
};

/// Labels test key-points with objects through representative classes and scores the labelling (Rituerto et al.
/// 2016, §4.5.2, Fig. 9): a key-point classified into class c (the class of the word it was assigned to, noise_label
/// when its nearest word is at distance ≥ th_M) is labelled with every object c represents. `objects[i]` is the true
/// object of test key-point i (noise_label: on no labelled object; a key-point on an object the training data did not
/// have is scored like one on no object). Sweeping th_M means calling this with each th_M's assignment.
/// O(n log classes). Thread-safe (pure). Throws cairn::invalid_input for empty or different-size inputs.
inline ObjectLabelling object_labelling(const RepresentativeClasses& representatives,
                                        std::span<const cluster_label> objects,
                                        std::span<const cluster_label> classes) {
  constexpr std::string_view function = "cairn::object_labelling";
  detail::require_non_empty(function, "objects", objects.size());
  detail::require_same_size(function, "classes", classes.size(), "objects", objects.size());
  ObjectLabelling result;
  result.objects.resize(representatives.objects.size());
  for (std::size_t o = 0; o < representatives.objects.size(); ++o)
    result.objects[o].object = representatives.objects[o];
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const bool on_known = !is_noise(objects[i]) && detail::contains_label(representatives.objects, objects[i]);
    const std::size_t truth = on_known ? detail::label_index(representatives.objects, objects[i]) : 0;
    bool found = false;
    for (const cluster_label o : representatives.objects_of(classes[i])) {
      const std::size_t index = detail::label_index(representatives.objects, o);
      if (on_known && index == truth) {
        ++result.objects[index].true_positives;
        found = true;
      } else {
        ++result.objects[index].false_positives;
      }
    }
    if (on_known && !found) ++result.objects[truth].false_negatives;
  }
  std::size_t tp = 0, fp = 0, fn = 0;
  for (ObjectDetection& d : result.objects) {
    if (d.true_positives + d.false_positives > 0) {
      d.precision = static_cast<double>(d.true_positives) / static_cast<double>(d.true_positives + d.false_positives);
    }
    if (d.true_positives + d.false_negatives > 0) {
      d.recall = static_cast<double>(d.true_positives) / static_cast<double>(d.true_positives + d.false_negatives);
    }
    tp += d.true_positives;
    fp += d.false_positives;
    fn += d.false_negatives;
  }
  if (tp + fp > 0) result.precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
  if (tp + fn > 0) result.recall = static_cast<double>(tp) / static_cast<double>(tp + fn);
  return result;
}

}  // namespace cairn
