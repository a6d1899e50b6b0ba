// Hanley–McNeil SE, DeLong variance / CI and the paired DeLong test: small known vectors (counted by hand), a
// brute-force O(m·n) placement-value oracle, and pROC 1.18.0 (var(roc, method = "delong"), ci.auc, roc.test).
#include <cairn/roc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "roc_test_support.hpp"
#include "support/catch.hpp"

TEST_CASE("delong: small known vectors counted by hand", "[roc][delong]") {
  const auto a = cairn::delong(std::vector<double>{0.1, 0.4, 0.35, 0.8}, std::vector<int>{0, 0, 1, 1});
  CHECK(a.auc == 0.75);
  CHECK(a.variance == Approx(0.125).epsilon(1e-15));
  CHECK(a.standard_error == Approx(std::sqrt(0.125)).epsilon(1e-15));
  CHECK(a.positives == 2);
  CHECK(a.negatives == 2);
  const std::vector<double> tied{0.1, 0.4, 0.4, 0.8, 0.6, 0.6};
  const std::vector<int> labels{0, 0, 1, 1, 0, 1};
  CHECK(cairn::delong_variance(tied, labels) == Approx(7.0 / 162.0).epsilon(1e-14));
  CHECK(cairn::delong(tied, labels).auc == Approx(7.0 / 9.0).epsilon(1e-15));
}

TEST_CASE("delong_variance equals the brute-force placement-value formula", "[roc][delong][oracle]") {
  for (const std::uint64_t seed : {41u, 42u, 43u}) {
    for (const int levels : {3, 50}) {
      const auto data = roc_test::random_samples(seed, 180, levels, 0.8);
      INFO("seed " << seed << ", levels " << levels);
      CHECK(cairn::delong_variance(data.scores, data.labels) ==
            Approx(roc_test::brute_force_delong_variance(data.scores, data.labels)).epsilon(1e-12));
      // Direction: variance of the reversed problem is the same.
      CHECK(cairn::delong_variance(data.scores, data.labels, {.direction = cairn::ScoreDirection::lower_is_positive}) ==
            Approx(cairn::delong_variance(data.scores, data.labels)).epsilon(1e-12));
    }
  }
}

TEST_CASE("delong_ci: AUC ± z·SE, clipped to [0, 1]", "[roc][delong][ci]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  const auto ci = cairn::delong_ci(scores, labels);
  const double z = 1.959963984540054;
  CHECK(ci.estimate == 0.75);
  CHECK(ci.lower == Approx(0.75 - z * std::sqrt(0.125)).epsilon(1e-13));
  CHECK(ci.upper == 1.0);
  CHECK(ci.level == 0.95);
  CHECK(cairn::normal_quantile(0.975) == Approx(z).epsilon(1e-14));
  CHECK(cairn::normal_quantile(0.5) == Approx(0.0).margin(1e-15));
  CHECK(cairn::normal_quantile(1e-10) == Approx(-6.361340902404056).epsilon(1e-12));
  CHECK(cairn::normal_quantile(0.95) == Approx(1.6448536269514715).epsilon(1e-14));
}

TEST_CASE("delong_ci: the options struct and the fields of the one interval type", "[roc][delong][ci]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  const auto ci = cairn::delong_ci(scores, labels);
  CHECK(ci.method == cairn::CiMethod::delong);
  CHECK(ci.standard_error == Approx(std::sqrt(0.125)).epsilon(1e-15));  // DeLong variance 0.125 (hand computed)
  CHECK(ci.replicate_auc.empty());
  const double z99 = 2.5758293035489004;  // Φ⁻¹(0.995)
  const auto ci99 = cairn::delong_ci(scores, labels, {.level = 0.99});
  CHECK(ci99.level == 0.99);
  CHECK(ci99.lower == Approx(std::max(0.0, 0.75 - z99 * std::sqrt(0.125))).margin(1e-13));
  // Lower scores positive: the negated scores give the same interval.
  const std::vector<double> negated{-0.1, -0.4, -0.35, -0.8};
  const auto flipped = cairn::delong_ci(negated, labels, {.direction = cairn::ScoreDirection::lower_is_positive});
  CHECK(flipped.estimate == ci.estimate);
  CHECK(flipped.lower == ci.lower);
  CHECK(flipped.upper == ci.upper);
}

