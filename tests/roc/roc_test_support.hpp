// Test helpers for the ROC tests: the fixture files written by scripts/fixtures/roc_*.{py,R} (plain CSV with a
// header, first column a data set name), brute-force oracles, and random data with ties and weights.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <cairn/core/random.hpp>

namespace roc_test {

/// A fixture table: column names and rows of fields (strings), read whole.
struct Fixture {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    throw std::runtime_error("fixture has no column " + name);
  }
};

inline Fixture read_fixture(const std::string& file) {
  const std::string path = std::string(CAIRN_SOURCE_DIR) + "/tests/fixtures/roc/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open fixture " + path + " (run scripts/fixtures/roc_*.py / .R)");
  Fixture fixture;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    if (first) {
      fixture.header = fields;
      first = false;
    } else {
      fixture.rows.push_back(fields);
    }
  }
  return fixture;
}

inline double number(const std::string& field) { return std::stod(field); }

/// A data set: scores, labels (0/1), weights.
struct Samples {
  std::vector<double> scores;
  std::vector<int> labels;
  std::vector<double> weights;
  std::vector<double> scores2;  // second score (pROC paired test fixtures)
};

/// Random data with ties (scores on a grid of `levels` values) and weights (about 10 % zero).
inline Samples random_samples(std::uint64_t seed, std::size_t n, int levels, double separation) {
  cairn::Rng rng(seed);
  Samples s;
  for (std::size_t i = 0; i < n; ++i) {
    const int label = cairn::uniform01(rng) < 0.4 ? 1 : 0;
    const double raw = cairn::standard_normal(rng) + separation * label;
    s.scores.push_back(std::round(raw * levels / 3.0) / levels);
    s.labels.push_back(label);
    s.weights.push_back(cairn::uniform01(rng) < 0.1 ? 0.0 : cairn::uniform_real(rng, 0.1, 2.0));
  }
  return s;
}

/// ψ(a, b) for "a is the positive": 1 if a beats b, ½ on a tie.
inline double psi(double positive, double negative, bool higher) {
  if (positive == negative) return 0.5;
  return (higher ? positive > negative : positive < negative) ? 1.0 : 0.0;
}

/// O(m·n) weighted Mann–Whitney AUC.
inline double brute_force_auc(const std::vector<double>& s, const std::vector<int>& y, const std::vector<double>& w,
                              bool higher = true) {
  double u = 0.0;
  double wp = 0.0;
  double wn = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (y[i] == 1) wp += w[i];
    if (y[i] == 0) wn += w[i];
    if (y[i] != 1) continue;
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (y[j] == 0) u += w[i] * w[j] * psi(s[i], s[j], higher);
    }
  }
  return u / (wp * wn);
}

/// O(m·n) DeLong variance from the placement values.
inline double brute_force_delong_variance(const std::vector<double>& s, const std::vector<int>& y) {
  std::vector<double> v10;
  std::vector<double> v01;
  std::size_t m = 0;
  std::size_t n = 0;
  for (const int label : y) (label == 1 ? m : n) += 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (y[i] == 1 && y[j] == 0) sum += psi(s[i], s[j], true);
      if (y[i] == 0 && y[j] == 1) sum += psi(s[j], s[i], true);
    }
    if (y[i] == 1) v10.push_back(sum / static_cast<double>(n));
    if (y[i] == 0) v01.push_back(sum / static_cast<double>(m));
  }
  double a = 0.0;
  for (const double v : v10) a += v;
  a /= static_cast<double>(m);
  double s10 = 0.0;
  double s01 = 0.0;
  for (const double v : v10) s10 += (v - a) * (v - a);
  for (const double v : v01) s01 += (v - a) * (v - a);
  s10 /= static_cast<double>(m - 1);
  s01 /= static_cast<double>(n - 1);
  return s10 / static_cast<double>(m) + s01 / static_cast<double>(n);
}

}  // namespace roc_test
