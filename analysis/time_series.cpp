#include "time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "csv_columns.hpp"

namespace gc::analysis {

TimeSeries readTimeSeries(const std::string& path) {
  const std::array<std::string, 4> names = {"tau", "dh_star", "I", "Ek_star"};
  TimeSeries t;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : readColumns<4>(path, names, {true, true, true, false})) {
    t.tau.push_back(toNumber(row.fields[0], path, row.line, "tau"));
    t.dh_star.push_back(toNumber(row.fields[1], path, row.line, "dh_star"));
    // An empty I is a value the run could not define (before the front moved), not an error.
    t.I.push_back(row.fields[2].empty() ? kNaN : toNumber(row.fields[2], path, row.line, "I"));
    t.Ek_star.push_back(row.fields[3].empty() ? kNaN : toNumber(row.fields[3], path, row.line, "Ek_star"));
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

namespace {
// The upper median (the element at size / 2 once ordered); NaN for no values.
double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

double finalInertialNumber(const TimeSeries& t, double fraction) {
  std::vector<double> defined;
  for (double v : t.I)
    if (std::isfinite(v)) defined.push_back(v);
  if (defined.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(fraction * defined.size()));
  return median(std::vector<double>(defined.end() - keep, defined.end()));
}

double inertialNumberBetween(const TimeSeries& t, double tau_lo, double tau_hi) {
  std::vector<double> inside;
  for (std::size_t i = 0; i < t.tau.size(); ++i)
    if (t.tau[i] > tau_lo && t.tau[i] < tau_hi && std::isfinite(t.I[i])) inside.push_back(t.I[i]);
  return median(inside);
}

KineticPeak kineticPeak(const TimeSeries& t) {
  KineticPeak p{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  for (std::size_t i = 0; i < t.tau.size(); ++i)
    if (std::isfinite(t.Ek_star[i]) && !(t.Ek_star[i] <= p.Ek_star)) p = {t.Ek_star[i], t.tau[i]};
  return p;
}

double kineticEnergyFallenBy(const TimeSeries& t, double fraction) {
  const KineticPeak peak = kineticPeak(t);
  if (!std::isfinite(peak.Ek_star)) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < t.tau.size(); ++i)
    if (t.tau[i] > peak.tau && t.Ek_star[i] <= fraction * peak.Ek_star) return t.tau[i];
  return std::numeric_limits<double>::quiet_NaN();
}

void TimeAxisEnd::add(const TimeSeries& t) {
  const double fallen = kineticEnergyFallenBy(t, fraction_);
  if (!std::isfinite(fallen)) uncut_ = true;
  else end_ = std::max(end_, fallen);
  if (!t.tau.empty()) last_ = std::max(last_, t.tau.back());
}

double TimeAxisEnd::tau() const {
  return !uncut_ && end_ > 0 && end_ < last_ ? end_ : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gc::analysis
