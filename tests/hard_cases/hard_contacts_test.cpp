// Hard cases at the grain level, and the runtime guard that stops a run going bad.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/guard.hpp"
#include "engine/units.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"
#include "support/test_column.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

double stepFor(const Material& m, double v) { return test::sphereSphere(m, d).contactTime_s(v) / 20; }

// Runs `steps` steps with the guard every 100 and checks that the total energy never exceeds
// its initial value by more than `tolerance` of it.
void runGuarded(World& w, int steps, double tolerance) {
  w.prepare();
  GuardLimits limits;
  limits.y_min_m = 0;
  const double e0 = totalEnergy_J(w);
  limits.energy_ceiling_J = energyCeiling(w, tolerance);
  for (int s = 1; s <= steps; ++s) {
    w.step();
    if (s % 100 == 0) {
      ASSERT_NO_THROW(checkWorld(w, limits));
      ASSERT_LE(totalEnergy_J(w), limits.energy_ceiling_J) << "step " << s << ", E0 = " << e0;
    }
  }
}

TEST(HardContacts, GrainsInsertedWithLargeOverlapsSeparateWithoutBlowingUp) {
  // Two grains overlapping by 30% of a radius (the guard's bound is 50%), and a third on them.
  const Material m = test::thesisMaterial(0.5, 0.5);
  World w(test::settings(m, kG0_m_s2, stepFor(m, 1.0), TangentialLaw::History));
  w.addWall(floorWall(0.0));
  const double overlap = 0.3 * 0.5 * d;
  w.addGrain(circleGrain(d), 0, 0.5 * d);
  w.addGrain(circleGrain(d), d - overlap, 0.5 * d);
  w.addGrain(circleGrain(d), 0.5 * d, 1.3 * d);
  w.prepare();
  const double elastic0 = w.elasticEnergy_J();
  ASSERT_GT(elastic0, 0.0);
  runGuarded(w, 200000, 1e-3);
  // The released elastic energy bounds what the grains could have gained: e = 0.5 dissipates.
  EXPECT_LT(w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J(), elastic0);
  for (double y : w.grains().y_m) EXPECT_GT(y, 0.4 * d) << "nothing through the floor";
}

TEST(HardContacts, AGrainPinchedInTheCornerIsPushedOutWithNoMoreThanItsElasticEnergy) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  World w(test::settings(m, kG0_m_s2, stepFor(m, 1.0), TangentialLaw::History));
  w.addWall(floorWall(0.0));
  w.addWall(verticalWall(0.0, true, "left"));
  // 20% of the radius into both the floor and the wall: it is shot out of the corner, bounces
  // (e = 0.5) and rolls away along the floor.
  w.addGrain(circleGrain(d), 0.4 * d, 0.4 * d);
  w.prepare();
  const double elastic0 = w.elasticEnergy_J();
  runGuarded(w, 200000, 1e-3);
  const GrainStore& g = w.grains();
  EXPECT_GT(g.x_m[0], 0.5 * d) << "out of the wall";
  EXPECT_GT(g.y_m[0], 0.49 * d) << "not through the floor";
  EXPECT_LT(w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J(), 0.5 * elastic0)
      << "bounces with e = 0.5 leave less than half the energy it was given";
}

TEST(HardContacts, AnImpactTenTimesFasterThanPlannedStaysStableAndElastic) {
  // dt is chosen for 1 m/s, the impact comes at 10 m/s: the contact is 10^(1/5) = 1.6 times
  // shorter (12.6 steps instead of 20). With e = 1 the rebound must keep its speed within 1%.
  const Material m = test::thesisMaterial(1.0, 0.0);
  World w(test::settings(m, 0.0, stepFor(m, 1.0)));
  w.addWall(floorWall(0.0));
  w.addGrain(circleGrain(d), 0, 0.6 * d, 0, 0, -10.0);
  runGuarded(w, 2000, 1e-2);
  EXPECT_NEAR(w.grains().vy_m_s[0] / 10.0, 1.0, 0.01);
  double worst = 0;
  for (const auto& c : w.contacts()) worst = std::max(worst, c.overlap_m);
  EXPECT_EQ(worst, 0.0) << "it has left the floor";
}

TEST(HardContacts, ASettledColumnLeftForAMillionStepsStaysPut) {
  const ColumnScene s = test::smallColumnScene(40, 1.0);
  const Packing p = prepareColumn(s);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()));
  World w = makeColumnWorld(s, p, dt.dt_s, /*walls_up=*/true);
  runGuarded(w, 20000, 1e-3);  // the packing starts at rest without contact history: let it take the load
  const std::vector<double> x = w.grains().x_m, y = w.grains().y_m;
  runGuarded(w, 1000000, 1e-3);
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::hypot(w.grains().x_m[i] - x[i], w.grains().y_m[i] - y[i]));
  EXPECT_LT(worst, 1e-3 * s.column.diameter_m) << "largest displacement over 10^6 steps";
}

