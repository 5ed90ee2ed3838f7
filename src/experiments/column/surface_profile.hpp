// The deposit's surface profile h(x): the top of its grains on a grid of bins one mean diameter
// wide, bin i covering [i d, (i + 1) d). The end-of-run test compares two profiles.
#pragma once

#include <vector>

#include "engine/world.hpp"

namespace gc {

struct SurfaceProfile {
  double bin_m = 0;
  int first_bin = 0;            // the index of top_m[0]
  std::vector<double> top_m;    // highest point of the listed grains in each bin, 0 where none

  /// The top in bin i (0 outside the profile).
  double at(int i) const {
    const int k = i - first_bin;
    return k >= 0 && k < static_cast<int>(top_m.size()) ? top_m[k] : 0;
  }
};

/// The profile of the listed bodies: each end of each shape (a circle's centre, a capsule's core
/// ends) lands in the bin of its x and raises it to its top.
SurfaceProfile surfaceProfile(const World& world, const std::vector<int>& bodies, double bin_m);

/// The run-out as the experiments measure it, where the deposit's continuous thickness falls below
/// `thickness_m` (one grain diameter): walking out from the axis x = 0 bin by bin, the outer edge of
/// the last bin whose top stands at least that high above the floor (y = 0) before the first that
/// does not. Grains beyond a thinner stretch (a train rolling away, a grain in the air) do not
/// count. The thesis's Fig. 1.2 (delta r = r_inf - r0) and the PRE's r_inf (Eq. 1) are this extent.
struct ThicknessFront {
  double right_m = 0, left_m = 0;  // left_m <= 0
  /// Measured from the axis: the half extent (both walls released) or the right edge (gate).
  double front_m(bool symmetric) const { return symmetric ? 0.5 * (right_m - left_m) : right_m; }
};
ThicknessFront thicknessFront(const SurfaceProfile& p, double thickness_m);

/// The largest |h_a(x) - h_b(x)| over the bins of either profile (both must have the same bins).
double largestDifference_m(const SurfaceProfile& a, const SurfaceProfile& b);

}  // namespace gc
