#include "experiments/accuracy/energy_drift_probe.hpp"

#include <cmath>
#include <random>

#include "engine/families/registry.hpp"
#include "engine/guard.hpp"
#include "engine/time_step.hpp"
#include "engine/units.hpp"
#include "engine/world.hpp"

namespace gc {

double elasticBoxDrift(const Material& material, double d, double v, double steps_per_contact, int steps) {
  Material m = material;
  m.restitution = 1;
  m.friction = 0;
  const double mass = massProperties(circleGrain(d), m.density_kg_m3, MassModel::Sphere).mass_kg;
  const double tc = hertzContactTime_s(0.5 * mass, 0.25 * d, combine(m, m).Ystar_Pa, 3 * v);
  WorldSettings s;
  s.grain = s.wall = m;
  s.contact.tangential = TangentialLaw::None;
  s.gravity_m_s2 = kG0_m_s2;
  s.dt_s = tc / steps_per_contact;
  s.length_unit_m = d;
  World w(s);
  const double side = 12 * d;
  w.addWall(floorWall(0.0));
  w.addWall(verticalWall(0.0, true, "left"));
  w.addWall(verticalWall(side, false, "right"));
  Wall ceiling = floorWall(side, "ceiling");
  ceiling.ny = -1;
  ceiling.offset_m = -side;
  w.addWall(ceiling);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-v, v);
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 6; ++col) w.addGrain(circleGrain(d), (1 + 2 * col) * d, (1 + 2 * row) * d, 0, u(rng), u(rng));
  w.prepare();
  const double e0 = totalEnergy_J(w);
  double worst = 0;
  for (int i = 1; i <= steps; ++i) {
    w.step();
    if (i % 100 == 0) worst = std::max(worst, std::fabs(totalEnergy_J(w) - e0) / e0);
  }
  return worst;
}

}  // namespace gc
