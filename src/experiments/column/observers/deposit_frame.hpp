// The part of the plane a picture of the collapse shows: the deposit of a sample (deposit.hpp), from
// the floor to its top. Grains beyond it (rollers, trains) are counted at the frame's edge instead
// of stretching the frame to the farthest of them.
#pragma once

#include <algorithm>

#include "experiments/column/collapse_observer.hpp"
#include "output/grain_frame.hpp"

namespace gc {

inline FrameBox depositFrame(const CollapseSample& s) {
  return {s.x_left_m, s.x_right_m, 0.0, std::max(s.deposit_top_m, s.h_m)};
}

}  // namespace gc
