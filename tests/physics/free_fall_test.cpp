// Chung & Ooi-style sanity check: with a constant force velocity Verlet is exact, so a falling grain
// follows h0 - g t^2 / 2 to round-off (relative 1e-12), which is also h* = 1 - tau^2 of the
// gravity article with tau = t / sqrt(2 h0 / g).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/guard.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

TEST(FreeFall, FollowsHeightMinusHalfGTSquaredToRoundOff) {
  for (double g0_multiple : {0.1, 1.0, 10.0}) {
    const double g = 9.81 * g0_multiple, h0 = 0.05;
    World w(test::settings(test::thesisMaterial(0.5, 0.5), g, 1e-5, TangentialLaw::History));
    w.addGrain(circleGrain(test::kDiameter_m), 0, h0);
    const double t_fall = std::sqrt(2 * h0 / g);
    // The energy guard must not mistake the round-off of a free fall for a gain of energy.
    w.prepare();
    GuardLimits limits;
    limits.energy_ceiling_J = energyCeiling(w, 0.01);
    double worst = 0;
    while (w.time_s() < 0.9 * t_fall) {
      w.step();
      ASSERT_NO_THROW(checkWorld(w, limits)) << "t = " << w.time_s();
      const double t = w.time_s();
      const double tau = t / t_fall;
      worst = std::max(worst, std::fabs(w.grains().y_m[0] / h0 - (1 - tau * tau)));
      ASSERT_NEAR(w.grains().vy_m_s[0] / (-g * t), 1.0, 1e-12);
    }
    EXPECT_LT(worst, 1e-12) << "g = " << g;
  }
}

}  // namespace
}  // namespace gc
