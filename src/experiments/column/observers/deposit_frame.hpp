// The part of the plane a picture of the collapse shows: the deposit of a sample (deposit.hpp), from
// the floor to its top. Grains beyond it (rollers, trains) are counted at the frame's edge instead
// of stretching the frame to the farthest of them.
#pragma once

#include <algorithm>
#include <cmath>

#include "experiments/column/collapse_observer.hpp"
#include "output/grain_frame.hpp"

namespace gc {

inline FrameBox depositFrame(const CollapseSample& s) {
  return {s.x_left_m, s.x_right_m, 0.0, std::max(s.deposit_top_m, s.h_m)};
}

/// The margin around the deposit in every picture and movie of a run: three grain diameters.
inline double frameMargin_m(const CollapseContext& c) { return 3 * c.scene.column.diameter_m; }

/// One colour scale for every picture and movie frame of a run, so that they compare: half the
/// free-fall speed of the column top, sqrt(2 g h0) / 2; faster grains saturate at red.
inline double speedScale_m_s(const CollapseContext& c) {
  return 0.5 * std::sqrt(2 * c.scene.engine.world.gravity_m_s2 * c.h0_m);
}

}  // namespace gc
