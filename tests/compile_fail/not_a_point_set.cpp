// Something that is not a set of points at all.
// EXPECT: the points argument is not a cairn point set
#include <array>
#include <vector>

#include "entry.hpp"

int main() {
#ifdef CAIRN_COMPILE_FAIL_FIXED
  const std::vector<std::array<double, 2>> points{{0.0, 0.0}, {3.0, 4.0}};
#else
  const double points = 5.0;
#endif
  return static_cast<int>(sum_of_distances_to_first(points));
}
