// Cairn points with a metric written for another type.
// EXPECT: the metric cannot measure these points
#include <array>
#include <string>
#include <vector>

#include "entry.hpp"

int main() {
  const std::vector<std::array<double, 2>> points{{0.0, 0.0}, {3.0, 4.0}};
#ifdef CAIRN_COMPILE_FAIL_FIXED
  const auto metric = [](const std::array<double, 2>& a, const std::array<double, 2>& b) { return a[0] - b[0]; };
#else
  const auto metric = [](const std::string& a, const std::string& b) { return a == b ? 0.0 : 1.0; };
#endif
  return static_cast<int>(sum_of_distances_to_first(points, metric));
}
