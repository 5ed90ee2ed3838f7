// The run loop of the shallow-water model for one column (thesis chapter 5): a step of height h0
// and width x0 against a back wall, released at t = 0 and run until the flow stops (or max_time_s),
// writing profiles.csv (h and u along x at the output times) and front.csv (the front and the top).
#pragma once

#include <string>

#include "experiments/shallow_water/shallow_water.hpp"

namespace gc::swe {

struct RunOptions {
  double cells_per_x0 = 100, length_m = 0, max_time_s = 10, interval_s = 0.01, front_threshold = 1e-3;
};

struct RunResult {
  double h0 = 0, x0 = 0, x_inf = 0, h_inf = 0, t_stop = 0;
  bool stopped = false;
  double volume_error = 0;
  int cells = 0;
};

/// The most rows profiles.csv may get (cells x outputs): about 600 MB.
inline constexpr double kMaxProfileRows = 1e7;

/// One column until at rest (or max_time_s); profiles.csv and front.csv go into dir when `write`.
/// Throws std::runtime_error when the flow reaches the end of the domain or loses mass through it.
RunResult runColumn(const Parameters& p, double h0_m, double x0_m, const RunOptions& o, const std::string& dir,
                    bool write);

}  // namespace gc::swe
