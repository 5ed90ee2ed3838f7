// The engine gives the same trajectory, to the last bit, for any thread count: pair
// forces are computed in parallel into per-pair slots and gathered onto the grains in pair order
// (each thread owning a range of grains), which is the order of the serial loop; walls are
// shared out between threads by whole grains.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

// A box of circles, N3 glued grains and capsules of elongation 3, dropped on each other with
// friction and rotation: single and multi-point contacts, grain-grain and grain-wall.
World mixedBox(int threads, bool rounded = false) {
  WorldSettings s = test::settings(test::thesisMaterial(0.5, 0.5), 9.81, 2e-6, TangentialLaw::History);
  s.threads = threads;
  World w(s);
  w.addWall(floorWall(0.0));
  w.addWall(verticalWall(-12 * d, true, "left"));
  w.addWall(verticalWall(12 * d, false, "right"));
  int k = 0;
  for (int row = 0; row < 12; ++row)
    for (int col = 0; col < 6; ++col, ++k) {
      const double x = (col - 2.5) * 3.6 * d + (row % 2) * 0.4 * d, y = (0.8 + 1.3 * row) * d;
      const double angle = 0.3 * k, vx = 0.02 * std::sin(1.7 * k), vy = -0.05;
      const GrainShape shape = k % 3 == 0 ? circleGrain(d)
                               : k % 3 == 1 ? (rounded ? roundedPolygonGrain(5, 0.2, d) : gluedGrain(3, d))
                                            : capsuleGrain(3, d);
      w.addGrain(shape, x, y, angle, vx, vy, 0.0);
    }
  return w;
}

// `least_contacts`: contacts there must be for the test to mean anything (the box with rounded
// pentagons, about one diameter across where an N3 grain is three, piles up to 30 contacts in
// these steps; the N3 box to more than 50).
void expectSameTrajectories(bool rounded, int least_contacts) {
  std::vector<World> worlds;
  for (int threads : {1, 2, 3, 4}) worlds.push_back(mixedBox(threads, rounded));
  int most_contacts = 0;
  for (int step = 0; step < 2500; ++step) {
    for (World& w : worlds) w.step();
    if (step % 500 == 0) most_contacts = std::max(most_contacts, static_cast<int>(worlds[0].contacts().size()));
  }
  ASSERT_GT(most_contacts, least_contacts) << "the grains must have piled up for the test to mean anything";
  const GrainStore& ref = worlds[0].grains();
  for (std::size_t t = 1; t < worlds.size(); ++t) {
    const GrainStore& g = worlds[t].grains();
    for (std::size_t i = 0; i < ref.bodyCount(); ++i) {
      ASSERT_EQ(g.x_m[i], ref.x_m[i]) << "grain " << i << ", " << t + 1 << " threads";
      ASSERT_EQ(g.y_m[i], ref.y_m[i]) << "grain " << i << ", " << t + 1 << " threads";
      ASSERT_EQ(g.angle_rad[i], ref.angle_rad[i]) << "grain " << i << ", " << t + 1 << " threads";
      ASSERT_EQ(g.omega_rad_s[i], ref.omega_rad_s[i]) << "grain " << i << ", " << t + 1 << " threads";
    }
  }
}

TEST(ThreadCount, OneTwoThreeAndFourThreadsGiveTheSameTrajectoryBitForBit) { expectSameTrajectories(false, 50); }

// The same with rounded pentagons in place of the N3 grains: their pairs with circles, capsules and
// one another, and their corners on the walls, on every thread.
TEST(ThreadCount, RoundedPolygonsTooGiveTheSameTrajectoryBitForBit) { expectSameTrajectories(true, 25); }

}  // namespace
}  // namespace gc
