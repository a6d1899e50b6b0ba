// Tests for include/cairn/vocab/measures.hpp: the measures of a visual vocabulary of Rituerto et al. (2016, eqs. 7–12)
// on hand-made cases whose values are computed by hand in the comments.
#include <cairn/vocab/measures.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "support/catch.hpp"
#include "support/messages.hpp"

using cairn::cluster_label;
using cairn::noise_label;
using cairn::testing::invalid_input_message;
using Labels = std::vector<cluster_label>;

TEST_CASE("class_accuracy: A_Total and A_Average by hand", "[vocab][measures]") {
  // Class 0: 2 of 3 right; class 1: 1 of 2 right (one unassigned); class 2: 1 of 1.
  const Labels truth{0, 0, 0, 1, 1, 2};
  const Labels predicted{0, 0, 1, 1, noise_label, 2};
  const auto a = cairn::class_accuracy(truth, predicted);
  CHECK(a.correct == 4);
  CHECK(a.features == 6);
  CHECK(a.unassigned == 1);
  CHECK(a.total == Approx(4.0 / 6.0));
  CHECK(a.classes == Labels{0, 1, 2});
  CHECK(a.class_features == std::vector<std::size_t>{3, 2, 1});
  CHECK(a.per_class[0] == Approx(2.0 / 3.0));
  CHECK(a.per_class[1] == Approx(0.5));
  CHECK(a.per_class[2] == Approx(1.0));
  CHECK(a.average == Approx((2.0 / 3.0 + 0.5 + 1.0) / 3.0));

  // Leaving the unassigned feature out: 4 of 5, class 1 becomes 1 of 1.
  const auto b = cairn::class_accuracy(truth, predicted, {.count_unassigned = false});
  CHECK(b.features == 5);
  CHECK(b.total == Approx(0.8));
  CHECK(b.average == Approx((2.0 / 3.0 + 1.0 + 1.0) / 3.0));

  // A class all of whose features went unassigned has no accuracy when they are left out.
  const auto c = cairn::class_accuracy(Labels{0, 1, 1}, Labels{noise_label, 1, 0}, {.count_unassigned = false});
  CHECK(c.total == Approx(0.5));
  CHECK(c.average == Approx(0.5));
  CHECK(c.class_features[0] == 0);

  // Perfect and hopeless.
  CHECK(cairn::class_accuracy(truth, truth).average == 1.0);
  CHECK(cairn::class_accuracy(truth, Labels(6, 9)).total == 0.0);
}

TEST_CASE("class_accuracy: bad input", "[vocab][measures]") {
  CHECK(invalid_input_message([] { (void)cairn::class_accuracy(Labels{}, Labels{}); }) ==
        "cairn::class_accuracy: truth: must not be empty");
  CHECK(invalid_input_message([] {
          (void)cairn::class_accuracy(Labels{1, 2}, Labels{1});
        }) == "cairn::class_accuracy: predicted.size() = 1: must equal truth.size() = 2");
  CHECK(invalid_input_message([] {
          (void)cairn::class_accuracy(Labels{1, noise_label}, Labels{1, 1});
        }) == "cairn::class_accuracy: truth[1] = noise_label: every item needs a label here");
  CHECK(invalid_input_message([] {
          (void)cairn::class_accuracy(Labels{1}, Labels{noise_label}, {.count_unassigned = false});
        }) == "cairn::class_accuracy: predicted: no feature was assigned to a word: no accuracy to measure");
}

