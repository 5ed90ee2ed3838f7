// What the analysis reads from one run's timeseries.csv: the free-fall phase, the flow's
// inertial number and the kinetic energy's peak (PRE article Figs. 3-4).
#pragma once

#include <string>
#include <vector>

namespace gc::analysis {

struct TimeSeries {
  std::vector<double> tau, dh_star, I;  // I is NaN where the run left it empty (undefined)
  std::vector<double> Ek_star;           // NaN throughout when the file has no Ek_star column
};

TimeSeries readTimeSeries(const std::string& path);

/// The largest tau up to which |dh* - tau^2| <= tolerance holds at every sample from tau = 0 on:
/// how long the top of the column falls freely (gravity article Fig. 3, dh* = 1 - h*).
double freeFallUntil(const TimeSeries& t, double tolerance);

/// The median of I over the last `fraction` of the samples where I is defined (NaN if none).
double finalInertialNumber(const TimeSeries& t, double fraction = 0.1);

/// The median of I over the samples with tau_lo < tau < tau_hi where I is defined (NaN if none):
/// the PRE article's plateau ("I reaches a value close to 0.02 for all cases" after tau = 1).
double inertialNumberBetween(const TimeSeries& t, double tau_lo, double tau_hi);

/// The largest Ek* of the run and the first tau at which it is reached (NaN, NaN without Ek*):
/// the PRE article's Fig. 3 ("the shorter grains gain more kinetic energy").
struct KineticPeak {
  double Ek_star, tau;
};
KineticPeak kineticPeak(const TimeSeries& t);

/// The first tau after the peak of Ek* at which Ek* has fallen to `fraction` of that peak: where the
/// flow is over for a plot's time axis (NaN without Ek*, or when Ek* never falls that far).
double kineticEnergyFallenBy(const TimeSeries& t, double fraction);

/// Where a plot of several runs' time series ends: at the tau at which the last of them has Ek*
/// fallen to `fraction` of its peak (kineticEnergyFallenBy), so that one long creeping run does not
/// squeeze the others into the left of the plot. Fed each series as it is read.
class TimeAxisEnd {
 public:
  explicit TimeAxisEnd(double fraction) : fraction_(fraction) {}
  void add(const TimeSeries& t);
  /// NaN when a series never falls that far or has no Ek*, when there are none, or when the cut
  /// would not shorten the axis.
  double tau() const;

 private:
  double fraction_;
  double end_ = -1, last_ = -1;
  bool uncut_ = false;
};

}  // namespace gc::analysis
