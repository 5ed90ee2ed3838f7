// Runs that share a packing (the gravity article's design: one packing per column, collapsed at
// every mu): the packing is found from the run's name, and the fits count it as the unit, so that
// their 95% intervals cover the true exponent about 95% of the time in studies shaped like the
// thesis's, where counting every run as independent does not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "group_fit.hpp"
#include "regime_fit.hpp"
#include "shared_packings.hpp"

namespace gc::analysis {
namespace {

RunResult named(const std::string& run, const std::string& shape = "circle") {
  RunResult r;
  r.source = "summary.csv";
  r.run = run;
  r.shape = shape;
  return r;
}

TEST(SharedPackings, ThePackingIsTheRunNameWithoutItsFrictionAndGravity) {
  EXPECT_EQ(packingOfRun(named("a2.58_p2_mu0.7_g0.1")), "summary.csv|circle|a2.58_p2");
  EXPECT_EQ(packingOfRun(named("a1.5_mu0.5_g1")), "summary.csv|circle|a1.5");
  EXPECT_EQ(packingOfRun(named("a22.53_mu0.95_g10")), "summary.csv|circle|a22.53");
  // A shape study's names carry no mu or g; "_gate" or "_mu" without a number is not a token.
  EXPECT_EQ(packingOfRun(named("N3_a3_p1", "N3")), "summary.csv|N3|N3_a3_p1");
  EXPECT_EQ(packingOfRun(named("a2_gate_mux")), "summary.csv|circle|a2_gate_mux");
  // Rows without a name are packings of their own.
  RunResult r = named("");
  r.line = 7;
  EXPECT_EQ(packingOfRun(r), "summary.csv|line 7");
}

TEST(SharedPackings, OnePointPerPackingAtTheGeometricMeanOfItsRuns) {
  std::vector<RunResult> runs = {named("a2_mu0.5_g1"), named("a2_mu0.9_g1"), named("a4_mu0.5_g1")};
  runs[0].a = runs[1].a = 2, runs[2].a = 4;
  runs[0].h_inf_over_h0 = 0.4, runs[1].h_inf_over_h0 = 0.9, runs[2].h_inf_over_h0 = 0.3;
  const PackingPoints p = pointsPerPacking({&runs[0], &runs[1], &runs[2]}, &RunResult::h_inf_over_h0);
  ASSERT_EQ(p.a.size(), 2u);
  EXPECT_TRUE(p.shared);
  EXPECT_EQ(p.runs, 3);
  EXPECT_DOUBLE_EQ(p.a[0], 2);
  EXPECT_NEAR(p.y[0], 0.6, 1e-12);  // sqrt(0.4 * 0.9)
  EXPECT_DOUBLE_EQ(p.y[1], 0.3);
}

// One synthetic study shaped like the thesis's: Table 4.1's ten columns, one packing each,
// collapsed at six mu; ln h_inf/h0 = ln lambda + beta ln a + c_column + e_run, with a column effect
// (the packing) shared by the column's six runs and a smaller scatter of each run.
std::vector<RunResult> thesisShapedStudy(std::mt19937_64& rng, double beta) {
  const double a_of[] = {1.5, 1.67, 2.18, 2.55, 3.06, 3.64, 4.5, 5.7, 14.58, 22.75};
  const double mus[] = {0.5, 0.6, 0.7, 0.8, 0.9, 0.95};
  std::normal_distribution<double> column_effect(0.0, 0.06), run_scatter(0.0, 0.02);
  std::vector<RunResult> runs;
  for (double a : a_of) {
    const double c = column_effect(rng);
    for (double mu : mus) {
      char name[64];
      std::snprintf(name, sizeof name, "a%g_mu%g_g1", a, mu);
      RunResult r = named(name);
      r.a = a, r.mu = mu, r.g_over_g0 = 1;
      r.h_inf_over_h0 = 0.75 * std::pow(a, beta) * std::exp(c + run_scatter(rng));
      // x* on one power law too (the N = 5000 grid's 2.97 a^0.757), with its own column effect.
      r.x_star = 2.97 * std::pow(a, 0.757) * std::exp(-c + run_scatter(rng));
      runs.push_back(r);
    }
  }
  return runs;
}

TEST(SharedPackings, IntervalsCoverTheTrueExponentAboutNinetyFivePercentOfTheTime) {
  std::mt19937_64 rng(44);
  const double beta = -0.80;
  const int studies = 1000;
  int covered = 0, pooled_covered = 0, breaks = 0, pooled_breaks = 0, x_breaks = 0, pooled_x_breaks = 0;
  for (int s = 0; s < studies; ++s) {
    const std::vector<RunResult> runs = thesisShapedStudy(rng, beta);
    std::vector<const RunResult*> all;
    std::vector<double> a, y;
    for (const RunResult& r : runs) all.push_back(&r), a.push_back(r.a), y.push_back(r.h_inf_over_h0);
    const auto fit = fitGroup(all, &RunResult::h_inf_over_h0, false, 0, 1e300, "synthetic");
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->law.n, 10);
    EXPECT_EQ(fit->runs, 60);
    covered += fit->law.beta_lo <= beta && beta <= fit->law.beta_hi;
    // The same runs counted as 60 independent points.
    const PowerLawFit pooled = fitPowerLaw(a, y, "pooled");
    pooled_covered += pooled.beta_lo <= beta && beta <= pooled.beta_hi;
    // The regime test on what scaling gives it: one point per packing, and every run.
    const PackingPoints p = pointsPerPacking(all, &RunResult::h_inf_over_h0);
    breaks += fitTwoRegimes(p.a, p.y, LowerRegime::Unity, "synthetic", 0).break_supported;
    pooled_breaks += fitTwoRegimes(a, y, LowerRegime::Unity, "pooled", 0).break_supported;
    std::vector<double> x;
    for (const RunResult& r : runs) x.push_back(r.x_star);
    const PackingPoints px = pointsPerPacking(all, &RunResult::x_star);
    x_breaks += fitTwoRegimes(px.a, px.y, LowerRegime::Linear, "synthetic x*", 0).break_supported;
    pooled_x_breaks += fitTwoRegimes(a, x, LowerRegime::Linear, "pooled x*", 0).break_supported;
  }
  const double coverage = static_cast<double>(covered) / studies;
  const double pooled_coverage = static_cast<double>(pooled_covered) / studies;
  // 1000 studies: the binomial standard deviation of a 95% coverage is 0.007.
  EXPECT_NEAR(coverage, 0.95, 0.025) << "packing means";
  EXPECT_LT(pooled_coverage, 0.80) << "every run counted as independent (what the fits did before)";
  // A single power law is found as one: a break is reported in few studies.
  EXPECT_LT(static_cast<double>(breaks) / studies, 0.10);
  EXPECT_LT(static_cast<double>(x_breaks) / studies, 0.10) << "x*, one point per packing";
  // Every run counted as independent, the column effect reads as curvature: a break is "found" in
  // over a quarter of the studies (0.28 with this seed).
  EXPECT_GT(static_cast<double>(pooled_x_breaks) / studies, 0.15) << "x*, every run";
  std::printf("coverage %.3f (packing means), %.3f (pooled); breaks of h %.3f (packing means), %.3f (pooled); "
              "of x* %.3f, %.3f\n",
              coverage, pooled_coverage, static_cast<double>(breaks) / studies,
              static_cast<double>(pooled_breaks) / studies, static_cast<double>(x_breaks) / studies,
              static_cast<double>(pooled_x_breaks) / studies);
}

// Packings that gave the same numbers have a scatter at round-off, which is no error bar: the fit
// goes through the column means unweighted, not weighting one column 1e30 times the others.
TEST(SharedPackings, IdenticalPackingsAreNotWeightedByTheirRoundOff) {
  std::vector<RunResult> runs;
  const double a_of[] = {1.5, 3, 6, 12};
  for (double a : a_of)
    for (int p = 1; p <= 3; ++p) {
      RunResult r = named("a" + std::to_string(a) + "_p" + std::to_string(p) + "_mu0.5_g1");
      r.a = a, r.mu = 0.5, r.g_over_g0 = 1;
      // The same number to round-off in every column (a few units of the last digit).
      r.h_inf_over_h0 = 0.3 * std::pow(a / 3, -0.8) * (a == 12 ? 1.05 : 1.0) * (1 + p * 2.2e-16);
      runs.push_back(r);
    }
  std::vector<const RunResult*> all;
  for (const RunResult& r : runs) all.push_back(&r);
  const auto fit = fitGroup(all, &RunResult::h_inf_over_h0, true, 0, 1e300, "identical packings");
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->errors, "residuals of the column means");
  EXPECT_EQ(fit->law.n, 4);
  EXPECT_GT(fit->law.beta_se, 1e-3) << "the a = 12 column's 5% is a real residual";
}

}  // namespace
}  // namespace gc::analysis
