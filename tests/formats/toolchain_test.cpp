// The compiler must keep every rounding we ask for. GCC 12.2's basic-block (SLP)
// vectoriser dropped the double -> float -> double round trip for two of the three
// members of a braced Vec3 at -O2; the project builds with -fno-tree-slp-vectorize
// (CMakeLists.txt). This replays the case that failed.
#include <vector>

#include <gtest/gtest.h>

#include "shardkit/vec.h"

namespace shardkit {
namespace {

double through_float(double v) { return static_cast<float>(v); }
Vec3 through_float(Vec3 v) { return {through_float(v.x), through_float(v.y), through_float(v.z)}; }
__attribute__((noinline)) bool same(const Vec3& a, const Vec3& b) { return a == b; }

TEST(Toolchain, FloatRoundTripIsKeptInBracedStructs) {
  volatile double scale = 1;  // keep the values out of constant folding
  std::vector<Vec3> wide{{0.1 * scale, 1.0 / 3 * scale, -2.5e-8 * scale}};
  const Vec3 rounded{0.1f, static_cast<float>(1.0 / 3), static_cast<float>(-2.5e-8)};
  EXPECT_TRUE(same(rounded, through_float(wide[0])));
}

}  // namespace
}  // namespace shardkit
