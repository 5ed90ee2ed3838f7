// A world at rest stays at rest: shared by the tests of grains lying on the floor or on one another.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/world.hpp"

namespace gc::test {

/// Lets `w` settle for `settle_steps`, then checks that over `steps` more no body moves by 1e-6 of
/// `length_m` or turns by 1e-6 rad, and no body spins faster than 1e-4 rad/s.
inline void expectStill(World& w, int settle_steps, int steps, double length_m) {
  for (int s = 0; s < settle_steps; ++s) w.step();
  const GrainStore& g = w.grains();
  const std::vector<double> x = g.x_m, y = g.y_m, a = g.angle_rad;
  double worst_omega = 0;
  for (int s = 0; s < steps; ++s) {
    w.step();
    for (double o : g.omega_rad_s) worst_omega = std::max(worst_omega, std::fabs(o));
  }
  for (std::size_t i = 0; i < g.bodyCount(); ++i) {
    EXPECT_LT(std::fabs(g.x_m[i] - x[i]), 1e-6 * length_m) << "grain " << i << " drifted";
    EXPECT_LT(std::fabs(g.y_m[i] - y[i]), 1e-6 * length_m) << "grain " << i;
    EXPECT_LT(std::fabs(g.angle_rad[i] - a[i]), 1e-6) << "grain " << i << " turned";
  }
  EXPECT_LT(worst_omega, 1e-4) << "spin";
}

}  // namespace gc::test
