// Measurements of the deposit on hand-built packings: the top near the axis, which grains are the
// deposit and which rolled away (a train touching the tip does not move the front), its profile.
#include <gtest/gtest.h>

#include "engine/guard.hpp"

#include <cmath>

#include "engine/families/registry.hpp"
#include "experiments/column/deposit.hpp"
#include "experiments/column/surface_profile.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;
const double kRestSpeed_m_s = 0.01 * std::sqrt(9.81 * d);  // the collapse's default, 0.01 sqrt(g d)
const double kEscape_s = 1e-5;  // ten steps of the test world
const DepositRule kRule{0.05 * d, kRestSpeed_m_s, kEscape_s};

// The deposit of a single sample (nothing has escaped yet).
Deposit depositNow(const World& w, const DepositRule& rule = kRule) { return DepositTracker(rule).update(w); }

World staticWorld() {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 9.81, 1e-6));
  w.addWall(floorWall(0.0));
  return w;
}

// A heap at rest: rows of 6, 5, 4 grains (each row resting in the hollows of the one below),
// centred on x = 0; its right edge is at 2.5 d + 0.5 d = 3 d (the bottom row, spacing 1 d).
void addHeap(World& w) {
  for (int row = 0; row < 3; ++row)
    for (int i = 0; i < 6 - row; ++i)
      w.addGrain(circleGrain(d), (i - 2.5 + 0.5 * row) * d, (0.5 + row * std::sqrt(0.75)) * d);
}

// A train of `n` grains on the floor, touching each other and (overlap 0.002 d) the heap's right edge.
std::vector<int> addTrain(World& w, int n) {
  std::vector<int> ids;
  for (int i = 0; i < n; ++i) ids.push_back(w.addGrain(circleGrain(d), (3.5 + i) * d - 0.002 * d, 0.5 * d));
  return ids;
}

void roll(World& w, const std::vector<int>& ids, double vx_m_s) {
  for (int b : ids) {
    w.grains().vx_m_s[b] = vx_m_s;
    w.grains().omega_rad_s[b] = -vx_m_s / (0.5 * d);
  }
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

TEST(Deposit, IsTheLargestConnectedGroupAndCountsWhatIsOutsideIt) {
  World w = staticWorld();
  // A row of 5 touching grains (overlap 1% d) and, apart, a pair and a lone grain.
  for (int i = 0; i < 5; ++i) w.addGrain(circleGrain(d), i * 0.99 * d, 0.5 * d);
  w.addGrain(circleGrain(d), 20 * d, 0.5 * d);
  w.addGrain(circleGrain(d), 20.99 * d, 0.5 * d);
  w.addGrain(circleGrain(d), -10 * d, 0.5 * d);
  w.prepare();
  const Deposit dep = depositNow(w);
  EXPECT_EQ(dep.bodies, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(dep.deposit.left_m, -0.5 * d);
  EXPECT_DOUBLE_EQ(dep.deposit.right_m, 4 * 0.99 * d + 0.5 * d);
  EXPECT_DOUBLE_EQ(dep.all.right_m, 20.99 * d + 0.5 * d);
  EXPECT_DOUBLE_EQ(dep.all.left_m, -10.5 * d);
  EXPECT_EQ(dep.escaped_grains, 3);
  EXPECT_NEAR(dep.escaped_mass_fraction, 3.0 / 8.0, 1e-12);
}

TEST(Deposit, AGapToleranceJoinsGrainsThatAlmostTouch) {
  World w = staticWorld();
  for (int i = 0; i < 3; ++i) w.addGrain(circleGrain(d), i * 1.03 * d, 0.5 * d);  // gaps of 0.03 d
  w.addGrain(circleGrain(d), 10 * d, 0.5 * d);
  w.prepare();
  EXPECT_EQ(depositNow(w, {0.0, kRestSpeed_m_s, kEscape_s}).bodies.size(), 1u);
  EXPECT_EQ(depositNow(w).bodies.size(), 3u);
}

TEST(Deposit, GluedGrainsUseEverySphereForTheFront) {
  World w = staticWorld();
  w.addGrain(gluedGrain(3, d), 0, 0.5 * d);
  w.addGrain(gluedGrain(3, d), 2.99 * d, 0.5 * d);  // touches the first end to end
  w.prepare();
  const Deposit dep = depositNow(w);
  EXPECT_NEAR(dep.deposit.left_m, -1.5 * d, 1e-15);
  EXPECT_NEAR(dep.deposit.right_m, 2.99 * d + 1.5 * d, 1e-15);
}

// Puts the train's grains on the floor in a row, the first at x_m, touching each other.
void place(World& w, const std::vector<int>& ids, double x_m) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    w.grains().x_m[ids[i]] = x_m + i * d;
    w.grains().y_m[ids[i]] = 0.5 * d;
  }
  w.grains().updateShapePositions();
  w.prepare();
}

