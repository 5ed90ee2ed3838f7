#include "engine/integrator.hpp"

namespace gc {

void halfKick(GrainStore& g, double dt, bool rotation, const std::vector<int>* bodies) {
  const double h = 0.5 * dt;
  if (bodies) {
    for (const int i : *bodies) {
      g.vx_m_s[i] += h * g.fx_N[i] * g.inv_mass_1_kg[i];
      g.vy_m_s[i] += h * g.fy_N[i] * g.inv_mass_1_kg[i];
      if (rotation) g.omega_rad_s[i] += h * g.torque_N_m[i] * g.inv_inertia_1_kg_m2[i];
    }
    return;
  }
  const std::size_t n = g.bodyCount();
  for (std::size_t i = 0; i < n; ++i) {
    g.vx_m_s[i] += h * g.fx_N[i] * g.inv_mass_1_kg[i];
    g.vy_m_s[i] += h * g.fy_N[i] * g.inv_mass_1_kg[i];
  }
  if (!rotation) return;
  for (std::size_t i = 0; i < n; ++i) g.omega_rad_s[i] += h * g.torque_N_m[i] * g.inv_inertia_1_kg_m2[i];
}

void drift(GrainStore& g, double dt, bool rotation, const std::vector<int>* bodies) {
  if (bodies) {
    // Frozen bodies have zero velocity: the update would leave them where they are.
    for (const int i : *bodies) {
      g.x_m[i] += dt * g.vx_m_s[i];
      g.y_m[i] += dt * g.vy_m_s[i];
      if (rotation) g.angle_rad[i] += dt * g.omega_rad_s[i];
    }
    return;
  }
  const std::size_t n = g.bodyCount();
  for (std::size_t i = 0; i < n; ++i) {
    g.x_m[i] += dt * g.vx_m_s[i];
    g.y_m[i] += dt * g.vy_m_s[i];
  }
  if (!rotation) return;
  for (std::size_t i = 0; i < n; ++i) g.angle_rad[i] += dt * g.omega_rad_s[i];
}

}  // namespace gc
