// The flank angle of a deposit (analysis/flank_angle.hpp) against piles of known slope.
#include <gtest/gtest.h>

#include <cmath>

#include "flank_angle.hpp"

namespace gc::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A triangular heap of disks of diameter d on a triangular lattice-like fill: peak at x = 0,
// height H, flanks at `left_deg` and `right_deg`, plus three grains rolled away far to the right.
GrainCentres heap(double d, double H, double left_deg, double right_deg) {
  GrainCentres g;
  const double tl = std::tan(left_deg * kPi / 180), tr = std::tan(right_deg * kPi / 180);
  for (double y = 0.5 * d; y <= H; y += 0.5 * d)
    for (double x = -(H - y) / tl; x <= (H - y) / tr; x += 0.25 * d) g.x_m.push_back(x), g.y_m.push_back(y);
  for (double x : {30 * d, 31 * d, 40 * d}) g.x_m.push_back(x), g.y_m.push_back(0.5 * d);
  return g;
}

TEST(FlankAngle, MeasuresTheSlopesOfATriangularHeap) {
  const double d = 1e-3;
  const FlankAngles f = flankAngles(heap(d, 20 * d, 30, 20), d);
  // The top of a bin is its highest point on the half-d grid: within half a d of the line, so the
  // fitted slope over a flank 12 d high is within about 1 degree.
  EXPECT_NEAR(f.left_deg, 30, 1.0);
  EXPECT_NEAR(f.right_deg, 20, 1.0);
  EXPECT_NEAR(f.mean_deg(), 25, 1.0);
  EXPECT_GE(f.left_bins, 15);
  EXPECT_NEAR(f.peak_m, 20 * d, 0.5 * d);
}

TEST(FlankAngle, AFlatTopDoesNotBendTheFlank) {
  // A truncated heap (a plateau 20 d wide, with a dip of 0.3 of its height in the middle):
  // the flanks are still the 35-degree lines.
  const double d = 1e-3, H = 15 * d, t = std::tan(35 * kPi / 180);
  GrainCentres g;
  for (double x = -10 * d - H / t; x <= 10 * d + H / t; x += 0.25 * d) {
    double h = std::min(H, H - (std::fabs(x) - 10 * d) * t);
    if (std::fabs(x) < d) h = 0.7 * H;
    for (double y = 0.5 * d; y <= h; y += 0.5 * d) g.x_m.push_back(x), g.y_m.push_back(y);
  }
  const FlankAngles f = flankAngles(g, d);
  EXPECT_NEAR(f.left_deg, 35, 1.0);
  EXPECT_NEAR(f.right_deg, 35, 1.0);
}

TEST(FlankAngle, ALayerTooLowForAFlankHasNoAngle) {
  // One row of grains: no bin between 0.2 and 0.8 of the peak.
  GrainCentres g;
  for (int i = 0; i < 50; ++i) g.x_m.push_back(i * 1e-3), g.y_m.push_back(0.5e-3);
  const FlankAngles f = flankAngles(g, 1e-3);
  EXPECT_TRUE(std::isnan(f.left_deg));
  EXPECT_TRUE(std::isnan(f.right_deg));
  EXPECT_TRUE(std::isnan(f.mean_deg()));
}

}  // namespace
}  // namespace gc::analysis
