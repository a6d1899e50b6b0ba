// A range of a type that is not a cairn point, passed with the default metric (cairn::Euclidean).
// EXPECT: the point type is not a cairn point, and the metric cannot measure it
#include <string>
#include <vector>

#include "entry.hpp"

struct Keypoint {
  std::string name;
};

int main() {
  const std::vector<Keypoint> keypoints{{"a"}, {"b"}};
#ifdef CAIRN_COMPILE_FAIL_FIXED  // the same call with a metric for the type compiles
  return static_cast<int>(sum_of_distances_to_first(
      keypoints, [](const Keypoint& a, const Keypoint& b) { return a.name == b.name ? 0.0 : 1.0; }));
#else
  return static_cast<int>(sum_of_distances_to_first(keypoints));
#endif
}
