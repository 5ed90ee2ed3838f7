// Chung & Ooi (2011) benchmarks 1 and 2: an elastic head-on impact of two equal spheres, and of a
// sphere on the floor. Largest overlap, largest force and contact duration against Hertz theory:
//   delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5),  F_max = 4/3 Y* sqrt(R*) delta_max^(3/2),
//   t_c = 2 (delta_max / v) * integral_0^1 dx / sqrt(1 - x^(5/2)),
// each within 1%.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

struct ImpactRecord {
  double max_overlap_m = 0, max_force_N = 0, duration_s = 0;
};

// The integral of t_c, evaluated here independently of time_step.cpp by Simpson's rule on
// x = 1 - u^2 (which removes the singularity at x = 1).
double contactTimeIntegral() {
  const int n = 20000;
  auto f = [](double u) {
    if (u == 0) return 2.0 / std::sqrt(2.5);
    const double x = 1 - u * u;
    return 2 * u / std::sqrt(1 - std::pow(x, 2.5));
  };
  double s = f(0) + f(1);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(static_cast<double>(i) / n);
  return s / (3.0 * n);
}

// Runs until the contact has ended; the duration is measured between the linearly interpolated
// instants at which the overlap crosses zero.
ImpactRecord runImpact(World& w, double (*overlap)(const World&), double (*force)(const World&)) {
  ImpactRecord r;
  double prev = overlap(w), t_start = -1;
  for (int s = 0; s < 200000; ++s) {
    w.step();
    const double o = overlap(w);
    if (o > 0 && prev <= 0) t_start = w.time_s() - w.dt_s() * o / (o - prev);
    if (o > 0) {
      r.max_overlap_m = std::max(r.max_overlap_m, o);
      r.max_force_N = std::max(r.max_force_N, force(w));
    }
    if (o <= 0 && prev > 0) {
      const double t_end = w.time_s() - w.dt_s() * (-o) / (prev - o);
      r.duration_s = t_end - t_start;
      return r;
    }
    prev = o;
  }
  ADD_FAILURE() << "the contact never ended";
  return r;
}

double pairOverlap(const World& w) {
  const GrainStore& g = w.grains();
  return g.shape_radius_m[0] + g.shape_radius_m[1] - std::hypot(g.x_m[1] - g.x_m[0], g.y_m[1] - g.y_m[0]);
}
double pairForce(const World& w) { return std::fabs(w.grains().fx_N[0]); }
double floorOverlap(const World& w) { return w.grains().shape_radius_m[0] - w.grains().y_m[0]; }
double floorForce(const World& w) { return std::fabs(w.grains().fy_N[0]); }

void expectHertz(const ImpactRecord& r, const test::Effective& e, double v) {
  const double dmax = std::pow(15 * e.mstar_kg * v * v / (16 * e.Ystar_Pa * std::sqrt(e.Rstar_m)), 0.4);
  const double fmax = 4.0 / 3.0 * e.Ystar_Pa * std::sqrt(e.Rstar_m) * std::pow(dmax, 1.5);
  const double tc = 2 * dmax / v * contactTimeIntegral();
  EXPECT_NEAR(r.max_overlap_m / dmax, 1.0, 0.01) << "largest overlap " << r.max_overlap_m << " m";
  EXPECT_NEAR(r.max_force_N / fmax, 1.0, 0.01) << "largest force " << r.max_force_N << " N";
  EXPECT_NEAR(r.duration_s / tc, 1.0, 0.01) << "contact duration " << r.duration_s << " s";
}

TEST(HertzImpact, TwoEqualSpheresHeadOnMatchHertzTheory) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  const double v = 1.0;  // each sphere moves at v/2: relative speed v
  const test::Effective e = test::sphereSphere(m, test::kDiameter_m);
  const double tc = hertzContactTime_s(e.mstar_kg, e.Rstar_m, e.Ystar_Pa, v);
  World w(test::settings(m, 0.0, tc / 1000));
  const double gap = 0.02 * test::kDiameter_m;
  w.addGrain(circleGrain(test::kDiameter_m), -0.5 * (test::kDiameter_m + gap), 0, 0, 0.5 * v);
  w.addGrain(circleGrain(test::kDiameter_m), 0.5 * (test::kDiameter_m + gap), 0, 0, -0.5 * v);
  expectHertz(runImpact(w, pairOverlap, pairForce), e, v);
}

TEST(HertzImpact, SphereOnFloorMatchesHertzTheory) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  const double v = 0.7;
  const test::Effective e = test::sphereWall(m, test::kDiameter_m);
  const double tc = hertzContactTime_s(e.mstar_kg, e.Rstar_m, e.Ystar_Pa, v);
  World w(test::settings(m, 0.0, tc / 1000));
  w.addWall(floorWall(0.0));
  w.addGrain(circleGrain(test::kDiameter_m), 0, 0.51 * test::kDiameter_m, 0, 0, -v);
  expectHertz(runImpact(w, floorOverlap, floorForce), e, v);
}

TEST(HertzImpact, ContactTimeFormulaAgreesWithTheLiteratureConstant) {
  // t_c = 2.87 (m*^2 / (R* Y*^2 v))^(1/5) in the literature; ours keeps the exact integral.
  const double m = 1e-6, r = 2e-4, y = 3e6, v = 0.8;
  EXPECT_NEAR(hertzContactTime_s(m, r, y, v) / (2.87 * std::pow(m * m / (r * y * y * v), 0.2)), 1.0,
              0.002);
}

}  // namespace
}  // namespace gc
