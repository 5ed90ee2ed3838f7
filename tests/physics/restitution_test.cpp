// Chung & Ooi (2011) benchmark 3: the rebound ratio of a head-on impact over e = 0.1 ... 1.0 at two
// impact speeds.
// - Without the clamp (the LIGGGHTS default) the measured ratio is within 1% of the input e.
// - With Fn >= 0 the ratio is higher; it must match, within 1%, a fine RK4 integration of the one
//   contact equation m* x'' = -max(0, kn(x) x + gamma_n(x) x'), done here independently.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

double measuredRestitution(double e, double v, bool clamp) {
  const Material m = test::thesisMaterial(e, 0.0);
  const test::Effective eff = test::sphereSphere(m, test::kDiameter_m);
  const double tc = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, v);
  WorldSettings s = test::settings(m, 0.0, tc / 400);
  s.contact.clamp_normal_force = clamp;
  World w(s);
  const double gap = 0.01 * test::kDiameter_m;
  w.addGrain(circleGrain(test::kDiameter_m), -0.5 * (test::kDiameter_m + gap), 0, 0, 0.5 * v);
  w.addGrain(circleGrain(test::kDiameter_m), 0.5 * (test::kDiameter_m + gap), 0, 0, -0.5 * v);
  bool touched = false;
  for (int i = 0; i < 100000; ++i) {
    w.step();
    const double overlap =
        test::kDiameter_m - (w.grains().x_m[1] - w.grains().x_m[0]);
    if (overlap > 0) touched = true;
    if (touched && overlap < 0) break;
  }
  return (w.grains().vx_m_s[1] - w.grains().vx_m_s[0]) / v;
}

// The same contact as one ODE for the overlap x, integrated by RK4 with 20000 steps per contact.
double integratedRestitution(double e, double v, bool clamp) {
  const Material m = test::thesisMaterial(e, 0.0);
  const test::Effective eff = test::sphereSphere(m, test::kDiameter_m);
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
  auto accel = [&](double x, double xd) {
    if (x <= 0) return 0.0;
    const double srd = std::sqrt(eff.Rstar_m * x);
    const double kn = 4.0 / 3.0 * eff.Ystar_Pa * srd;
    const double gn = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * eff.Ystar_Pa * srd * eff.mstar_kg);
    double f = kn * x + gn * xd;
    if (clamp) f = std::max(f, 0.0);
    return -f / eff.mstar_kg;
  };
  const double h = hertzContactTime_s(eff.mstar_kg, eff.Rstar_m, eff.Ystar_Pa, v) / 20000;
  double x = 0, xd = v;
  for (int i = 0; i < 10000000; ++i) {
    const double k1x = xd, k1v = accel(x, xd);
    const double k2x = xd + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
    const double k3x = xd + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
    const double k4x = xd + h * k3v, k4v = accel(x + h * k3x, xd + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0 && i > 10) break;
  }
  return -xd / v;
}

class RestitutionSweep : public ::testing::TestWithParam<double> {};

TEST_P(RestitutionSweep, UnclampedReboundEqualsInputAtTwoSpeeds) {
  const double e = GetParam();
  for (double v : {0.1, 1.0}) {
    EXPECT_NEAR(measuredRestitution(e, v, false) / e, 1.0, 0.01) << "e = " << e << ", v = " << v;
  }
}

TEST_P(RestitutionSweep, ClampedReboundMatchesIndependentIntegration) {
  const double e = GetParam();
  for (double v : {0.1, 1.0}) {
    const double expected = integratedRestitution(e, v, true);
    EXPECT_NEAR(measuredRestitution(e, v, true) / expected, 1.0, 0.01) << "e = " << e << ", v = " << v;
    if (e < 1) {
      EXPECT_GT(expected, e) << "the clamp should raise the effective restitution";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ZeroPointOneToOne, RestitutionSweep,
                         ::testing::Values(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0));

}  // namespace
}  // namespace gc
