// beta(mu) and log10 lambda(mu) (gravity article Eqs. 10-11) through power laws at several mu,
// over every g and at each g of a grid.
#include <gtest/gtest.h>

#include "laws_of_mu.hpp"

namespace gc::analysis {
namespace {

const double kEveryG = std::nan("");

// Power laws on exact lines beta = b1 mu + b0, log10 lambda = l1 mu + l0.
std::vector<PowerLawAtMu> onLines(double g, const std::vector<double>& mus, double b1, double b0, double l1,
                                  double l0) {
  std::vector<PowerLawAtMu> v;
  for (double mu : mus) {
    PowerLawAtMu l;
    l.mu = mu, l.g_over_g0 = g, l.runs = 10, l.beta = b1 * mu + b0, l.lambda = std::pow(10.0, l1 * mu + l0);
    v.push_back(l);
  }
  return v;
}

TEST(LawsOfMu, RecoversTheArticlesLinesFromPowerLawsOnThem) {
  // Eqs. 10-11 of the gravity article (data/reference/published_linear_laws.csv): beta = 0.06 mu - 0.80,
  // log10 lambda = 0.20 mu - 0.43 (its lambda line read as log10 lambda, as the reference file says).
  const auto laws = lawsOfMu(onLines(kEveryG, {0.5, 0.7, 0.95}, 0.06, -0.80, 0.20, -0.43));
  ASSERT_EQ(laws.size(), 1u);
  EXPECT_TRUE(std::isnan(laws[0].g_over_g0));
  EXPECT_EQ(laws[0].mus, 3);
  EXPECT_EQ(laws[0].runs, 30);
  EXPECT_NEAR(laws[0].beta.slope, 0.06, 1e-12);
  EXPECT_NEAR(laws[0].beta.intercept, -0.8, 1e-12);
  EXPECT_NEAR(laws[0].beta.slope_se, 0.0, 1e-12);  // exact points: no scatter
  EXPECT_NEAR(laws[0].log10_lambda.slope, 0.20, 1e-12);
  EXPECT_NEAR(laws[0].log10_lambda.intercept, -0.43, 1e-12);
}

TEST(LawsOfMu, FitsEachGravityApartAndSkipsOneWithTooFewFrictions) {
  std::vector<PowerLawAtMu> all = onLines(0.1, {0.5, 0.7, 0.8, 0.95}, 0.2, -0.7, 0.05, -0.25);
  for (const PowerLawAtMu& l : onLines(10, {0.5, 0.6, 0.7}, -0.1, -0.9, 0.1, -0.1)) all.push_back(l);
  for (const PowerLawAtMu& l : onLines(1, {0.5, 0.95}, 0.5, -0.5, 0.5, -0.5)) all.push_back(l);  // two mu: no line
  for (const PowerLawAtMu& l : onLines(kEveryG, {0.5, 0.7, 0.8}, 0.06, -0.80, 0.20, -0.43)) all.push_back(l);
  const auto laws = lawsOfMu(all);
  ASSERT_EQ(laws.size(), 3u);
  EXPECT_TRUE(std::isnan(laws[0].g_over_g0));  // every g first, then increasing g
  EXPECT_DOUBLE_EQ(laws[1].g_over_g0, 0.1);
  EXPECT_DOUBLE_EQ(laws[2].g_over_g0, 10);
  EXPECT_EQ(laws[1].mus, 4);
  EXPECT_EQ(laws[1].runs, 40);
  EXPECT_NEAR(laws[1].beta.slope, 0.2, 1e-12);
  EXPECT_NEAR(laws[1].log10_lambda.intercept, -0.25, 1e-12);
  EXPECT_NEAR(laws[2].beta.slope, -0.1, 1e-12);
  EXPECT_NEAR(laws[2].beta.intercept, -0.9, 1e-12);
  EXPECT_NEAR(laws[0].beta.slope, 0.06, 1e-12);
}

TEST(LawsOfMu, GivesTheSlopesErrorFromTheScatterAboutTheLine) {
  // beta = 0.1 mu - 0.8 + (+e, -2e, +e) at mu = 0.5, 0.7, 0.9: the residuals have RSS = 6 e^2 over one
  // degree of freedom and sum (mu - mean)^2 = 0.08, so se(slope) = sqrt(6 e^2 / 0.08).
  const double e = 0.01;
  std::vector<PowerLawAtMu> v = onLines(kEveryG, {0.5, 0.7, 0.9}, 0.1, -0.8, 0, -0.2);
  v[0].beta += e, v[1].beta -= 2 * e, v[2].beta += e;
  const auto laws = lawsOfMu(v);
  ASSERT_EQ(laws.size(), 1u);
  EXPECT_NEAR(laws[0].beta.slope, 0.1, 1e-12);  // symmetric residuals leave the slope
  EXPECT_NEAR(laws[0].beta.slope_se, std::sqrt(6 * e * e / 0.08), 1e-12);
}

}  // namespace
}  // namespace gc::analysis