// The train rolls away from the still heap and stays away for the escape time: the tracker saw it
// leave. Returns the deposit of the first sample away.
Deposit sendAway(World& w, DepositTracker& tracker, const std::vector<int>& train) {
  place(w, train, 8.5 * d);
  const Deposit away = tracker.update(w);
  const double from_s = w.time_s();
  while (w.time_s() < from_s + 1.01 * kEscape_s) w.step();
  tracker.update(w);
  return away;
}

TEST(Deposit, ARollingTrainTouchingTheTipDoesNotMoveTheFront) {
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> train = addTrain(w, 4);
  DepositTracker tracker(kRule);
  Deposit dep = sendAway(w, tracker, train);  // the train rolled away from the heap, stayed away ...
  EXPECT_EQ(dep.bodies.size(), 15u);
  EXPECT_EQ(dep.escaped_grains, 4);
  place(w, train, 3.498 * d);  // ... and now touches the tip, rolling back against it
  roll(w, train, -3 * kRestSpeed_m_s);
  dep = tracker.update(w);
  EXPECT_EQ(dep.bodies.size(), 15u);
  EXPECT_NEAR(dep.deposit.right_m, 3 * d, 1e-3 * d) << "the heap's edge, not the train's";
  EXPECT_EQ(dep.escaped_grains, 4);
  EXPECT_EQ(dep.cluster_grains, 19) << "the main cluster of earlier versions holds the train";
  EXPECT_NEAR(dep.cluster.right_m, 7 * d - 0.002 * d, 1e-9);
  // A tracker that had not seen the train leave counts it in: the history is what tells.
  EXPECT_EQ(DepositTracker(kRule).update(w).bodies.size(), 19u);
}

TEST(Deposit, AnEscapedGrainComesBackOnlyWhenBuriedByTheFlow) {
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> lone = addTrain(w, 1);
  place(w, lone, 8.5 * d);
  DepositRule rule = kRule;
  rule.stopped_fraction = 0.05;
  DepositTracker tracker(rule);
  tracker.update(w);
  while (w.time_s() < 0.5 * kEscape_s) w.step();
  EXPECT_EQ(tracker.update(w).escaped_grains, 1);
  place(w, lone, 3.52 * d);  // within the gap (0.02 d), not touching
  EXPECT_EQ(tracker.update(w).bodies.size(), 16u) << "back before the escape time: the deposit";
  place(w, lone, 8.5 * d);
  tracker.update(w);
  while (w.time_s() < 2.01 * kEscape_s) w.step();
  EXPECT_TRUE(tracker.update(w).stopped);  // away for the escape time while the heap was still: escaped
  roll(w, {0, 1, 2}, 3 * kRestSpeed_m_s);  // the heap flows again (3 of 15 grains move) ...
  EXPECT_FALSE(tracker.update(w).stopped);
  place(w, lone, 3.52 * d);
  roll(w, {0, 1, 2}, 3 * kRestSpeed_m_s);
  EXPECT_EQ(tracker.update(w).bodies.size(), 15u) << "escaped: drifting still within the gap is not enough";
  place(w, lone, 3.498 * d);
  roll(w, {0, 1, 2}, 3 * kRestSpeed_m_s);
  roll(w, lone, 3 * kRestSpeed_m_s);
  EXPECT_EQ(tracker.update(w).bodies.size(), 15u) << "pressed against it, but moving";
  roll(w, lone, 0.0);
  EXPECT_EQ(tracker.update(w).bodies.size(), 16u) << "... pressed against it and still: buried by the flow";
  // Once the deposit has stopped, nothing that left comes back.
  place(w, lone, 8.5 * d);
  roll(w, {0, 1, 2}, 0.0);
  tracker.update(w);
  const double away_s = w.time_s();
  while (w.time_s() < away_s + 1.01 * kEscape_s) w.step();
  roll(w, {0, 1, 2}, 0.0);
  EXPECT_TRUE(tracker.update(w).stopped);
  place(w, lone, 3.498 * d);
  EXPECT_EQ(tracker.update(w).bodies.size(), 15u) << "the deposit had stopped: a train leaning on it stays out";
}

