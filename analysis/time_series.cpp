#include "time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "csv_columns.hpp"

namespace gc::analysis {

TimeSeries readTimeSeries(const std::string& path) {
  const std::array<std::string, 3> names = {"tau", "dh_star", "I"};
  TimeSeries t;
  for (const auto& row : readColumns<3>(path, names, {true, true, true})) {
    t.tau.push_back(toNumber(row.fields[0], path, row.line, "tau"));
    t.dh_star.push_back(toNumber(row.fields[1], path, row.line, "dh_star"));
    // An empty I is a value the run could not define (before the front moved), not an error.
    t.I.push_back(row.fields[2].empty() ? std::numeric_limits<double>::quiet_NaN()
                                        : toNumber(row.fields[2], path, row.line, "I"));
  }
  return t;
}

double freeFallUntil(const TimeSeries& t, double tolerance) {
  double until = 0;
  for (std::size_t i = 0; i < t.tau.size(); ++i) {
    if (std::fabs(t.dh_star[i] - t.tau[i] * t.tau[i]) > tolerance) break;
    until = t.tau[i];
  }
  return until;
}

double finalInertialNumber(const TimeSeries& t, double fraction) {
  std::vector<double> defined;
  for (double v : t.I)
    if (std::isfinite(v)) defined.push_back(v);
  if (defined.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(fraction * defined.size()));
  std::vector<double> tail(defined.end() - keep, defined.end());
  std::nth_element(tail.begin(), tail.begin() + tail.size() / 2, tail.end());
  return tail[tail.size() / 2];
}

}  // namespace gc::analysis
