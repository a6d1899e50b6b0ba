// ROC and precision–recall curves: hand-computed vertices, ties as diagonal segments, collinear dropping,
// direction, label types, Eigen inputs, and scikit-learn 1.2.1's roc_curve / precision_recall_curve.
#include <cairn/roc.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roc_test_support.hpp"
#include "support/catch.hpp"

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}

TEST_CASE("roc_curve: the known 4-sample vector, vertex by vertex", "[roc][curve]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  const cairn::RocCurve roc = cairn::roc_curve(scores, labels);
  // Descending: 0.8 (+), 0.4 (−), 0.35 (+), 0.1 (−).
  REQUIRE(roc.size() == 5);
  CHECK(roc.thresholds == std::vector<double>{0.8, 0.4, 0.35, 0.1, -inf});
  CHECK(roc.fall_out == std::vector<double>{0.0, 0.0, 0.5, 0.5, 1.0});
  CHECK(roc.recall == std::vector<double>{0.0, 0.5, 0.5, 1.0, 1.0});
  CHECK(roc.true_positives == std::vector<double>{0, 1, 1, 2, 2});
  CHECK(roc.false_positives == std::vector<double>{0, 0, 1, 1, 2});
  CHECK(roc.positives == 2.0);
  CHECK(roc.negatives == 2.0);
  CHECK(cairn::auc(roc) == 0.75);
}

TEST_CASE("roc_curve: a tie between classes is one diagonal segment", "[roc][curve]") {
  // scores .1 .4 .4 .8 .6 .6, labels 0 0 1 1 0 1: the tie at .6 (one +, one −) and at .4 (one +, one −).
  const std::vector<double> scores{0.1, 0.4, 0.4, 0.8, 0.6, 0.6};
  const std::vector<int> labels{0, 0, 1, 1, 0, 1};
  const auto roc = cairn::roc_curve(scores, labels);
  REQUIRE(roc.size() == 5);  // 4 distinct scores + the origin
  CHECK(roc.thresholds == std::vector<double>{0.8, 0.6, 0.4, 0.1, -inf});
  CHECK(roc.true_positives == std::vector<double>{0, 1, 2, 3, 3});
  CHECK(roc.false_positives == std::vector<double>{0, 0, 1, 2, 3});
  // Area: 1/3·(1/3 + 2/3)/2 + 1/3·(2/3 + 1)/2 + 1/3·1 = 1/6 + 5/18 + 1/3 = 7/9.
  CHECK(cairn::auc(roc) == Approx(7.0 / 9.0).epsilon(1e-15));
}

TEST_CASE("roc_curve: drop_collinear removes exactly the vertices on a straight segment", "[roc][curve]") {
  // Descending: +, +, −, −: the full curve (0,0) (0,½) (0,1) (½,1) (1,1) has two collinear middle vertices.
  const std::vector<double> scores{4, 3, 2, 1};
  const std::vector<int> labels{1, 1, 0, 0};
  const auto full = cairn::roc_curve(scores, labels);
  REQUIRE(full.size() == 5);
  const auto thin = cairn::roc_curve(scores, labels, {.drop_collinear = true});
  CHECK(thin.fall_out == std::vector<double>{0.0, 0.0, 1.0});
  CHECK(thin.recall == std::vector<double>{0.0, 1.0, 1.0});
  CHECK(thin.thresholds == std::vector<double>{4.0, 2.0, -inf});  // the kept vertex keeps its own β

  // Two diagonal tie groups with the same slope (2+2− then 1+1−) collapse into one segment.
  const std::vector<double> tied{5, 5, 5, 5, 3, 3, 1};
  const std::vector<int> tied_labels{1, 1, 0, 0, 1, 0, 0};
  const auto tied_thin = cairn::roc_curve(tied, tied_labels, {.drop_collinear = true});
  CHECK(tied_thin.true_positives == std::vector<double>{0, 3, 3});
  CHECK(tied_thin.false_positives == std::vector<double>{0, 3, 4});
  CHECK(tied_thin.thresholds == std::vector<double>{5.0, 1.0, -inf});

  // Random data: the thinned curve is a subset with the same area and no collinear triple left.
  const auto data = roc_test::random_samples(11, 300, 8, 0.7);
  const auto a = cairn::roc_curve(data.scores, data.labels);
  const auto b = cairn::roc_curve(data.scores, data.labels, {.drop_collinear = true});
  CHECK(b.size() < a.size());
  CHECK(cairn::auc(b) == Approx(cairn::auc(a)).epsilon(1e-13));
  std::set<double> full_thresholds(a.thresholds.begin(), a.thresholds.end());
  for (std::size_t k = 0; k < b.size(); ++k) CHECK(full_thresholds.count(b.thresholds[k]) == 1);
  for (std::size_t k = 1; k + 1 < b.size(); ++k) {
    const double cross =
        (b.false_positives[k] - b.false_positives[k - 1]) * (b.true_positives[k + 1] - b.true_positives[k]) -
        (b.true_positives[k] - b.true_positives[k - 1]) * (b.false_positives[k + 1] - b.false_positives[k]);
    CHECK(cross != 0.0);
  }
}

