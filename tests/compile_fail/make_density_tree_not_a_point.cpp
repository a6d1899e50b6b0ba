// cairn::make_density_tree, given a range of a type that is neither a cairn point nor given with a metric: the entry
// check reports the missing requirement once (and the tree it would build inside adds no second error).
// EXPECT: the point type is not a cairn point, and the metric cannot measure it
#include <string>
#include <vector>

#include <cairn/cluster/density_mst.hpp>

struct Keypoint {
  std::string name;
};

int main() {
  const std::vector<Keypoint> keypoints{{"a"}, {"b"}};
#ifdef CAIRN_COMPILE_FAIL_FIXED  // the same call with a metric for the type compiles
  const cairn::DensityTree tree =
      cairn::make_density_tree(keypoints, cairn::DensityKind::inverse_sum,
                               [](const Keypoint& a, const Keypoint& b) { return a.name == b.name ? 0.0 : 1.0; });
#else
  const cairn::DensityTree tree = cairn::make_density_tree(keypoints, cairn::DensityKind::inverse_sum);
#endif
  return static_cast<int>(tree.size());
}
