// Chung & Ooi (2011) benchmark 4 in the plane: a sphere launched sliding without spin on a floor
// with friction mu decelerates at mu g, spins up, and rolls from t = 2 v0 / (7 mu g) on at
// 5 v0 / 7 (I = 2/5 m r^2); a disk (I = 1/2 m r^2) rolls from t = v0 / (3 mu g) at 2 v0 / 3.
// Both within 1%.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

struct Rolling {
  double t_roll_s, v_roll_m_s;
};

Rolling slideUntilRolling(MassModel model, double mu, double v0) {
  const Material m = test::thesisMaterial(0.5, mu);
  const test::Effective eff = test::sphereWall(m, test::kDiameter_m, model);
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, 0.1);
  WorldSettings s = test::settings(m, kG0_m_s2, tc / 50, TangentialLaw::History);
  s.mass_model = model;
  World w(s);
  w.addWall(floorWall(0.0));
  // Start at the static overlap, so that no bounce disturbs the sliding.
  const double weight = eff.mstar_kg * kG0_m_s2;
  const double overlap = std::pow(weight / (4.0 / 3.0 * eff.Ystar_Pa * std::sqrt(eff.Rstar_m)), 2.0 / 3.0);
  const double r = 0.5 * test::kDiameter_m;
  w.addGrain(circleGrain(test::kDiameter_m), 0, r - overlap, 0, v0, 0, 0);
  const GrainStore& g = w.grains();
  for (int i = 0; i < 10000000; ++i) {
    w.step();
    // Slip speed of the contact point (rolling to +x means omega < 0).
    const double slip = g.vx_m_s[0] + g.omega_rad_s[0] * r;
    if (slip < 1e-3 * v0) return {w.time_s(), g.vx_m_s[0]};
  }
  ADD_FAILURE() << "never rolled";
  return {0, 0};
}

TEST(SlideToRoll, SphereRollsAtFiveSeventhsAfterTwoSeventhsV0OverMuG) {
  for (double mu : {0.3, 0.5}) {
    const double v0 = 0.2;
    const Rolling r = slideUntilRolling(MassModel::Sphere, mu, v0);
    EXPECT_NEAR(r.t_roll_s / (2 * v0 / (7 * mu * kG0_m_s2)), 1.0, 0.01) << "mu = " << mu;
    EXPECT_NEAR(r.v_roll_m_s / (5 * v0 / 7), 1.0, 0.01) << "mu = " << mu;
  }
}

TEST(SlideToRoll, DiskRollsAtTwoThirdsAfterV0OverThreeMuG) {
  const double mu = 0.5, v0 = 0.2;
  const Rolling r = slideUntilRolling(MassModel::Disk, mu, v0);
  EXPECT_NEAR(r.t_roll_s / (v0 / (3 * mu * kG0_m_s2)), 1.0, 0.01);
  EXPECT_NEAR(r.v_roll_m_s / (2 * v0 / 3), 1.0, 0.01);
}

}  // namespace
}  // namespace gc
