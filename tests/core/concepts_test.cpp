// Compile-time acceptance and rejection of feature types by cairn's concepts, with archetype types.
#include <cairn/core.hpp>
// The fast-path concept and a tree, to show that packed registered structs reach the fast kernels.
#include <cairn/cluster/density_tree.hpp>

#include <cmath>

#include <array>
#include <list>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace archetype {
// Registered by the one-line macro.
struct Landmark {
  float x, y, z;
  int id;
};
// Registered by an array member.
struct Descriptor {
  std::array<double, 8> values;
  double angle;
};
// Adapted through ADL free functions declared next to the type.
struct Polar {
  double r, theta;
};
inline std::size_t cairn_dimension(const Polar&) { return 2; }
inline double cairn_coordinate(const Polar& p, std::size_t k) { return k == 0 ? p.r : p.theta; }
// A type with no coordinates at all: usable only with a user distance.
struct Keypoint {
  std::string name;
};
// Coordinates of a non-arithmetic type: rejected.
struct BadScalar {
  std::string s;
};
// A full traits specialisation, by hand.
struct Pixel {
  unsigned char rgb[3];
};
// Nothing but its coordinates: registered as packed, so ranges of it are strided storage.
struct Vec3 {
  float x, y, z;
};
struct Sample2 {
  double u, v;
};
// One array member and nothing else: packed through CAIRN_REGISTER_POINT_ARRAY.
struct Feature4 {
  std::array<float, 4> values;
};
}  // namespace archetype

CAIRN_REGISTER_POINT(archetype::Landmark, float, x, y, z)
CAIRN_REGISTER_POINT_ARRAY(archetype::Descriptor, values)
CAIRN_REGISTER_PACKED_POINT(archetype::Vec3, float, x, y, z)
CAIRN_REGISTER_PACKED_POINT(archetype::Sample2, double, u, v)
CAIRN_REGISTER_POINT_ARRAY(archetype::Feature4, values)

template <>
struct cairn::point_traits<archetype::Pixel> {
  using scalar = unsigned char;
  static constexpr std::size_t dimension = 3;
  static constexpr unsigned char get(const archetype::Pixel& p, std::size_t k) { return p.rgb[k]; }
};

template <>
struct cairn::point_traits<archetype::BadScalar> {
  using scalar = std::string;
  static constexpr std::size_t dimension = 1;
  static std::string get(const archetype::BadScalar& p, std::size_t) { return p.s; }
};

using namespace archetype;

// ---- single points -------------------------------------------------------------------------------
static_assert(cairn::Point<std::array<float, 3>>);
static_assert(cairn::PackedPoint<std::array<float, 3>>);
static_assert(cairn::Point<Eigen::Vector3f>);
static_assert(cairn::PackedPoint<Eigen::Vector4d>);
static_assert(cairn::Point<Eigen::VectorXd> && !cairn::PackedPoint<Eigen::VectorXd>);
static_assert(cairn::Point<Eigen::RowVector2f>);
static_assert(cairn::Point<std::vector<double>> && cairn::ContiguousPoint<std::vector<double>>);
static_assert(cairn::Point<Landmark> && !cairn::ContiguousPoint<Landmark>);
static_assert(cairn::static_dimension_v<Landmark> == 3);
static_assert(cairn::ContiguousPoint<Descriptor> && !cairn::PackedPoint<Descriptor>);
static_assert(cairn::static_dimension_v<Descriptor> == 8);
static_assert(cairn::Point<Polar> && cairn::static_dimension_v<Polar> == cairn::dynamic_dimension);
static_assert(cairn::Point<Pixel>);
static_assert(cairn::PackedPoint<Vec3> && cairn::static_dimension_v<Vec3> == 3);
static_assert(cairn::PackedPoint<Sample2> && cairn::static_dimension_v<Sample2> == 2);
static_assert(cairn::PackedPoint<Feature4> && cairn::static_dimension_v<Feature4> == 4);
static_assert(!cairn::PackedPoint<Landmark>, "CAIRN_REGISTER_POINT alone reads members one by one");
static_assert(cairn::Point<cairn::PointRef<float>>);

