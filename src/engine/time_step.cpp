#include "engine/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/contact/contact_law.hpp"
#include "engine/families/registry.hpp"
#include "engine/units.hpp"

namespace gc {

double rayleighTime_s(double radius, double density, double youngs, double poisson) {
  const double shear = youngs / (2 * (1 + poisson));
  return kPi * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

TimeStep chooseTimeStep(const TimeStepRequest& r) {
  const GrainShape smallest = circleGrain(r.smallest_diameter_m);
  const double m = massProperties(smallest, r.grain.density_kg_m3, r.mass_model).mass_kg;
  const double radius = 0.5 * r.smallest_diameter_m;
  const double v = std::max(r.impact_speed_m_s, 1e-3);
  const ScenePairs pairs = scenePairs(r.grain, r.wall);  // as the world mixes them
  const double tc_grain = contactTime_s(r.contact, pairs.grain_grain, 0.5 * m, 0.5 * radius, v);
  const double tc_wall = contactTime_s(r.contact, pairs.grain_wall, m, radius, v);
  TimeStep t;
  t.contact_time_s = std::min(tc_grain, tc_wall);
  if (r.polygons) {
    // The area law's stiffest contact (a face pressed flat, polygon_contact.hpp) is the Hooke
    // spring of the pair, whatever the scene's normal slot: its half period.
    const double tp_grain = NormalHooke::contactTime_s(pairs.grain_grain, r.contact, 0.5 * m, 0.5 * radius, v);
    const double tp_wall = NormalHooke::contactTime_s(pairs.grain_wall, r.contact, m, radius, v);
    t.contact_time_s = std::min({t.contact_time_s, tp_grain, tp_wall});
  }
  t.rayleigh_time_s =
      rayleighTime_s(radius, r.grain.density_kg_m3, r.grain.youngs_modulus_Pa, r.grain.poisson_ratio);
  t.bound_s = t.contact_time_s / kMinStepsPerContact;
  if (r.dt_s > 0) {
    if (r.dt_s > t.bound_s && !r.force_dt) {
      std::ostringstream msg;
      msg << "dt_s = " << r.dt_s << " s is above the stability bound " << t.bound_s
          << " s (contact time " << t.contact_time_s << " s at an impact speed of " << v
          << " m/s, divided by " << kMinStepsPerContact
          << "); use a smaller dt_s, or set force_dt = true to run it anyway";
      throw std::invalid_argument(msg.str());
    }
    t.dt_s = r.dt_s;
  } else {
    t.dt_s = t.contact_time_s / r.steps_per_contact;
  }
  return t;
}

long long checkedStepCount(double time_s, double dt_s, const std::string& what) {
  const double steps = std::ceil(time_s / dt_s - 1e-9);
  if (!(steps <= kMaxSteps) || !(steps >= 0)) {
    std::ostringstream s;
    s << what << " (" << time_s << " s at dt = " << dt_s << " s) asks for " << steps << " steps, beyond the " << kMaxSteps
      << " a run may take";
    throw std::invalid_argument(s.str());
  }
  return static_cast<long long>(steps);
}

std::string TimeStep::describe() const {
  // A step not chosen yet (a run's manifest can be written before its world is built): no ratios to
  // a step of 0.
  if (!(dt_s > 0)) return "dt = not chosen yet";
  std::ostringstream s;
  s << "dt = " << dt_s << " s (contact time " << contact_time_s << " s = " << contact_time_s / dt_s
    << " steps; Rayleigh time " << rayleigh_time_s << " s = " << rayleigh_time_s / dt_s
    << " steps; bound " << bound_s << " s)";
  return s.str();
}

}  // namespace gc
