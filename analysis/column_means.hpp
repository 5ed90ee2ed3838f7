// The runs of one column over its packings ([study] packings = K: runs <column>_p1_... to _pK_...,
// output_schema.hpp columnOfRun), averaged: the mean of each quantity and its standard error from
// the scatter between packings, the error bar the scaling fits weigh the column by.
#pragma once

#include <string>
#include <vector>

#include "summary_table.hpp"

namespace gc::analysis {

struct ColumnMean {
  std::string source, column, shape;  // column: the run name without its packing token
  double mu = 0, g_over_g0 = 0;
  int n = 0;        // packings
  double a = 0;     // mean aspect ratio of its packings
  double y = 0;     // mean of the quantity
  double sd = 0;    // between packings (n - 1 in the denominator; 0 for n = 1)
  double se = 0;    // sd / sqrt(n)
};

/// The means of runs->*field per column (same summary file, grain kind, column name, mu and g), in
/// the order the columns first appear; NaN values are left out.
std::vector<ColumnMean> columnMeans(const std::vector<const RunResult*>& runs, double RunResult::*field);

/// True when some column has more than one packing among `runs`.
bool hasSeveralPackings(const std::vector<RunResult>& runs);

}  // namespace gc::analysis
