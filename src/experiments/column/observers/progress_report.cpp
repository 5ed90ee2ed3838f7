#include "experiments/column/observers/progress_report.hpp"

#include <cstdio>

namespace gc {

void ProgressReport::sample(const CollapseContext& c, const CollapseSample& s) {
  char extra[96];
  std::snprintf(extra, sizeof extra, "tau = %.2f, h* = %.3f, x* = %.3f, Ek* = %.2e", s.tau, s.h_m / c.h0_m,
                (s.x_front_m - c.x0_m) / c.x0_m, s.Ek_star);
  progress_.update(s.t_s, c.max_time_s, extra);
}

}  // namespace gc
