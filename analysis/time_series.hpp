// What the analysis reads from one run's timeseries.csv: the free-fall phase and the flow's
// inertial number.
#pragma once

#include <string>
#include <vector>

namespace gc::analysis {

struct TimeSeries {
  std::vector<double> tau, dh_star, I;  // I is NaN where the run left it empty (undefined)
};

TimeSeries readTimeSeries(const std::string& path);

/// The largest tau up to which |dh* - tau^2| <= tolerance holds at every sample from tau = 0 on:
/// how long the top of the column falls freely (gravity article Fig. 3, dh* = 1 - h*).
double freeFallUntil(const TimeSeries& t, double tolerance);

/// The median of I over the last `fraction` of the samples where I is defined (NaN if none).
double finalInertialNumber(const TimeSeries& t, double fraction = 0.1);

}  // namespace gc::analysis