TEST_CASE("normalized_inverse_pixel_deviation: eqs. 9-10 by hand", "[vocab][measures]") {
  // Two-pixel patches. Class 0: (0, 10), (2, 10): std per pixel 1, 0 -> S = 0.5. Class 1: (0, 0), (4, 8): std 2, 4
  // -> S = 3. Class 2: one patch -> S = 0. A feature in no class is left out.
  Eigen::MatrixXd patches(6, 2);
  patches << 0, 10, 2, 10, 0, 0, 4, 8, 7, 7, 100, -50;
  const Labels classes{0, 0, 1, 1, 2, noise_label};
  const auto s = cairn::normalized_inverse_pixel_deviation(patches, classes);
  CHECK(s.classes == Labels{0, 1, 2});
  CHECK(s.features == std::vector<std::size_t>{2, 2, 1});
  CHECK(s.deviation[0] == Approx(0.5));
  CHECK(s.deviation[1] == Approx(3.0));
  CHECK(s.deviation[2] == 0.0);
  CHECK(s.max_deviation == Approx(3.0));
  CHECK(s.normalized_inverse[0] == Approx(5.0 / 6.0));
  CHECK(s.normalized_inverse[1] == Approx(0.0).margin(1e-12));
  CHECK(s.normalized_inverse[2] == 1.0);
  CHECK(s.mean == Approx((5.0 / 6.0 + 0.0 + 1.0) / 3.0));
  CHECK(s.weighted_mean == Approx((5.0 / 6.0 * 2 + 0.0 * 2 + 1.0) / 5.0));

  // Sample deviation: class 0 sqrt(2)/2, class 1 3 sqrt(2); one patch 0. A fixed S_max of 127.5 (8-bit gray levels).
  const auto t =
      cairn::normalized_inverse_pixel_deviation(patches, classes, {.max_deviation = 127.5, .sample_deviation = true});
  CHECK(t.deviation[0] == Approx(std::sqrt(2.0) / 2));
  CHECK(t.deviation[1] == Approx(3 * std::sqrt(2.0)));
  CHECK(t.normalized_inverse[1] == Approx(1 - 3 * std::sqrt(2.0) / 127.5));
  CHECK(t.max_deviation == 127.5);

  // Leaving class 1 out: S_max is class 0's.
  const auto u = cairn::normalized_inverse_pixel_deviation(patches, classes, {.excluded_class = cluster_label{1}});
  CHECK(u.classes == Labels{0, 2});
  CHECK(u.normalized_inverse[0] == Approx(0.0).margin(1e-12));

  // Float patches, gray levels far from zero (the two-pass deviation keeps them exact).
  Eigen::MatrixXf big(2, 1);
  big << 1.0e6F, 1.0e6F + 2.0F;
  CHECK(cairn::normalized_inverse_pixel_deviation(big, Labels{3, 3}, {.max_deviation = 2.0}).deviation[0] ==
        Approx(1.0));

  // All patches of every class equal: S_max = 0, S' = 1.
  const Eigen::MatrixXd flat = Eigen::MatrixXd::Constant(3, 4, 9.0);
  CHECK(cairn::normalized_inverse_pixel_deviation(flat, Labels{0, 0, 1}).mean == 1.0);
}

TEST_CASE("normalized_inverse_pixel_deviation: bad input", "[vocab][measures]") {
  Eigen::MatrixXd patches(2, 2);
  patches << 0, 1, 2, std::numeric_limits<double>::quiet_NaN();
  CHECK(invalid_input_message([&] {
          (void)cairn::normalized_inverse_pixel_deviation(patches, Labels{0, 0});
        }) == "cairn::normalized_inverse_pixel_deviation: patches(1, 1) = nan: must be finite");
  patches(1, 1) = 3;
  CHECK(invalid_input_message([&] { (void)cairn::normalized_inverse_pixel_deviation(patches, Labels{0}); }) ==
        "cairn::normalized_inverse_pixel_deviation: classes.size() = 1: must equal patches.rows() = 2");
  CHECK(invalid_input_message([&] {
          (void)cairn::normalized_inverse_pixel_deviation(patches, Labels{noise_label, noise_label});
        }) == "cairn::normalized_inverse_pixel_deviation: classes: no class to measure");
  CHECK(invalid_input_message([&] {
          (void)cairn::normalized_inverse_pixel_deviation(patches, Labels{0, 0}, {.max_deviation = 0.5});
        }) ==
        "cairn::normalized_inverse_pixel_deviation: options.max_deviation = 0.5: must be >= the largest class "
        "deviation 1");
  CHECK(invalid_input_message([&] {
          (void)cairn::normalized_inverse_pixel_deviation(Eigen::MatrixXd(0, 3), Labels{});
        }) == "cairn::normalized_inverse_pixel_deviation: patches: must not be empty");
}

TEST_CASE("intra_class_distance: per class, mean over classes, pooled", "[vocab][measures]") {
  // Sets 0, 1, 2 in class 0 (asymmetric distances), set 3 alone in class 1, set 4 in no class.
  Eigen::MatrixXd d(5, 5);
  d << 0, 1, 2, 9, 9,  //
      3, 0, 4, 9, 9,   //
      5, 6, 0, 9, 9,   //
      9, 9, 9, 0, 9,   //
      9, 9, 9, 9, 0;
  const auto r = cairn::intra_class_distance(d, Labels{0, 0, 0, 1, noise_label});
  CHECK(r.classes == Labels{0});
  CHECK(r.sets == std::vector<std::size_t>{3});
  CHECK(r.per_class[0] == Approx((1 + 2 + 3 + 4 + 5 + 6) / 6.0));
  CHECK(r.mean == Approx(3.5));
  CHECK(r.singleton_classes == 1);
  CHECK(r.pooled == Approx(3.5));

  // Two classes of different sizes: the mean counts each class once, the pooled mean each pair.
  // Class 0 = {0, 1}: (1 + 3) / 2 = 2. Class 2 = {2, 3, 4}: all six ordered pairs are 9.
  const auto s = cairn::intra_class_distance(d, Labels{0, 0, 2, 2, 2});
  CHECK(s.per_class[0] == Approx(2.0));
  CHECK(s.per_class[1] == Approx(9.0));
  CHECK(s.mean == Approx(5.5));
  CHECK(s.pooled == Approx((4.0 + 54.0) / 8.0));

  // Excluding a class (the "non-paired" one).
  const auto t = cairn::intra_class_distance(d, Labels{0, 0, 2, 2, 2}, {.excluded_class = cluster_label{2}});
  CHECK(t.classes == Labels{0});
  CHECK(t.mean == Approx(2.0));

  // No class of two sets: zeros.
  CHECK(cairn::intra_class_distance(d, Labels{0, 1, 2, 3, 4}).mean == 0.0);
}

