#include "flank_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "csv_columns.hpp"
#include "power_law_fit.hpp"

namespace gc::analysis {

GrainCentres readGrainCentres(const std::string& path) {
  GrainCentres g;
  for (const auto& row : readColumns<2>(path, {"x_m", "y_m"}, {true, true})) {
    g.x_m.push_back(toNumber(row.fields[0], path, row.line, "x_m"));
    g.y_m.push_back(toNumber(row.fields[1], path, row.line, "y_m"));
  }
  return g;
}

double FlankAngles::mean_deg() const {
  double sum = 0;
  int n = 0;
  for (double a : {left_deg, right_deg})
    if (std::isfinite(a)) sum += a, ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

}  // namespace

FlankAngles flankAngles(const GrainCentres& g, double bin_m, double lower, double upper) {
  FlankAngles f;
  f.left_deg = f.right_deg = kNaN;
  if (g.x_m.empty() || !(bin_m > 0)) return f;
  const auto [lo_it, hi_it] = std::minmax_element(g.x_m.begin(), g.x_m.end());
  const double x_lo = *lo_it;
  const int bins = static_cast<int>((*hi_it - x_lo) / bin_m) + 1;
  std::vector<double> top(bins, -1.0);  // -1: an empty bin (a centre is never below the floor)
  for (std::size_t i = 0; i < g.x_m.size(); ++i) {
    double& t = top[static_cast<int>((g.x_m[i] - x_lo) / bin_m)];
    t = std::max(t, g.y_m[i]);
  }
  const int peak = static_cast<int>(std::max_element(top.begin(), top.end()) - top.begin());
  f.peak_m = top[peak];
  for (int side : {-1, +1}) {
    // The foot: the first bin outwards that is empty or below `lower`; the flank's top: the last
    // bin before it that reaches `upper` (a dip of a rough plateau does not start the flank).
    int foot = peak + side;
    while (foot >= 0 && foot < bins && top[foot] >= lower * f.peak_m) foot += side;
    int start = peak;
    for (int k = peak; k != foot; k += side)
      if (top[k] >= upper * f.peak_m) start = k;
    std::vector<double> x, y;
    for (int k = start + side; k != foot; k += side) {
      x.push_back(x_lo + (k + 0.5) * bin_m);
      y.push_back(top[k]);
    }
    // The least-squares line through the flank's bins (fitLine needs the kMinBins = 3 points).
    const int n = static_cast<int>(x.size());
    const double angle =
        n >= FlankAngles::kMinBins ? std::atan(std::fabs(fitLine(x, y, "flank").slope)) * 180.0 / kPi : kNaN;
    (side < 0 ? f.left_deg : f.right_deg) = angle;
    (side < 0 ? f.left_bins : f.right_bins) = n;
  }
  return f;
}

}  // namespace gc::analysis
