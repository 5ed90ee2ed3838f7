// A contact's memory has one owner (contact_memory.hpp): two grains that touch, part while their
// pair stays listed (within the broadphase's skin) and touch again start the second contact with
// the tangential spring at zero, as two grains that never met; the same for a grain that leaves
// the floor and lands again. Compared with a fresh world set in the same state just before the
// second contact: their forces agree to the last bit, and a history left over would change them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

WorldSettings slidingSettings(double gravity_m_s2) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  return test::settings(m, gravity_m_s2, test::sphereSphere(m, d).contactTime_s(0.05) / 40, TangentialLaw::History);
}

// A world holding w's grains as they are now (positions, velocities), without contact history.
World freshCopy(const World& w, bool floor) {
  World fresh(w.settings());
  if (floor) fresh.addWall(floorWall(0.0));
  const GrainStore& g = w.grains();
  for (std::size_t i = 0; i < g.bodyCount(); ++i)
    fresh.addGrain(circleGrain(d), g.x_m[i], g.y_m[i], g.angle_rad[i], g.vx_m_s[i], g.vy_m_s[i], g.omega_rad_s[i]);
  fresh.prepare();
  return fresh;
}

double historySum(const std::vector<double>& h) {
  double s = 0;
  for (double v : h) s += std::fabs(v);
  return s;
}

// Steps w through a contact and 10 steps apart after it (at most 20000 steps). `stretched` is the
// largest |history| of `history` (the pairs' or a wall's) while it touched: 0 if it never did.
struct FirstContact {
  bool touched = false;
  double stretched = 0;
};
FirstContact touchAndPart(World& w, const std::vector<double>& history) {
  FirstContact c;
  int apart_steps = 0;
  for (int i = 0; i < 20000 && apart_steps < 10; ++i) {
    w.step();
    if (!w.contacts().empty()) c.touched = true, c.stretched = std::max(c.stretched, historySum(history));
    else if (c.touched) ++apart_steps;
  }
  return c;
}

// Steps both worlds until the first touches again, then compares every grain's force.
void expectSameSecondContact(World& w, World& fresh) {
  for (int i = 0; i < 20000 && w.contacts().empty(); ++i) {
    w.step();
    fresh.step();
  }
  ASSERT_FALSE(w.contacts().empty()) << "the grains touch again";
  w.step();
  fresh.step();
  const GrainStore &a = w.grains(), &b = fresh.grains();
  for (std::size_t i = 0; i < a.bodyCount(); ++i) {
    EXPECT_EQ(a.fx_N[i], b.fx_N[i]) << "grain " << i;
    EXPECT_EQ(a.fy_N[i], b.fy_N[i]) << "grain " << i;
    EXPECT_EQ(a.torque_N_m[i], b.torque_N_m[i]) << "grain " << i;
  }
}

TEST(ContactMemory, TwoGrainsThatPartWithinTheSkinMeetAgainWithoutHistory) {
  World w(slidingSettings(0.0));
  // An oblique collision: the tangential spring is stretched while they touch.
  w.addGrain(circleGrain(d), 0, 0, 0, 0.025, 0.02, 0);
  w.addGrain(circleGrain(d), 1.01 * d, 0, 0, -0.025, -0.02, 0);
  w.prepare();
  const FirstContact first = touchAndPart(w, w.pairs().history);
  ASSERT_TRUE(first.touched);
  ASSERT_GT(first.stretched, 0.0) << "the collision stretched the spring";
  ASSERT_EQ(w.pairs().size(), 1u) << "parted by less than the skin: still a listed pair";
  EXPECT_EQ(historySum(w.pairs().history), 0.0) << "a pair that parted holds no history";
  // Sent back towards each other, sliding the other way.
  GrainStore& g = w.grains();
  for (std::size_t i = 0; i < 2; ++i) g.vx_m_s[i] = -g.vx_m_s[i], g.vy_m_s[i] = 0.5 * g.vy_m_s[i];
  World fresh = freshCopy(w, false);
  expectSameSecondContact(w, fresh);
}

TEST(ContactMemory, AGrainThatLeavesTheFloorLandsAgainWithoutHistory) {
  World w(slidingSettings(kG0_m_s2));
  w.addWall(floorWall(0.0));
  // Landing while sliding: the floor slot's spring is stretched, and the grain bounces (e = 0.5).
  w.addGrain(circleGrain(d), 0, 0.5 * d + 1e-5, 0, 0.05, -0.08, 0);
  w.prepare();
  const FirstContact first = touchAndPart(w, w.walls().history[0]);
  ASSERT_TRUE(first.touched);
  ASSERT_GT(first.stretched, 0.0);
  EXPECT_EQ(historySum(w.walls().history[0]), 0.0) << "a slot that parted holds no history";
  World fresh = freshCopy(w, true);
  expectSameSecondContact(w, fresh);
}

}  // namespace
}  // namespace gc
