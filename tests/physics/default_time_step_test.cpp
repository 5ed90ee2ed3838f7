// The physics at the default time step t_c/20, with the figures README.md quotes as bounds: the
// restitution error of a binary collision and the energy drift of an elastic box, measured by
// the probes accuracy_cost uses (experiments/accuracy/).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/accuracy/energy_drift_probe.hpp"
#include "experiments/accuracy/restitution_probe.hpp"
#include "engine/material.hpp"
#include "engine/time_step.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

TEST(DefaultTimeStep, RestitutionErrorOfABinaryCollisionIsBelowOnePointFivePercent) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  ContactModel law;
  const double e = measuredRestitution(m, law, MassModel::Sphere, test::kDiameter_m, 1.0, 20);
  // README (accuracy cost): 1.4% at t_c/20; at t_c/200 the same probe gives 0.17%.
  EXPECT_LT(std::fabs(e / 0.5 - 1), 0.015) << "e = " << e;
  EXPECT_LT(std::fabs(measuredRestitution(m, law, MassModel::Sphere, test::kDiameter_m, 1.0, 200) / 0.5 - 1), 0.002);
}

TEST(DefaultTimeStep, ElasticBoxDriftsLessThanSixHundredthsOfAPercent) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  // README (accuracy cost): 0.057% over 10^5 steps at t_c/20.
  EXPECT_LT(elasticBoxDrift(m, test::kDiameter_m, 0.3, 20, 100000), 6e-4);
}

// The step follows the stiffest contact the scene can make. Hertz: t_c ~ (m*^2 / (R* Y*^2 v))^(1/5);
// two equal spheres have m* = m/2, R* = r/2, Y* = Y / (2 (1 - nu^2)), a sphere on a wall of its
// material m, r and the same Y*, so its contact is the longer and the grains' sets the step; on a
// wall 100 times stiffer Y* is Y / (1.01 (1 - nu^2)) and the wall's contact is (1.98)^(1/5) = 1.15
// times shorter than the grains': the step is then the wall's contact time over steps_per_contact.
TEST(DefaultTimeStep, AStifferWallShortensTheStep) {
  TimeStepRequest r;
  r.grain = r.wall = test::thesisMaterial(0.5, 0.5);
  r.smallest_diameter_m = test::kDiameter_m;
  r.impact_speed_m_s = 0.5;
  const TimeStep same = chooseTimeStep(r);
  r.wall.youngs_modulus_Pa = 100 * r.grain.youngs_modulus_Pa;
  const TimeStep stiff = chooseTimeStep(r);
  const test::Effective wall = test::sphereWall(r.grain, test::kDiameter_m);
  const ScenePairs pairs = scenePairs(r.grain, r.wall);
  const double tc_wall = hertzContactTime_s(wall.mstar_kg, wall.Rstar_m, pairs.grain_wall.Ystar_Pa, 0.5);
  EXPECT_NEAR(same.dt_s / stiff.dt_s, std::pow(2 / 1.01, 0.2), 0.01) << "the stiff wall shortens the step";
  EXPECT_NEAR(stiff.contact_time_s / tc_wall, 1.0, 1e-12);
  EXPECT_NEAR(stiff.dt_s, tc_wall / r.steps_per_contact, 1e-12 * stiff.dt_s);
}

}  // namespace
}  // namespace gc
