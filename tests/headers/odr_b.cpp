// Second translation unit: the same inline entities, instantiated again.
#include <cairn/cairn.hpp>

#include <vector>

double odr_unit_b() {
  std::vector<std::array<double, 2>> pts{{0.0, 0.0}, {3.0, 4.0}};
  const auto view = cairn::points(pts);
  cairn::Rng rng(3);
  (void)cairn::uniform01(rng);
  return cairn::Euclidean{}(view.point(0), view.point(1));
}
