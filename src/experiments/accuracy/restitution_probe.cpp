#include "experiments/accuracy/restitution_probe.hpp"

#include "engine/families/registry.hpp"
#include "engine/time_step.hpp"
#include "engine/world.hpp"

namespace gc {

double measuredRestitution(const Material& m, const ContactModel& law, MassModel model, double d, double v,
                           double steps_per_contact) {
  const double mass = massProperties(circleGrain(d), m.density_kg_m3, model).mass_kg;
  const double tc = hertzContactTime_s(0.5 * mass, 0.25 * d, combine(m, m).Ystar_Pa, v);
  WorldSettings s;
  s.grain = s.wall = m;
  s.grain.friction = s.wall.friction = 0;  // head-on: friction plays no part
  s.contact = law;
  s.contact.tangential = TangentialLaw::None;
  s.mass_model = model;
  s.gravity_m_s2 = 0;
  s.dt_s = tc / steps_per_contact;
  s.length_unit_m = d;
  World w(s);
  const double gap = 0.01 * d;
  w.addGrain(circleGrain(d), -0.5 * (d + gap), 0, 0, 0.5 * v);
  w.addGrain(circleGrain(d), 0.5 * (d + gap), 0, 0, -0.5 * v);
  bool touched = false;
  for (int i = 0; i < 10000000; ++i) {
    w.step();
    const double overlap = d - (w.grains().x_m[1] - w.grains().x_m[0]);
    touched |= overlap > 0;
    if (touched && overlap < 0) break;
  }
  return (w.grains().vx_m_s[1] - w.grains().vx_m_s[0]) / v;
}

}  // namespace gc
