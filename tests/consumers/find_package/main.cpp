// A downstream program: include the umbrella header, use a point set and a metric.
#include <cairn/cairn.hpp>

#include <array>
#include <cstdio>
#include <vector>

int main() {
  std::vector<std::array<float, 3>> points{{0.f, 0.f, 0.f}, {1.f, 2.f, 2.f}};
  const auto view = cairn::points(points);
  const double d = cairn::Euclidean{}(view.point(0), view.point(1));
  std::printf("cairn %s: distance %.1f\n", cairn::version, d);
  return d == 3.0 ? 0 : 1;
}
