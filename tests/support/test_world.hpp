// Small helpers shared by the tests: the thesis's material and a world around it.
#pragma once

#include <algorithm>

#include "engine/families/registry.hpp"
#include "engine/time_step.hpp"
#include "engine/world.hpp"

namespace gc::test {

inline constexpr double kDiameter_m = 0.9e-3;  // thesis section 4.3

inline Material thesisMaterial(double restitution, double friction) {
  Material m;  // rho = 2500 kg/m^3, Y = 4e6 Pa, nu = 0.5 (thesis section 4.3)
  m.restitution = restitution;
  m.friction = friction;
  return m;
}

inline WorldSettings settings(const Material& m, double gravity_m_s2, double dt_s,
                              TangentialLaw tangential = TangentialLaw::None) {
  WorldSettings s;
  s.grain = m;
  s.wall = m;
  s.gravity_m_s2 = gravity_m_s2;
  s.dt_s = dt_s;
  s.length_unit_m = kDiameter_m;
  s.contact.tangential = tangential;
  return s;
}

/// Effective constants of two equal spheres of diameter d (m* = m/2, R* = d/4) or of a sphere and
/// a wall (m* = m, R* = d/2).
struct Effective {
  double mstar_kg, Rstar_m, Ystar_Pa;
  /// Hertz contact time of an impact at relative speed v.
  double contactTime_s(double v_m_s) const { return hertzContactTime_s(mstar_kg, Rstar_m, Ystar_Pa, v_m_s); }
};

inline Effective sphereSphere(const Material& m, double d, MassModel model = MassModel::Sphere) {
  const double mass = massProperties(circleGrain(d), m.density_kg_m3, model).mass_kg;
  return {0.5 * mass, 0.25 * d, combine(m, m).Ystar_Pa};
}

inline Effective sphereWall(const Material& m, double d, MassModel model = MassModel::Sphere) {
  const double mass = massProperties(circleGrain(d), m.density_kg_m3, model).mass_kg;
  return {mass, 0.5 * d, combine(m, m).Ystar_Pa};
}

/// Thesis grains (e = 0.5, friction 0.5, tangential history) under g0 above a floor, stepped at a
/// twentieth of the Hertz contact time of a corner of radius `corner_radius_m` (a sphere's mass on
/// the wall): where rounded shapes are set down to come to rest.
inline World roundedCornersOnAFloor(double corner_radius_m) {
  const Material m = thesisMaterial(0.5, 0.5);
  const Effective eff = sphereWall(m, kDiameter_m);
  const double tc = hertzContactTime_s(eff.mstar_kg, corner_radius_m, eff.Ystar_Pa, 0.1);
  World w(settings(m, kG0_m_s2, tc / 20, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  return w;
}

/// Steps `w` until its grains have touched (a grain or a wall) and parted again, at most
/// `max_steps`; returns whether they touched.
inline bool stepThroughOneCollision(World& w, int max_steps) {
  bool touched = false;
  for (int i = 0; i < max_steps; ++i) {
    w.step();
    const bool touching = !w.contacts().empty();
    touched |= touching;
    if (touched && !touching) break;
  }
  return touched;
}

}  // namespace gc::test
