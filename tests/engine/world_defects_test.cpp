// Defects of the engine found in review, each with the test that failed before its fix.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

double floorTimeStep(const Material& m, double v) { return test::sphereWall(m, d).contactTime_s(v) / 20; }

// The reproduction: one capsule (elongation 5, d = 0.9 mm) released at y = 3 mm, angle
// 0.5 rad, without friction, e = 0.5, g0, for 0.15 s. Normal forces at its end caps turn it, so
// it must fall flat (angle ~0, centre at d/2) instead of standing on one cap at y = 1.31 mm.
TEST(WorldDefects, AFrictionlessCapsuleFallsFlat) {
  const Material m = test::thesisMaterial(0.5, 0.0);
  World w(test::settings(m, kG0_m_s2, floorTimeStep(m, 1.0)));
  w.addWall(floorWall(0.0));
  w.addGrain(capsuleGrain(5, d), 0.0, 3e-3, 0.5);
  w.prepare();
  EXPECT_TRUE(w.rotationActive()) << w.kernelName();
  while (w.time_s() < 0.15) w.step();
  const double angle = std::fmod(std::fabs(w.grains().angle_rad[0]), kPi);
  EXPECT_LT(std::min(angle, kPi - angle), 0.02) << "it lies flat";
  EXPECT_NEAR(w.grains().y_m[0], 0.5 * d, 0.02 * d);
}

// prepare() computes the forces of the initial state; it must not advance the tangential spring,
// or a scene that starts in a sliding contact gets one extra step of history.
TEST(WorldDefects, PrepareDoesNotAdvanceContactHistory) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  const double dt = floorTimeStep(m, 0.1);
  World w(test::settings(m, kG0_m_s2, dt, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  // Pressed 1e-7 m into the floor, slipping at 1 mm/s: slow enough that one step of slip stays
  // below the Coulomb cap (kt vt dt < mu Fn).
  w.addGrain(circleGrain(d), 0.0, 0.5 * d - 1e-7, 0, 1e-3, 0);
  w.prepare();
  ASSERT_EQ(w.walls().historySize(), 1);
  EXPECT_EQ(w.walls().history[0][0], 0.0) << "no history before the first step";
  w.step();
  // After one step the spring holds one step of slip, vt dt; with the extra step of prepare() it
  // held 2 vt dt. (The slip at the half step is 4% below 1 mm/s: friction slows the grain and
  // spins it up; 10% is the bound.)
  EXPECT_NEAR(w.walls().history[0][0], 1e-3 * dt, 0.1 * 1e-3 * dt);
}

// The freezer's spin test must use the grain's farthest point: an N5 grain turning so slowly that
// its circles' rims move at 0.4 times the freezing speed has tips moving at twice it.
TEST(WorldDefects, ASpinningElongatedGrainIsNotFrozen) {
  WorldSettings s = test::settings(test::thesisMaterial(0.5, 0.5), 0.0, 1e-6);
  s.freeze.enabled = true;
  s.freeze.after_steps = 100;
  World w(s);
  const double tip = 2.5 * d;  // the outer rim of N5's end sphere
  w.addGrain(gluedGrain(5, d), 0, 0, 0, 0, 0, 2 * s.freeze.speed_m_s / tip);
  for (int i = 0; i < 2000; ++i) w.step();
  EXPECT_EQ(w.frozenCount(), 0) << "its tips move at twice the freezing speed";
  // The same grain turning ten times slower rests and freezes.
  World slow(s);
  slow.addGrain(gluedGrain(5, d), 0, 0, 0, 0, 0, 0.2 * s.freeze.speed_m_s / tip);
  for (int i = 0; i < 2000; ++i) slow.step();
  EXPECT_EQ(slow.frozenCount(), 1);
}

// A frozen grain skips its wall contacts; when it wakes, its first kick must use all its contacts.
// A grain rests frozen on the floor and a second grain lands on it. Elastic and frictionless, so
// the forces depend on positions alone: before every kick the stored forces must equal a fresh
// evaluation of the same state. Before the fix the grain woke after the step's forces were
// computed, and its first kick lacked the floor.
TEST(WorldDefects, AWokenGrainKicksWithAllItsContacts) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  WorldSettings s = test::settings(m, kG0_m_s2, floorTimeStep(m, 0.5));
  s.freeze.enabled = true;
  s.freeze.after_steps = 200;
  World w(s);
  w.addWall(floorWall(0.0));
  // At its static Hertz overlap on the floor: mg = 4/3 Y* sqrt(R) delta^(3/2).
  const test::Effective eff = test::sphereWall(m, d);
  const double weight = eff.mstar_kg * kG0_m_s2;
  const double rest = std::pow(weight / (4.0 / 3.0 * eff.Ystar_Pa * std::sqrt(eff.Rstar_m)), 2.0 / 3.0);
  w.addGrain(circleGrain(d), 0.0, 0.5 * d - rest, 0);
  for (int i = 0; i < 20000 && w.frozenCount() == 0; ++i) w.step();
  ASSERT_EQ(w.frozenCount(), 1) << "the lower grain froze";
  w.addGrain(circleGrain(d), 0.0, 1.6 * d, 0, 0, -0.3);
  w.prepare();
  int checked = 0;
  for (int i = 0; i < 20000 && checked < 50; ++i) {
    if (w.frozenCount() == 0) {
      const double fy = w.grains().fy_N[0];
      w.computeForces();  // the same state again, every contact of the woken grain included
      ASSERT_DOUBLE_EQ(fy, w.grains().fy_N[0]) << "the force the woken grain is about to be kicked with, step "
                                               << w.steps();
      ++checked;
    }
    w.step();
  }
  EXPECT_EQ(checked, 50) << "the lower grain woke";
}

}  // namespace
}  // namespace gc
