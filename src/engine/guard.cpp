#include "engine/guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/shape_geometry.hpp"

namespace gc {

namespace {

[[noreturn]] void stop(const World& w, const GuardLimits& l, int grain, const std::string& what) {
  std::ostringstream s;
  s << "numerical instability at step " << w.steps() << " (t = " << w.time_s() << " s), grain "
    << grain << ": " << what << ". Likely cause: ";
  if (l.dt_bound_s > 0 && w.dt_s() > 0.5 * l.dt_bound_s)
    s << "dt = " << w.dt_s() << " s is close to or above the bound of the stiffest contact ("
      << l.dt_bound_s << " s); use a smaller dt_s or more steps_per_contact";
  else
    s << "an impact faster than the time step was chosen for (set [simulation] impact_speed_m_s), "
         "or grains created overlapping";
  throw InstabilityError(s.str(), w.steps(), grain);
}

}  // namespace

double totalEnergy_J(const World& w) {
  return w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J() + w.potentialEnergy_J() +
         w.elasticEnergy_J();
}

double energyCeiling(const World& w, double tolerance) {
  const GrainStore& g = w.grains();
  // What the system can release: its energy above the lowest of its grains and floors.
  double lowest = 1e300, mass = 0;
  for (std::size_t i = 0; i < g.bodyCount(); ++i) lowest = std::min(lowest, g.y_m[i]), mass += g.mass_kg[i];
  for (const Wall& wall : w.walls().walls)
    if (wall.active && wall.ny > 0) lowest = std::min(lowest, wall.offset_m / wall.ny);
  const double total = totalEnergy_J(w);
  const double releasable = g.bodyCount() ? total - mass * w.settings().gravity_m_s2 * lowest : 0.0;
  // The round-off of the sums themselves (a grain falling freely conserves energy only to it).
  const double roundoff = 1e-9 * std::fabs(total);
  return total + tolerance * std::max(releasable, 0.0) + roundoff;
}

void checkWorld(const World& w, const GuardLimits& l) {
  const GrainStore& g = w.grains();
  for (std::size_t i = 0; i < g.bodyCount(); ++i) {
    const double values[] = {g.x_m[i], g.y_m[i], g.vx_m_s[i], g.vy_m_s[i], g.omega_rad_s[i],
                             g.angle_rad[i]};
    for (double v : values)
      if (!std::isfinite(v)) stop(w, l, static_cast<int>(i), "its state is not finite (NaN or inf)");
    if (g.x_m[i] < l.x_min_m || g.x_m[i] > l.x_max_m || g.y_m[i] < l.y_min_m || g.y_m[i] > l.y_max_m) {
      std::ostringstream s;
      s << "it left the domain at (" << g.x_m[i] << ", " << g.y_m[i] << ") m";
      stop(w, l, static_cast<int>(i), s.str());
    }
  }
  if (l.energy_ceiling_J > 0) {
    const double e = totalEnergy_J(w);
    if (e > l.energy_ceiling_J) {
      // The grain with the largest kinetic energy is where the energy went.
      int fastest = 0;
      double most = -1;
      for (std::size_t i = 0; i < g.bodyCount(); ++i) {
        const double k = g.mass_kg[i] * (g.vx_m_s[i] * g.vx_m_s[i] + g.vy_m_s[i] * g.vy_m_s[i]);
        if (k > most) most = k, fastest = static_cast<int>(i);
      }
      std::ostringstream s;
      s << "the total energy rose to " << e << " J, above the ceiling " << l.energy_ceiling_J
        << " J set at the start (the system can only dissipate); it is the fastest grain";
      stop(w, l, fastest, s.str());
    }
  }
  const PairList& p = w.pairs();
  auto size = [&](std::size_t s) { return overlapRadius_m(g, s); };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = std::min(size(p.shape_a[k]), size(p.shape_b[k]));
    if (p.overlap_m[k] > l.max_overlap_fraction * r) {
      std::ostringstream s;
      s << "its overlap with grain " << g.shape_body[p.shape_b[k]] << " is " << p.overlap_m[k] / r
        << " of the radius (bound " << l.max_overlap_fraction << ")";
      stop(w, l, g.shape_body[p.shape_a[k]], s.str());
    }
  }
  for (const Wall& wall : w.walls().walls) {
    if (!wall.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s) {
      const double r = size(s);
      const double overlap = wallDepth_m(wall, g, s);
      if (overlap > l.max_overlap_fraction * r) {
        std::ostringstream m;
        m << "it overlaps the wall '" << wall.name << "' by " << overlap / r << " of its radius (bound "
          << l.max_overlap_fraction << ")";
        stop(w, l, g.shape_body[s], m.str());
      }
    }
  }
}

}  // namespace gc
