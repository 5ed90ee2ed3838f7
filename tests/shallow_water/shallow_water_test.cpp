// Verification of the shallow-water solver (thesis chapter 5) against closed-form solutions:
// a lake at rest, a pile below the friction angle, mass conservation, Ritter's frictionless dam
// break and Mangeney et al.'s dam break with Coulomb friction (with convergence under refinement),
// and the record that the thesis's printed self-similar solution does not satisfy Eq. 5.1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "experiments/shallow_water/dam_break_solutions.hpp"
#include "experiments/shallow_water/shallow_water.hpp"
#include "experiments/shallow_water/swe_run.hpp"

namespace gc::swe {
namespace {

const double g = 9.81;

double l1Error(const Solver& s, const State& st, double (*exact)(double, double)) {
  double e = 0;
  for (int i = 0; i < s.cells(); ++i) e += std::fabs(st.h_m[i] - exact(s.x(i), st.t_s)) * s.dx();
  return e;
}

void runTo(const Solver& s, State& st, double t) {
  while (st.t_s < t) s.step(st, t);
}

TEST(ShallowWater, ALakeAtRestStaysAtRest) {
  // Through the held-face rule, and through the HLL flux with that rule off (a flat lake then
  // balances its pressure by the fluxes themselves), frictionless and with friction.
  for (bool held : {true, false})
    for (double mu : {0.0, 0.5}) {
      Grid grid;
      grid.length_m = 1;
      grid.cells = 200;
      grid.friction_held_faces = held;
      Solver s({g, 1.0, mu, 0.0}, grid);
      State st = s.column(0.1, 1.0);  // wet everywhere
      runTo(s, st, 0.5);
      for (int i = 0; i < s.cells(); ++i) {
        ASSERT_NEAR(st.h_m[i], 0.1, 1e-15) << "cell " << i << ", held faces " << held << ", mu " << mu;
        ASSERT_NEAR(st.q_m2_s[i], 0.0, 1e-15) << "cell " << i << ", held faces " << held << ", mu " << mu;
      }
    }
}

TEST(ShallowWater, APileGentlerThanTheFrictionAngleStaysAtRest) {
  Grid grid;
  grid.length_m = 1;
  grid.cells = 200;
  const double mu = 0.5, slope = 0.4;  // K |h_x| = 0.4 < mu
  Solver s({g, 1.0, mu, 0.0}, grid);
  State st;
  st.h_m.resize(grid.cells);
  st.q_m2_s.assign(grid.cells, 0.0);
  // Wet everywhere (a dry toe steeper than mu over one cell would rightly slump).
  for (int i = 0; i < grid.cells; ++i) st.h_m[i] = 0.5 - slope * s.x(i);
  const std::vector<double> start = st.h_m;
  runTo(s, st, 0.5);
  for (int i = 0; i < grid.cells; ++i) ASSERT_EQ(st.h_m[i], start[i]) << "cell " << i;
  EXPECT_EQ(s.maxSpeed(st), 0.0);
}

TEST(ShallowWater, AFiniteColumnConservesMassAndComesToRestAtTheFrictionAngle) {
  Grid grid;
  grid.length_m = 0.5;
  grid.cells = 500;
  const double h0 = 0.05, x0 = 0.05, mu = 0.5;
  Solver s({g, 1.0, mu, 0.0}, grid);
  State st = s.column(h0, x0);
  const double v0 = s.volume(st);
  int steps = 0;
  while (steps++ < 200000) {
    s.step(st, 1e9);
    if (s.maxSpeed(st) == 0 && st.t_s > 0.01) break;
  }
  EXPECT_EQ(s.maxSpeed(st), 0.0) << "the flow stops in finite time";
  EXPECT_NEAR(s.volume(st) / v0, 1.0, 1e-14) << "mass to round-off (README: 1e-15)";
  const double front = s.front(st, 1e-3 * h0);
  EXPECT_GT(front, x0);
  EXPECT_LT(front, grid.length_m * 0.9) << "stayed inside the domain";
  // At rest no slope exceeds the friction angle (one cell of tolerance at the front).
  for (int i = 1; i < grid.cells; ++i) {
    if (st.h_m[i] < 1e-3 * h0 || st.h_m[i - 1] < 1e-3 * h0) continue;
    EXPECT_LE(std::fabs(st.h_m[i] - st.h_m[i - 1]) / s.dx(), mu * 1.05) << "cell " << i;
  }
}

double ritterCase(double x, double t) { return ritter(x, t, 0.1, 0.5, g, 1.0).h_m; }

TEST(ShallowWater, FrictionlessDamBreakConvergesToRitter) {
  // Reservoir h0 = 0.1 m on [0, 0.5] m; c0 = 0.99 m/s; the back wall is felt after x0/c0 = 0.5 s.
  double previous = 0, order = 0;
  for (int cells : {200, 400, 800}) {
    Grid grid;
    grid.length_m = 2.0;
    grid.cells = cells;
    Solver s({g, 1.0, 0.0, 0.0}, grid);
    State st = s.column(0.1, 0.5);
    runTo(s, st, 0.3);
    const double e = l1Error(s, st, ritterCase) / (0.1 * 0.5);  // relative to the volume
    if (previous > 0) order = std::log2(previous / e);
    previous = e;
    std::printf("Ritter, %d cells: relative L1 error of h %.3e, observed order %.2f\n", cells, e, order);
    // README: relative L1 errors 1.01e-2, 5.0e-3, 2.5e-3 at 200, 400, 800 cells.
    EXPECT_LT(e, 2.6e-3 * 800 / cells) << cells << " cells";
  }
  // The kinks at the ends of the fan and the dry front limit the L1 order to 1 (MUSCL gives 2 only
  // where the solution is smooth).
  EXPECT_NEAR(order, 1.0, 0.1) << "observed order of the L1 error (README: 1.0)";
}

double mangeneyCase(double x, double t) {
  return mangeney(x, t, 0.1, 1.0, g, 1.0, 0.4, 30.0 * M_PI / 180).h_m;
}

TEST(ShallowWater, DamBreakWithCoulombFrictionConvergesToMangeney) {
  // A 30 degree bed (tan = 0.577 > mu = 0.4: everything moves), dam at x = 1 m, h0 = 0.1 m.
  // The wave from the back wall reaches the dam's fan after x_dam / (2 c0) = 0.54 s.
  double previous = 0, order = 0;
  for (int cells : {300, 600, 1200}) {
    Grid grid;
    grid.length_m = 3.0;
    grid.cells = cells;
    Solver s({g, 1.0, 0.4, 30.0 * M_PI / 180}, grid);
    State st = s.column(0.1, 1.0);
    runTo(s, st, 0.4);
    double e = 0;
    for (int i = 0; i < s.cells(); ++i)
      if (s.x(i) > 0.6) e += std::fabs(st.h_m[i] - mangeneyCase(s.x(i), st.t_s)) * s.dx();
    e /= 0.1;
    if (previous > 0) order = std::log2(previous / e);
    previous = e;
    std::printf("Mangeney, %d cells: relative L1 error of h %.3e, observed order %.2f\n", cells, e, order);
    // README: 5.8e-3, 2.8e-3, 1.4e-3 at 300, 600, 1200 cells.
    EXPECT_LT(e, 1.5e-3 * 1200 / cells) << cells << " cells";
  }
  EXPECT_NEAR(order, 1.0, 0.1) << "observed order (README: 1.0)";
}

TEST(ShallowWater, MangeneySolutionSatisfiesTheEquationsWhereTheThesisSolutionDoesNot) {
  // Residuals of Eq. 5.1 by centred differences inside the flowing region, in units of the terms'
  // own size: the mass residual h_t + (h u)_x and the momentum residual u_t + u u_x + g K h_x - s.
  const double K = 1.0, mu = 0.4, theta = 30.0 * M_PI / 180, h0 = 0.1;
  const double m = g * std::cos(theta) * (std::tan(theta) - mu);
  auto residuals = [&](auto f, double x, double t, double source) {
    const double e = 1e-6;
    const double ht = (f(x, t + e).h_m - f(x, t - e).h_m) / (2 * e);
    const double qx = (f(x + e, t).h_m * f(x + e, t).u_m_s - f(x - e, t).h_m * f(x - e, t).u_m_s) / (2 * e);
    const double ut = (f(x, t + e).u_m_s - f(x, t - e).u_m_s) / (2 * e);
    const double ux = (f(x + e, t).u_m_s - f(x - e, t).u_m_s) / (2 * e);
    const double hx = (f(x + e, t).h_m - f(x - e, t).h_m) / (2 * e);
    const double u = f(x, t).u_m_s;
    const double mass = std::fabs(ht + qx) / (std::fabs(ht) + std::fabs(qx));
    const double momentum = std::fabs(ut + u * ux + g * std::cos(theta) * K * hx - source) /
                            (std::fabs(ut) + std::fabs(u * ux) + std::fabs(g * K * hx) + std::fabs(source));
    return std::make_pair(mass, momentum);
  };
  auto mangeneyPoint = [&](double x, double t) { return mangeney(x, t, h0, 1.0, g, K, mu, theta); };
  for (double x : {1.0, 1.2, 1.5}) {
    const auto [mass, momentum] = residuals(mangeneyPoint, x, 0.3, m);
    EXPECT_LT(mass, 1e-6) << "x = " << x;
    EXPECT_LT(momentum, 1e-6) << "x = " << x;
  }
  // The thesis's Eqs. 5.30-5.31 on a flat floor (source -g mu), inside its flow region.
  auto thesisPoint = [&](double x, double t) { return thesisSelfSimilar(x, t, 0.5, g, K, mu); };
  const auto [mass, momentum] = residuals(thesisPoint, 0.6, 0.05, -g * mu);
  EXPECT_GT(mass + momentum, 0.1) << "the printed solution satisfies Eq. 5.1? (mass " << mass
                                  << ", momentum " << momentum << ")";
  // And its volume is not conserved: int h dx at t = 0.05 s and 0.1 s.
  auto volume = [&](double t) {
    double v = 0;
    for (int i = 0; i < 100000; ++i) v += thesisSelfSimilar((i + 0.5) * 1e-4, t, 0.5, g, K, mu).h_m * 1e-4;
    return v;
  };
  EXPECT_GT(volume(0.1) / volume(0.05), 1.5);
}

TEST(SweRun, AFlowThatLeavesTheDomainIsAnErrorNotAResult) {
  // 30 degrees with mu = 0.5 (tan 30 = 0.577 > mu): nothing stops it; before, this reported
  // at_rest = 1, x* = -1, h_inf/h0 = 0 and a volume error of -1.
  RunOptions o;
  o.max_time_s = 5;
  try {
    runColumn({g, 1.0, 0.5, 30.0 * M_PI / 180}, 0.05, 0.05, o, "", false);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
  }
  // The same column on the floor stops inside.
  EXPECT_TRUE(runColumn({g, 1.0, 0.5, 0.0}, 0.05, 0.05, o, "", false).stopped);
}

}  // namespace
}  // namespace gc::swe