TEST_CASE("hanley_mcneil_ci: AUC ± z·SE_Hanley-McNeil, clipped to [0, 1]", "[roc][hanley-mcneil][ci]") {
  const std::vector<double> scores{0.1, 0.4, 0.35, 0.8};
  const std::vector<int> labels{0, 0, 1, 1};
  // A = 0.75, m = n = 2: SE² = (0.1875 + 0.0375 + (9/14 − 0.5625)) / 4 (Hanley & McNeil 1982, by hand).
  const double se = std::sqrt((0.1875 + 0.0375 + (9.0 / 14.0 - 0.5625)) / 4.0);
  const double z = 1.959963984540054;
  const auto ci = cairn::hanley_mcneil_ci(scores, labels);
  CHECK(ci.method == cairn::CiMethod::hanley_mcneil);
  CHECK(ci.estimate == 0.75);
  CHECK(ci.level == 0.95);
  CHECK(ci.standard_error == Approx(se).epsilon(1e-15));
  CHECK(ci.lower == Approx(0.75 - z * se).epsilon(1e-13));
  CHECK(ci.upper == 1.0);                 // 0.75 + z·SE > 1
  const double z80 = 1.2815515655446004;  // Φ⁻¹(0.9)
  const auto ci80 = cairn::hanley_mcneil_ci(scores, labels, {.level = 0.8});
  CHECK(ci80.lower == Approx(0.75 - z80 * se).epsilon(1e-13));
  CHECK(ci80.upper == Approx(std::min(1.0, 0.75 + z80 * se)).epsilon(1e-13));
  CHECK_THROWS_AS(cairn::hanley_mcneil_ci(scores, labels, {.level = 1.5}), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::hanley_mcneil_ci(scores, std::vector<int>{0, 0, 0, 0}), cairn::invalid_input);
}

TEST_CASE("hanley_mcneil_se: the 1982 formula", "[roc][hanley-mcneil]") {
  // A = 0.75, m = n = 2: Q1 = 0.6, Q2 = 9/14; SE² = (0.1875 + 0.0375 + (9/14 − 0.5625)) / 4.
  const double expected = std::sqrt((0.1875 + 0.0375 + (9.0 / 14.0 - 0.5625)) / 4.0);
  CHECK(cairn::hanley_mcneil_se(0.75, 2, 2) == Approx(expected).epsilon(1e-15));
  CHECK(cairn::hanley_mcneil_se(std::vector<double>{0.1, 0.4, 0.35, 0.8}, std::vector<int>{0, 0, 1, 1}) ==
        Approx(expected).epsilon(1e-15));
  // A = 0.9 with 50 + 50 samples, the formula written out.
  const double a = 0.9;
  const double q1 = a / (2 - a);
  const double q2 = 2 * a * a / (1 + a);
  CHECK(cairn::hanley_mcneil_se(a, 50, 50) ==
        Approx(std::sqrt((a * (1 - a) + 49 * (q1 - a * a) + 49 * (q2 - a * a)) / 2500.0)).epsilon(1e-15));
  CHECK(cairn::hanley_mcneil_se(1.0, 10, 10) == 0.0);
  CHECK_THROWS_AS(cairn::hanley_mcneil_se(1.5, 10, 10), cairn::invalid_input);
  CHECK_THROWS_AS(cairn::hanley_mcneil_se(0.5, 0, 10), cairn::invalid_input);
}

