// Preparing a column (thesis section 4.3): N grains at random non-overlapping positions between
// two walls, settled under gravity until their translational kinetic energy is below a threshold.
// A criterion on the largest speed never triggers (rattlers); one on the energy does
// (both measured with LIGGGHTS 3.8 on the thesis's 2000-grain column).
#pragma once

#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// x0 of the column: [column] half_width_m, or the width that holds N grains at the estimated
/// packing fraction as a column of the target aspect ratio.
double columnHalfWidth(const ColumnSpec& c);

struct PreparationReport {
  double settle_time_s = 0;
  long long steps = 0;
  double wall_s = 0;
  double dt_s = 0;
};

/// Pours and settles the column of `scene`; throws SceneError if the column cannot hold its grains
/// and std::runtime_error if it has not settled within settle_max_time_s.
Packing prepareColumn(const ColumnScene& scene, PreparationReport* report = nullptr);

}  // namespace gc
