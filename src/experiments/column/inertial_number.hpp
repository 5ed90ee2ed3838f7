// The inertial number of the collapse, Eq. 7 of the gravity article (Eq. 2 of the PRE article):
//   I = d_eff (x - x0)^(3/2) / ((h0 - h) t sqrt(c0A g)),
// the ratio of the pressure time scale T_P = d_eff (x - x0)^(1/2) / sqrt(c0A g) to the inverse
// shear rate (x - x0) / (t (h0 - h)). x is the front, h the top of the deposit, c0A the solid area of
// the column, d_eff = d sqrt(k) for N_k grains (PRE), d for circles.
// Both articles print the denominator as (h - h0), which is negative while the column falls; the
// physically meaningful reading, and the one whose values (about 0.02) the PRE reports, is h0 - h.
#pragma once

#include <cmath>
#include <optional>

namespace gc {

struct InertialNumberInput {
  double d_eff_m, x_front_m, x0_m, h_m, h0_m, t_s, solid_area_m2, g_m_s2;
};

/// I, or nothing while it is undefined (t = 0, the front not yet past x0, or the top not yet down).
inline std::optional<double> inertialNumber(const InertialNumberInput& in) {
  const double spread = in.x_front_m - in.x0_m, drop = in.h0_m - in.h_m;
  if (in.t_s <= 0 || spread <= 0 || drop <= 0) return std::nullopt;
  return in.d_eff_m * std::pow(spread, 1.5) / (drop * in.t_s * std::sqrt(in.solid_area_m2 * in.g_m_s2));
}

}  // namespace gc
