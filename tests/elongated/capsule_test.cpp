// Capsules and glued grains: mass properties, contact continuity, stability at rest, tipping over,
// elastic collisions of spinning capsules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/contact/capsule_contact.hpp"
#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "support/expect_still.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

TEST(CapsuleMass, ReducesToTheSphereAndMatchesAStadiumIntegratedOnAGrid) {
  const MassProperties sphere = massProperties(circleGrain(d), 2500, MassModel::Sphere);
  const MassProperties cap1 = massProperties(capsuleGrain(1.0, d), 2500, MassModel::Sphere);
  EXPECT_NEAR(cap1.mass_kg / sphere.mass_kg, 1.0, 1e-14);
  EXPECT_NEAR(cap1.inertia_kg_m2 / sphere.inertia_kg_m2, 1.0, 1e-14);
  // Disk model: a stadium of thickness d, integrated on a fine grid.
  const double elongation = 4, r = 0.5 * d, h = 0.5 * (elongation - 1) * d;
  double m = 0, inertia = 0;
  const int n = 2000;
  const double hx = (h + r) / n, hy = r / n;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      const double x = (i + 0.5) * hx, y = (j + 0.5) * hy;
      const double ex = std::max(0.0, std::fabs(x) - h);
      if (ex * ex + y * y > r * r) continue;
      const double dm = 2500 * d * hx * hy;
      m += dm;
      inertia += dm * (x * x + y * y);
    }
  const MassProperties stadium = massProperties(capsuleGrain(elongation, d), 2500, MassModel::Disk);
  EXPECT_NEAR(stadium.mass_kg / m, 1.0, 1e-3);
  EXPECT_NEAR(stadium.inertia_kg_m2 / inertia, 1.0, 1e-3);
}

TEST(CapsuleContact, ForceIsContinuousThroughTheParallelBlend) {
  // Capsule b lies on capsule a (both 3 d long) and is turned by theta about its lower end, which
  // keeps an overlap of 0.01 d: the Hertz load (weight x overlap^(3/2) summed over the points)
  // must change smoothly from parallel through the end of the blend at 10 degrees.
  const double r = 0.5 * d, h = d;
  double previous = -1, worst_jump = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double theta = (i / 2000.0) * 20.0 * kPi / 180;
    const Vec2 hb{h * std::cos(theta), h * std::sin(theta)};
    const Vec2 lower_end{-0.8 * d, 0.99 * d};
    const ContactPoints cp = capsuleContact({0, 0}, {h, 0}, r, lower_end + hb, hb, r);
    double load = 0;  // sum of weight x overlap^(3/2): proportional to the Hertz normal force
    for (int k = 0; k < cp.count; ++k) load += cp.point[k].weight * std::pow(cp.point[k].overlap_m, 1.5);
    if (previous >= 0) worst_jump = std::max(worst_jump, std::fabs(load - previous) / std::pow(0.01 * d, 1.5));
    previous = load;
  }
  EXPECT_LT(worst_jump, 0.05) << "largest change between steps of 0.01 degree, relative to a full contact";
}

TEST(CapsuleContact, TheWeightsOfTouchingPointsSumToOne) {
  // Capsule b (3 d long) crosses capsule a at its middle, turned by theta, pressed 0.01 d in.
  // Below 10 degrees the blend adds the two ends of the overlapping stretch, which here do not
  // touch: the closest point alone must then carry the whole contact (before the weights were
  // renormalised it carried 1 - w, a quarter of the Hertz force at 5 degrees).
  const double r = 0.5 * d, h = d;
  for (int i = 0; i <= 200; ++i) {
    const double theta = (i / 200.0) * 20.0 * kPi / 180;
    const Vec2 hb{h * std::cos(theta), h * std::sin(theta)};
    const ContactPoints cp = capsuleContact({0, 0}, {h, 0}, r, {0, 0.99 * d}, hb, r);
    ASSERT_GE(cp.count, 1) << "theta = " << theta;
    double sum = 0;
    for (int k = 0; k < cp.count; ++k) sum += cp.point[k].weight;
    EXPECT_NEAR(sum, 1.0, 1e-12) << "theta = " << theta * 180 / kPi << " degrees";
  }
}

