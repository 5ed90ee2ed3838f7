// Freezing resting grains: a settled column freezes and stays put; a falling grain wakes the
// grains it hits, the energy never rises, and the column freezes again.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/families/registry.hpp"
#include "engine/guard.hpp"
#include "engine/units.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

ColumnScene smallColumn() {
  ColumnScene s = test::smallColumnScene(120, 1.0);
  s.engine.world.freeze.enabled = true;
  s.engine.world.freeze.after_steps = 500;
  return s;
}

TEST(Freezing, ASettledColumnFreezesAndStaysPut) {
  const ColumnScene s = smallColumn();
  const Packing p = prepareColumn(s);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()));
  World w = makeColumnWorld(s, p, dt.dt_s, true);
  w.prepare();
  for (int i = 0; i < 30000; ++i) w.step();
  EXPECT_GT(w.frozenCount(), 0.8 * s.column.grains) << "most of a settled column rests";
  const std::vector<double> x = w.grains().x_m, y = w.grains().y_m;
  for (int i = 0; i < 50000; ++i) w.step();
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::hypot(w.grains().x_m[i] - x[i], w.grains().y_m[i] - y[i]));
  EXPECT_LT(worst, 1e-3 * s.column.diameter_m);
}

// Grains freezing and waking while the pair forces are computed and gathered on two threads: the
// walked pairs change with the frozen set, and the trajectory stays the one thread's to the last bit.
TEST(Freezing, TwoThreadsFreezeAndWakeAsOneDoes) {
  std::vector<World> worlds;
  for (int threads : {1, 2}) {
    ColumnScene s = smallColumn();
    s.engine.world.threads = threads;
    const Packing p = prepareColumn(s);
    const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()));
    worlds.push_back(makeColumnWorld(s, p, dt.dt_s, true));
    worlds.back().prepare();
  }
  int frozen = 0;
  for (int i = 0; i < 20000; ++i) {
    for (World& w : worlds) w.step();
    if (i == 12000) {
      // A knock: the column's top grains sent down fast, so that frozen grains wake.
      for (World& w : worlds) {
        GrainStore& g = w.grains();
        for (std::size_t b = 0; b < g.bodyCount(); ++b)
          if (g.y_m[b] > 0.8 * g.y_m[g.bodyCount() - 1]) g.vy_m_s[b] = -0.05;
      }
    }
    frozen = std::max(frozen, worlds[0].frozenCount());
  }
  ASSERT_GT(frozen, 0) << "grains must have frozen for the test to mean anything";
  const GrainStore &a = worlds[0].grains(), &b = worlds[1].grains();
  for (std::size_t i = 0; i < a.bodyCount(); ++i) {
    ASSERT_EQ(a.x_m[i], b.x_m[i]) << "grain " << i;
    ASSERT_EQ(a.y_m[i], b.y_m[i]) << "grain " << i;
  }
  EXPECT_EQ(worlds[0].frozenCount(), worlds[1].frozenCount());
}

// The small column settled for 30000 steps (most of it frozen: *frozen_before), then a grain
// released two diameters above its top at 0.5 m/s downwards.
World frozenColumnWithAFallingGrain(int* frozen_before) {
  const ColumnScene s = smallColumn();
  const Packing p = prepareColumn(s);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, 1.0);
  World w = makeColumnWorld(s, p, dt.dt_s, true);
  w.prepare();
  for (int i = 0; i < 30000; ++i) w.step();
  *frozen_before = w.frozenCount();
  w.addGrain(circleGrain(s.column.diameter_m), 0.0, p.height_m() + 2 * s.column.diameter_m, 0, 0, -0.5);
  w.prepare();
  return w;
}

TEST(Freezing, AFallingGrainWakesWhatItHitsAndTheColumnRefreezes) {
  int frozen_before = 0;
  World world = frozenColumnWithAFallingGrain(&frozen_before);
  ASSERT_GT(frozen_before, 0);
  GuardLimits limits;
  limits.energy_ceiling_J = energyCeiling(world, 1e-3);
  int fewest = frozen_before;
  for (int i = 1; i <= 60000; ++i) {
    world.step();
    fewest = std::min(fewest, world.frozenCount());
    if (i % 500 == 0) {
      ASSERT_NO_THROW(checkWorld(world, limits));
    }
  }
  EXPECT_LT(fewest, frozen_before) << "the impact woke grains";
  EXPECT_GT(world.frozenCount(), fewest) << "and they froze again once at rest";
}

// The step walks lists of what is awake instead of testing a flag per grain: after every phase
// that can change them, the lists must be exactly the grains and shapes not frozen and the pairs
// with a grain not frozen, ascending, or frozen grains would be moved or awake ones left behind.
TEST(Freezing, TheStepWalksExactlyTheAwakeGrainsShapesAndPairs) {
  // The falling grain wakes some and they freeze again: the lists change while checked.
  int frozen_before = 0;
  World w = frozenColumnWithAFallingGrain(&frozen_before);
  ASSERT_GT(frozen_before, 0);
  int changes = 0, last_frozen = w.frozenCount();
  for (int i = 1; i <= 20000; ++i) {
    w.step();
    if (w.frozenCount() != last_frozen) ++changes;
    last_frozen = w.frozenCount();
    if (i % 250 != 0) continue;
    const GrainStore& g = w.grains();
    const char* frozen = w.freezer().frozen();
    ASSERT_NE(frozen, nullptr);
    std::vector<int> bodies, shapes, pairs;
    for (std::size_t b = 0; b < g.bodyCount(); ++b) {
      if (frozen[b]) continue;
      bodies.push_back(static_cast<int>(b));
      for (int sh = g.first_shape[b]; sh < g.first_shape[b] + g.shape_count[b]; ++sh) shapes.push_back(sh);
    }
    const PairList& pl = w.pairs();
    for (std::size_t k = 0; k < pl.size(); ++k)
      if (!frozen[g.shape_body[pl.shape_a[k]]] || !frozen[g.shape_body[pl.shape_b[k]]]) pairs.push_back(static_cast<int>(k));
    ASSERT_EQ(*w.freezer().awakeBodies(), bodies) << "step " << i;
    ASSERT_EQ(*w.freezer().awakeShapes(), shapes) << "step " << i;
    ASSERT_EQ(*w.freezer().activePairs(pl), pairs) << "step " << i;
    EXPECT_EQ(static_cast<int>(g.bodyCount() - bodies.size()), w.frozenCount());
  }
  EXPECT_GT(changes, 2) << "grains woke and froze during the check";
}

TEST(Freezing, OffByDefault) {
  // A grain at rest (no gravity) for 3000 steps, beyond the 2000 resting steps that freeze it when
  // freezing is on: frozen only when asked.
  WorldSettings s;
  s.gravity_m_s2 = 0;
  EXPECT_FALSE(s.freeze.enabled);
  World off(s);
  off.addGrain(circleGrain(1e-3), 0, 0);
  for (int i = 0; i < 3000; ++i) off.step();
  EXPECT_EQ(off.frozenCount(), 0);
  EXPECT_EQ(off.freezer().awakeBodies(), nullptr) << "off: every grain is walked";
  s.freeze.enabled = true;
  World on(s);
  on.addGrain(circleGrain(1e-3), 0, 0);
  for (int i = 0; i < 3000; ++i) on.step();
  EXPECT_EQ(on.frozenCount(), 1);
}

}  // namespace
}  // namespace gc
