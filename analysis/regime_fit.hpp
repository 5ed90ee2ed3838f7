// The two regimes of the deposit: below a break a_c the column barely collapses (h_inf = h0, or a
// run-out proportional to a), above it the power law lambda a^beta (thesis Tables 2.2-2.3).
#pragma once

#include <vector>

#include "power_law_fit.hpp"

namespace gc::analysis {

enum class LowerRegime {
  Unity,   // y = 1 below the break (h_inf / h0 = 1)
  Linear,  // y = c a below the break (x* = c a)
};

struct RegimeFit {
  double break_a = 0, break_a_se = 0;  // se: standard deviation over residual-bootstrap refits
  double lower_coefficient = 1;        // c of the Linear regime (1 for Unity)
  double beta = 0, beta_se = 0;        // exponent above the break (se at the fitted break)
  double lambda = 0;                   // prefactor above the break, from continuity at a_c
  int n_lower = 0, n_upper = 0;
  double rss_log = 0;
};

/// Fits the continuous two-regime law in log space: for a trial break a_c the model is linear in
/// its other parameters (a hinge at ln a_c), so a_c is found by a fine scan over the data's range
/// and the rest by least squares. Needs at least 2 points on each side of the break (3 points
/// above it); throws FitError otherwise. `bootstrap` residual resamples (fixed seed) give the
/// break's standard error.
RegimeFit fitTwoRegimes(const std::vector<double>& a, const std::vector<double>& y, LowerRegime lower,
                        const std::string& what, int bootstrap = 200);

}  // namespace gc::analysis
