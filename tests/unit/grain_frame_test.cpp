// The frame of grain pictures: equal scales on both axes, a plot never thinner than the stated
// minimum for very flat deposits and very tall columns, grains beyond the frame counted.
#include <gtest/gtest.h>

#include "output/figures.hpp"
#include "output/grain_frame.hpp"

namespace gc {
namespace {

void expectEqualScales(const FrameLayout& l) {
  EXPECT_NEAR(l.box.width_m() / l.plot_width_px, l.box.height_m() / l.plot_height_px,
              1e-2 * l.box.height_m() / l.plot_height_px)
      << "metres per pixel, x and y";
}

TEST(GrainFrame, AColumnOfAspectTwoKeepsItsShapeAndItsMargin) {
  // a = h0 / x0 = 2 with both walls: as wide (2 x0) as high.
  const FrameLayout l = frameLayout({-0.014, 0.014, 0, 0.028}, 0.001);
  EXPECT_DOUBLE_EQ(l.box.x_lo_m, -0.015);
  EXPECT_DOUBLE_EQ(l.box.x_hi_m, 0.015);
  EXPECT_DOUBLE_EQ(l.box.y_lo_m, 0.0) << "the floor stays at the bottom";
  EXPECT_DOUBLE_EQ(l.box.y_hi_m, 0.029);
  EXPECT_EQ(l.plot_width_px, FrameLayout::kLongSide_px);
  EXPECT_EQ(l.plot_height_px, 1450);
  expectEqualScales(l);
}

TEST(GrainFrame, AFlatDepositGetsSkyNotSqueezedLabels) {
  // A final deposit 0.4 m wide and 4 mm high (a = 20, 100 times wider than high).
  const FrameLayout l = frameLayout({-0.2, 0.2, 0, 0.004}, 0.0027);
  EXPECT_EQ(l.plot_width_px, FrameLayout::kLongSide_px);
  EXPECT_GE(l.plot_height_px, FrameLayout::kMinShortSide_px);
  EXPECT_GE(l.box.y_hi_m, 0.004) << "the deposit is still all in view";
  expectEqualScales(l);
  EXPECT_EQ(l.canvas_height_px, l.plot_height_px + FrameLayout::kTop_px + FrameLayout::kBottom_px);
}

TEST(GrainFrame, ATallColumnGetsFloorBesideIt) {
  // a = 25 at release: 6 mm wide, 0.15 m high.
  const FrameLayout l = frameLayout({-0.003, 0.003, 0, 0.15}, 0.0027);
  EXPECT_EQ(l.plot_height_px, FrameLayout::kLongSide_px);
  EXPECT_GE(l.plot_width_px, FrameLayout::kMinShortSide_px);
  EXPECT_NEAR(0.5 * (l.box.x_lo_m + l.box.x_hi_m), 0.0, 1e-15) << "still centred";
  expectEqualScales(l);
}

TEST(GrainFrame, GrainsBeyondTheFrameAreCountedOncePerGrain) {
  const FrameBox box{-0.1, 0.1, 0, 0.01};
  // Grain 0 inside; grain 1 a capsule drawn as three circles, beyond on the right; grain 2 beyond
  // on the left; grain 3 a triangle beyond on the right (its centre at x = 0.6), grain 4 a square
  // inside although a corner pokes out.
  GrainOutlines g;
  g.circles = {{0.0, 0.001, 1e-3, 0, 0},
               {0.5, 0.001, 1e-3, 0, 1},
               {0.501, 0.001, 1e-3, 0, 1},
               {0.502, 0.001, 1e-3, 0, 1},
               {-0.3, 0.001, 1e-3, 0, 2}};
  g.polygons.push_back({{0.59, 0.61, 0.60}, {0.0, 0.0, 0.003}, 0.2, 3});
  g.polygons.push_back({{0.095, 0.105, 0.105, 0.095}, {0.0, 0.0, 0.01, 0.01}, 0.1, 4});
  const Beyond b = grainsBeyond(g, box);
  EXPECT_EQ(b.grains, 3);
  EXPECT_DOUBLE_EQ(b.farthest_m, 0.6);
  EXPECT_EQ(grainData(g.circles, box), "0 0.001 0.001 0\n");
  // The square's outline, closed, then a blank line; the triangle is beyond the frame.
  EXPECT_EQ(polygonData(g.polygons, box), "0.095 0 0.1\n0.105 0 0.1\n0.105 0.01 0.1\n0.095 0.01 0.1\n0.095 0 0.1\n\n");
}

}  // namespace
}  // namespace gc
