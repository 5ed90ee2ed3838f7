#include "regime_fit.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace gc::analysis {

namespace {

// Least squares of z = c0 + s * hinge (Linear: z = ln y - ln a) or z = s * hinge (Unity: z = ln y),
// hinge = max(0, ln a - ln a_c). Returns the RSS; fills c0 and s.
double hingeFit(const std::vector<double>& la, const std::vector<double>& z, double lac, bool intercept,
                double* c0, double* s, double* s_se, int* below) {
  const std::size_t n = la.size();
  double sh = 0, shh = 0, sz = 0, shz = 0;
  int nb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = std::max(0.0, la[i] - lac);
    nb += h == 0 ? 1 : 0;
    sh += h, shh += h * h, sz += z[i], shz += h * z[i];
  }
  *below = nb;
  double c = 0, slope = 0;
  if (intercept) {
    const double det = n * shh - sh * sh;
    if (det <= 0) return 1e300;
    slope = (n * shz - sh * sz) / det;
    c = (sz - slope * sh) / n;
  } else {
    if (shh <= 0) return 1e300;
    slope = shz / shh;
  }
  double rss = 0;
  for (std::size_t i = 0; i < n; ++i) rss += std::pow(z[i] - c - slope * std::max(0.0, la[i] - lac), 2);
  const int params = intercept ? 3 : 2;  // with the break
  const double s2 = rss / std::max(1, static_cast<int>(n) - params);
  if (intercept) {
    const double det = n * shh - sh * sh;
    *s_se = std::sqrt(s2 * n / det);
  } else {
    *s_se = std::sqrt(s2 / shh);
  }
  *c0 = c;
  *s = slope;
  return rss;
}

struct Best {
  double rss = 1e300, lac = 0, c0 = 0, s = 0, s_se = 0;
  int below = 0;
};

Best scan(const std::vector<double>& la, const std::vector<double>& z, bool intercept) {
  const double lo = *std::min_element(la.begin(), la.end()), hi = *std::max_element(la.begin(), la.end());
  const int n = static_cast<int>(la.size());
  Best best;
  const int steps = 2000;
  for (int k = 0; k <= steps; ++k) {
    const double lac = lo + (hi - lo) * k / steps;
    double c0 = 0, s = 0, se = 0;
    int below;
    const double rss = hingeFit(la, z, lac, intercept, &c0, &s, &se, &below);
    if (below < 2 || n - below < 3) continue;
    if (rss < best.rss) best = {rss, lac, c0, s, se, below};
  }
  return best;
}

}  // namespace

RegimeFit fitTwoRegimes(const std::vector<double>& a, const std::vector<double>& y, LowerRegime lower,
                        const std::string& what, int bootstrap) {
  const bool linear = lower == LowerRegime::Linear;
  std::vector<double> la, z;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] <= 0 || y[i] <= 0) throw FitError(what + ": values <= 0 cannot be fitted in log-log");
    la.push_back(std::log(a[i]));
    z.push_back(std::log(y[i]) - (linear ? std::log(a[i]) : 0.0));
  }
  if (a.size() < 5) throw FitError(what + ": " + std::to_string(a.size()) + " points; two regimes need at least 5");
  const Best best = scan(la, z, linear);
  if (best.rss >= 1e300)
    throw FitError(what + ": no break leaves 2 points below and 3 above it (all a nearly equal?)");

  RegimeFit r;
  r.break_a = std::exp(best.lac);
  r.lower_coefficient = linear ? std::exp(best.c0) : 1.0;
  // Above the break: ln y = ln c + q ln a + s (ln a - ln a_c), q = 1 (Linear) or 0 (Unity).
  r.beta = (linear ? 1.0 : 0.0) + best.s;
  r.beta_se = best.s_se;
  r.lambda = std::exp((linear ? best.c0 : 0.0) - best.s * best.lac);
  r.n_lower = best.below;
  r.n_upper = static_cast<int>(a.size()) - best.below;
  r.rss_log = best.rss;

  // Residual bootstrap around the fitted law.
  std::vector<double> model(la.size()), resid(la.size());
  for (std::size_t i = 0; i < la.size(); ++i) {
    model[i] = best.c0 + best.s * std::max(0.0, la[i] - best.lac);
    resid[i] = z[i] - model[i];
  }
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, la.size() - 1);
  double sum = 0, sum2 = 0;
  int ok = 0;
  for (int b = 0; b < bootstrap; ++b) {
    std::vector<double> zb(la.size());
    for (std::size_t i = 0; i < la.size(); ++i) zb[i] = model[i] + resid[pick(rng)];
    const Best bb = scan(la, zb, linear);
    if (bb.rss >= 1e300) continue;
    const double br = std::exp(bb.lac);
    sum += br;
    sum2 += br * br;
    ++ok;
  }
  r.break_a_se = ok > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / ok) / (ok - 1))) : 0.0;
  return r;
}

}  // namespace gc::analysis
