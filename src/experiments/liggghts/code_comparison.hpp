// Two codes' runs of one collapse side by side (liggghts_compare): one CSV of both time series,
// one summary row per code, the largest gap between their h*(tau) and x*(tau) curves, and a picture.
#pragma once

#include <string>
#include <vector>

#include "experiments/column/collapse_observer.hpp"
#include "experiments/column/collapse_summary.hpp"

namespace gc {

struct CodeRun {
  std::string code;                     // "this_tool", "liggghts"
  std::vector<CollapseSample> samples;  // in time order
  CollapseSummary summary;
};

/// The largest |h*_b - h*_a| and |x*_b - x*_a| at b's sample times within a's time range (a
/// interpolated linearly), and where they are.
struct CurveGap {
  double h_star = 0, tau_h = 0;
  double x_star = 0, tau_x = 0;
};
CurveGap largestCurveGap(const CodeRun& a, const CodeRun& b, double h0_m, double x0_m);

/// The time from which the top near the axis stays within `tolerance_m` of its last value: when
/// the column's height has settled, whether or not trains still roll off the deposit (an end time
/// both codes' runs give, where the rest test may not see a LIGGGHTS deposit at rest).
double heightSettledTime_s(const std::vector<CollapseSample>& samples, double tolerance_m);

/// The last sample at or before t_s (the first sample when none is).
const CollapseSample& sampleAt(const std::vector<CollapseSample>& samples, double t_s);

/// comparison_timeseries.csv: "code" then the columns of timeseries.csv, every sample of both runs.
void writeComparisonTimeSeries(const std::string& path, const CodeRun& a, const CodeRun& b, double h0_m, double x0_m);

/// comparison_summary.csv: "code", the columns of summary.csv, tau_h_settled (with the tolerance
/// given, in tau = t / t_unit), t_common_s (the earlier of the two runs' last samples) and each
/// code's h_inf_over_h0_common and x_star_common there (the deposits erode as trains leave them, so
/// runs that end at different times are also compared at one time), then max_abs_dh_star, tau_max_dh, max_abs_dx_star, tau_max_dx (the same on both rows).
void writeComparisonSummary(const std::string& path, const CodeRun& a, const CodeRun& b, const CurveGap& gap,
                            double settle_tolerance_m, double t_unit_s);

/// h*(tau) and x*(tau) of both codes from comparison_timeseries.csv; false (after a warning)
/// when gnuplot cannot draw it.
bool plotComparison(const std::string& png_path, const std::string& csv, const CodeRun& a, const CodeRun& b,
                    const std::string& title);

}  // namespace gc
