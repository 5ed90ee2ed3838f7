// What the ParaView frames carry beyond positions (paraview_frames.hpp): each contact's point and
// its forces as vectors, which must add up to the force the step put on the grain, and each
// shape's boundary as a polygon, which must enclose the shape's area.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/column/observers/paraview_frames.hpp"
#include "experiments/column/observers/shape_boundary.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

// A world without gravity or walls, with friction and a tangential spring, stepped at a fortieth
// of the Hertz contact time.
World frictionWorld() {
  const Material m = test::thesisMaterial(0.5, 0.5);
  return World(test::settings(m, 0.0, test::sphereSphere(m, d).contactTime_s(0.1) / 40, TangentialLaw::History));
}

// Grain 0 (at the origin, at rest) pressed by grain 1 (placed at (x, y), sliding along -y and
// turning) for a few steps; then the contact lines' vectors against grain 0's force: with no
// gravity and no walls, the force on grain 0 is minus what it exerts on grain 1, normal plus
// tangential, to round-off.
void expectVectorsAddUpToTheForce(const GrainShape& a, const GrainShape& b, double x, double y, double angle_rad) {
  World w = frictionWorld();
  w.addGrain(a, 0, 0);
  w.addGrain(b, x, y, angle_rad, -0.02, -0.05, 3.0);
  for (int i = 0; i < 5; ++i) w.step();
  const VtpData c = contactLines(w);
  ASSERT_EQ(c.line_from.size(), 1u) << "one contact";
  auto arrayOf = [&](const char* name) {
    for (const VtpArray& a : c.line_data)
      if (a.name == name) return a.values;
    ADD_FAILURE() << "no array " << name;
    return std::vector<double>{};
  };
  const std::vector<double> fn = arrayOf("fn_N"), ft = arrayOf("ft_N"), n = arrayOf("normal"),
                            normal_force = arrayOf("normal_force_N"), tangential = arrayOf("tangential_force_N"),
                            point = arrayOf("contact_point_m");
  ASSERT_GT(fn[0], 0.0);
  ASSERT_GT(std::fabs(ft[0]), 1e-3 * fn[0]) << "the grains slide: a tangential force";
  EXPECT_NEAR(std::hypot(n[0], n[1]), 1.0, 1e-12);
  EXPECT_NEAR(std::hypot(tangential[0], tangential[1]), std::fabs(ft[0]), 1e-12 * fn[0]);
  EXPECT_NEAR(tangential[0] * n[0] + tangential[1] * n[1], 0.0, 1e-12 * fn[0]) << "tangential is across the normal";
  const GrainStore& g = w.grains();
  const double scale = 1e-9 * fn[0];
  EXPECT_NEAR(g.fx_N[0], -(normal_force[0] + tangential[0]), scale);
  EXPECT_NEAR(g.fy_N[0], -(normal_force[1] + tangential[1]), scale);
  // The point lies between the two grains' centres, in the overlap (within a grain of both).
  EXPECT_LT(std::hypot(point[0] - g.x_m[0], point[1] - g.y_m[0]), d);
  EXPECT_LT(std::hypot(point[0] - g.x_m[1], point[1] - g.y_m[1]), d);
}

TEST(ParaViewFrames, ContactVectorsOfTwoCirclesAddUpToTheForce) {
  expectVectorsAddUpToTheForce(circleGrain(d), circleGrain(d), 0.999 * d, 0.0, 0.0);
  // And the point is the middle of the overlap on the line of centres: (0.999 d - 0.5 d) less half
  // the overlap (0.001 d, less what five steps changed).
  World w = frictionWorld();
  w.addGrain(circleGrain(d), 0, 0);
  w.addGrain(circleGrain(d), 0.999 * d, 0);
  w.prepare();
  const std::vector<ContactRecord> r = w.contacts(ContactDetail::WithFrames);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].px_m, 0.4995 * d, 1e-12 * d);
  EXPECT_NEAR(r[0].py_m, 0.0, 1e-12 * d);
  EXPECT_DOUBLE_EQ(r[0].nx, 1.0);
}

TEST(ParaViewFrames, ContactVectorsOfACapsuleAndACircleAddUpToTheForce) {
  expectVectorsAddUpToTheForce(capsuleGrain(3.0, d), circleGrain(d), 0.3 * d, 0.99 * d, 0.0);
}

TEST(ParaViewFrames, ContactVectorsOfTwoPolygonsAddUpToTheForce) {
  // Two squares face to face, offset so that the chord is not through the centres.
  expectVectorsAddUpToTheForce(regularPolygonGrain(4, d), regularPolygonGrain(4, d), 0.2 * d, 0.87 * d, 0.05);
}

TEST(ParaViewFrames, ContactVectorsOfTwoRoundedPolygonsAddUpToTheForce) {
  expectVectorsAddUpToTheForce(roundedPolygonGrain(5, 0.2, d), roundedPolygonGrain(5, 0.2, d), 0.1 * d, 0.98 * d, 0.3);
}

// Each boundary polygon is closed, counter-clockwise and encloses its shape's area within the
// error of 32-gons standing for its arcs: a circle's inscribed 32-gon has (32 / 2 pi) sin(2 pi /
// 32) = 0.9936 of the disk's area, so 1% bounds every family.
TEST(ParaViewFrames, GrainBoundariesEncloseTheirShapesArea) {
  for (const GrainShape& shape : {circleGrain(d), gluedGrain(3, d), capsuleGrain(2.5, d), regularPolygonGrain(5, d),
                                  roundedPolygonGrain(6, 0.25, d), roundedRectangleGrain(2.5, 0.25, d)}) {
    World w = frictionWorld();
    w.addGrain(shape, 0.3 * d, -0.2 * d, 0.7);
    const GrainStore& g = w.grains();
    const VtpData b = grainBoundaries(w);
    ASSERT_EQ(b.polygon_sizes.size(), g.shapeCount());
    std::size_t first = 0;
    for (std::size_t s = 0; s < g.shapeCount(); ++s) {
      const int n = b.polygon_sizes[s];
      double area = 0;
      for (int k = 0; k < n; ++k) {
        const std::size_t i = first + k, j = first + (k + 1) % n;
        area += 0.5 * (b.x_m[i] * b.y_m[j] - b.x_m[j] * b.y_m[i]);
      }
      EXPECT_GT(area, 0.0) << "counter-clockwise";
      EXPECT_NEAR(area / g.shape_area_m2[s], 0.995, 0.006) << "shape " << s;
      first += n;
    }
    EXPECT_EQ(first, b.x_m.size());
  }
}

}  // namespace
}  // namespace gc