TEST_CASE("roc_curve: vertex k counts exactly the samples with s > thresholds[k]", "[roc][curve]") {
  const auto data = roc_test::random_samples(5, 200, 6, 0.5);
  for (const bool weighted : {false, true}) {
    const auto roc = weighted ? cairn::roc_curve(data.scores, data.labels, data.weights)
                              : cairn::roc_curve(data.scores, data.labels);
    for (std::size_t k = 0; k < roc.size(); ++k) {
      const cairn::Confusion c = weighted
                                     ? cairn::confusion_at(data.scores, data.labels, data.weights, roc.thresholds[k])
                                     : cairn::confusion_at(data.scores, data.labels, roc.thresholds[k]);
      CHECK(c.true_positives == Approx(roc.true_positives[k]).margin(1e-12));
      CHECK(c.false_positives == Approx(roc.false_positives[k]).margin(1e-12));
    }
    CHECK(roc.fall_out.back() == 1.0);
    CHECK(roc.recall.back() == 1.0);
  }
}

TEST_CASE("roc_curve: lower_is_positive on s equals higher_is_positive on −s", "[roc][curve]") {
  const auto data = roc_test::random_samples(6, 150, 5, 0.8);
  std::vector<double> negated;
  for (const double s : data.scores) negated.push_back(-s);
  const auto up = cairn::roc_curve(data.scores, data.labels);
  const auto down = cairn::roc_curve(negated, data.labels, {.direction = cairn::ScoreDirection::lower_is_positive});
  REQUIRE(up.size() == down.size());
  CHECK(up.fall_out == down.fall_out);
  CHECK(up.recall == down.recall);
  for (std::size_t k = 0; k < up.size(); ++k) CHECK(up.thresholds[k] == -down.thresholds[k]);
  CHECK(down.thresholds.back() == inf);
  CHECK(cairn::auc(negated, data.labels, {.direction = cairn::ScoreDirection::lower_is_positive}) ==
        cairn::auc(data.scores, data.labels));
}

TEST_CASE("roc_curve: any label type with a positive value", "[roc][curve][labels]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const double expected = 0.75;
  CHECK(cairn::auc(scores, std::vector<int>{0, 0, 1, 1}) == expected);
  CHECK(cairn::auc(scores, std::vector<int>{-1, -1, 1, 1}) == expected);
  CHECK(cairn::auc(scores, std::vector<unsigned char>{0, 0, 1, 1}) == expected);
  CHECK(cairn::auc(scores, std::vector<double>{0.0, 0.0, 1.0, 1.0}) == expected);
  const bool flags[] = {false, false, true, true};
  CHECK(cairn::auc(scores, flags) == expected);
  const std::vector<std::string> names{"ground", "ground", "obstacle", "obstacle"};
  CHECK(cairn::auc(scores, cairn::binary_labels(names, std::string("obstacle"))) == expected);
  CHECK(cairn::auc(scores, cairn::binary_labels(names, std::string("ground"))) == 1.0 - expected);
  // Three classes, one of them positive.
  const std::vector<int> classes{7, 3, 5, 5};
  CHECK(cairn::auc(scores, cairn::binary_labels(classes, 5)) == expected);
}

