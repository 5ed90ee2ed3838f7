#include "experiments/column/surface_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/guard.hpp"
#include "engine/shape_geometry.hpp"

namespace gc {

SurfaceProfile surfaceProfile(const World& w, const std::vector<int>& bodies, double bin_m) {
  const GrainStore& g = w.grains();
  SurfaceProfile p;
  p.bin_m = bin_m;
  if (bodies.empty()) return p;
  // The bins are indexed by a coordinate, so the coordinate is checked first: a grain that is not
  // finite, or so far out that its bin is not an int or the profile would take more than
  // kMaxBins, is an instability (the guard names its cause), never a cast or an allocation of
  // gigabytes.
  constexpr double kMaxBins = 1 << 22;  // 4M bins of d: 3.8 km of floor at d = 0.9 mm, 32 MB
  double lo_x = 1e300, hi_x = -1e300;
  for (int b : bodies)
    for (int s = g.first_shape[b]; s < g.first_shape[b] + g.shape_count[b]; ++s)
      forEachTopPoint(g, s, [&](double x_m, double) {
        if (!std::isfinite(x_m) || std::fabs(x_m / bin_m) > kMaxBins)
          throw InstabilityError("numerical instability at step " + std::to_string(w.steps()) + ", grain " +
                                     std::to_string(b) + ": at x = " + std::to_string(x_m) +
                                     " m, beyond any deposit the surface profile can bin",
                                 w.steps(), b);
        lo_x = std::min(lo_x, x_m);
        hi_x = std::max(hi_x, x_m);
      });
  if ((hi_x - lo_x) / bin_m > kMaxBins)
    throw InstabilityError("numerical instability at step " + std::to_string(w.steps()) +
                               ": the grains spread over more than " + std::to_string(static_cast<long>(kMaxBins)) +
                               " grain diameters",
                           w.steps(), -1);
  int lo = 1 << 30, hi = -(1 << 30);
  auto bin = [&](double x) { return static_cast<int>(std::floor(x / bin_m)); };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      p.first_bin = lo;
      p.top_m.assign(hi - lo + 1, 0.0);
    }
    for (int b : bodies)
      for (int s = g.first_shape[b]; s < g.first_shape[b] + g.shape_count[b]; ++s)
        // Each top point in its bin (shape_geometry.hpp: a polygon in the bin of its centre).
        forEachTopPoint(g, s, [&](double x_m, double top_m) {
          const int i = bin(x_m);
          if (pass == 0) {
            lo = std::min(lo, i);
            hi = std::max(hi, i);
          } else {
            p.top_m[i - lo] = std::max(p.top_m[i - lo], top_m);
          }
        });
  }
  return p;
}

double largestDifference_m(const SurfaceProfile& a, const SurfaceProfile& b) {
  if (a.bin_m != b.bin_m) throw std::invalid_argument("largestDifference_m: profiles on different bins");
  const int lo = std::min(a.first_bin, b.first_bin);
  const int hi = std::max(a.first_bin + static_cast<int>(a.top_m.size()), b.first_bin + static_cast<int>(b.top_m.size()));
  double worst = 0;
  for (int i = lo; i < hi; ++i) worst = std::max(worst, std::fabs(a.at(i) - b.at(i)));
  return worst;
}

ThicknessFront thicknessFront(const SurfaceProfile& p, double thickness_m) {
  ThicknessFront f;
  // Bin i covers [i d, (i + 1) d): bin 0 starts at the axis going right, bin -1 going left.
  for (int i = 0; p.at(i) >= thickness_m; ++i) f.right_m = (i + 1) * p.bin_m;
  for (int i = -1; p.at(i) >= thickness_m; --i) f.left_m = i * p.bin_m;
  return f;
}

}  // namespace gc
