#include "experiments/column/observers/progress_report.hpp"

#include <cstdio>

namespace gc {

void ProgressReport::sample(const CollapseContext& c, const CollapseSample& s) {
  // The first sample this process sees: tau 0, or where a resumed run went on from.
  if (first_tau_ < 0) first_tau_ = s.tau;
  if (s.tau <= first_tau_) return;
  const double max_tau = c.max_time_s / c.t_unit_s;
  const double per_tau_s = progress_.elapsed_s() / (s.tau - first_tau_);  // wall time per unit of tau so far
  const double rest_tau = typicalRestTau(c.scene.column.grain);
  char left[200];
  if (s.tau < rest_tau && rest_tau < max_tau)
    std::snprintf(left, sizeof left, "estimated %.0f s left if it comes to rest by tau %.0f as 9 in 10 measured columns "
                  "of its shape did, at most %.0f s (max_tau %.3g)", per_tau_s * (rest_tau - s.tau), rest_tau,
                  per_tau_s * (max_tau - s.tau), max_tau);
  else if (s.tau >= rest_tau)
    std::snprintf(left, sizeof left, "past tau %.0f, when 9 in 10 measured columns of its shape were at rest: at most "
                  "%.0f s left (max_tau %.3g)", rest_tau, per_tau_s * (max_tau - s.tau), max_tau);
  else
    std::snprintf(left, sizeof left, "at most %.0f s left (max_tau %.3g)", per_tau_s * (max_tau - s.tau), max_tau);
  char line[400];
  std::snprintf(line, sizeof line, "tau = %.2f (t = %.4f s), %.0f s elapsed, %s; h* = %.3f, x* = %.3f, Ek* = %.2e, "
                "%.0f%% of the deposit moving", s.tau, s.t_s, progress_.elapsed_s(), left, s.h_m / c.h0_m,
                (s.x_front_m - c.x0_m) / c.x0_m, s.Ek_star, 100 * s.moving_fraction);
  progress_.report(line);
}

}  // namespace gc
