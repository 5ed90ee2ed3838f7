// The runs of one or more summary.csv files (from collapse, gravity_study or the shape study).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace gc::analysis {

struct RunResult {
  std::string source;      // the summary file
  std::string run;         // the run's name ("" for a collapse summary)
  unsigned line = 0;       // its line in the summary file
  std::string shape;
  double a = 0, mu = 0, g_over_g0 = 0;
  double h_inf_over_h0 = 0, h_inf_over_x0 = 0, x_star = 0;
  // The extent of the deposit over the half-width, x_inf / x0 = 1 + x*: the PRE's r_inf / r0 (Eq. 1),
  // whose exponent is its p_k (Table I).
  double x_inf_over_x0 = 0;
  // x* of the main contact cluster (trains touching the deposit included), NaN where the summary
  // has no such column (runs of versions before the deposit was told from the rollers).
  double x_star_cluster = std::numeric_limits<double>::quiet_NaN();
  // The run-out where the deposit's continuous thickness falls below one diameter, as x* and as
  // x_inf / x0; NaN where the summary has no such column (runs of versions before it was measured).
  double x_star_thickness = std::numeric_limits<double>::quiet_NaN();
  double x_inf_thickness_over_x0 = std::numeric_limits<double>::quiet_NaN();
  bool at_rest = true;
  double d_m = std::numeric_limits<double>::quiet_NaN();  // the mean grain diameter, NaN where not given
  std::string timeseries;  // its timeseries.csv, when that file exists
  std::string final_grains;  // its snapshots/grains_final.csv (the deposit), when that file exists
  // The deposit's flank angles (flank_angle.hpp), NaN unless scaling measured them.
  double flank_deg = std::numeric_limits<double>::quiet_NaN();
  double flank_left_deg = std::numeric_limits<double>::quiet_NaN();
  double flank_right_deg = std::numeric_limits<double>::quiet_NaN();
};

/// Reads every row; throws CsvError naming file, line and column on a bad field.
std::vector<RunResult> readSummaries(const std::vector<std::string>& files);

}  // namespace gc::analysis
