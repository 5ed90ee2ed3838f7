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
  // The break against one power law y = c a^p through all points (fitted in the same log space):
  // the two laws are not nested, so they are compared by the corrected Akaike information
  // criterion, AICc = n ln(RSS / n) + 2K + 2K(K + 1) / (n - K - 1), K the fitted parameters plus
  // the residual variance (one law 3; two regimes 3 with a unit lower law, 4 with a linear one).
  // The break is supported when the two regimes lower AICc by more than 2 (Burnham & Anderson,
  // Model Selection and Multimodel Inference, 2002: below 2 the simpler law is as well supported).
  double single_beta = 0, single_beta_se = 0;  // the one power law's exponent p
  double delta_aicc = 0;                       // AICc(one law) - AICc(two regimes)
  bool break_supported = false;                // delta_aicc > kBreakDeltaAicc
};

/// The AICc gain a break must bring to be reported (RegimeFit's comment).
inline constexpr double kBreakDeltaAicc = 2.0;

/// Fits the continuous two-regime law in log space: for a trial break a_c the model is linear in
/// its other parameters (a hinge at ln a_c), so a_c is found by a fine scan over the data's range
/// and the rest by least squares. Needs at least 2 points on each side of the break (3 points
/// above it); throws FitError otherwise. `bootstrap` residual resamples (fixed seed) give the
/// break's standard error.
RegimeFit fitTwoRegimes(const std::vector<double>& a, const std::vector<double>& y, LowerRegime lower,
                        const std::string& what, int bootstrap = 200);

}  // namespace gc::analysis