TEST(Guard, AStepFarAboveTheBoundStopsTheRunNamingStepGrainAndCause) {
  // dt 20 times the bound: two grains meeting at 1 m/s overlap far too much within a step.
  const Material m = test::thesisMaterial(0.5, 0.5);
  const double bound = 4 * stepFor(m, 1.0);  // t_c / 5, as time_step.hpp refuses beyond
  World w(test::settings(m, 0.0, 20 * bound));
  w.addGrain(circleGrain(d), -0.55 * d, 0, 0, 0.5);
  w.addGrain(circleGrain(d), 0.55 * d, 0, 0, -0.5);
  GuardLimits limits;
  limits.dt_bound_s = bound;
  w.prepare();
  limits.energy_ceiling_J = energyCeiling(w, 0.01);
  try {
    for (int s = 0; s < 100; ++s) {
      w.step();
      checkWorld(w, limits);
    }
    FAIL() << "the guard let it run";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("at step"), std::string::npos) << what;
    EXPECT_NE(what.find("grain"), std::string::npos) << what;
    EXPECT_NE(what.find("bound of the stiffest contact"), std::string::npos) << what;
    EXPECT_TRUE(e.grain() == 0 || e.grain() == 1) << "names one of the two grains, not " << e.grain();
    EXPECT_GT(e.step(), 0);
  }
}

TEST(Guard, NaNStopsTheRun) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), kG0_m_s2, 1e-6));
  w.addGrain(circleGrain(d), 0, d);
  w.addGrain(circleGrain(d), 3 * d, d);
  w.prepare();
  w.grains().vx_m_s[1] = std::nan("");
  try {
    checkWorld(w, GuardLimits{});
    FAIL();
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.grain(), 1);
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos);
  }
}

// Each cause of the guard on its own, with the grain it names.
std::string guardMessage(World& w, const GuardLimits& limits, int expected_grain) {
  try {
    checkWorld(w, limits);
  } catch (const InstabilityError& e) {
    EXPECT_EQ(e.grain(), expected_grain) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the guard let it pass";
  return "";
}

TEST(Guard, AnOverlapBeyondHalfTheRadiusStopsTheRun) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 0.0, 1e-7));
  w.addGrain(circleGrain(d), 0, 0);
  w.addGrain(circleGrain(d), 0.7 * d, 0);  // overlap 0.3 d = 0.6 r
  w.prepare();
  const std::string what = guardMessage(w, GuardLimits{}, 0);
  EXPECT_NE(what.find("overlap with grain 1"), std::string::npos) << what;
}

TEST(Guard, AnOverlapWithAWallBeyondHalfTheRadiusStopsTheRun) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 0.0, 1e-7));
  w.addWall(floorWall(0.0));
  w.addGrain(circleGrain(d), 0, 0.5 * d);
  w.addGrain(circleGrain(d), 3 * d, 0.2 * d);  // 0.3 d into the floor
  w.prepare();
  const std::string what = guardMessage(w, GuardLimits{}, 1);
  EXPECT_NE(what.find("wall 'floor'"), std::string::npos) << what;
}

TEST(Guard, LeavingTheDomainStopsTheRun) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 0.0, 1e-7));
  w.addGrain(circleGrain(d), 0, 0);
  w.addGrain(circleGrain(d), 10 * d, 0);
  w.prepare();
  GuardLimits limits;
  limits.x_max_m = 5 * d;
  const std::string what = guardMessage(w, limits, 1);
  EXPECT_NE(what.find("left the domain"), std::string::npos) << what;
}

TEST(Guard, EnergyRisingAboveTheCeilingStopsTheRunNamingTheFastestGrain) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), kG0_m_s2, 1e-7));
  w.addWall(floorWall(0.0));
  w.addGrain(circleGrain(d), 0, 2 * d);
  w.addGrain(circleGrain(d), 3 * d, 2 * d);
  w.prepare();
  GuardLimits limits;
  limits.energy_ceiling_J = energyCeiling(w, 0.01);
  EXPECT_NO_THROW(checkWorld(w, limits));
  w.grains().vy_m_s[1] = 1.0;  // energy from nowhere
  const std::string what = guardMessage(w, limits, 1);
  EXPECT_NE(what.find("total energy rose"), std::string::npos) << what;
}

}  // namespace
}  // namespace gc
