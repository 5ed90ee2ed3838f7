// Measurements of the deposit on hand-built packings: the top near the axis, the main cluster and
// its fronts, and the rest criteria.
#include <gtest/gtest.h>

#include "experiments/column/deposit.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

World staticWorld() {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 9.81, 1e-6));
  w.addWall(floorWall(0.0));
  return w;
}

TEST(Deposit, TopNearTheAxisSeesOnlyGrainsWithinTheBand) {
  World w = staticWorld();
  w.addGrain(circleGrain(d), 0.5 * d, 0.5 * d);
  w.addGrain(circleGrain(d), 1.5 * d, 3.5 * d);   // inside |x| < 2d: top = 4 d
  w.addGrain(circleGrain(d), 2.5 * d, 9.5 * d);   // outside the band
  w.prepare();
  EXPECT_DOUBLE_EQ(topNearAxis(w, 0.0, 2 * d), 4 * d);
  EXPECT_DOUBLE_EQ(topNearAxis(w, 0.0, 3 * d), 10 * d);
}

TEST(Deposit, MainClusterIsTheLargestTouchingGroupAndGivesTheFronts) {
  World w = staticWorld();
  // A row of 5 touching grains (overlap 1% d) and, apart, a pair and a lone grain.
  for (int i = 0; i < 5; ++i) w.addGrain(circleGrain(d), i * 0.99 * d, 0.5 * d);
  w.addGrain(circleGrain(d), 20 * d, 0.5 * d);
  w.addGrain(circleGrain(d), 20.99 * d, 0.5 * d);
  w.addGrain(circleGrain(d), -10 * d, 0.5 * d);
  w.prepare();
  const std::vector<int> main = mainCluster(w);
  EXPECT_EQ(main, (std::vector<int>{0, 1, 2, 3, 4}));
  const Fronts f = clusterFronts(w, main);
  EXPECT_DOUBLE_EQ(f.left_m, -0.5 * d);
  EXPECT_DOUBLE_EQ(f.right_m, 4 * 0.99 * d + 0.5 * d);
}

TEST(Deposit, AGapToleranceJoinsGrainsThatAlmostTouch) {
  World w = staticWorld();
  for (int i = 0; i < 3; ++i) w.addGrain(circleGrain(d), i * 1.03 * d, 0.5 * d);  // gaps of 0.03 d
  w.addGrain(circleGrain(d), 10 * d, 0.5 * d);
  w.prepare();
  EXPECT_EQ(mainCluster(w, 0.0).size(), 1u);
  EXPECT_EQ(mainCluster(w, 0.05 * d).size(), 3u);
}

TEST(Deposit, ClusterOfGluedGrainsUsesEverySphereForTheFront) {
  World w = staticWorld();
  w.addGrain(gluedGrain(3, d), 0, 0.5 * d);
  w.addGrain(gluedGrain(3, d), 2.99 * d, 0.5 * d);  // touches the first end to end
  w.prepare();
  const Fronts f = clusterFronts(w, mainCluster(w));
  EXPECT_NEAR(f.left_m, -1.5 * d, 1e-15);
  EXPECT_NEAR(f.right_m, 2.99 * d + 1.5 * d, 1e-15);
}

TEST(RestDetector, NeedsTheEnergyBelowTheThresholdForTheWholeHoldTime) {
  RestDetector r(1.0, 0.5);
  EXPECT_FALSE(r.update(0.0, 0.5));
  EXPECT_FALSE(r.update(0.3, 0.5));
  EXPECT_FALSE(r.update(0.4, 2.0));  // a burst resets it
  EXPECT_FALSE(r.update(0.5, 0.1));
  EXPECT_FALSE(r.update(0.9, 0.1));
  EXPECT_TRUE(r.update(1.0, 0.1));
  EXPECT_DOUBLE_EQ(r.since_s(), 0.5);
}

TEST(ShapeRestDetector, NeedsTopAndFrontStillWithinTolerance) {
  ShapeRestDetector r(0.1, 0.5, 1.0);
  EXPECT_FALSE(r.update(0.0, 10.0, 20.0));
  EXPECT_FALSE(r.update(0.6, 10.05, 20.4));
  EXPECT_FALSE(r.update(0.8, 10.05, 20.6));  // the front moved 0.6 > 0.5: a new window
  EXPECT_FALSE(r.update(1.7, 10.0, 20.9));
  EXPECT_TRUE(r.update(1.8, 10.0, 21.0));
  EXPECT_DOUBLE_EQ(r.since_s(), 0.8);
}

}  // namespace
}  // namespace gc
