// Where a column's walls stand: the one place that knows the back wall, the front wall (the gate or
// the right side wall) and the width, for preparation, the world, packing checks and measurements.
#pragma once

namespace gc {

enum class Release {
  BothWalls,  // walls at -x0 and +x0, both removed at t = 0 (the thesis's set-up)
  Gate,       // a fixed back wall at x = 0 and a gate at x = x0 removed at t = 0 (the experiments')
};

struct ColumnGeometry {
  Release release = Release::BothWalls;
  double x0_m = 0;  // the half width (both walls) or the width (gate): the x0 of a = h0 / x0

  double backWall_m() const { return release == Release::Gate ? 0.0 : -x0_m; }
  double frontWall_m() const { return x0_m; }
  double width_m() const { return frontWall_m() - backWall_m(); }
  /// Columns of width() per x0: 2 (both walls) or 1 (gate).
  double widthsPerX0() const { return release == Release::Gate ? 1.0 : 2.0; }
};

}  // namespace gc
