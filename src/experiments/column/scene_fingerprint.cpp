#include "experiments/column/scene_fingerprint.hpp"

#include <cstdint>
#include <cstdio>
#include <sstream>

#include "experiments/run_directory.hpp"
#include "output/number_format.hpp"

namespace gc {

namespace {

void material(std::ostringstream& s, const char* table, const Material& m) {
  s << table << ".density_kg_m3 = " << shortestNumber(m.density_kg_m3) << "\n"
    << table << ".youngs_modulus_Pa = " << shortestNumber(m.youngs_modulus_Pa) << "\n"
    << table << ".poisson_ratio = " << shortestNumber(m.poisson_ratio) << "\n"
    << table << ".restitution = " << shortestNumber(m.restitution) << "\n"
    << table << ".friction = " << shortestNumber(m.friction) << "\n"
    << table << ".rolling_friction = " << shortestNumber(m.rolling_friction) << "\n";
}

}  // namespace

std::string sceneDescription(const ColumnScene& scene, FingerprintScope scope) {
  const EngineScene& e = scene.engine;
  const WorldSettings& w = e.world;
  const ColumnSpec& c = scene.column;
  std::ostringstream s;
  auto n = [](double v) { return shortestNumber(v); };
  s << "tool = granular_collapse " << toolVersion() << "\n";
  material(s, "material", w.grain);
  material(s, "wall_material", w.wall);
  s << "contact = " << describe(w.contact) << ", hooke_velocity_m_s " << n(w.contact.hooke_velocity_m_s) << "\n"
    << "mass_model = " << (w.mass_model == MassModel::Disk ? "disk" : "sphere") << "\n"
    << "gravity_g0 = " << n(e.gravity_g0()) << "\n"
    << "steps_per_contact = " << n(e.steps_per_contact) << "\ndt_s = " << n(e.dt_s) << "\nforce_dt = " << e.force_dt
    << "\nimpact_speed_m_s = " << n(e.impact_speed_m_s) << "\nseed = " << e.seed << "\n"
    << "freeze = " << w.freeze.enabled << " " << n(w.freeze.speed_m_s) << " " << n(w.freeze.wake_speed_m_s) << " "
    << w.freeze.after_steps << "\n"
    << "column.grains = " << c.grains << "\ncolumn.diameter_m = " << n(c.diameter_m)
    << "\ncolumn.polydispersity = " << n(c.polydispersity) << "\ncolumn.grain = " << c.grain.name()
    << "\ncolumn.half_width_m = " << n(c.half_width_m) << "\ncolumn.aspect_ratio = " << n(c.aspect_ratio)
    << "\ncolumn.packing_fraction = " << n(c.packing_fraction)
    << "\ncolumn.release = " << (c.release == Release::Gate ? "gate" : "both_walls")
    << "\ncolumn.preparation = " << (c.preparation == Preparation::Random ? "random " + n(c.pour_height_ratio) : "lattice")
    << "\ncolumn.packing_file = " << c.packing_file << "\ncolumn.settle_energy = " << n(c.settle_energy)
    << "\ncolumn.settle_max_time_s = " << n(c.settle_max_time_s)
    << "\ncolumn.prepare_gravity_g0 = " << n(c.prepare_gravity_g0) << "\n";
  if (scope == FingerprintScope::Collapse) {
    const RunSpec& r = scene.run;
    s << "run.max_tau = " << n(r.max_tau) << "\nrun.output_interval_tau = " << n(r.output_interval_tau)
      << "\nrun.rest_speed = " << n(r.rest_speed) << "\nrun.escape_time_tau = " << n(r.escape_time_tau) << "\nrun.settle_time_tau = " << n(r.settle_time_tau) << "\nrun.rest_moving_fraction = " << n(r.rest_moving_fraction)
      << "\nrun.rest_window_tau = " << n(r.rest_window_tau)
      << "\nrun.rest_profile_tolerance_d = " << n(r.rest_profile_tolerance_d)
      << "\nrun.rest_top_tolerance_d = " << n(r.rest_top_tolerance_d)
      << "\nrun.rest_front_tolerance_d = " << n(r.rest_front_tolerance_d)
      << "\nrun.stop_at_rest = " << r.stop_at_rest << "\nrun.snapshot_tau =";
    for (double t : r.snapshot_tau) s << " " << n(t);
    s << "\n";
  }
  return s.str();
}

std::string sceneFingerprint(const ColumnScene& scene, FingerprintScope scope) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : sceneDescription(scene, scope)) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace gc
