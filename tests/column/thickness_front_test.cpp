// The run-out by the experiments' definition: where the deposit's continuous thickness, walking
// out from the axis, first falls below one grain diameter (surface_profile.hpp).
#include <gtest/gtest.h>

#include "experiments/column/surface_profile.hpp"

namespace gc {
namespace {

// Bins of 1 mm from x = -4 mm; tops in mm.
SurfaceProfile profile(std::vector<double> tops_mm) {
  SurfaceProfile p;
  p.bin_m = 1e-3;
  p.first_bin = -4;
  for (double t : tops_mm) p.top_m.push_back(t * 1e-3);
  return p;
}

TEST(ThicknessFront, EndsAtTheFirstBinThinnerThanOneDiameter) {
  //               x = -4 -3  -2  -1 | 0   1   2    3    4   5
  const SurfaceProfile p = profile({1, 0.5, 2, 3, 3, 2, 1.2, 0.4, 1.5, 1.5});
  const ThicknessFront f = thicknessFront(p, 1e-3);
  // Right: bins 0, 1, 2 hold >= 1 mm, bin 3 does not: the front is bin 2's outer edge, 3 mm; the
  // thick stretch beyond (bins 4, 5: grains that left the deposit) does not count.
  EXPECT_DOUBLE_EQ(f.right_m, 3e-3);
  // Left: bins -1, -2 hold it, bin -3 does not: -2 mm.
  EXPECT_DOUBLE_EQ(f.left_m, -2e-3);
  EXPECT_DOUBLE_EQ(f.front_m(true), 2.5e-3);   // both walls released: the half extent
  EXPECT_DOUBLE_EQ(f.front_m(false), 3e-3);    // gate: the right edge
}

TEST(ThicknessFront, IsZeroWhenTheAxisItselfIsThin) {
  const ThicknessFront f = thicknessFront(profile({2, 2, 2, 2, 0.5, 2, 2}), 1e-3);
  EXPECT_DOUBLE_EQ(f.right_m, 0.0);
  EXPECT_DOUBLE_EQ(f.left_m, -4e-3);  // to the profile's end
}

}  // namespace
}  // namespace gc
