// CAIRN_REGISTER_PACKED_POINT on a struct that holds more than its coordinates.
// EXPECT: the type must hold nothing but the listed coordinates
#include <cairn/core/point.hpp>

struct Landmark {
  float x, y, z;
#ifndef CAIRN_COMPILE_FAIL_FIXED
  int id;
#endif
};
CAIRN_REGISTER_PACKED_POINT(Landmark, float, x, y, z)

int main() { return cairn::PackedPoint<Landmark> ? 0 : 1; }
