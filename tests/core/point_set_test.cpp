// One property, run over every adaptor: the same points give the same distances, whatever holds them.
#include <cairn/core.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "support/catch.hpp"

namespace {

struct Landmark {
  float x, y, z;
};

using Reference = std::vector<std::array<double, 3>>;

Reference reference_points(std::uint64_t seed, std::size_t n) {
  cairn::Rng rng(seed);
  Reference points(n);
  // Quarter-integers: exact in float and double, so both scalar types see the same coordinates.
  for (auto& p : points)
    for (auto& c : p) c = static_cast<double>(static_cast<int>(cairn::uniform_index(rng, 41)) - 20) / 4.0;
  return points;
}

template <class T>
struct ColumnMajor {
  using scalar = T;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> data;
  explicit ColumnMajor(const Reference& r) : data(static_cast<Eigen::Index>(r.size()), 3) {
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k)
        data(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = static_cast<T>(r[i][k]);
  }
  const auto& set() const { return data; }
};

template <class T>
struct RowMajor {
  using scalar = T;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> data;
  explicit RowMajor(const Reference& r) : data(ColumnMajor<T>(r).data) {}
  const auto& set() const { return data; }
};

struct Expression {
  using scalar = double;
  Eigen::MatrixXd data;
  explicit Expression(const Reference& r) : data(ColumnMajor<double>(r).data * 0.5) {}
  auto set() const { return data * 2.0; }  // an expression with no storage of its own
};

struct Block {
  using scalar = double;
  Eigen::MatrixXd data;
  explicit Block(const Reference& r) : data(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r.size()) + 2, 5)) {
    data.block(1, 1, static_cast<Eigen::Index>(r.size()), 3) = ColumnMajor<double>(r).data;
  }
  auto set() const { return data.block(1, 1, data.rows() - 2, 3); }  // inner block: both strides ≠ 1
};

template <class T>
struct ArrayRange {
  using scalar = T;
  std::vector<std::array<T, 3>> data;
  explicit ArrayRange(const Reference& r) {
    for (const auto& p : r) data.push_back({static_cast<T>(p[0]), static_cast<T>(p[1]), static_cast<T>(p[2])});
  }
  const auto& set() const { return data; }
};

struct EigenVectorRange {
  using scalar = float;
  std::vector<Eigen::Vector3f> data;
  explicit EigenVectorRange(const Reference& r) {
    for (const auto& p : r)
      data.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  const auto& set() const { return data; }
};

struct NestedVectors {
  using scalar = double;
  std::vector<std::vector<double>> data;
  explicit NestedVectors(const Reference& r) {
    for (const auto& p : r) data.emplace_back(p.begin(), p.end());
  }
  const auto& set() const { return data; }
};

struct RegisteredStruct {
  using scalar = float;
  std::vector<Landmark> data;
  explicit RegisteredStruct(const Reference& r) {
    for (const auto& p : r)
      data.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
  const auto& set() const { return data; }
};

/// The definition of each metric, written out on the reference coordinates in scalar type T.
template <class T>
struct Expected {
  static double euclidean(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return static_cast<double>(std::sqrt(sq(a, b)));
  }
  static double squared(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return static_cast<double>(sq(a, b));
  }
  static double l1(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    T s = 0;
    for (int k = 0; k < 3; ++k) s += std::abs(static_cast<T>(a[k]) - static_cast<T>(b[k]));
    return static_cast<double>(s);
  }
  static T sq(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    T s = 0;
    for (int k = 0; k < 3; ++k) {
      const T d = static_cast<T>(a[k]) - static_cast<T>(b[k]);
      s += d * d;
    }
    return s;
  }
};

}  // namespace

CAIRN_REGISTER_POINT(Landmark, float, x, y, z)

TEMPLATE_TEST_CASE("every adaptor gives the same distances", "[core][point_set]", ColumnMajor<double>,
                   ColumnMajor<float>, RowMajor<double>, RowMajor<float>, Expression, Block, ArrayRange<double>,
                   ArrayRange<float>, EigenVectorRange, NestedVectors, RegisteredStruct) {
  const std::uint64_t seed = 20261213;
  INFO("seed " << seed);
  const Reference ref = reference_points(seed, 25);
  const TestType holder(ref);
  const auto& view = cairn::points(holder.set());
  using T = typename TestType::scalar;
  REQUIRE(view.size() == ref.size());
  REQUIRE(view.dimension() == 3);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) REQUIRE(static_cast<double>(view.coordinate(i, k)) == ref[i][k]);
    for (std::size_t j = 0; j < ref.size(); ++j) {
      REQUIRE(cairn::Euclidean{}(view.point(i), view.point(j)) == Expected<T>::euclidean(ref[i], ref[j]));
      REQUIRE(cairn::SquaredEuclidean{}(view.point(i), view.point(j)) == Expected<T>::squared(ref[i], ref[j]));
      REQUIRE(cairn::L1{}(view.point(i), view.point(j)) == Expected<T>::l1(ref[i], ref[j]));
    }
  }
  if constexpr (cairn::StridedPointSet<std::remove_cvref_t<decltype(holder.set())>>) {
    // The strided description agrees with coordinate().
    for (std::size_t i = 0; i < ref.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k)
        REQUIRE(view.data()[static_cast<std::ptrdiff_t>(i) * view.point_stride() +
                            static_cast<std::ptrdiff_t>(k) * view.coordinate_stride()] == static_cast<T>(ref[i][k]));
  }
}

TEST_CASE("validate_points rejects empty sets, NaN, Inf and ragged dimensions", "[core][point_set]") {
  Eigen::MatrixXd empty(0, 3);
  CHECK_THROWS_WITH(cairn::detail::validate_points("cairn::f", "points", cairn::points(empty)),
                    "cairn::f: points.size() = 0: needs at least 1 point");
  Eigen::MatrixXd X = Eigen::MatrixXd::Ones(4, 2);
  X(2, 1) = std::nan("");
  CHECK_THROWS_WITH(cairn::detail::validate_points("cairn::f", "points", cairn::points(X)),
                    "cairn::f: points[2][1] = nan: must be finite");
  X(2, 1) = -INFINITY;
  CHECK_THROWS_WITH(cairn::detail::validate_points("cairn::f", "points", cairn::points(X)),
                    "cairn::f: points[2][1] = -inf: must be finite");
  std::vector<std::vector<double>> ragged{{1, 2}, {1, 2}, {3}};
  CHECK_THROWS_WITH(cairn::detail::validate_points("cairn::f", "points", cairn::points(ragged)),
                    "cairn::f: points[2] dimension = 1: must equal the first point's dimension 2");
  Eigen::MatrixXd no_columns(3, 0);
  CHECK_THROWS_AS(cairn::detail::validate_points("cairn::f", "points", cairn::points(no_columns)),
                  cairn::invalid_input);
  CHECK_THROWS_WITH(cairn::detail::validate_points("cairn::f", "points", cairn::points(X.topRows(1)), 2),
                    "cairn::f: points.size() = 1: needs at least 2 points");
  CHECK_NOTHROW(cairn::detail::validate_points("cairn::f", "points", cairn::points(X.topRows(2))));
}
