// Several packings per column: the means and their errors, and the weighted power law through them.
#include <gtest/gtest.h>

#include <cmath>

#include "column_means.hpp"
#include "power_law_fit.hpp"

namespace gc::analysis {
namespace {

RunResult run(const std::string& name, double a, double h, double mu = 0.5) {
  RunResult r;
  r.source = "study/summary.csv";
  r.run = name;
  r.shape = "circle";
  r.a = a;
  r.mu = mu;
  r.g_over_g0 = 1;
  r.h_inf_over_h0 = h;
  return r;
}

TEST(ColumnMeans, AveragePacketsOfOneColumnWithTheirScatter) {
  const std::vector<RunResult> runs = {run("a2_p1_mu0.5_g1", 2.0, 0.40), run("a2_p2_mu0.5_g1", 2.2, 0.44),
                                       run("a2_p3_mu0.5_g1", 1.9, 0.36), run("a4_p1_mu0.5_g1", 4.0, 0.25),
                                       run("a2_p1_mu0.9_g1", 2.0, 0.50, 0.9)};
  EXPECT_TRUE(hasSeveralPackings(runs));
  std::vector<const RunResult*> all;
  for (const RunResult& r : runs) all.push_back(&r);
  const std::vector<ColumnMean> m = columnMeans(all, &RunResult::h_inf_over_h0);
  ASSERT_EQ(m.size(), 3u) << "a2 at mu 0.5 (3 packings), a4, a2 at mu 0.9";
  EXPECT_EQ(m[0].column, "a2_mu0.5_g1");
  EXPECT_EQ(m[0].n, 3);
  EXPECT_NEAR(m[0].y, 0.40, 1e-15);
  EXPECT_NEAR(m[0].a, (2.0 + 2.2 + 1.9) / 3, 1e-15);
  EXPECT_NEAR(m[0].sd, 0.04, 1e-15);  // sqrt((0 + 0.0016 + 0.0016) / 2)
  EXPECT_NEAR(m[0].se, 0.04 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(m[1].n, 1);
  EXPECT_EQ(m[1].sd, 0.0);
  EXPECT_FALSE(hasSeveralPackings({run("a2_mu0.5_g1", 2, 0.4), run("a4_mu0.5_g1", 4, 0.25)}));
}

TEST(PowerLawFitWeighted, ExactPointsGiveTheLawAndTheWeightsStandardErrors) {
  // y = 0.7 a^-0.8 exactly, each with a 2% error: beta exact, se(beta) = 0.02 / sqrt(sum (ln a - mean)^2).
  std::vector<double> a = {1.5, 2.2, 3.7, 5.75, 14.6, 22.5}, y, se;
  double mean = 0, ss = 0;
  for (double v : a) mean += std::log(v) / a.size();
  for (double v : a) {
    y.push_back(0.7 * std::pow(v, -0.8));
    se.push_back(0.02 * y.back());
    ss += (std::log(v) - mean) * (std::log(v) - mean);
  }
  const PowerLawFit f = fitPowerLawWeighted(a, y, se, "exact");
  EXPECT_NEAR(f.beta, -0.8, 1e-12);
  EXPECT_NEAR(f.lambda, 0.7, 1e-12);
  EXPECT_NEAR(f.beta_se, 0.02 / std::sqrt(ss), 1e-12);
  // A point off the law with a large error hardly moves the fit; with a small one it pulls it.
  std::vector<double> y2 = y, se2 = se;
  y2[2] *= 1.3;
  se2[2] = 1.0 * y2[2];
  EXPECT_NEAR(fitPowerLawWeighted(a, y2, se2, "loose").beta, -0.8, 0.002);
  se2[2] = 0.001 * y2[2];
  const PowerLawFit pulled = fitPowerLawWeighted(a, y2, se2, "tight");
  EXPECT_GT(std::fabs(pulled.beta + 0.8), 0.02);
  EXPECT_GT(pulled.beta_se, f.beta_se) << "scatter beyond the errors widens the standard error";
  se2[2] = 0;
  EXPECT_THROW(fitPowerLawWeighted(a, y2, se2, "zero error"), FitError);
}

}  // namespace
}  // namespace gc::analysis
