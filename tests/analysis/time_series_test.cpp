// What `scaling` reads from a run's time series: the free fall, the inertial number's plateau and
// final value, the kinetic energy's peak.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "support/temp_files.hpp"
#include "time_series.hpp"

namespace gc::analysis {
namespace {

// tau = 0, 0.1, ..., 5 (tau = 0.1 k, written to 17 digits); dh* = tau^2 up to tau = 0.5, then 0.25 + 0.1 (tau - 0.5); Ek* a bump
// peaking at tau = 0.7; I = 0.02 + 0.5 exp(-5 tau), empty at tau = 0.
std::string writeSeries(bool with_ek) {
  std::ostringstream s;
  s.precision(17);
  s << "tau,dh_star,I" << (with_ek ? ",Ek_star" : "") << "\n";
  for (int k = 0; k <= 50; ++k) {
    const double tau = 0.1 * k;
    s << tau << "," << (tau <= 0.5 ? tau * tau : 0.25 + 0.1 * (tau - 0.5)) << ",";
    if (k > 0) s << 0.02 + 0.5 * std::exp(-5 * tau);
    if (with_ek) s << "," << 0.25 * std::exp(-std::pow((tau - 0.7) / 0.3, 2));
    s << "\n";
  }
  return test::writeFile(test::tempDir() + "/timeseries.csv", s.str());
}

TEST(TimeSeries, FindsTheFreeFallThePlateauOfIAndTheKineticPeak) {
  const TimeSeries t = readTimeSeries(writeSeries(true));
  EXPECT_NEAR(freeFallUntil(t, 0.01), 0.5, 1e-12) << "at tau = 0.6 dh* is 0.26, 0.1 below tau^2";
  // Median over 1 < tau < 3 (tau = 1.1 ... 2.9): the value at tau = 2.0.
  EXPECT_NEAR(inertialNumberBetween(t, 1.0, 3.0), 0.02 + 0.5 * std::exp(-10.0), 1e-12);
  EXPECT_NEAR(finalInertialNumber(t), 0.02 + 0.5 * std::exp(-5 * 4.8), 1e-12) << "median of the last 10% (tau 4.6-5)";
  const KineticPeak p = kineticPeak(t);
  EXPECT_NEAR(p.Ek_star, 0.25, 1e-12);
  EXPECT_NEAR(p.tau, 0.7, 1e-12);
}

TEST(TimeSeries, AnOlderRunWithoutEkHasNoPeak) {
  const TimeSeries t = readTimeSeries(writeSeries(false));
  EXPECT_TRUE(std::isnan(kineticPeak(t).Ek_star));
  EXPECT_TRUE(std::isnan(inertialNumberBetween(t, 6.0, 7.0))) << "no samples in the interval";
}

// The bump 0.25 exp(-((tau - 0.7) / 0.3)^2) falls to 1% of its peak where (tau - 0.7) / 0.3 =
// sqrt(ln 100) = 2.146, at tau = 1.344: the first sample at or past it is tau = 1.4.
TEST(TimeSeries, FindsWhereTheKineticEnergyHasFallenToAFractionOfItsPeak) {
  const TimeSeries t = readTimeSeries(writeSeries(true));
  EXPECT_NEAR(kineticEnergyFallenBy(t, 0.01), 1.4, 1e-12);
  EXPECT_NEAR(kineticEnergyFallenBy(t, 0.5), 1.0, 1e-12) << "half the peak at tau = 0.95: the sample tau = 1.0";
  EXPECT_TRUE(std::isnan(kineticEnergyFallenBy(t, 1e-300))) << "never that low within tau 5";
  EXPECT_TRUE(std::isnan(kineticEnergyFallenBy(readTimeSeries(writeSeries(false)), 0.01))) << "no Ek*";
}

}  // namespace
}  // namespace gc::analysis
