// The end-of-collapse test on hand-built deposits: a still one ends after one window, a creeping
// one or one whose grains move does not, and a roller brushing the tip for one sample does not
// restart the window.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "experiments/column/deposit.hpp"
#include "experiments/column/rest_test.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;
const double kSample_s = 0.01, kWindow_s = 0.1;
// The collapse's default tolerances ([run] rest_*): profile 0.5 d, top 0.1 d, front 0.5 d, 1% moving.
const RestRule kRule{kWindow_s, 0.5 * d, 0.1 * d, 0.5 * d, 0.01};

// The state of a heap of rows 6, 5, 4 shifted right by `shift_m`, as the collapse samples it.
DepositState heapAt(double t_s, double shift_m, double moving_fraction = 0) {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 9.81, 1e-6));
  w.addWall(floorWall(0.0));
  for (int row = 0; row < 3; ++row)
    for (int i = 0; i < 6 - row; ++i)
      w.addGrain(circleGrain(d), (i - 2.5 + 0.5 * row) * d + shift_m, (0.5 + row * std::sqrt(0.75)) * d);
  w.prepare();
  const Deposit dep = DepositTracker({0.05 * d, 1e-3, 1.0}).update(w);
  return {t_s, topNearAxis(w, 0.0, 2 * d), dep.deposit.right_m, moving_fraction, surfaceProfile(w, dep.bodies, d)};
}

TEST(DepositRestTest, AStillDepositIsAtRestAfterOneWindow) {
  DepositRestTest rest(kRule);
  int n = 0;
  while (!rest.update(heapAt(n * kSample_s, 0))) ++n;
  EXPECT_EQ(n, 10) << "at rest at the first sample a whole window after the first";
  EXPECT_DOUBLE_EQ(rest.since_s(), 0.0);
}

TEST(DepositRestTest, ACreepingDepositIsNotAtRest) {
  // Creeping by 0.06 d per sample: 0.6 d per window, beyond the 0.5 d front tolerance although it
  // moves less than that between any two samples, and even if no grain were counted as moving.
  DepositRestTest rest(kRule);
  for (int n = 0; n < 100; ++n) EXPECT_FALSE(rest.update(heapAt(n * kSample_s, 0.06 * d * n))) << n;
  // A slower creep, 0.02 d per sample, stays within the shape tolerances; its grains move faster
  // than the rest speed, which is what holds it.
  DepositRestTest slower(kRule);
  for (int n = 0; n < 100; ++n) EXPECT_FALSE(slower.update(heapAt(n * kSample_s, 0.02 * d * n, 1.0))) << n;
  DepositRestTest shape_only(kRule);
  int ended = -1;
  for (int n = 0; n < 100 && ended < 0; ++n)
    if (shape_only.update(heapAt(n * kSample_s, 0.02 * d * n, 0.0))) ended = n;
  EXPECT_GT(ended, 0) << "the shape alone lets a creep of 0.2 d per window pass: the speed test is needed";
}

TEST(DepositRestTest, MovingGrainsInAnySampleOfTheWindowKeepItGoing) {
  DepositRestTest rest(kRule);
  int n = 0;
  // 2% of the grains move until t = 0.2 s, then all is still: at rest one window later.
  while (!rest.update(heapAt(n * kSample_s, 0, n < 20 ? 0.02 : 0.0))) ++n;
  EXPECT_EQ(n, 30);
  EXPECT_NEAR(rest.since_s(), 0.2, 1e-12);
}

TEST(DepositRestTest, ARollerBrushingTheTipForOneSampleDoesNotRestartTheWindow) {
  DepositRestTest rest(kRule);
  int n = 0;
  for (;; ++n) {
    DepositState s = heapAt(n * kSample_s, 0);
    if (n == 5) s.front_m += 4 * d;  // a train counted in for one sample in mid-window
    if (rest.update(s)) break;
  }
  EXPECT_EQ(n, 10);
}

}  // namespace
}  // namespace gc
