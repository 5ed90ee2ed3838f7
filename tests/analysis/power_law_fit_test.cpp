// Power-law and two-regime fits on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "power_law_fit.hpp"
#include "regime_fit.hpp"

namespace gc::analysis {
namespace {

// y = lambda a^beta with log-normal noise of standard deviation sigma, a log-spaced in [1.5, 22].
void synthetic(double lambda, double beta, double sigma, int n, std::mt19937_64& rng, std::vector<double>& a,
               std::vector<double>& y) {
  std::normal_distribution<double> noise(0.0, sigma);
  a.clear();
  y.clear();
  for (int i = 0; i < n; ++i) {
    const double ai = 1.5 * std::pow(22.0 / 1.5, static_cast<double>(i) / (n - 1));
    a.push_back(ai);
    y.push_back(lambda * std::pow(ai, beta) * std::exp(noise(rng)));
  }
}

TEST(PowerLawFit, ExactDataGiveExactParameters) {
  std::mt19937_64 rng(1);
  std::vector<double> a, y;
  synthetic(0.55, -0.80, 0.0, 10, rng, a, y);
  const PowerLawFit f = fitPowerLaw(a, y, "exact");
  EXPECT_NEAR(f.beta, -0.80, 1e-12);
  EXPECT_NEAR(f.lambda, 0.55, 1e-12);
  EXPECT_NEAR(f.beta_se, 0.0, 1e-10);
}

TEST(PowerLawFit, NoisyDataFallInsideTheIntervalWithNominalCoverage) {
  std::mt19937_64 rng(2);
  std::vector<double> a, y;
  const int draws = 4000;
  int beta_in = 0, lambda_in = 0;
  for (int k = 0; k < draws; ++k) {
    synthetic(0.55, -0.80, 0.08, 11, rng, a, y);
    const PowerLawFit f = fitPowerLaw(a, y, "noisy");
    beta_in += (f.beta_lo <= -0.80 && -0.80 <= f.beta_hi) ? 1 : 0;
    lambda_in += (f.lambda_lo <= 0.55 && 0.55 <= f.lambda_hi) ? 1 : 0;
  }
  // 95% intervals: the binomial standard deviation of the coverage over 4000 draws is 0.0034.
  EXPECT_NEAR(static_cast<double>(beta_in) / draws, 0.95, 0.015);
  EXPECT_NEAR(static_cast<double>(lambda_in) / draws, 0.95, 0.015);
}

TEST(PowerLawFit, TheRangeOfASelectsThePoints) {
  std::vector<double> a = {0.5, 1, 2, 4, 8}, y = {1, 1, 0.5, 0.25, 0.125};
  const PowerLawFit f = fitPowerLaw(a, y, "range", 2, 8);
  EXPECT_EQ(f.n, 3);
  EXPECT_NEAR(f.beta, -1.0, 1e-12);
}

TEST(PowerLawFit, TooFewPointsAndNonPositiveValuesAreRefused) {
  try {
    fitPowerLaw({1, 2}, {1, 2}, "x_star [mu=0.50]");
    FAIL();
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("x_star [mu=0.50]: 2 points"), std::string::npos) << e.what();
  }
  try {
    fitPowerLaw({1, 2, 3}, {1, 0, 2}, "h_inf_over_h0 [all]");
    FAIL();
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("<= 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fitPowerLaw({2, 2, 2}, {1, 2, 3}, "same a"), FitError);
}

TEST(RegimeFit, RecoversTheBreakOfSyntheticHeightData) {
  // h_inf / h0 = 1 below a_c = 1.7, then (a / a_c)^-0.7, with 2% noise.
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> a, y;
  for (int i = 0; i < 30; ++i) {
    const double ai = 0.4 * std::pow(20.0 / 0.4, i / 29.0);
    a.push_back(ai);
    y.push_back((ai < 1.7 ? 1.0 : std::pow(ai / 1.7, -0.7)) * std::exp(noise(rng)));
  }
  const RegimeFit f = fitTwoRegimes(a, y, LowerRegime::Unity, "h");
  EXPECT_TRUE(f.break_supported) << "delta AICc " << f.delta_aicc;
  EXPECT_NEAR(f.break_a, 1.7, 3 * f.break_a_se + 0.05) << "+- " << f.break_a_se;
  EXPECT_LT(f.break_a_se, 0.3);
  EXPECT_NEAR(f.beta, -0.7, 3 * f.beta_se);
}

TEST(RegimeFit, RecoversTheBreakOfSyntheticRunOutData) {
  // x* = 1.2 a below a_c = 2.5, then continuous with 1.2 a_c (a / a_c)^(2/3).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> a, y;
  for (int i = 0; i < 30; ++i) {
    const double ai = 0.4 * std::pow(20.0 / 0.4, i / 29.0);
    a.push_back(ai);
    y.push_back((ai < 2.5 ? 1.2 * ai : 1.2 * 2.5 * std::pow(ai / 2.5, 2.0 / 3.0)) * std::exp(noise(rng)));
  }
  const RegimeFit f = fitTwoRegimes(a, y, LowerRegime::Linear, "x");
  EXPECT_TRUE(f.break_supported) << "delta AICc " << f.delta_aicc;
  EXPECT_NEAR(f.break_a, 2.5, 3 * f.break_a_se + 0.05) << "+- " << f.break_a_se;
  EXPECT_NEAR(f.lower_coefficient, 1.2, 0.05);
  EXPECT_NEAR(f.beta, 2.0 / 3.0, 3 * f.beta_se);
}

TEST(RegimeFit, OnePowerLawWithNoiseHasNoBreak) {
  // 24 points of x* = 1.5 a^0.7 with 3% noise, a in [1.5, 22.5]: the case that reported a break
  // at a = 1.75 (2 below, 22 above) before the break had to beat one power law. Over 20 noise
  // draws a break may pass the AICc test by chance, as a test of its kind does: at most 4 of 20.
  int breaks = 0;
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(100 + seed);
    std::normal_distribution<double> noise(0.0, 0.03);
    std::vector<double> a, y;
    for (int i = 0; i < 24; ++i) {
      const double ai = 1.5 * std::pow(15.0, i / 23.0);
      a.push_back(ai);
      y.push_back(1.5 * std::pow(ai, 0.7) * std::exp(noise(rng)));
    }
    const RegimeFit f = fitTwoRegimes(a, y, LowerRegime::Linear, "x", 0);
    EXPECT_NEAR(f.single_beta, 0.7, 4 * f.single_beta_se) << seed;
    if (f.break_supported) ++breaks;
    if (seed == 4) EXPECT_FALSE(f.break_supported) << "the draw that once reported a break: delta AICc " << f.delta_aicc;
  }
  EXPECT_LE(breaks, 4);
  // The same for h_inf / h0 = 0.9 a^-0.8 (all points above the unit regime's reach).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::vector<double> a, y;
  for (int i = 0; i < 24; ++i) {
    const double ai = 1.5 * std::pow(15.0, i / 23.0);
    a.push_back(ai);
    y.push_back(0.9 * std::pow(ai, -0.8) * std::exp(noise(rng)));
  }
  EXPECT_FALSE(fitTwoRegimes(a, y, LowerRegime::Unity, "h", 0).break_supported);
}

TEST(RegimeFit, TooFewPointsAreRefused) {
  EXPECT_THROW(fitTwoRegimes({1, 2, 3, 4}, {1, 1, 0.5, 0.3}, LowerRegime::Unity, "h"), FitError);
}

}  // namespace
}  // namespace gc::analysis
