// Rounded rectangles (a rectangular core swept by a disk, of the capsule's length and width): area
// and mass against a grid, the capsule as the limit of full rounding, the kind's bounding circle
// against the stored part's, rest on the floor and on one another, the kind's name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/grain_kind.hpp"
#include "engine/units.hpp"
#include "support/expect_still.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

TEST(RoundedRectangleMass, AreaAndInertiaMatchAGrid) {
  for (double e : {1.5, 3.0, 6.0}) {
    for (double f : {0.05, 0.2, 0.45}) {
      const GrainKind k = roundedRectangleKind(e, f);
      const GrainShape s = k.shape(d);
      // The kind's closed form against the part's (rounded_polygon.cpp's perimeter sum).
      EXPECT_NEAR(k.planeArea_m2(d) / planeArea_m2(s), 1.0, 1e-12) << e << " " << f;
      // A point is inside when its distance to the core rectangle is at most r.
      const double a = 0.5 * (e - 2 * f) * d, b = 0.5 * (1 - 2 * f) * d, r = f * d;
      const int n = 1200;
      const double hx = 2 * (a + r) / n, hy = 2 * (b + r) / n;
      double area = 0, polar = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double x = -(a + r) + (i + 0.5) * hx, y = -(b + r) + (j + 0.5) * hy;
          const double dx = std::max(std::fabs(x) - a, 0.0), dy = std::max(std::fabs(y) - b, 0.0);
          if (dx * dx + dy * dy > r * r) continue;
          area += hx * hy;
          polar += hx * hy * (x * x + y * y);
        }
      EXPECT_NEAR(area / k.planeArea_m2(d), 1.0, 2e-3) << e << " " << f;
      // The disk model: a prism of thickness d_A, the diameter of the circle of its area.
      const double t = 2 * std::sqrt(k.planeArea_m2(d) / kPi);
      const MassProperties m = massProperties(s, 2500, MassModel::Disk);
      EXPECT_NEAR(m.mass_kg / (2500 * t * k.planeArea_m2(d)), 1.0, 1e-12);
      EXPECT_NEAR(m.inertia_kg_m2 / (2500 * t * polar), 1.0, 2e-3) << e << " " << f;
    }
  }
}

TEST(RoundedRectangleMass, FullRoundingIsTheCapsule) {
  // f -> 1/2: the core's width goes to zero and the grain to the capsule of elongation e.
  for (double e : {2.0, 3.0, 5.0}) {
    const GrainKind k = roundedRectangleKind(e, 0.5 - 1e-9);
    EXPECT_NEAR(k.planeArea_m2(d) / capsuleKind(e).planeArea_m2(d), 1.0, 1e-8) << e;
    EXPECT_NEAR(k.boundingInDiameters(), capsuleKind(e).boundingInDiameters(), 1e-8) << e;
  }
}

TEST(RoundedRectangleKind, TheBoundingCircleIsTheStoredParts) {
  // Preparation spaces grains by the kind's bounding circle; the broadphase and the deposit use the
  // part's, which the grain store computes from the core's vertices.
  for (double e : {1.2, 3.0, 8.0})
    for (double f : {0.1, 0.3}) {
      GrainStore g;
      const GrainShape s = roundedRectangleGrain(e, f, d);
      g.addGrain(s, massProperties(s, 2500, MassModel::Sphere), 0, 0, 0.3);
      EXPECT_NEAR(g.shape_radius_m[0], 0.5 * d * roundedRectangleKind(e, f).boundingInDiameters(), 1e-15);
      EXPECT_EQ(g.shape_family[0], ShapeFamily::RoundedPolygon);
      EXPECT_EQ(g.wall_ends, 4u) << "a slot per corner";
    }
}

TEST(RoundedRectangleRest, OnTheFloorAndOnOneAnotherTheyStayPut) {
  // Gravity, friction 0.5, e = 0.5, f = 0.2: two rounded rectangles of elongation 3 lying flat on the
  // floor and a third across both come to rest and stay (no creep of a face on a face or on the
  // floor).
  const double f = 0.2;
  World w = test::roundedCornersOnAFloor(f * d);
  const GrainShape bar = roundedRectangleGrain(3, f, d);
  w.addGrain(bar, -1.6 * d, 0.5 * d, 0.0);
  w.addGrain(bar, 1.6 * d, 0.5 * d, 0.0);
  w.addGrain(bar, 0.1 * d, 1.5 * d + 0.001 * d, 0.0);
  test::expectStill(w, 30000, 100000, d);
  const GrainStore& g = w.grains();
  for (std::size_t i = 0; i < g.bodyCount(); ++i)
    EXPECT_NEAR(std::remainder(g.angle_rad[i], kPi), 0.0, 1e-3) << "grain " << i << " lies on a long face";
  EXPECT_NEAR(g.y_m[0], 0.5 * d, 0.01 * d);
  EXPECT_NEAR(g.y_m[2], 1.5 * d, 0.02 * d) << "the third rests on the other two";
}

TEST(RoundedRectangleKind, NamesReadBackAndBadFormsAreRefused) {
  for (const GrainKind& k : {roundedRectangleKind(3, 0.1), roundedRectangleKind(2.5, 0.25), roundedRectangleKind(64, 0.05)}) {
    EXPECT_EQ(GrainKind::parse(k.name()), k) << k.name();
    EXPECT_EQ(k.shapeFamily(), ShapeFamily::RoundedPolygon);
  }
  EXPECT_EQ(roundedRectangleKind(3, 0.1).name(), "roundrect3r0.1");
  EXPECT_EQ(roundedRectangleKind(3, 0.1).gluedOfSameLength(), gluedKind(3));
  for (const char* bad : {"roundrect3", "roundrect3r", "roundrect1r0.1", "roundrect3r0.5", "roundrect3r0", "roundrectxr0.1",
                          "roundrect3r0.1x", "roundrect65r0.1"})
    EXPECT_THROW(GrainKind::parse(bad), std::invalid_argument) << bad;
  EXPECT_THROW(roundedRectangleKind(1, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace gc
