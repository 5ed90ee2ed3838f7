// The pictures of `scaling`, drawn by gnuplot from the CSV tables it writes.
#pragma once

#include <string>
#include <vector>

#include "summary_table.hpp"

namespace gc::analysis {

/// `quantity` of every run against a, log-log, one point style per value of `group_column`
/// (a column of points.csv), with the fitted power law of group "all" when there is one.
void plotScaling(const std::string& png, const std::string& points_csv, const std::string& quantity,
                 const std::string& ylabel, double lambda, double beta);

/// One curve per run of `column` against tau, from each run's timeseries.csv (at most 8 runs).
void plotTimeSeries(const std::string& png, const std::vector<RunResult>& runs,
                    const std::vector<std::string>& columns, const std::string& ylabel, bool log_y,
                    bool free_fall);

/// h_inf/h0 against g/g0, one curve per column (fixed a): the gravity article's Fig. 6.
void plotHeightAgainstGravity(const std::string& png, const std::string& points_csv);

}  // namespace gc::analysis