TEST(Deposit, NothingEscapesWhileTheDepositFlows) {
  // A tall column's falling grains and a thin current part and touch again: while the deposit
  // flows, a grain away from it for longer than the escape time is still counted back in.
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> lone = addTrain(w, 1);
  place(w, lone, 8.5 * d);
  DepositTracker tracker(kRule);
  roll(w, {0, 1, 2, 3}, 3 * kRestSpeed_m_s);
  EXPECT_FALSE(tracker.update(w).stopped);
  while (w.time_s() < 2.01 * kEscape_s) w.step();
  roll(w, {0, 1, 2, 3}, 3 * kRestSpeed_m_s);
  tracker.update(w);
  place(w, lone, 3.52 * d);
  roll(w, {0, 1, 2, 3}, 3 * kRestSpeed_m_s);
  EXPECT_EQ(tracker.update(w).bodies.size(), 16u);
}

TEST(Deposit, AStillGrainBeyondAnEscapedTrainIsNotTheDeposit) {
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> train = addTrain(w, 4);
  DepositTracker tracker(kRule);
  sendAway(w, tracker, train);
  place(w, train, 3.498 * d);
  roll(w, {train[0], train[1], train[2]}, 3 * kRestSpeed_m_s);
  roll(w, {train[3]}, 0.0);  // the last one stopped, the others roll against the tip
  const Deposit dep = tracker.update(w);
  EXPECT_EQ(dep.bodies.size(), 15u);
  EXPECT_EQ(dep.escaped_grains, 4);
}

TEST(Deposit, ASingleLayerTipAtRestIsPartOfTheDeposit) {
  World w = staticWorld();
  addHeap(w);
  addTrain(w, 4);  // at rest: the deposit's thin tip
  w.prepare();
  const Deposit dep = depositNow(w);
  EXPECT_EQ(dep.bodies.size(), 19u);
  EXPECT_NEAR(dep.deposit.right_m, 7 * d - 0.002 * d, 1e-12);
  EXPECT_EQ(dep.escaped_grains, 0);
}

TEST(Deposit, CountsItsMovingGrains) {
  World w = staticWorld();
  addHeap(w);
  w.prepare();
  roll(w, {0, 1, 2}, 2 * kRestSpeed_m_s);
  roll(w, {3}, 0.5 * kRestSpeed_m_s);
  const Deposit dep = depositNow(w);
  EXPECT_EQ(dep.moving_grains, 3);
  EXPECT_NEAR(dep.moving_fraction, 3.0 / 15.0, 1e-15);
  EXPECT_FALSE(dep.stopped);
  EXPECT_EQ(dep.bodies.size(), 15u) << "a moving deposit keeps its moving grains: the flow";
}

TEST(Deposit, OnceStoppedItsMovingGrainsAreNotTheDeposit) {
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> tip = addTrain(w, 4);  // a still single-layer tip ...
  w.prepare();
  roll(w, {tip[3]}, 3 * kRestSpeed_m_s);  // ... whose last grain rolls away, still touching
  DepositRule rule = kRule;
  rule.stopped_fraction = 0.1;  // 1 of 19 grains moves: stopped
  const Deposit dep = depositNow(w, rule);
  EXPECT_TRUE(dep.stopped);
  EXPECT_EQ(dep.bodies.size(), 18u);
  EXPECT_NEAR(dep.deposit.right_m, 6 * d - 0.002 * d, 1e-12) << "the front is the still tip's";
  rule.stopped_fraction = 0.01;  // the same deposit counted as still flowing keeps it
  EXPECT_EQ(depositNow(w, rule).bodies.size(), 19u);
}

