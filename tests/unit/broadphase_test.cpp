// The broadphase lists every touching pair (checked against all pairs by brute force) as grains
// move, never a pair within one body, and prunes pairs whose fat AABBs separated.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "engine/broadphase.hpp"
#include "engine/families/registry.hpp"

namespace gc {
namespace {

TEST(Broadphase, FindsEveryTouchingPairAsGrainsMove) {
  const double d = 1e-3;
  GrainStore g;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(0, 30 * d), vel(-0.02 * d, 0.02 * d);
  for (int i = 0; i < 400; ++i) g.addGrain(circleGrain(d * (0.9 + 0.2 * (i % 3) / 2.0)), {1, 1}, pos(rng), pos(rng), 0);
  g.addGrain(gluedGrain(3, d), {1, 1}, 15 * d, 15 * d, 0.3);
  std::vector<double> vx(g.bodyCount()), vy(g.bodyCount());
  for (std::size_t i = 0; i < vx.size(); ++i) vx[i] = vel(rng), vy[i] = vel(rng);
  Broadphase bp(LengthScale{d});
  PairList pairs;
  bp.addShapes(g);
  std::size_t most_pairs = 0;
  for (int step = 0; step < 300; ++step) {
    for (std::size_t i = 0; i < g.bodyCount(); ++i) g.x_m[i] += vx[i], g.y_m[i] += vy[i];
    g.updateShapePositions();
    bp.update(g, pairs);
    std::set<std::pair<int, int>> listed;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      ASSERT_NE(g.shape_body[pairs.shape_a[k]], g.shape_body[pairs.shape_b[k]]);
      ASSERT_TRUE(listed.insert({pairs.shape_a[k], pairs.shape_b[k]}).second) << "duplicate pair";
    }
    most_pairs = std::max(most_pairs, pairs.size());
    const int n = static_cast<int>(g.shapeCount());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (g.shape_body[a] == g.shape_body[b]) continue;
        const double dist = std::hypot(g.shape_x_m[a] - g.shape_x_m[b], g.shape_y_m[a] - g.shape_y_m[b]);
        if (dist < g.shape_radius_m[a] + g.shape_radius_m[b]) {
          ASSERT_TRUE(listed.count({a, b})) << "touching pair " << a << "-" << b << " missing at step " << step;
        }
      }
  }
  // Pairs are pruned: the list stays near the number of fat-AABB overlaps, not all pairs ever met.
  EXPECT_LT(most_pairs, 2000u);
}

TEST(Broadphase, AProxyReentersTheTreeOnlyWhenItLeavesItsFatBox) {
  // Box2D 2.4.1 fattens a re-inserted box by b2_aabbMargin (0.1 length units, here 0.1 d) and,
  // ahead of the motion, by b2_aabbMultiplier = 4 times the last displacement: a grain moving
  // 0.01 d per step leaves its fat box about every (0.1 + 0.04) / 0.01 = 14 steps (the first box,
  // made at rest, after about 10), so 140 steps re-insert it 9 to 10 times (9 measured); a grain at
  // rest never.
  const double d = 1e-3;
  GrainStore g;
  g.addGrain(circleGrain(d), {1, 1}, 0, 0, 0);
  g.addGrain(circleGrain(d), {1, 1}, 5 * d, 0, 0);
  Broadphase bp(LengthScale{d});
  PairList pairs;
  bp.addShapes(g);
  bp.update(g, pairs);
  EXPECT_EQ(bp.counts().updates, 1);
  EXPECT_EQ(bp.counts().reinserted, 0);
  for (int step = 0; step < 140; ++step) {
    g.x_m[1] += 0.01 * d;
    g.updateShapePositions();
    bp.update(g, pairs);
  }
  const BroadphaseCounts& c = bp.counts();
  EXPECT_EQ(c.updates, 141);
  EXPECT_EQ(c.proxies_moved, 2 * 141);
  EXPECT_GE(c.reinserted, 9);
  EXPECT_LE(c.reinserted, 11);
  // The pair list is walked at the first update (its proxies new) and after each re-insertion.
  EXPECT_EQ(c.prunes, c.reinserted + 1);
}

TEST(PairList, RemovesByMovingTheLastPairAndKeepsHistoryAligned) {
  PairList p;
  p.setHistorySize(2);  // tangential and rolling springs
  const PairKind cc = PairKind::CircleCircle;
  EXPECT_TRUE(p.add(5, 2, cc));
  EXPECT_FALSE(p.add(2, 5, cc)) << "the same pair in the other order";
  EXPECT_TRUE(p.add(1, 3, PairKind::WithCapsule));
  p.historyOf(1)[0] = 7.0;
  p.historyOf(1)[1] = 8.0;
  p.removeAt(0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.shape_a[0], 1);
  EXPECT_EQ(p.kind[0], PairKind::WithCapsule);
  EXPECT_EQ(p.historyOf(0)[0], 7.0);
  EXPECT_EQ(p.historyOf(0)[1], 8.0);
  EXPECT_EQ(p.history.size(), 2u);
  EXPECT_TRUE(p.add(2, 5, cc)) << "a removed pair can come back";
  EXPECT_EQ(p.historyOf(1)[0], 0.0) << "with no history";
  EXPECT_FALSE(p.add(1, 3, cc));
  EXPECT_THROW(p.setHistorySize(1), std::logic_error) << "the layout is fixed once pairs exist";
}

}  // namespace
}  // namespace gc
