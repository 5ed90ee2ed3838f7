// The motion bound (motion_bound.hpp) and the skipping of capsule pairs and capsule-wall contacts
// known to be apart: every point of a grain moves less than its bound, and the contacts a world
// finds are exactly the contacts that touch, whether the grains moved by the integrator or by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/contact/capsule_contact.hpp"
#include "engine/families/registry.hpp"
#include "engine/motion_bound.hpp"
#include "engine/units.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

TEST(MotionBound, BoundsTheDisplacementOfEveryPointOfTheGrain) {
  // A capsule of elongation 4 moved and turned at random: each of 41 points along its outline
  // (core ends and sides at the radius) moves by at most the bound, and the worst point comes
  // within 40% of it (a bound without the rotation term fails the first check at once).
  GrainStore g;
  g.addGrain(capsuleGrain(4, d), massProperties(capsuleGrain(4, d), 2500, MassModel::Sphere), 0.01, 0.02, 0.3);
  MotionBound bound;
  bound.reset(g, 1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double x0 = g.x_m[0], y0 = g.y_m[0], a0 = g.angle_rad[0];
  const double h = 1.5 * d, r = 0.5 * d;
  double tightest = 0;
  for (int trial = 0; trial < 200; ++trial) {
    g.x_m[0] = x0 + 0.1 * d * u(rng);
    g.y_m[0] = y0 + 0.1 * d * u(rng);
    g.angle_rad[0] = a0 + 0.2 * u(rng);
    bound.update(g);
    const double moved = bound.moved_m()[0];
    for (int i = 0; i <= 40; ++i) {
      // Points of the body frame: along the core (-h..h) at heights -r, 0, r.
      const double lx = -h + 2 * h * (i % 11) / 10.0, ly = r * ((i / 11) % 3 - 1);
      const double px0 = x0 + std::cos(a0) * lx - std::sin(a0) * ly, py0 = y0 + std::sin(a0) * lx + std::cos(a0) * ly;
      const double a = g.angle_rad[0];
      const double px = g.x_m[0] + std::cos(a) * lx - std::sin(a) * ly, py = g.y_m[0] + std::sin(a) * lx + std::cos(a) * ly;
      const double shift = std::hypot(px - px0, py - py0);
      ASSERT_LE(shift, moved) << "trial " << trial << ", point " << i;
      tightest = std::max(tightest, shift / moved);
    }
  }
  EXPECT_GT(tightest, 0.6) << "the bound is not needlessly loose";
}

TEST(MotionBound, ResetsItsAnchorsPastTheLimit) {
  GrainStore g;
  g.addGrain(circleGrain(d), massProperties(circleGrain(d), 2500, MassModel::Sphere), 0, 0, 0);
  MotionBound bound;
  bound.reset(g, 0.1 * d);
  g.x_m[0] = 0.06 * d;
  EXPECT_FALSE(bound.update(g));
  EXPECT_DOUBLE_EQ(bound.moved_m()[0], 0.06 * d);
  g.y_m[0] = 0.06 * d;  // now 0.12 d from the anchor: past the limit
  EXPECT_TRUE(bound.update(g)) << "the caller must forget its stored separations";
  EXPECT_EQ(bound.moved_m()[0], 0.0) << "anchored at the current pose";
  g.x_m[0] = 0.0;  // moving back towards the old anchor counts as moving
  bound.update(g);
  EXPECT_DOUBLE_EQ(bound.moved_m()[0], 0.06 * d);
}

// Capsules (elongation 3) dropped in a box: after every step, each capsule pair of the pair list
// is touching exactly when its exact narrow phase says so, and so is each capsule end against each
// wall, although most of them are skipped as known to be apart.
class SkippedCapsuleContacts : public ::testing::Test {
 protected:
  void SetUp() override {
    const Material m = test::thesisMaterial(0.5, 0.5);
    const double dt = test::sphereSphere(m, d).contactTime_s(0.3) / 20;
    world_ = std::make_unique<World>(test::settings(m, kG0_m_s2, dt, TangentialLaw::History));
    world_->addWall(floorWall(0.0));
    world_->addWall(verticalWall(-6 * d, true, "left"));
    world_->addWall(verticalWall(6 * d, false, "right"));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int row = 0; row < 12; ++row)
      for (int col = 0; col < 3; ++col)
        world_->addGrain(capsuleGrain(3, d), (-4 + 4 * col + 0.3 * u(rng)) * d, (0.8 + 1.3 * row) * d, 0.2 * u(rng),
                         0.05 * u(rng), 0.05 * u(rng), 5 * u(rng));
    world_->prepare();
  }

  // Checks every contact against its exact narrow phase; returns how many capsule pairs hold a
  // stored separation (are being skipped or can be).
  int checkEveryContact(int step) {
    const World& w = *world_;
    const GrainStore& g = w.grains();
    const PairList& p = w.pairs();
    int stored = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const int sa = p.shape_a[k], sb = p.shape_b[k];
      const ContactPoints cp =
          capsuleContact({g.shape_x_m[sa], g.shape_y_m[sa]}, {g.shape_hx_m[sa], g.shape_hy_m[sa]}, g.shape_radius_m[sa],
                         {g.shape_x_m[sb], g.shape_y_m[sb]}, {g.shape_hx_m[sb], g.shape_hy_m[sb]}, g.shape_radius_m[sb]);
      EXPECT_EQ(cp.count > 0, p.overlap_m[k] > 0) << "step " << step << ", pair " << sa << "-" << sb;
      stored += p.apart_m[k] > 0 ? 1 : 0;
    }
    for (std::size_t wi = 0; wi < w.walls().walls.size(); ++wi)
      for (std::size_t s = 0; s < g.shapeCount(); ++s)
        for (int e = 0; e < 2; ++e) {
          const bool touches = wallOverlap(w.walls().walls[wi], g, s, e) > 0;
          EXPECT_EQ(touches, w.walls().overlap_m[wi][g.wallSlot(s, e)] > 0)
              << "step " << step << ", wall " << wi << ", shape " << s << ", end " << e;
        }
    return stored;
  }

  std::unique_ptr<World> world_;
};