TEST_CASE("intra_class_distance: bad input", "[vocab][measures]") {
  CHECK(invalid_input_message([] {
          (void)cairn::intra_class_distance(Eigen::MatrixXd(2, 3), Labels{0, 0});
        }) == "cairn::intra_class_distance: set_distances.cols() = 3: must equal set_distances.rows() = 2");
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(2, 2);
  d(1, 0) = -1;
  CHECK(invalid_input_message([&] { (void)cairn::intra_class_distance(d, Labels{0}); }) ==
        "cairn::intra_class_distance: set_classes.size() = 1: must equal set_distances.rows() = 2");
  CHECK(invalid_input_message([&] {
          (void)cairn::intra_class_distance(d, Labels{0, 0});
        }) == "cairn::intra_class_distance: set_distances(1, 0) = -1: must be finite and >= 0");
  // A bad distance between sets of different classes is never read.
  CHECK(cairn::intra_class_distance(d, Labels{0, 1}).mean == 0.0);
}

TEST_CASE("object_entropy: one object per class is 0, even spread is 1", "[vocab][measures]") {
  // Each object in its own class: entropy 0 (Table 1's best case).
  const auto a = cairn::object_entropy(Labels{0, 0, 1, 1, 2}, Labels{5, 5, 7, 7, 9});
  CHECK(a.objects == Labels{0, 1, 2});
  CHECK(a.entropy == std::vector<double>{0.0, 0.0, 0.0});
  CHECK(a.mean == 0.0);
  CHECK(a.categories == 3);

  // Object 0 spread evenly over classes 1 and 2, object 1 all in class 1; features on no object and unassigned
  // features left out. n = 2 classes occur: object 0 -> 1, object 1 -> 0.
  const Labels objects{0, 0, 1, 1, 1, noise_label, 0};
  const Labels classes{1, 2, 1, 1, 1, 2, noise_label};
  const auto b = cairn::object_entropy(objects, classes);
  CHECK(b.entropy[0] == Approx(1.0));
  CHECK(b.entropy[1] == 0.0);
  CHECK(b.features == std::vector<std::size_t>{2, 3});
  CHECK(b.unassigned == 1);
  CHECK(b.mean == Approx(0.5));
  CHECK(b.weighted_mean == Approx(2.0 / 5.0));

  // Over a vocabulary of 4 classes (two never used): object 0 -> log2(2) / log2(4) = 0.5.
  const auto c = cairn::object_entropy(objects, classes, {.categories = 4});
  CHECK(c.categories == 4);
  CHECK(c.entropy[0] == Approx(0.5));

  // Hand-computed: 1, 1, 2 of 4 features over 3 of 8 words: (-(2 · 1/4 log2 1/4) - 1/2 log2 1/2) / 3 = 1.5 / 3.
  const auto d = cairn::object_entropy(Labels{4, 4, 4, 4}, Labels{0, 1, 2, 2}, {.categories = 8});
  CHECK(d.entropy[0] == Approx(0.5));
  // The same through the measure module's row entropy over the same n.
  const auto table = cairn::contingency_table(Labels{4, 4, 4, 4}, Labels{0, 1, 2, 2});
  CHECK(cairn::row_normalized_entropy(table, 8)[0] == Approx(0.5));
  CHECK(cairn::row_normalized_entropy(table)[0] == Approx(1.5 / std::log2(3.0)));
}

TEST_CASE("object_entropy: bad input", "[vocab][measures]") {
  CHECK(invalid_input_message([] {
          (void)cairn::object_entropy(Labels{0, noise_label}, Labels{noise_label, 1});
        }) == "cairn::object_entropy: objects: no feature has both an object and a class or word");
  CHECK(invalid_input_message([] {
          (void)cairn::object_entropy(Labels{0, 0}, Labels{1, 2}, {.categories = 1});
        }) == "cairn::object_entropy: options.categories = 1: must be 0 or >= the 2 classes or words that occur");
  CHECK(invalid_input_message([] { (void)cairn::object_entropy(Labels{0}, Labels{}); }) ==
        "cairn::object_entropy: assigned.size() = 0: must equal objects.size() = 1");
  const auto table = cairn::contingency_table(Labels{0, 0}, Labels{1, 2});
  CHECK(invalid_input_message([&] { (void)cairn::row_normalized_entropy(table, 1); }) ==
        "cairn::row_normalized_entropy: categories = 1: must be >= table.columns() = 2");
}