TEST(Deposit, AGrainThatRejoinsCountsForTheFrontOnlyOnceSettled) {
  // A creeping tip sets its last grain moving for a sample and still the next: the front is that
  // of the grains that stayed (the settle time), so it does not flicker with the tip.
  World w = staticWorld();
  addHeap(w);
  const std::vector<int> tip = addTrain(w, 4);
  w.prepare();
  DepositRule rule = kRule;
  rule.stopped_fraction = 0.1;
  rule.settle_time_s = 2 * kEscape_s;
  DepositTracker tracker(rule);
  const double tip_edge = 7 * d - 0.002 * d, inner_edge = 6 * d - 0.002 * d;
  EXPECT_NEAR(tracker.update(w).deposit.right_m, tip_edge, 1e-12) << "the column is settled from the start";
  roll(w, {tip[3]}, 3 * kRestSpeed_m_s);
  Deposit dep = tracker.update(w);
  EXPECT_EQ(dep.bodies.size(), 18u);
  EXPECT_NEAR(dep.deposit.right_m, inner_edge, 1e-12);
  roll(w, {tip[3]}, 0.0);
  dep = tracker.update(w);
  EXPECT_EQ(dep.bodies.size(), 19u) << "still again and touching: in the deposit ...";
  EXPECT_EQ(dep.settled_grains, 18);
  EXPECT_NEAR(dep.deposit.right_m, inner_edge, 1e-12) << "... but not yet at its front";
  const double back_s = w.time_s();
  while (w.time_s() < back_s + 1.01 * rule.settle_time_s) w.step();
  roll(w, {tip[3]}, 0.0);
  dep = tracker.update(w);
  EXPECT_EQ(dep.settled_grains, 19);
  EXPECT_NEAR(dep.deposit.right_m, tip_edge, 1e-6 * d) << "settled: the front again";
}

TEST(SurfaceProfile, BinsOfOneDiameterHoldTheTopOfTheirGrains) {
  World w = staticWorld();
  addHeap(w);
  w.prepare();
  std::vector<int> all(15);
  for (int i = 0; i < 15; ++i) all[i] = i;
  const SurfaceProfile p = surfaceProfile(w, all, d);
  // Bottom-row centres at -2.5 d ... 2.5 d: bins -3 ... 2.
  EXPECT_EQ(p.first_bin, -3);
  ASSERT_EQ(p.top_m.size(), 6u);
  const double top3 = (0.5 + 2 * std::sqrt(0.75)) * d + 0.5 * d;
  EXPECT_NEAR(p.at(-3), d, 1e-12) << "only the bottom row's -2.5 d grain";
  EXPECT_NEAR(p.at(-1), top3, 1e-12) << "the top row's -1 d grain";
  EXPECT_EQ(p.at(5), 0) << "outside the profile";
  SurfaceProfile q = p;
  q.top_m[2] += 0.3 * d;
  EXPECT_NEAR(largestDifference_m(p, q), 0.3 * d, 1e-15);
  q = p;
  q.first_bin = -2;  // shifted by one bin: the largest change is the bin beyond the old edge
  EXPECT_NEAR(largestDifference_m(p, q), (1 + std::sqrt(0.75)) * d, 1e-12);
}

// A grain whose coordinate is not finite, or so far out that the profile would need millions of
// bins, is an instability naming the grain: never an int cast of NaN or an allocation of gigabytes
// (a run of a far too long time step reached the measurements before the guard did).
TEST(SurfaceProfile, ARunawayOrNonFiniteGrainIsAnInstabilityNotAHugeProfile) {
  for (double x : {std::nan(""), 1e300, 1e12, -5e4, 3000.0}) {
    World w = staticWorld();
    addHeap(w);
    w.prepare();
    std::vector<int> all(15);
    for (int i = 0; i < 15; ++i) all[i] = i;
    w.grains().x_m[7] = x;
    if (x == 3000.0) w.grains().x_m[8] = -x;  // each within the bins' range, the two apart beyond it
    w.grains().updateShapePositions();
    try {
      surfaceProfile(w, all, d);
      FAIL() << "a profile with a grain at x = " << x;
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find("numerical instability"), std::string::npos) << e.what();
      if (x == 3000.0) EXPECT_EQ(e.grain(), -1) << "the spread, not one grain";
      else EXPECT_EQ(e.grain(), 7) << e.what();
    }
  }
}

}  // namespace
}  // namespace gc
