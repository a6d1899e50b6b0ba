// First of two translation units that include the umbrella header and use inline functions and templates.
#include <cairn/cairn.hpp>

#include <vector>

double odr_unit_b();

double odr_unit_a() {
  std::vector<std::array<double, 2>> pts{{0.0, 0.0}, {3.0, 4.0}};
  const auto view = cairn::points(pts);
  return cairn::Euclidean{}(view.point(0), view.point(1));
}

int main() {
  const double a = odr_unit_a();
  const double b = odr_unit_b();
  return (a == 5.0 && b == 5.0) ? 0 : 1;
}