TEST_CASE("roc_curve: Eigen vectors, maps, blocks and strided views", "[roc][curve][eigen]") {
  const std::vector<int> labels{0, 0, 1, 1};
  Eigen::VectorXd column(4);
  column << 0.1, 0.4, 0.35, 0.8;
  Eigen::RowVectorXf row(4);
  row << 0.1f, 0.4f, 0.35f, 0.8f;
  Eigen::MatrixXd matrix(4, 2);
  matrix.col(0) = column;
  matrix.col(1) = -column;
  Eigen::VectorXi eigen_labels(4);
  eigen_labels << 0, 0, 1, 1;
  CHECK(cairn::auc(column, labels) == 0.75);
  CHECK(cairn::auc(row, labels) == 0.75);
  CHECK(cairn::auc(matrix.col(0), labels) == 0.75);
  CHECK(cairn::auc(matrix.col(1), labels) == 0.25);
  CHECK(cairn::auc(matrix.row(0), std::vector<int>{0, 1}) == 0.0);  // a row of a column-major matrix: strided, copied
  CHECK(cairn::auc(column, eigen_labels) == 0.75);
  CHECK(cairn::auc(column * 2.0, labels) == 0.75);  // an expression
  const std::vector<float> as_float{0.1f, 0.4f, 0.35f, 0.8f};
  const auto a = cairn::roc_curve(as_float, labels);
  const auto b = cairn::roc_curve(row, labels);
  CHECK(a.thresholds == b.thresholds);
  CHECK(a.thresholds[0] == static_cast<double>(0.8f));
}

TEST_CASE("roc_curve: float, double and integer scores give the same curve", "[roc][curve]") {
  const auto data = roc_test::random_samples(9, 300, 4, 0.6);
  std::vector<float> f;
  std::vector<int> i;
  std::vector<long long> ll;
  std::vector<double> d;
  for (const double s : data.scores) {
    i.push_back(static_cast<int>(std::lround(s * 4.0)));
    ll.push_back(static_cast<long long>(std::lround(s * 4.0)) - 5000000000LL);
    d.push_back(static_cast<double>(i.back()));
    f.push_back(static_cast<float>(i.back()));
  }
  const auto rd = cairn::roc_curve(d, data.labels);
  const auto rf = cairn::roc_curve(f, data.labels);
  const auto ri = cairn::roc_curve(i, data.labels);
  const auto rl = cairn::roc_curve(ll, data.labels);
  CHECK(rd.thresholds == rf.thresholds);
  CHECK(rd.thresholds == ri.thresholds);
  CHECK(rd.recall == rl.recall);
  CHECK(rd.fall_out == rl.fall_out);
  CHECK(rd.recall == ri.recall);
  CHECK(rd.fall_out == rf.fall_out);
}

TEST_CASE("roc_curve: zero weights drop out; integer weights equal repeated samples", "[roc][curve][weights]") {
  const std::vector<double> scores{0.9, 0.7, 0.7, 0.5, 0.3, 0.2};
  const std::vector<int> labels{1, 0, 1, 1, 0, 0};
  const std::vector<double> weights{2, 1, 0, 3, 1, 2};
  std::vector<double> repeated_scores;
  std::vector<int> repeated_labels;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    for (int r = 0; r < static_cast<int>(weights[i]); ++r) {
      repeated_scores.push_back(scores[i]);
      repeated_labels.push_back(labels[i]);
    }
  }
  const auto weighted = cairn::roc_curve(scores, labels, weights);
  const auto repeated = cairn::roc_curve(repeated_scores, repeated_labels);
  CHECK(weighted.thresholds == repeated.thresholds);
  CHECK(weighted.true_positives == repeated.true_positives);
  CHECK(weighted.false_positives == repeated.false_positives);
  const auto pr_w = cairn::precision_recall_curve(scores, labels, weights);
  const auto pr_r = cairn::precision_recall_curve(repeated_scores, repeated_labels);
  CHECK(pr_w.precision == pr_r.precision);
  CHECK(pr_w.recall == pr_r.recall);
}

