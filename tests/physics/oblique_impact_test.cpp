// The Coulomb cap of the tangential spring follows LIGGGHTS 3.8's rule (tangential_history.hpp):
// an oblique impact of a sphere on the floor, with sticking and sliding phases, gives the same
// rebound (tangential velocity, spin, normal velocity) at the default dt = t_c/20 as an
// independent fine integration of the same contact equations written out here.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

struct Rebound {
  double vx, vy, omega;
};

// A sphere at the floor with velocity (vx, vy) < 0, no gravity, integrated with 20000 steps per
// contact time: state y, vx, vy, omega and the spring xi.
Rebound integrated(const Material& mat, double vx0, double vy0) {
  const PairMaterial pm = combine(mat, mat);
  const MassProperties mp = massProperties(circleGrain(d), mat.density_kg_m3, MassModel::Sphere);
  const double m = mp.mass_kg, inertia = mp.inertia_kg_m2, r = 0.5 * d;
  const double tc = hertzContactTime_s(m, r, pm.Ystar_Pa, std::fabs(vy0));
  const double h = tc / 20000;
  double y = r, vx = vx0, vy = vy0, w = 0, xi = 0;
  bool touched = false;
  for (int i = 0; i < 10000000; ++i) {
    const double overlap = r - y;
    double fx = 0, fy = 0, torque = 0;
    if (overlap > 0) {
      touched = true;
      const double arm = r - 0.5 * overlap;  // contact point below the centre, mid-overlap
      const double slide = vx + w * arm, approach = -vy;
      const double srd = std::sqrt(r * overlap);
      const double kn = 4.0 / 3.0 * pm.Ystar_Pa * srd, kt = 8 * pm.Gstar_Pa * srd;
      const double gn = -2 * std::sqrt(5.0 / 6.0) * pm.beta * std::sqrt(2 * pm.Ystar_Pa * srd * m);
      const double gt = -2 * std::sqrt(5.0 / 6.0) * pm.beta * std::sqrt(kt * m);
      const double fn = kn * overlap + gn * approach;
      xi += slide * h;
      double ft = -kt * xi;
      if (std::fabs(ft) > pm.friction * std::fabs(fn)) {
        ft = std::copysign(pm.friction * std::fabs(fn), ft);
        xi = -ft / kt;
      } else {
        ft -= gt * slide;
      }
      fx = ft;
      fy = fn;
      torque = arm * ft;
    } else if (touched) {
      break;
    } else {
      xi = 0;
    }
    vx += h * fx / m;
    vy += h * fy / m;
    w += h * torque / inertia;
    y += h * vy;
  }
  return {vx, vy, w};
}

Rebound simulated(const Material& mat, double vx0, double vy0, double steps_per_contact) {
  const test::Effective eff = test::sphereWall(mat, d);
  const double tc = eff.contactTime_s(std::fabs(vy0));
  World w(test::settings(mat, 0.0, tc / steps_per_contact, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  w.addGrain(circleGrain(d), 0, 0.5 * d + 1e-9, 0, vx0, vy0);
  test::stepThroughOneCollision(w, 100000);
  const GrainStore& g = w.grains();
  return {g.vx_m_s[0], g.vy_m_s[0], g.omega_rad_s[0]};
}

class ObliqueImpact : public ::testing::TestWithParam<double> {};

TEST_P(ObliqueImpact, ReboundMatchesAnIndependentIntegrationOfTheLiggghtsRule) {
  const double angle_deg = GetParam();  // from the normal
  Material mat = test::thesisMaterial(0.5, 0.3);
  const double v = 0.5, a = angle_deg * M_PI / 180;
  const double vx0 = v * std::sin(a), vy0 = -v * std::cos(a);
  const Rebound ref = integrated(mat, vx0, vy0);
  // At dt = t_c/200 the engine converges onto the reference (measured: within 0.12% of v); at the
  // default t_c/20 the spin is 2.5% of v off at 60 degrees (the discretisation of a sliding contact).
  for (const auto& [steps, bound] : {std::pair{200.0, 0.004}, std::pair{20.0, 0.03}}) {
    const Rebound sim = simulated(mat, vx0, vy0, steps);
    EXPECT_NEAR(sim.vx, ref.vx, bound * v) << "tangential rebound, dt = t_c/" << steps;
    EXPECT_NEAR(sim.vy, ref.vy, bound * v) << "normal rebound, dt = t_c/" << steps;
    EXPECT_NEAR(sim.omega * 0.5 * d, ref.omega * 0.5 * d, bound * v) << "rim speed, dt = t_c/" << steps;
  }
  EXPECT_LT(ref.vx, vx0) << "friction slowed the slip";
}

// 10 degrees: the contact sticks for most of the impact; 60 degrees: it slides throughout.
INSTANTIATE_TEST_SUITE_P(Angles, ObliqueImpact, ::testing::Values(10.0, 30.0, 60.0));

}  // namespace
}  // namespace gc
