// The [swe] table of a shallow-water scene (SI units), validated like every scene.
#pragma once

#include <string>
#include <vector>

#include "experiments/shallow_water/shallow_water.hpp"

namespace gc::swe {

struct SweScene {
  double h0_m = 0.03, x0_m = 0.015;
  Parameters physics;
  double cells_per_x0 = 100;   // >= 10: fewer cannot resolve the column
  double domain_length_m = 0;  // 0: long enough for the run-out (3 x0 + 4 K h0 / mu)
  double max_time_s = 10;
  double output_interval_s = 0.01;
  double front_threshold = 1e-3;  // the front is where h falls below this x h0
  std::vector<double> aspect_ratios;  // extra columns of the same area, for the run-out scaling
};

/// Throws SceneError naming the file, the key and the allowed range.
SweScene loadSweScene(const std::string& file);

}  // namespace gc::swe