TEST(CapsuleCollision, ElasticNearlyParallelCapsulesConserveEnergyThroughTheBlend) {
  // e = 1, no friction, no gravity: capsule b falls flat onto capsule a, turned by 4 degrees
  // (inside the blend), off centre so that the contact rocks from one point to several and back.
  // The total energy (kinetic + elastic, the elastic energy weighted as the force is) stays within
  // the bound during the contact and the kinetic energy after it equals that before.
  const Material m = test::thesisMaterial(1.0, 0.0);
  const test::Effective eff = test::sphereSphere(m, d);
  const double tc = eff.contactTime_s(0.2);
  World w(test::settings(m, 0.0, tc / 20));
  const double tilt = 4 * kPi / 180;
  w.addGrain(capsuleGrain(4, d), 0, 0, 0.0);
  w.addGrain(capsuleGrain(4, d), 0.6 * d, 1.2 * d, tilt, 0.0, -0.2, 5.0);  // the lower tip 0.09 d above a
  w.prepare();
  const double e0 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  double worst = 0;
  int touching = 0, several = 0;
  for (int s = 0; s < 20000; ++s) {
    w.step();
    const double e = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J() + w.elasticEnergy_J();
    worst = std::max(worst, std::fabs(e / e0 - 1));
    if (!w.contacts().empty()) {
      ++touching;
      const ContactPoints cp = capsuleContact({w.grains().shape_x_m[0], w.grains().shape_y_m[0]},
                                              {w.grains().shape_hx_m[0], w.grains().shape_hy_m[0]}, 0.5 * d,
                                              {w.grains().shape_x_m[1], w.grains().shape_y_m[1]},
                                              {w.grains().shape_hx_m[1], w.grains().shape_hy_m[1]}, 0.5 * d);
      several += cp.count > 1 ? 1 : 0;
    }
  }
  ASSERT_GT(several, 5) << "the contact must pass through several points";
  ASSERT_TRUE(w.contacts().empty()) << "they separate again";
  EXPECT_LT(worst, 1e-3) << "largest energy error during the contact (measured 5.3e-4; (" << touching << " steps in contact)";
  const double e1 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  EXPECT_NEAR(e1 / e0, 1.0, 1e-4) << "measured 1.5e-5";
  std::printf("capsules through the blend: %d steps in contact, %d with several points, worst energy error %.2e, "
              "final kinetic energy ratio %.6f\n", touching, several, worst, e1 / e0);
}

World restingWorld(double friction) {
  const Material m = test::thesisMaterial(0.5, friction);
  const test::Effective eff = test::sphereWall(m, d);
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, 0.1);
  World w(test::settings(m, kG0_m_s2, tc / 20, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  return w;
}

// Lets the world settle, then checks every body stays put over `steps` more steps.
void expectStill(World& w, int steps) { test::expectStill(w, 20000, steps, d); }

TEST(CapsuleRest, ACapsuleAndAnN5GrainOnTheFloorStayPut) {
  World w = restingWorld(0.5);
  w.addGrain(capsuleGrain(5, d), -5 * d, 0.5 * d, 0.0);
  w.addGrain(gluedGrain(5, d), 5 * d, 0.5 * d, 0.0);
  expectStill(w, 100000);
  EXPECT_NEAR(w.grains().y_m[0], 0.5 * d, 0.01 * d);
  EXPECT_NEAR(w.grains().y_m[1], 0.5 * d, 0.01 * d);
}

TEST(CapsuleRest, ACapsuleLyingOnAnotherStaysPut) {
  World w = restingWorld(0.5);
  w.addGrain(capsuleGrain(5, d), 0, 0.5 * d, 0.0);
  w.addGrain(capsuleGrain(3, d), 0.7 * d, 1.5 * d, 0.0);  // off centre, parallel
  expectStill(w, 100000);
  EXPECT_NEAR(w.grains().y_m[1], 1.5 * d, 0.02 * d) << "it rests on the lower capsule";
}

TEST(CapsuleRest, ACapsuleDroppedOnItsCapTipsOver) {
  World w = restingWorld(0.5);
  // Standing almost upright (2 degrees off vertical), its lower cap just above the floor.
  const double e = 5, tilt = 2 * kPi / 180, h = 0.5 * (e - 1) * d;
  w.addGrain(capsuleGrain(e, d), 0, 0.5 * d + h * std::cos(tilt) + 0.01 * d, kPi / 2 - tilt);
  for (int s = 0; s < 400000; ++s) w.step();
  const double angle = std::fmod(std::fabs(w.grains().angle_rad[0]), kPi);
  EXPECT_LT(std::min(angle, kPi - angle), 0.05) << "it ends lying on the floor";
  EXPECT_NEAR(w.grains().y_m[0], 0.5 * d, 0.02 * d);
}

TEST(CapsuleCollision, ElasticSpinningCapsulesConserveEnergy) {
  // e = 1, no friction, no gravity: the kinetic energy after the collisions equals that before.
  const Material m = test::thesisMaterial(1.0, 0.0);
  const test::Effective eff = test::sphereSphere(m, d);
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, 1.0);
  World w(test::settings(m, 0.0, tc / 50));
  w.addGrain(capsuleGrain(4, d), -2.5 * d, 0.3 * d, 0.4, 0.4, 0.0, 300.0);
  w.addGrain(capsuleGrain(3, d), 2.5 * d, -0.2 * d, -0.7, -0.4, 0.05, -200.0);
  w.prepare();
  const double e0 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  int touching_steps = 0;
  for (int s = 0; s < 40000; ++s) {
    w.step();
    touching_steps += w.contacts().empty() ? 0 : 1;
  }
  ASSERT_GT(touching_steps, 20) << "they must collide";
  ASSERT_TRUE(w.contacts().empty()) << "and separate again";
  const double e1 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  EXPECT_NEAR(e1 / e0, 1.0, 1e-3);
}

TEST(CapsuleContact, NoContactWithinOneBody) {
  World w = restingWorld(0.5);
  GrainShape cross = capsuleGrain(3, d);
  cross.parts.push_back(capsulePart(0, 0, kPi / 2, d, 0.5 * d));  // a second capsule across the first
  w.addGrain(cross, 0, 2 * d, 0.0);
  for (int s = 0; s < 1000; ++s) w.step();
  EXPECT_EQ(w.pairs().size(), 0u);
}

}  // namespace
}  // namespace gc