static_assert(!cairn::Point<Keypoint>);
static_assert(!cairn::Point<BadScalar>, "a non-arithmetic scalar is rejected by HasPointScalar");
static_assert(!cairn::HasPointScalar<BadScalar>);
static_assert(!cairn::Point<double>);
static_assert(!cairn::Point<std::string>);
static_assert(!cairn::Point<Eigen::Matrix3f>, "a matrix is a point set, not a point");
static_assert(!cairn::Point<std::array<bool, 4>>, "bool coordinates are rejected");

// ---- point sets ----------------------------------------------------------------------------------
static_assert(cairn::StridedPointSet<Eigen::MatrixXd>);
static_assert(cairn::StridedPointSet<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>);
static_assert(cairn::StridedPointSet<Eigen::Map<const Eigen::MatrixXf>>);
static_assert(cairn::StridedPointSet<decltype(std::declval<Eigen::MatrixXd&>().block(0, 0, 2, 2))>);
static_assert(cairn::StridedPointSet<decltype(std::declval<Eigen::MatrixXd&>() * 2.0)>,
              "an expression is evaluated once into strided storage");
static_assert(cairn::StridedPointSet<std::vector<std::array<float, 16>>>);
static_assert(cairn::StridedPointSet<std::vector<Eigen::Vector3f>>);
static_assert(cairn::CoordinatePointSet<std::vector<Landmark>> && !cairn::StridedPointSet<std::vector<Landmark>>);
static_assert(cairn::StridedPointSet<std::vector<Vec3>> &&
                  cairn::DensityTreeFastPath<std::vector<Vec3>, cairn::Euclidean>,
              "a packed registered struct reaches the fast kernels");
static_assert(cairn::StridedPointSet<std::array<Sample2, 5>>);
static_assert(cairn::StridedPointSet<std::vector<Feature4>>);
static_assert(!cairn::StridedPointSet<std::vector<Descriptor>>, "an array member with other members is not packed");
static_assert(cairn::CoordinatePointSet<std::vector<Polar>>);
static_assert(cairn::CoordinatePointSet<std::vector<std::vector<double>>>);
static_assert(cairn::PointSet<std::vector<Keypoint>> && !cairn::CoordinatePointSet<std::vector<Keypoint>>,
              "any type is a point set for a user distance, but has no coordinates");
static_assert(!cairn::StridedPointSet<Eigen::MatrixXi>, "fast kernels are for floating point only");
static_assert(cairn::CoordinatePointSet<Eigen::MatrixXi>);
static_assert(!cairn::PointSet<std::list<std::array<float, 2>>>, "a point set must be random access");
static_assert(!cairn::PointSet<int>);

// ---- metrics -------------------------------------------------------------------------------------
static_assert(cairn::MetricFor<cairn::Euclidean, std::array<float, 3>>);
static_assert(cairn::MetricFor<cairn::L1, Landmark>);
static_assert(cairn::MetricFor<cairn::Hamming, std::array<std::uint64_t, 4>>);
static_assert(!cairn::MetricFor<cairn::Hamming, std::array<float, 4>>, "Hamming needs 64-bit words");
static_assert(!cairn::MetricFor<cairn::Euclidean, Keypoint>);
inline constexpr auto name_distance = [](const Keypoint& a, const Keypoint& b) { return a.name == b.name ? 0.0 : 1.0; };
static_assert(cairn::MetricFor<decltype(name_distance), Keypoint>);
static_assert(!cairn::MetricFor<decltype(name_distance), Landmark>);
inline constexpr auto string_result = [](const Keypoint&, const Keypoint&) { return std::string("far"); };
static_assert(!cairn::MetricFor<decltype(string_result), Keypoint>, "a metric must return a number");

// ---- the entry-point check (its failures are pinned by tests/compile_fail) -------------------------------
static_assert(cairn::detail::check_point_set<Eigen::MatrixXd, cairn::Euclidean>());
static_assert(cairn::detail::check_point_set<std::vector<Landmark>, cairn::L1>());
static_assert(cairn::detail::check_point_set<std::vector<Keypoint>, decltype(name_distance)>());

