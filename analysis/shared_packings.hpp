// Runs that share a packing. In the gravity article's design one packing per column is collapsed at
// every mu and every g (thesis Table 4.1), so the runs of a column are not independent: a packing
// that happens to leave a high deposit does so at every mu. A fit that counts each run as one
// independent point then shrinks its standard error by about sqrt(runs per packing). The packing is
// the unit of independent scatter: where runs share one, the power laws are fitted through one point
// per packing (the mean of ln y over its runs, the quantity a log-log fit works in), with n - 2
// degrees of freedom for n packings. With a regressor (a) that is the same for every run of a
// packing and every packing collapsed at the same set of mu and g, that fit's exponent is the
// pooled fit's to round-off, and its error is the exact one of a model with a random effect per
// packing (the balanced one-way case; Searle, Casella & McCulloch, Variance Components, 1992, ch. 3).
#pragma once

#include <string>
#include <vector>

#include "summary_table.hpp"

namespace gc::analysis {

/// The packing a run was collapsed from: the summary file, the grain kind and the run's name
/// without its friction and gravity tokens ("a2.58_p2_mu0.7_g0.1" -> "a2.58_p2"). A row without a
/// run name is a packing of its own.
std::string packingOfRun(const RunResult& r);

struct PackingPoints {
  std::vector<double> a, y;  // one point per packing: its mean a and exp(mean ln y)
  int runs = 0;              // the runs behind them
  bool shared = false;       // some packing holds more than one run
};

/// One point per packing of `runs`, in the order the packings first appear; NaN values are left
/// out. A packing with a value <= 0 (no logarithm) keeps that value as its point, so that the fit
/// refuses it with its usual message.
PackingPoints pointsPerPacking(const std::vector<const RunResult*>& runs, double RunResult::*field);

}  // namespace gc::analysis
