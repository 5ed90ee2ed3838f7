// Each slot of the contact law on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/contact/normal_hertz.hpp"
#include "engine/contact/normal_hooke.hpp"
#include "engine/contact/rolling_resistance.hpp"
#include "engine/contact/tangential_history.hpp"
#include "engine/material.hpp"

namespace gc {
namespace {

ContactInput input(double overlap, double approach, double slide = 0, double spin = 0) {
  return {overlap, approach, slide, spin, 2e-4, 5e-7, 1e-6};
}

ContactModel model(bool clamp, double hooke_velocity_m_s = 1.0) {
  ContactModel m;
  m.clamp_normal_force = clamp;
  m.hooke_velocity_m_s = hooke_velocity_m_s;
  return m;
}

PairMaterial pm(double e, double mu) {
  Material m;
  m.restitution = e;
  m.friction = mu;
  return combine(m, m);
}

TEST(NormalHertz, ElasticForceIsFourThirdsYStarSqrtRDeltaCubedHalves) {
  const PairMaterial p = pm(1.0, 0.5);
  const NormalOutput o = NormalHertz::force(NormalHertz::params(p, model(false)), input(1e-6, 0.3));
  EXPECT_NEAR(o.fn_N, 4.0 / 3.0 * p.Ystar_Pa * std::sqrt(2e-4) * std::pow(1e-6, 1.5), 1e-15);
  EXPECT_NEAR(o.kt_N_m, 8 * p.Gstar_Pa * std::sqrt(2e-4 * 1e-6), 1e-9);
  EXPECT_EQ(o.gamma_t_kg_s, 0.0) << "no damping for e = 1";
}

TEST(NormalHertz, DampingOpposesApproachAndMayPullUnlessClamped) {
  const PairMaterial p = pm(0.5, 0.5);
  const auto free = NormalHertz::params(p, model(false));
  const double elastic = NormalHertz::force(free, input(1e-7, 0.0)).fn_N;
  EXPECT_GT(NormalHertz::force(free, input(1e-7, 0.5)).fn_N, elastic);
  EXPECT_LT(NormalHertz::force(free, input(1e-7, -0.5)).fn_N, 0.0) << "separating fast: pull";
  EXPECT_EQ(NormalHertz::force(NormalHertz::params(p, model(true)), input(1e-7, -0.5)).fn_N, 0.0);
}

TEST(NormalHertz, ElasticEnergyIsTheIntegralOfTheForce) {
  const auto p = NormalHertz::params(pm(1.0, 0.0), model(false));
  const double d = 3e-6, h = d / 100000;
  double work = 0;
  for (int i = 0; i < 100000; ++i) work += NormalHertz::force(p, input((i + 0.5) * h, 0)).fn_N * h;
  EXPECT_NEAR(NormalHertz::energy(p, d, 2e-4, 5e-7) / work, 1.0, 1e-8);
}

TEST(NormalHooke, MatchesHertzLargestOverlapAtItsCharacteristicSpeed) {
  // Linear spring: delta_max = v sqrt(m*/kn); Hertz: (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5).
  const PairMaterial p = pm(1.0, 0.0);
  const double v = 0.7, m = 5e-7, r = 2e-4;
  const double kn = NormalHooke::stiffness(NormalHooke::params(p, model(false, v)), r, m);
  const double hertz = std::pow(15 * m * v * v / (16 * p.Ystar_Pa * std::sqrt(r)), 0.4);
  // With kn = 16/15 sqrt(R*) Y* A^(1/5), A = 15 m* v^2 / (16 sqrt(R*) Y*), both are A^(2/5).
  EXPECT_NEAR(v * std::sqrt(m / kn) / hertz, 1.0, 1e-12);
  const NormalOutput o = NormalHooke::force(NormalHooke::params(p, model(false, v)), input(1e-6, 0));
  EXPECT_NEAR(o.fn_N, kn * 1e-6, 1e-15);
  EXPECT_NEAR(o.kt_N_m, 2.0 / 7.0 * kn, 1e-12);
}

TEST(TangentialHistory, SticksElasticallyThenSlidesAtTheCoulombLimit) {
  const PairMaterial p = pm(1.0, 0.5);
  const auto np = NormalHertz::params(p, model(false));
  double spring = 0;
  ContactInput c = input(1e-6, 0, 1e-3);
  const NormalOutput n = NormalHertz::force(np, c);
  // One small step: elastic, force opposite to the slip, magnitude kt * slip * dt.
  const double f1 = TangentialHistory::force(&spring, c, n, 0.5);
  EXPECT_NEAR(f1, -n.kt_N_m * 1e-9, 1e-15);
  EXPECT_NEAR(spring, 1e-9, 1e-21);
  // Keep sliding: the force saturates at mu Fn exactly and the spring holds that force.
  double f = 0;
  for (int i = 0; i < 100000; ++i) f = TangentialHistory::force(&spring, c, n, 0.5);
  EXPECT_NEAR(f, -0.5 * n.fn_N, 1e-12 * n.fn_N);
  EXPECT_NEAR(-n.kt_N_m * spring, f, 1e-12 * n.fn_N);
  // The Coulomb threshold: just below mu Fn the contact sticks (no saturation).
  spring = 0.99 * 0.5 * n.fn_N / n.kt_N_m;
  c.slide_m_s = 0;
  EXPECT_NEAR(TangentialHistory::force(&spring, c, n, 0.5), -0.99 * 0.5 * n.fn_N, 1e-12 * n.fn_N);
}

TEST(RollingElasticPlastic, SpringTorqueOpposesSpinAndSaturates) {
  const auto np = NormalHertz::params(pm(0.5, 0.5), model(false));
  const ContactInput c = input(1e-6, 0, 0, 10.0);
  const NormalOutput n = NormalHertz::force(np, c);
  double spring = 0;
  const double m1 = RollingElasticPlastic::torque(&spring, c, n, 0.1);
  EXPECT_LT(m1, 0.0);
  EXPECT_NEAR(m1, -2.25 * n.kn_tangent_N_m * 0.01 * c.Rstar_m * c.Rstar_m * 10.0 * c.dt_s, 1e-20);
  double m = 0;
  for (int i = 0; i < 10000000 && std::fabs(m) < 0.1 * c.Rstar_m * n.fn_N; ++i)
    m = RollingElasticPlastic::torque(&spring, c, n, 0.1);
  EXPECT_NEAR(m, -0.1 * c.Rstar_m * n.fn_N, 1e-15) << "capped at mu_r R* Fn";
}

TEST(Material, EffectiveModuliOfTheThesisMaterial) {
  const PairMaterial p = pm(0.5, 0.5);
  EXPECT_NEAR(p.Ystar_Pa, 4e6 / (2 * 0.75), 1e-6);
  EXPECT_NEAR(p.Gstar_Pa, 4e6 / (4 * 1.5 * 1.5), 1e-6);
  EXPECT_NEAR(p.beta, std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI), 1e-15);
}

}  // namespace
}  // namespace gc