TEST_CASE("delong_test: identical scores, hand-checked z, symmetry", "[roc][delong][test]") {
  const auto data = roc_test::random_samples(51, 200, 10, 0.7);
  const auto same = cairn::delong_test(data.scores, data.scores, data.labels);
  CHECK(same.auc1 == cairn::auc(data.scores, data.labels));  // the one AUC path
  CHECK(same.z == 0.0);
  CHECK(same.p_value == 1.0);
  CHECK(same.variance == 0.0);
  std::vector<double> other;
  cairn::Rng rng(52);
  for (const double s : data.scores) other.push_back(s + cairn::standard_normal(rng));
  const auto t = cairn::delong_test(data.scores, other, data.labels);
  const auto r = cairn::delong_test(other, data.scores, data.labels);
  CHECK(t.z == Approx(-r.z).epsilon(1e-12));
  CHECK(t.p_value == Approx(r.p_value).epsilon(1e-12));
  CHECK(t.auc1 == Approx(cairn::auc(data.scores, data.labels)).epsilon(1e-14));
  CHECK(t.auc2 == Approx(cairn::auc(other, data.labels)).epsilon(1e-14));
  CHECK(t.z == Approx(t.difference / std::sqrt(t.variance)).epsilon(1e-14));
  CHECK(t.p_value == Approx(std::erfc(std::abs(t.z) / std::sqrt(2.0))).epsilon(1e-14));
  // Lower-is-positive on negated scores: the same test.
  std::vector<double> neg1;
  std::vector<double> neg2;
  for (std::size_t i = 0; i < other.size(); ++i) {
    neg1.push_back(-data.scores[i]);
    neg2.push_back(-other[i]);
  }
  const auto mirrored =
      cairn::delong_test(neg1, neg2, data.labels, {.direction = cairn::ScoreDirection::lower_is_positive});
  CHECK(mirrored.z == Approx(t.z).epsilon(1e-12));
  CHECK(mirrored.auc1 == t.auc1);
  // Uncorrelated scores: var(A1 − A2) ≈ var(A1) + var(A2) − 2 cov; with an independent second score the
  // covariance is small but not zero, so compare with the brute-force variances only loosely from above.
  const double v1 = cairn::delong_variance(data.scores, data.labels);
  const double v2 = cairn::delong_variance(other, data.labels);
  CHECK(t.variance < v1 + v2);  // positively correlated scores (other = scores + noise)
  // Float and double scores of the same values agree.
  std::vector<float> as_float(data.scores.begin(), data.scores.end());
  std::vector<double> back(as_float.begin(), as_float.end());
  const auto tf = cairn::delong_test(as_float, other, data.labels);
  const auto td = cairn::delong_test(back, other, data.labels);
  CHECK(tf.z == td.z);
}

TEST_CASE("delong, delong_ci and delong_test match pROC 1.18.0", "[roc][delong][proc]") {
  std::map<std::string, roc_test::Samples> data;
  for (const auto& row : roc_test::read_fixture("proc_data.csv").rows) {
    auto& d = data[row[0]];
    d.scores.push_back(roc_test::number(row[1]));
    d.scores2.push_back(roc_test::number(row[2]));
    d.labels.push_back(static_cast<int>(roc_test::number(row[3])));
  }
  std::map<std::string, std::map<std::string, double>> expected;
  for (const auto& row : roc_test::read_fixture("proc_results.csv").rows)
    expected[row[0]][row[1]] = roc_test::number(row[2]);
  REQUIRE(expected.size() == data.size());
  for (const auto& [name, d] : data) {
    INFO("dataset " << name);
    const auto& e = expected.at(name);
    const auto d1 = cairn::delong(d.scores, d.labels);
    const auto d2 = cairn::delong(d.scores2, d.labels);
    CHECK(d1.auc == Approx(e.at("auc1")).margin(1e-13));
    CHECK(d2.auc == Approx(e.at("auc2")).margin(1e-13));
    CHECK(d1.variance == Approx(e.at("var_delong1")).epsilon(1e-11));
    CHECK(d2.variance == Approx(e.at("var_delong2")).epsilon(1e-11));
    const auto ci95 = cairn::delong_ci(d.scores, d.labels);
    CHECK(ci95.lower == Approx(e.at("ci95_lower1")).margin(1e-12));
    CHECK(ci95.upper == Approx(e.at("ci95_upper1")).margin(1e-12));
    const auto ci90 = cairn::delong_ci(d.scores, d.labels, {.level = 0.90});
    CHECK(ci90.lower == Approx(e.at("ci90_lower1")).margin(1e-12));
    CHECK(ci90.upper == Approx(e.at("ci90_upper1")).margin(1e-12));
    const auto test = cairn::delong_test(d.scores, d.scores2, d.labels);
    CHECK(test.z == Approx(e.at("test_z")).epsilon(1e-10));
    CHECK(test.p_value == Approx(e.at("test_p")).epsilon(1e-10));
  }
}

