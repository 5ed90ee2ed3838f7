#include "power_law_fit.hpp"

#include <Eigen/Dense>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gc::analysis {

double t95(int dof) {
  boost::math::students_t dist(dof);
  return boost::math::quantile(dist, 0.975);
}

double twoSidedP(double t, int dof) {
  boost::math::students_t dist(dof);
  return 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y, const std::string& what) {
  const int n = static_cast<int>(x.size());
  if (n < 3)
    throw FitError(what + ": " + std::to_string(n) +
                   " points; a line has 2 parameters and needs at least 3 points for an uncertainty");
  Eigen::MatrixXd X(n, 2);
  Eigen::VectorXd Y(n);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = x[i];
    Y(i) = y[i];
  }
  double spread = 0;
  for (double v : x) spread = std::max(spread, std::fabs(v - x.front()));
  if (spread == 0) throw FitError(what + ": all points have the same abscissa; no slope can be fitted");
  const Eigen::MatrixXd xtx = X.transpose() * X;
  const Eigen::Vector2d coef = X.colPivHouseholderQr().solve(Y);
  const Eigen::VectorXd res = Y - X * coef;
  LineFit f;
  f.n = n;
  f.intercept = coef(0);
  f.slope = coef(1);
  f.rss = res.squaredNorm();
  const double s2 = f.rss / (n - 2);
  const Eigen::Matrix2d cov = s2 * xtx.inverse();
  f.intercept_se = std::sqrt(cov(0, 0));
  f.slope_se = std::sqrt(cov(1, 1));
  f.residual_sd = std::sqrt(s2);
  return f;
}

PowerLawFit fitPowerLaw(const std::vector<double>& a, const std::vector<double>& y, const std::string& what,
                        double a_min, double a_max) {
  std::vector<double> la, ly;
  PowerLawFit p;
  p.a_min = 1e300;
  p.a_max = -1e300;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < a_min || a[i] > a_max) continue;
    if (a[i] <= 0 || y[i] <= 0) {
      std::ostringstream s;
      s << what << ": a = " << a[i] << ", value = " << y[i] << " is <= 0, which a log-log fit cannot take";
      throw FitError(s.str());
    }
    la.push_back(std::log(a[i]));
    ly.push_back(std::log(y[i]));
    p.a_min = std::min(p.a_min, a[i]);
    p.a_max = std::max(p.a_max, a[i]);
  }
  const LineFit f = fitLine(la, ly, what);
  const double t = t95(f.n - 2);
  p.n = f.n;
  p.beta = f.slope;
  p.beta_se = f.slope_se;
  p.beta_lo = f.slope - t * f.slope_se;
  p.beta_hi = f.slope + t * f.slope_se;
  p.lambda = std::exp(f.intercept);
  p.lambda_se = p.lambda * f.intercept_se;
  p.lambda_lo = std::exp(f.intercept - t * f.intercept_se);
  p.lambda_hi = std::exp(f.intercept + t * f.intercept_se);
  p.rss_log = f.rss;
  return p;
}

PowerLawFit fitPowerLawWeighted(const std::vector<double>& a, const std::vector<double>& y,
                                const std::vector<double>& se_y, const std::string& what, double a_min, double a_max) {
  std::vector<double> la, ly, w;
  PowerLawFit p;
  p.a_min = 1e300;
  p.a_max = -1e300;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < a_min || a[i] > a_max) continue;
    if (a[i] <= 0 || y[i] <= 0 || !(se_y[i] > 0)) {
      std::ostringstream s;
      s << what << ": a = " << a[i] << ", value = " << y[i] << " +- " << se_y[i]
        << ": a weighted log-log fit needs positive values and errors";
      throw FitError(s.str());
    }
    la.push_back(std::log(a[i]));
    ly.push_back(std::log(y[i]));
    const double sigma = se_y[i] / y[i];  // the error of ln y
    w.push_back(1 / (sigma * sigma));
    p.a_min = std::min(p.a_min, a[i]);
    p.a_max = std::max(p.a_max, a[i]);
  }
  const int n = static_cast<int>(la.size());
  if (n < 3) throw FitError(what + ": " + std::to_string(n) + " points; a power law needs at least 3");
  Eigen::MatrixXd X(n, 2);
  Eigen::VectorXd Y(n), W(n);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = la[i];
    Y(i) = ly[i];
    W(i) = w[i];
  }
  const Eigen::Matrix2d xtwx = X.transpose() * W.asDiagonal() * X;
  if (std::fabs(xtwx.determinant()) < 1e-300) throw FitError(what + ": all points have the same a");
  const Eigen::Vector2d coef = xtwx.ldlt().solve(X.transpose() * W.asDiagonal() * Y);
  const Eigen::VectorXd res = Y - X * coef;
  double chi2 = 0;
  for (int i = 0; i < n; ++i) chi2 += W(i) * res(i) * res(i);
  const double scale = std::max(1.0, chi2 / (n - 2));
  const Eigen::Matrix2d cov = scale * xtwx.inverse();
  const double t = t95(n - 2);
  p.n = n;
  p.beta = coef(1);
  p.beta_se = std::sqrt(cov(1, 1));
  p.beta_lo = p.beta - t * p.beta_se;
  p.beta_hi = p.beta + t * p.beta_se;
  const double intercept_se = std::sqrt(cov(0, 0));
  p.lambda = std::exp(coef(0));
  p.lambda_se = p.lambda * intercept_se;
  p.lambda_lo = std::exp(coef(0) - t * intercept_se);
  p.lambda_hi = std::exp(coef(0) + t * intercept_se);
  p.rss_log = res.squaredNorm();
  return p;
}

}  // namespace gc::analysis