TEST_F(SkippedCapsuleContacts, TheContactsFoundAreExactlyTheContactsThatTouch) {
  int most_stored = 0, touching = 0;
  for (int step = 1; step <= 6000; ++step) {
    world_->step();
    if (step % 20 != 0) continue;
    most_stored = std::max(most_stored, checkEveryContact(step));
    touching = std::max<int>(touching, world_->contacts().size());
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(most_stored, 10) << "pairs are skipped at all";
  EXPECT_GT(touching, 20) << "the capsules pile up";
}

TEST(SkippedCapsuleContact, AGrainMovedByHandIsSeen) {
  // Two capsules at rest without gravity, one on the other 0.005 d apart, the lower one 0.005 d
  // above the floor: both contacts are stored as apart. By hand, capsule 0 is moved 0.01 d down
  // and capsule 1 0.02 d down (less than the 0.025 d at which the anchors are reset): the next
  // step must find both contacts, 0.005 d deep. A bound summed from the velocities (zero here)
  // would miss them.
  const Material m = test::thesisMaterial(0.5, 0.5);
  World w(test::settings(m, 0.0, 1e-6, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  w.addGrain(capsuleGrain(3, d), 0, 0.505 * d, 0);
  w.addGrain(capsuleGrain(3, d), 0.3 * d, 1.51 * d, 0);
  for (int i = 0; i < 10; ++i) w.step();
  ASSERT_EQ(w.pairs().size(), 1u);
  EXPECT_NEAR(w.pairs().apart_m[0], 0.005 * d, 1e-6 * d) << "the pair is stored as apart";
  EXPECT_NEAR(w.walls().apart_m[0][0], 0.005 * d, 1e-6 * d) << "capsule 0 is stored as apart from the floor";
  EXPECT_TRUE(w.contacts().empty());
  w.grains().y_m[0] -= 0.01 * d;
  w.grains().y_m[1] -= 0.02 * d;
  w.step();
  EXPECT_NEAR(w.pairs().overlap_m[0], 0.005 * d, 1e-4 * d) << "the capsules touch";
  EXPECT_NEAR(w.walls().overlap_m[0][w.grains().wallSlot(0, 0)], 0.005 * d, 1e-4 * d) << "capsule 0 touches the floor";
}

}  // namespace
}  // namespace gc
