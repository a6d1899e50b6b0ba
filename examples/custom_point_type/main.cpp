// Plugging your own feature types into cairn: the complete program shown in docs/concepts.md.
// 1. a struct with named coordinates, registered in one line;
// 2. a struct adapted by two ADL functions beside it;
// 3. a type with no coordinates at all, used with your own distance.
#include <cairn/cairn.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

// (1) Your point struct: coordinates are three named members; the id is not a coordinate.
struct Landmark {
  float x, y, z;
  int id;
};
CAIRN_REGISTER_POINT(Landmark, float, x, y, z)  // at global scope

// (2) A type in your own namespace, adapted by free functions found by argument-dependent lookup.
namespace robot {
struct RangeBearing {
  double range, bearing;
};
inline std::size_t cairn_dimension(const RangeBearing&) { return 2; }
inline double cairn_coordinate(const RangeBearing& p, std::size_t k) {
  return k == 0 ? p.range * std::cos(p.bearing) : p.range * std::sin(p.bearing);  // Cartesian coordinates
}
}  // namespace robot

// (3) A keypoint with a descriptor and an altitude angle: no coordinates, a distance of your own.
struct Keypoint {
  std::array<float, 4> descriptor;
  float theta;
};

int main() {
  static_assert(cairn::Point<Landmark>, "Landmark is a point: dimension 3, scalar float");
  static_assert(cairn::CoordinatePointSet<std::vector<Landmark>>);
  static_assert(cairn::Point<robot::RangeBearing>);
  static_assert(!cairn::Point<Keypoint> && cairn::PointSet<std::vector<Keypoint>>);

  const std::vector<Landmark> landmarks{
      {0, 0, 0, 10}, {0.1f, 0, 0, 11}, {0, 0.2f, 0, 12}, {5, 5, 0, 13}, {5.1f, 5, 0, 14}};
  const cairn::DensityTree tree(landmarks);  // Euclidean distance, the paper's density 1/Σδ
  std::printf("landmarks: root %zu, parent of landmark %d is landmark %d\n", tree.root(), landmarks[4].id,
              landmarks[tree.parent[4]].id);

  const std::vector<robot::RangeBearing> scan{{1.0, 0.0}, {1.0, 0.05}, {4.0, 1.5}};
  const double gap = cairn::Euclidean{}(scan[0], scan[1]);
  std::printf("range-bearing: distance between the first two returns %.4f m\n", gap);

  // Descriptor distance times an angle penalty (the enhanced-vocabulary distance of Rituerto et al. 2016).
  auto keypoint_distance = [](const Keypoint& a, const Keypoint& b) {
    double s = 0;
    for (std::size_t k = 0; k < a.descriptor.size(); ++k) {
      const double d = a.descriptor[k] - b.descriptor[k];
      s += d * d;
    }
    const double x = std::abs(a.theta - b.theta);
    return std::sqrt(s) * (1.0 + 4.0 * std::exp(-7.5 * std::exp(-10.0 * x)));
  };
  const std::vector<Keypoint> keypoints{{{1, 0, 0, 0}, 0.1f}, {{1, 0.1f, 0, 0}, 0.1f}, {{0, 0, 1, 0}, 1.2f}};
  const cairn::DensityTree keypoint_tree(keypoints, keypoint_distance);  // the generic path, same algorithm
  std::printf("keypoints: root %zu, edge lengths %.3f %.3f %.3f\n", keypoint_tree.root(), keypoint_tree.edge_length[0],
              keypoint_tree.edge_length[1], keypoint_tree.edge_length[2]);

  // Bad input is an exception that names the function, the argument and the value.
  std::vector<Landmark> broken = landmarks;
  broken[2].y = NAN;
  try {
    const cairn::DensityTree never(broken);
  } catch (const cairn::invalid_input& e) {
    std::printf("rejected: %s\n", e.what());
  }
  return 0;
}
