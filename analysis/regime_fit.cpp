#include "regime_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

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

// The break that fits best, among 2001 candidates evenly spaced in ln a. Each candidate's RSS comes
// in O(1) from suffix sums over the points sorted by a (the points above the break are a suffix),
// so a scan costs O(n log n) and not O(2001 n): 100,000 runs with the bootstrap took 260 s before.
// The closed form RSS = z'z - beta'X'z loses digits by cancellation when the fit is nearly exact,
// so the 8 best candidates are then refitted exactly and the smallest of those wins.
std::vector<std::size_t> sortedOrder(const std::vector<double>& la) {
  std::vector<std::size_t> order(la.size());
  for (std::size_t i = 0; i < la.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return la[a] < la[b]; });
  return order;
}

// `la` is sorted (ascending), z in the same order: the caller sorts once, since the bootstrap
// resamples z only, and walking sorted arrays keeps the scan in cache.
// Buffers of scan(), kept across the bootstrap's resamples (no allocation per resample).
struct ScanBuffers {
  std::vector<double> s1, s2, sz, slz;
  std::vector<std::pair<double, double>> candidates;
};

// `refits` of the best candidates are refitted exactly; the bootstrap, which needs only where the
// break falls among noisy resamples, takes the best closed-form candidate (refits = 0).
Best scan(const std::vector<double>& la, const std::vector<double>& z, bool intercept, ScanBuffers& buffers,
          std::size_t refits = 8) {
  const std::size_t n = la.size();
  // Suffix sums: s1[k] = sum over sorted points k ... n-1 of la, and so on.
  std::vector<double>& s1 = buffers.s1;
  std::vector<double>& s2 = buffers.s2;
  std::vector<double>& sz = buffers.sz;
  std::vector<double>& slz = buffers.slz;
  for (std::vector<double>* v : {&s1, &s2, &sz, &slz}) v->assign(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const double l = la[k], v = z[k];
    s1[k] = s1[k + 1] + l, s2[k] = s2[k + 1] + l * l, sz[k] = sz[k + 1] + v, slz[k] = slz[k + 1] + l * v;
  }
  double zz = 0;
  for (double v : z) zz += v * v;
  const double total_z = sz[0];
  const double lo = la.front(), hi = la.back();
  const int steps = 2000;
  std::vector<std::pair<double, double>>& candidates = buffers.candidates;  // (approximate rss, lac)
  candidates.clear();
  std::size_t k = 0;  // points with la <= lac
  for (int step = 0; step <= steps; ++step) {
    const double lac = lo + (hi - lo) * step / steps;
    while (k < n && la[k] <= lac) ++k;
    const int below = static_cast<int>(k);
    if (below < 2 || static_cast<int>(n) - below < 3) continue;
    const double m = static_cast<double>(n - k);
    const double sh = s1[k] - m * lac, shh = s2[k] - 2 * lac * s1[k] + m * lac * lac, shz = slz[k] - lac * sz[k];
    double rss = 1e300;
    if (intercept) {
      const double det = n * shh - sh * sh;
      if (det <= 0) continue;
      const double slope = (n * shz - sh * total_z) / det, c = (total_z - slope * sh) / n;
      rss = zz - c * total_z - slope * shz;
    } else {
      if (shh <= 0) continue;
      rss = zz - shz / shh * shz;
    }
    candidates.push_back({rss, lac});
  }
  Best best;
  if (refits == 0) {
    const auto it = std::min_element(candidates.begin(), candidates.end());
    if (it != candidates.end()) best.rss = it->first, best.lac = it->second;
    return best;
  }
  const std::size_t keep = std::min<std::size_t>(refits, candidates.size());
  std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end());
  for (std::size_t c = 0; c < keep; ++c) {
    double c0 = 0, s = 0, se = 0;
    int below;
    const double rss = hingeFit(la, z, candidates[c].second, intercept, &c0, &s, &se, &below);
    if (rss < best.rss || (rss == best.rss && candidates[c].second < best.lac))
      best = {rss, candidates[c].second, c0, s, se, below};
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
  {
    // Sorted by a once: scan() walks sorted arrays, and a fit does not depend on the order.
    const std::vector<std::size_t> order = sortedOrder(la);
    std::vector<double> la_sorted(la.size()), z_sorted(z.size());
    for (std::size_t i = 0; i < order.size(); ++i) la_sorted[i] = la[order[i]], z_sorted[i] = z[order[i]];
    la.swap(la_sorted);
    z.swap(z_sorted);
  }
  ScanBuffers buffers;
  const Best best = scan(la, z, linear, buffers);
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

  // One power law through all points, in the same space: z = c + q ln a (y = e^c a^(q + shift)).
  {
    const LineFit one = fitLine(la, z, what + " (one power law)");
    const double rss = one.rss;
    r.single_beta = one.slope + (linear ? 1.0 : 0.0);
    r.single_beta_se = one.slope_se;
    const double n = static_cast<double>(la.size());
    auto aicc = [n](double rss_value, double k) {
      // A residual sum of zero (points exactly on the law) would be -inf: floor it at rounding.
      return n * std::log(std::max(rss_value, 1e-300) / n) + 2 * k + 2 * k * (k + 1) / std::max(1.0, n - k - 1);
    };
    r.delta_aicc = aicc(rss, 3) - aicc(best.rss, linear ? 4 : 3);
    r.break_supported = r.delta_aicc > kBreakDeltaAicc;
  }

  // Residual bootstrap around the fitted law.
  std::vector<double> model(la.size()), resid(la.size());
  for (std::size_t i = 0; i < la.size(); ++i) {
    model[i] = best.c0 + best.s * std::max(0.0, la[i] - best.lac);
    resid[i] = z[i] - model[i];
  }
  // Resample b draws from its own generator (splitmix64 seeded with b), and the resamples are
  // split between two threads at a fixed point: the result does not depend on the threads.
  struct Tally {
    double sum = 0, sum2 = 0;
    int ok = 0;
  };
  auto resamples = [&](int first, int last, Tally* tally) {
    ScanBuffers own;
    std::vector<double> zb(la.size());
    const std::uint64_t count = la.size();
    for (int b = first; b < last; ++b) {
      std::uint64_t state = 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(b + 1);
      auto next = [&state]() {
        std::uint64_t x = (state += 0x9E3779B97F4A7C15ULL);
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
        return x ^ (x >> 31);
      };
      // next() % n: the bias is below n / 2^64, nothing next to the bootstrap's own scatter.
      for (std::size_t i = 0; i < la.size(); ++i) zb[i] = model[i] + resid[next() % count];
      const Best bb = scan(la, zb, linear, own, 0);
      if (bb.rss >= 1e300) continue;
      const double br = std::exp(bb.lac);
      tally->sum += br;
      tally->sum2 += br * br;
      ++tally->ok;
    }
  };
  Tally first_half, second_half;
  const int half = bootstrap / 2;
  std::thread helper(resamples, 0, half, &first_half);
  resamples(half, bootstrap, &second_half);
  helper.join();
  const double sum = first_half.sum + second_half.sum, sum2 = first_half.sum2 + second_half.sum2;
  const int ok = first_half.ok + second_half.ok;
  r.break_a_se = ok > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / ok) / (ok - 1))) : 0.0;
  return r;
}

}  // namespace gc::analysis
