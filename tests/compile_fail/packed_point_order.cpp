// CAIRN_REGISTER_PACKED_POINT with the members listed out of declaration order.
// EXPECT: the members must be listed in declaration order and be contiguous
#include <cairn/core/point.hpp>

struct Pixel {
  float column, row;
};
#ifdef CAIRN_COMPILE_FAIL_FIXED
CAIRN_REGISTER_PACKED_POINT(Pixel, float, column, row)
#else
CAIRN_REGISTER_PACKED_POINT(Pixel, float, row, column)
#endif

int main() { return cairn::PackedPoint<Pixel> ? 0 : 1; }