// ---- 1-D values ----------------------------------------------------------------------------------
static_assert(cairn::ValueSequence<std::vector<float>>);
static_assert(cairn::ValueSequence<std::array<double, 3>>);
static_assert(cairn::ValueSequence<Eigen::VectorXd>);
static_assert(cairn::ValueSequence<Eigen::RowVectorXf>);
static_assert(!cairn::ValueSequence<std::list<double>>);
static_assert(!cairn::ValueSequence<Eigen::MatrixXd>);

TEST_CASE("registered and adapted points expose their coordinates", "[core][concepts]") {
  const Landmark l{1.f, 2.f, 3.f, 7};
  CHECK(cairn::dimension(l) == 3);
  CHECK(cairn::coordinate(l, 2) == 3.f);
  const Descriptor d{{0, 1, 2, 3, 4, 5, 6, 7}, 0.5};
  CHECK(cairn::coordinate(d, 5) == 5.0);
  const Polar p{2.0, 0.25};
  CHECK(cairn::dimension(p) == 2);
  CHECK(cairn::coordinate(p, 1) == 0.25);
  const Pixel px{{10, 20, 30}};
  CHECK(cairn::coordinate(px, 1) == 20);
}

TEST_CASE("a packed registered struct gives the tree of the same points in an Eigen matrix", "[core][concepts]") {
  std::vector<Vec3> points;
  Eigen::MatrixXf matrix(40, 3);
  for (int i = 0; i < 40; ++i) {
    const Vec3 p{std::sin(0.7f * static_cast<float>(i)), std::cos(1.3f * static_cast<float>(i)),
                 static_cast<float>(i % 7) * 0.25f};
    points.push_back(p);
    matrix.row(i) << p.x, p.y, p.z;
  }
  const auto view = cairn::points(points);
  CHECK(view.data() == &points[0].x);
  CHECK(view.point_stride() == 3);
  CHECK(view.coordinate(5, 1) == points[5].y);
  const cairn::DensityTree from_structs(points);
  const cairn::DensityTree from_matrix(matrix);
  CHECK(from_structs.parent == from_matrix.parent);
  CHECK(from_structs.density == from_matrix.density);
  CHECK(from_structs.edge_length == from_matrix.edge_length);
}

TEST_CASE("views of Eigen storage do not copy; expressions are evaluated", "[core][concepts]") {
  Eigen::MatrixXd X(3, 2);
  X << 1, 2, 3, 4, 5, 6;
  const auto view = cairn::points(X);
  CHECK(view.data() == X.data());
  CHECK(view.point_stride() == 1);
  CHECK(view.coordinate_stride() == 3);
  CHECK(view.coordinate(2, 1) == 6.0);
  const auto block = cairn::points(X.bottomRows(2));
  CHECK(block.size() == 2);
  CHECK(block.coordinate(0, 0) == 3.0);
  const auto evaluated = cairn::points(X * 2.0);
  CHECK(evaluated.coordinate(1, 1) == 8.0);
  std::vector<std::array<float, 2>> v{{1.f, 2.f}, {3.f, 4.f}};
  const auto range = cairn::points(v);
  CHECK(range.data() == v[0].data());
  CHECK(range.point_stride() == 2);
}

// Derived Eigen expression types (VectorBlock from head()/segment()) are recognised as Eigen objects.
static_assert(cairn::ValueSequence<decltype(std::declval<Eigen::VectorXd&>().head(3))>);
static_assert(cairn::ValueSequence<decltype(std::declval<const Eigen::VectorXf&>().segment(1, 2))>);
static_assert(cairn::StridedPointSet<decltype(std::declval<Eigen::MatrixXd&>().topRows(2))>);

TEST_CASE("values_view of a vector segment", "[core][values]") {
  Eigen::VectorXd v(5);
  v << 1, 2, 3, 4, 5;
  const auto view = cairn::values_view(v.segment(1, 3));
  REQUIRE(view.size() == 3);
  CHECK(view.span().data() == v.data() + 1);
  CHECK(view[2] == 4.0);
}
