// The angle of a deposit's flanks: how steep a pile of grains stands (the angle of repose of a
// collapsed column; it compares polygons with circles).
//
// Read from a snapshot (snapshots/grains_*.csv), from the grains' centres only: the surface is the
// highest centre in each bin one mean diameter d wide; from the highest bin outwards on each side,
// the foot is the first bin below `lower` of the peak height (or empty: beyond the foot lie the
// grains that rolled away), the flank the bins between the foot and the last bin before it that
// reaches `upper` (so that a dip in a rough plateau does not start the flank), and its angle
// atan|slope| of the least-squares line through those bins. A grain's
// top is its centre plus a size that does not depend on x, so the centres' slope is the surface's.
// A low deposit (circles without rolling resistance spread to a few layers) gives few bins: a side
// needs at least kMinBins for an angle.
#pragma once

#include <string>
#include <vector>

namespace gc::analysis {

struct GrainCentres {
  std::vector<double> x_m, y_m;
};

/// The centres of a snapshot's grains (columns x_m, y_m).
GrainCentres readGrainCentres(const std::string& path);

struct FlankAngles {
  static constexpr int kMinBins = 3;
  double left_deg = 0, right_deg = 0;  // NaN for a side with fewer than kMinBins flank bins
  int left_bins = 0, right_bins = 0;
  double peak_m = 0;                   // the highest centre
  /// The mean of the two sides that have an angle (NaN when neither has).
  double mean_deg() const;
};

FlankAngles flankAngles(const GrainCentres& g, double bin_m, double lower = 0.2, double upper = 0.8);

}  // namespace gc::analysis