TEST_CASE("hanley_mcneil_se: unequal class sizes, Q1 with the positives and Q2 with the negatives",
          "[roc][hanley-mcneil]") {
  // Hanley & McNeil (1982), the standard error of the area: SE² = [A(1 − A) + (n_A − 1)(Q1 − A²) + (n_N − 1)(Q2 − A²)]
  // / (n_A n_N), with Q1 = A/(2 − A) (two abnormal cases against one normal) and Q2 = 2A²/(1 + A) (one abnormal against
  // two normals); n_A counts the abnormal (positive) cases. By hand for A = 0.8, n_A = 10, n_N = 40: Q1 = 2/3, Q2 =
  // 32/45, SE² = (0.16 + 9 · (2/3 − 0.64) + 39 · (32/45 − 0.64)) / 400 = 0.00793333…, SE = 0.0890693…
  CHECK(cairn::hanley_mcneil_se(0.8, 10, 40) ==
        Approx(std::sqrt((0.16 + 9.0 * (2.0 / 3.0 - 0.64) + 39.0 * (32.0 / 45.0 - 0.64)) / 400.0)).epsilon(1e-14));
  CHECK(cairn::hanley_mcneil_se(0.8, 10, 40) == Approx(0.0890693).margin(1e-7));
  // The classes are not interchangeable: 40 positives and 10 negatives give a smaller SE.
  CHECK(cairn::hanley_mcneil_se(0.8, 40, 10) ==
        Approx(std::sqrt((0.16 + 39.0 * (2.0 / 3.0 - 0.64) + 9.0 * (32.0 / 45.0 - 0.64)) / 400.0)).epsilon(1e-14));
  CHECK(cairn::hanley_mcneil_se(0.8, 40, 10) == Approx(0.0678233).margin(1e-7));
  // One positive, many negatives: only the Q2 term remains besides A(1 − A).
  const double a = 0.6;
  CHECK(cairn::hanley_mcneil_se(a, 1, 7) ==
        Approx(std::sqrt((a * (1 - a) + 6 * (2 * a * a / (1 + a) - a * a)) / 7.0)).epsilon(1e-14));

  // From scores: 3 positives, 5 negatives; the positives beat 5, 4 and 2 negatives: A = 11/15.
  const std::vector<double> scores{0.9, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1};
  const std::vector<int> labels{1, 0, 1, 0, 0, 1, 0, 0};
  const double auc = 11.0 / 15.0;
  REQUIRE(cairn::auc(scores, labels) == Approx(auc).epsilon(1e-15));
  const double q1 = auc / (2 - auc);
  const double q2 = 2 * auc * auc / (1 + auc);
  const double se = std::sqrt((auc * (1 - auc) + 2 * (q1 - auc * auc) + 4 * (q2 - auc * auc)) / 15.0);
  CHECK(cairn::hanley_mcneil_se(scores, labels) == Approx(se).epsilon(1e-14));
  const auto ci = cairn::hanley_mcneil_ci(scores, labels, {.level = 0.5});
  CHECK(ci.standard_error == Approx(se).epsilon(1e-14));
  const double z50 = 0.6744897501960817;  // Φ⁻¹(0.75)
  CHECK(ci.lower == Approx(auc - z50 * se).epsilon(1e-13));
  CHECK(ci.upper == Approx(auc + z50 * se).epsilon(1e-13));
}