TEST_CASE("precision_recall_curve: hand-computed vertices", "[roc][curve][pr]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  const auto pr = cairn::precision_recall_curve(scores, labels);
  CHECK(pr.thresholds == std::vector<double>{0.8, 0.4, 0.35, 0.1, -inf});
  CHECK(pr.recall == std::vector<double>{0.0, 0.5, 0.5, 1.0, 1.0});
  CHECK(pr.precision[0] == 1.0);  // nothing classified positive: precision 1 by convention
  CHECK(pr.precision[1] == 1.0);
  CHECK(pr.precision[2] == 0.5);
  CHECK(pr.precision[3] == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(pr.precision[4] == 0.5);
  CHECK(cairn::average_precision(pr) == Approx(0.5 * 1.0 + 0.5 * 2.0 / 3.0).epsilon(1e-15));
}

namespace {

std::map<std::string, roc_test::Samples> sklearn_datasets() {
  const auto fixture = roc_test::read_fixture("sklearn_data.csv");
  std::map<std::string, roc_test::Samples> data;
  for (const auto& row : fixture.rows) {
    auto& d = data[row[0]];
    d.scores.push_back(roc_test::number(row[1]));
    d.labels.push_back(static_cast<int>(roc_test::number(row[2])));
    d.weights.push_back(roc_test::number(row[3]));
  }
  return data;
}

}  // namespace

TEST_CASE("roc_curve matches scikit-learn 1.2.1 roc_curve(drop_intermediate=False)", "[roc][curve][sklearn]") {
  const auto data = sklearn_datasets();
  const auto fixture = roc_test::read_fixture("sklearn_curve.csv");
  // (dataset, weighted) → rows of (threshold, fpr, tpr) in order.
  std::map<std::pair<std::string, int>, std::vector<std::array<double, 3>>> expected;
  for (const auto& row : fixture.rows) {
    expected[{row[0], std::stoi(row[1])}].push_back(
        {roc_test::number(row[3]), roc_test::number(row[4]), roc_test::number(row[5])});
  }
  REQUIRE(expected.size() == 2 * data.size());
  for (const auto& [key, rows] : expected) {
    const auto& d = data.at(key.first);
    INFO("dataset " << key.first << (key.second ? " weighted" : ""));
    const auto roc =
        key.second ? cairn::roc_curve(d.scores, d.labels, d.weights) : cairn::roc_curve(d.scores, d.labels);
    REQUIRE(roc.size() == rows.size());
    // scikit-learn classifies s >= t and prepends t = max + 1; cairn classifies s > β: β_k = t_{k+1}.
    for (std::size_t k = 0; k < rows.size(); ++k) {
      CHECK(roc.fall_out[k] == Approx(rows[k][1]).margin(1e-12));
      CHECK(roc.recall[k] == Approx(rows[k][2]).margin(1e-12));
      if (k + 1 < rows.size()) CHECK(roc.thresholds[k] == rows[k + 1][0]);
    }
    CHECK(roc.thresholds.back() == -inf);
  }
}

TEST_CASE("precision_recall_curve matches scikit-learn 1.2.1", "[roc][curve][sklearn]") {
  const auto data = sklearn_datasets();
  const auto fixture = roc_test::read_fixture("sklearn_pr.csv");
  std::map<std::pair<std::string, int>, std::vector<std::array<double, 3>>> expected;
  for (const auto& row : fixture.rows) {
    expected[{row[0], std::stoi(row[1])}].push_back(
        {roc_test::number(row[3]), roc_test::number(row[4]), roc_test::number(row[5])});
  }
  for (const auto& [key, rows] : expected) {
    const auto& d = data.at(key.first);
    INFO("dataset " << key.first << (key.second ? " weighted" : ""));
    const auto pr = key.second ? cairn::precision_recall_curve(d.scores, d.labels, d.weights)
                               : cairn::precision_recall_curve(d.scores, d.labels);
    // scikit-learn's row with threshold t (s >= t) is cairn's vertex whose previous β is t.
    std::map<double, std::size_t> vertex_after;
    for (std::size_t k = 0; k + 1 < pr.size(); ++k) vertex_after[pr.thresholds[k]] = k + 1;
    REQUIRE(vertex_after.size() == rows.size());
    for (const auto& [threshold, precision, recall] : rows) {
      const std::size_t k = vertex_after.at(threshold);
      CHECK(pr.precision[k] == Approx(precision).margin(1e-12));
      CHECK(pr.recall[k] == Approx(recall).margin(1e-12));
    }
  }
}
