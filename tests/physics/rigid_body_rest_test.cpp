// A rigid grain of three glued spheres (the PRE article's N3) resting on the floor, with friction
// and damping, does not drift or spin over 10^5 steps once settled.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

TEST(RigidBodyRest, ThreeSphereGrainOnTheFloorDoesNotDriftOrSpin) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  const test::Effective eff = test::sphereWall(m, test::kDiameter_m);
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, 0.1);
  World w(test::settings(m, 9.81, tc / 20, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  w.addGrain(gluedGrain(3, test::kDiameter_m), 0, 0.5 * test::kDiameter_m, 0.0);
  ASSERT_EQ(w.grains().shapeCount(), 3u);
  for (int s = 0; s < 20000; ++s) w.step();  // settle on the floor
  EXPECT_EQ(w.pairs().size(), 0u) << "the circles of one body must never form pairs";
  const GrainStore& g = w.grains();
  const double x0 = g.x_m[0], y0 = g.y_m[0], a0 = g.angle_rad[0];
  double worst_omega = 0;
  for (int s = 0; s < 100000; ++s) {
    w.step();
    worst_omega = std::max(worst_omega, std::fabs(g.omega_rad_s[0]));
  }
  const double d = test::kDiameter_m;
  EXPECT_LT(std::fabs(g.x_m[0] - x0), 1e-9 * d) << "drift";
  EXPECT_LT(std::fabs(g.y_m[0] - y0), 1e-9 * d);
  EXPECT_LT(std::fabs(g.angle_rad[0] - a0), 1e-9) << "rotation";
  EXPECT_LT(worst_omega, 1e-6) << "spin";
  EXPECT_NEAR(g.y_m[0], 0.5 * d, 0.01 * d) << "it rests on its three spheres";
}

}  // namespace
}  // namespace gc
