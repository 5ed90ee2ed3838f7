// The physics at the default time step t_c/20, with the figures README.md quotes as bounds: the
// restitution error of a binary collision and the energy drift of an elastic box, measured by
// the probes accuracy_cost uses (experiments/accuracy/).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/accuracy/energy_drift_probe.hpp"
#include "experiments/accuracy/restitution_probe.hpp"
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

}  // namespace
}  // namespace gc
