// The world of a collapse takes its gravity from the scene alone, and so do tau's unit and the
// time step: at 0.1 g0 and 10 g0 the column's top falls as at g0 in tau, dh* = 1 - h* close to
// tau^2 (the gravity article's Fig. 3: dh* ~ tau^2 before tau ~ 1). A world built at g0 while tau
// kept the scene's g would fall sqrt(10) times too fast or too slow in tau, and dh* at tau = 0.5
// would be 2.5 or 0.025 instead of 0.25.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/units.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/observers/sample_record.hpp"
#include "experiments/column/preparation.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

TEST(GravityScaling, TheTopFallsAsTauSquaredAtATenthAndTenTimesG0) {
  for (double g_over_g0 : {0.1, 10.0}) {
    ColumnScene s = test::smallColumnScene(200, 4.0);
    s.engine.world.gravity_m_s2 = g_over_g0 * kG0_m_s2;
    s.run.max_tau = 0.6;
    s.run.stop_at_rest = false;
    SampleRecord record;
    const CollapseSummary sum = runCollapse(s, prepareColumn(s), test::tempDir(), "test", {&record});
    EXPECT_DOUBLE_EQ(sum.g_over_g0, g_over_g0);
    // The sample nearest tau = 0.5: the top has fallen by about tau^2 of h0. Measured here: 0.247
    // at 0.1 g0, 0.242 at 10 g0, 0.259 at g0 (h* starts a little below 1, the highest grain's
    // top against the top near the axis); 0.04 bounds both with room.
    const CollapseSample* near = nullptr;
    for (const CollapseSample& x : record.samples)
      if (!near || std::fabs(x.tau - 0.5) < std::fabs(near->tau - 0.5)) near = &x;
    ASSERT_NE(near, nullptr);
    ASSERT_NEAR(near->tau, 0.5, 0.02);
    const double dh = 1 - near->h_m / sum.h0_m;
    EXPECT_NEAR(dh, near->tau * near->tau, 0.04) << "g = " << g_over_g0 << " g0";
  }
}

}  // namespace
}  // namespace gc
