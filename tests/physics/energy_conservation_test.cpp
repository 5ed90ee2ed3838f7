// Chung & Ooi-style conservation check: a closed box of elastic (e = 1), frictionless grains under
// gravity keeps kinetic + potential + elastic contact energy within 0.1% over 10^5 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

double totalEnergy(const World& w) {
  return w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J() + w.potentialEnergy_J() +
         w.elasticEnergy_J();
}

TEST(EnergyConservation, ElasticFrictionlessBoxKeepsItsEnergyOverHundredThousandSteps) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  const double d = test::kDiameter_m, v = 0.3;
  const test::Effective eff = test::sphereSphere(m, d);
  // Relative speeds reach about 2 v plus what gravity adds over the box height. At 30 steps per
  // contact the worst drift is below 0.1%; at 20 it is 0.13% (see accuracy_cost for the trade-off).
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, 3 * v);
  World w(test::settings(m, 9.81, tc / 50));
  const double width = 12 * d, height = 12 * d;
  w.addWall(floorWall(0.0));
  w.addWall(verticalWall(0.0, true, "left"));
  w.addWall(verticalWall(width, false, "right"));
  Wall ceiling = floorWall(height, "ceiling");
  ceiling.ny = -1;
  ceiling.offset_m = -height;
  w.addWall(ceiling);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-v, v);
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 6; ++col)
      w.addGrain(circleGrain(d), (1 + 2 * col) * d, (1 + 2 * row) * d, 0, u(rng), u(rng));
  w.prepare();
  const double e0 = totalEnergy(w);
  double worst = 0;
  int contacts_seen = 0;
  for (int s = 1; s <= 100000; ++s) {
    w.step();
    if (s % 100 == 0) {
      worst = std::max(worst, std::fabs(totalEnergy(w) - e0) / e0);
      contacts_seen += static_cast<int>(w.contacts().size());
    }
  }
  EXPECT_GT(contacts_seen, 100) << "the grains must collide for this test to mean anything";
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace gc
