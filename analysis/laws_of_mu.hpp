// The gravity article's Eqs. 10-11: the exponent beta and log10 of the prefactor lambda of
// h_inf/h0 = lambda a^beta as straight lines in the friction coefficient mu. The article fits them
// through its per-mu power laws; over a grid of mu and g the same lines can be drawn at each g
// (through the power laws of the grid's (mu, g) cells), which shows whether the friction law
// itself moves with gravity.
#pragma once

#include <cmath>
#include <vector>

#include "power_law_fit.hpp"

namespace gc::analysis {

/// One power law of h_inf/h0 at a friction coefficient: fitted over every g of the runs
/// (g_over_g0 NaN) or at one g.
struct PowerLawAtMu {
  double mu = 0;                    // dimensionless
  double g_over_g0 = std::nan("");  // dimensionless; NaN: the runs of every g
  int runs = 0;                     // the runs fitted
  double beta = 0, beta_se = 0, lambda = 0;  // all dimensionless
};

/// beta(mu) and log10 lambda(mu) through the power laws of one g (or of every g).
struct LawsOfMu {
  double g_over_g0 = std::nan("");  // NaN: every g
  int runs = 0;                     // the runs behind the power laws
  int mus = 0;                      // how many values of mu
  LineFit beta, log10_lambda;
};

/// Groups the laws by g (the every-g laws apart) and fits the two lines where a group has three or
/// more values of mu (two make a line with no error); the every-g group first, then increasing g.
std::vector<LawsOfMu> lawsOfMu(const std::vector<PowerLawAtMu>& laws);

}  // namespace gc::analysis
