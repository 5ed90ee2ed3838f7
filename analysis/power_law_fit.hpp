// Least-squares fits: a straight line with standard errors, and the power law y = lambda a^beta
// fitted as the line ln y = ln lambda + beta ln a, with standard errors and 95% intervals
// (Student t with n - 2 degrees of freedom).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gc::analysis {

class FitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LineFit {
  int n = 0;
  double slope = 0, slope_se = 0, intercept = 0, intercept_se = 0;
  double residual_sd = 0;  // sqrt(RSS / (n - 2))
  double rss = 0;
};

/// y = intercept + slope x. Needs 3 points or more (2 parameters, and one degree of freedom for
/// the uncertainty); throws FitError naming `what` otherwise.
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y, const std::string& what);

struct PowerLawFit {
  int n = 0;
  double a_min = 0, a_max = 0;
  double beta = 0, beta_se = 0, beta_lo = 0, beta_hi = 0;              // 95% interval
  double lambda = 0, lambda_se = 0, lambda_lo = 0, lambda_hi = 0;      // lambda_se by the delta method
  double rss_log = 0;
};

/// y = lambda a^beta over the points with a_min <= a <= a_max. Refuses values <= 0 (no logarithm)
/// and fewer than 3 points, with a FitError naming `what`.
PowerLawFit fitPowerLaw(const std::vector<double>& a, const std::vector<double>& y, const std::string& what,
                        double a_min = 0, double a_max = 1e300);

/// The same through points with known errors: se_y[i] is the standard error of y[i] (a column's mean
/// over its packings: the packings' sd / sqrt(n)); ln y is weighted by (y / se_y)^2. The standard
/// errors are those of the weights, scaled up by sqrt(chi^2 / (n - 2)) when the points scatter more
/// about the law than their errors say (never down). Throws FitError for se_y <= 0.
PowerLawFit fitPowerLawWeighted(const std::vector<double>& a, const std::vector<double>& y,
                                const std::vector<double>& se_y, const std::string& what, double a_min = 0,
                                double a_max = 1e300);

/// The two-sided 95% quantile of Student's t with `dof` degrees of freedom.
double t95(int dof);

/// The two-sided p-value of a difference of `t` standard errors under Student's t with `dof`
/// degrees of freedom (dof >= 1).
double twoSidedP(double t, int dof);

}  // namespace gc::analysis