namespace {

// Training key-points. Class 10: 3 on object 0, 1 on object 1 (75 % object 0). Class 11: 2 on object 1, 2 on no
// object (50 % object 1 of all, 100 % of the labelled ones). Class 12: 1 on object 0, 1 on object 1 (50 % each).
// Class 13: only background. One key-point in no class.
const Labels training_objects{0, 0, 0, 1, 1, 1, noise_label, noise_label, 0, 1, noise_label, 0};
const Labels training_classes{10, 10, 10, 10, 11, 11, 11, 11, 12, 12, 13, noise_label};

}  // namespace

TEST_CASE("representative_classes: eq. 12 at several th_R", "[vocab][measures]") {
  const auto r = cairn::representative_classes(training_objects, training_classes, {.threshold = 0.5});
  CHECK(r.objects == Labels{0, 1});
  CHECK(r.classes == Labels{10, 11, 12, 13});
  CHECK(r.of_object[0] == Labels{10, 12});
  CHECK(r.of_object[1] == Labels{11, 12});
  CHECK(r.objects_of(12).size() == 2);
  CHECK(r.representative == 3);
  CHECK(r.multi_object == 1);
  CHECK(r.objects_of(13).empty());
  CHECK(r.objects_of(99).empty());
  CHECK(r.objects_of(noise_label).empty());

  // Above 50 %: class 12 is no longer representative, class 11 only when background is not counted.
  const auto s = cairn::representative_classes(training_objects, training_classes, {.threshold = 0.6});
  CHECK(s.of_object[0] == Labels{10});
  CHECK(s.of_object[1].empty());
  CHECK(s.multi_object == 0);
  const auto t =
      cairn::representative_classes(training_objects, training_classes, {.threshold = 0.6, .labelled_only = true});
  CHECK(t.of_object[1] == Labels{11});

  // Low th_R: class 10 also represents object 1 (25 %).
  const auto u = cairn::representative_classes(training_objects, training_classes, {.threshold = 0.25});
  CHECK(u.objects_of(10).size() == 2);

  CHECK(invalid_input_message([] {
          (void)cairn::representative_classes(training_objects, training_classes, {.threshold = 0});
        }) == "cairn::representative_classes: options.threshold = 0: must be in (0, 1]");
}

TEST_CASE("object_labelling: precision and recall through representative classes", "[vocab][measures]") {
  const auto r = cairn::representative_classes(training_objects, training_classes, {.threshold = 0.6});
  // Object 0 is represented by class 10 only; object 1 by none.
  // Test: on object 0: classes 10, 10, 11, unassigned -> TP 2, FN 2. On object 1: class 10 -> FP for object 0, FN 1.
  // On no object: class 10 -> FP; class 12 -> nothing.
  const Labels objects{0, 0, 0, 0, 1, noise_label, noise_label};
  const Labels classes{10, 10, 11, noise_label, 10, 10, 12};
  const auto l = cairn::object_labelling(r, objects, classes);
  REQUIRE(l.objects.size() == 2);
  CHECK(l.objects[0].object == 0);
  CHECK(l.objects[0].true_positives == 2);
  CHECK(l.objects[0].false_positives == 2);
  CHECK(l.objects[0].false_negatives == 2);
  CHECK(l.objects[0].precision == Approx(0.5));
  CHECK(l.objects[0].recall == Approx(0.5));
  CHECK(l.objects[1].true_positives == 0);
  CHECK(l.objects[1].false_negatives == 1);
  CHECK(l.objects[1].precision == 1.0);  // never claimed
  CHECK(l.objects[1].recall == 0.0);
  CHECK(l.precision == Approx(2.0 / 4.0));
  CHECK(l.recall == Approx(2.0 / 5.0));

  // A multi-object class labels a key-point with both objects: one is right, the other a false positive.
  const auto m = cairn::representative_classes(training_objects, training_classes, {.threshold = 0.5});
  const auto n = cairn::object_labelling(m, Labels{1}, Labels{12});
  CHECK(n.objects[0].false_positives == 1);
  CHECK(n.objects[1].true_positives == 1);
  CHECK(n.precision == Approx(0.5));
  CHECK(n.recall == 1.0);

  CHECK(invalid_input_message([&] { (void)cairn::object_labelling(r, Labels{0}, Labels{}); }) ==
        "cairn::object_labelling: classes.size() = 0: must equal objects.size() = 1");
}
