#include "scene/engine_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/units.hpp"

namespace gc {

namespace {

Material readMaterial(TableReader t, const Material& base) {
  Material m;
  // Physical bounds, wide: densest element 22,600 kg/m^3, stiffest material (diamond) 1.2e12 Pa.
  m.density_kg_m3 = t.number("density_kg_m3", base.density_kg_m3, {0, 1e5, true, false});
  m.youngs_modulus_Pa = t.number("youngs_modulus_Pa", base.youngs_modulus_Pa, {0, 1e13, true, false});
  m.poisson_ratio = t.number("poisson_ratio", base.poisson_ratio, Range::closed(0, 0.5));
  m.restitution = t.number("restitution", base.restitution, {0, 1, true, false});
  m.friction = t.number("friction", base.friction, Range::nonNegative());
  m.rolling_friction = t.number("rolling_friction", base.rolling_friction, Range::nonNegative());
  t.rejectUnknownKeys();
  return m;
}

}  // namespace

GrainKind readGrainKind(TableReader& t) {
  // The shapes and their keys are the families' declarations (grain_kind.hpp's kindScenes).
  const std::vector<KindScene>& scenes = kindScenes();
  std::vector<std::string> shapes;
  for (const KindScene& k : scenes) shapes.push_back(k.shape);
  const std::string shape = t.choice("shape", "circle", shapes);
  const KindScene& chosen = *std::find_if(scenes.begin(), scenes.end(), [&](const KindScene& k) { return k.shape == shape; });
  auto takes = [](const KindScene& k, const std::string& key) {
    return std::any_of(k.parameters.begin(), k.parameters.end(), [&](const KindParameter& p) { return key == p.key; });
  };
  // A key of another shape is refused, naming the shapes it belongs to and the keys this one takes.
  for (const KindScene& other : scenes)
    for (const KindParameter& p : other.parameters) {
      if (takes(chosen, p.key) || !t.has(p.key)) continue;
      std::string owners, keys;
      for (const KindScene& k : scenes)
        if (takes(k, p.key)) owners += std::string(owners.empty() ? "" : " or ") + "\"" + k.shape + "\"";
      for (const KindParameter& q : chosen.parameters) keys += std::string(keys.empty() ? "" : ", ") + q.key;
      throw SceneError(t.name(p.key) + " does not apply to shape = \"" + shape + "\" (it is a key of shape = " + owners +
                       "; \"" + shape + "\" takes " + (keys.empty() ? std::string("no keys") : keys) + ")");
    }
  std::vector<double> values;
  for (const KindParameter& p : chosen.parameters)
    values.push_back(p.whole ? static_cast<double>(t.integer(p.key, static_cast<long long>(p.default_value),
                                                             static_cast<long long>(p.lo), static_cast<long long>(p.hi)))
                             : t.number(p.key, p.default_value, {p.lo, p.hi, p.lo_open, p.hi_open}));
  try {
    return kindFromParameters(chosen.family, values);
  } catch (const std::invalid_argument& e) {
    throw SceneError(t.name("shape") + ": " + e.what());
  }
}

EngineScene readEngineScene(TableReader& r) {
  EngineScene s;  // its members' initial values are the keys' defaults
  s.file = r.file();

  TableReader sim = r.table("simulation");
  s.duration_s = sim.number("duration_s", s.duration_s, Range::positive());
  s.output_interval_s = sim.number("output_interval_s", s.duration_s / 100, Range::positive());
  s.dt_s = sim.number("dt_s", 0, Range::nonNegative());
  s.steps_per_contact = sim.number("steps_per_contact", s.steps_per_contact, Range::closed(kMinStepsPerContact, 1e6));
  s.force_dt = sim.flag("force_dt", false);
  s.impact_speed_m_s = sim.number("impact_speed_m_s", 0, Range::nonNegative());
  s.setGravity_g0(sim.number("gravity_g0", 1.0, Range::closed(0, 1000)));
  s.seed = static_cast<std::uint64_t>(sim.integer("seed", 1, 0, (1LL << 62)));
  s.allow_initial_overlap = sim.flag("allow_initial_overlap", false);
  // 0: the cores this machine has. The results do not depend on it (world.hpp). One by default:
  // two threads make a 2000-5000 grain column only 1.1-1.2x faster here (docs/performance.md), and
  // OpenMP's waiting threads spin, so runs side by side on a busy machine get much slower.
  s.world.threads = static_cast<int>(sim.integer("threads", 1, 0, kMaxThreads));
  FreezeSettings& fz = s.world.freeze;
  fz.enabled = sim.flag("freeze_resting", false);
  fz.speed_m_s = sim.number("freeze_speed_m_s", fz.speed_m_s, Range::positive());
  fz.wake_speed_m_s = sim.number("freeze_wake_speed_m_s", fz.wake_speed_m_s, Range::positive());
  fz.after_steps = static_cast<int>(sim.integer("freeze_after_steps", fz.after_steps, 10, 100000000));
  const std::string mass = sim.choice("mass_model", "sphere", {"sphere", "disk"});
  s.world.mass_model = mass == "disk" ? MassModel::Disk : MassModel::Sphere;
  sim.rejectUnknownKeys();

  s.world.grain = readMaterial(r.table("material"), Material{});
  s.world.wall = readMaterial(r.table("wall_material"), s.world.grain);

  TableReader c = r.table("contact");
  ContactModel asked;
  asked.normal = c.choice("normal", "hertz", {"hertz", "hooke"}) == "hooke" ? NormalLaw::Hooke
                                                                           : NormalLaw::Hertz;
  asked.tangential = c.choice("tangential", "history", {"history", "none"}) == "none"
                         ? TangentialLaw::None
                         : TangentialLaw::History;
  asked.rolling = c.choice("rolling", "none", {"none", "elastic_plastic"}) == "elastic_plastic"
                      ? RollingLaw::ElasticPlastic
                      : RollingLaw::None;
  asked.clamp_normal_force = c.flag("clamp_normal_force", false);
  asked.hooke_velocity_m_s = c.number("hooke_velocity_m_s", 1.0, Range::positive());
  c.rejectUnknownKeys();
  s.world.contact = effectiveContactModel(asked, s.world.grain, s.world.wall);

  for (TableReader& w : r.tables("wall")) {
    const std::string kind = w.choice("kind", "floor", {"floor", "left", "right"});
    const std::string name = w.text("name", kind);
    if (kind == "floor") {
      s.walls.push_back(floorWall(w.number("y_m", 0, {-1e300, 1e300}), name));
    } else {
      // A "left" wall keeps grains on its right (x > x_w), a "right" wall on its left.
      s.walls.push_back(verticalWall(w.number("x_m", 0, {-1e300, 1e300}), kind == "left", name));
    }
    w.rejectUnknownKeys();
    for (std::size_t i = 0; i + 1 < s.walls.size(); ++i)
      if (s.walls[i].name == name) throw SceneError(w.name("name") + " = \"" + name + "\" is used twice");
  }

  const Range anywhere{-1e300, 1e300};
  for (TableReader& g : r.tables("grain")) {
    GrainSpec spec;
    spec.kind = readGrainKind(g);
    spec.diameter_m = g.number("diameter_m", 0.9e-3, {0, 1, true, false});
    spec.x_m = g.number("x_m", 0, anywhere);
    spec.y_m = g.number("y_m", 0, anywhere);
    spec.angle_rad = g.number("angle_rad", 0, anywhere);
    spec.vx_m_s = g.number("vx_m_s", 0, anywhere);
    spec.vy_m_s = g.number("vy_m_s", 0, anywhere);
    spec.omega_rad_s = g.number("omega_rad_s", 0, anywhere);
    g.rejectUnknownKeys();
    s.grains.push_back(spec);
  }
  return s;
}

EngineScene loadEngineScene(const std::string& file) {
  TableReader r = TableReader::open(file);
  EngineScene s = readEngineScene(r);
  r.rejectUnknownKeys();
  if (s.grains.empty()) throw SceneError(file + ": [[grain]] lists no grain; a dem scene needs one or more");
  return s;
}

ContactModel effectiveContactModel(const ContactModel& asked, const Material& grain,
                                   const Material& wall) {
  ContactModel m = asked;
  if (grain.friction == 0 && wall.friction == 0) m.tangential = TangentialLaw::None;
  if (grain.rolling_friction == 0 && wall.rolling_friction == 0) m.rolling = RollingLaw::None;
  return m;
}

double estimatedImpactSpeed(const EngineScene& s) {
  double vmax = 0, top = -1e300, floor_y = 1e300;
  for (const GrainSpec& g : s.grains) {
    vmax = std::max(vmax, std::hypot(g.vx_m_s, g.vy_m_s) +
                              std::fabs(g.omega_rad_s) * 0.5 * g.diameter_m * g.kind.lengthInDiameters());
    top = std::max(top, g.y_m);
  }
  for (const Wall& w : s.walls)
    if (w.ny > 0) floor_y = std::min(floor_y, w.offset_m);
  const double drop = floor_y < 1e300 ? std::max(0.0, top - floor_y) : 0.0;
  return 2 * vmax + std::sqrt(2 * s.world.gravity_m_s2 * drop);
}

TimeStep sceneTimeStep(const EngineScene& s, double smallest_diameter_m, double impact_speed, bool polygons) {
  TimeStepRequest q;
  q.polygons = polygons;
  q.grain = s.world.grain;
  q.wall = s.world.wall;
  q.contact = s.world.contact;
  q.mass_model = s.world.mass_model;
  q.smallest_diameter_m = smallest_diameter_m;
  q.impact_speed_m_s = s.impact_speed_m_s > 0 ? s.impact_speed_m_s : impact_speed;
  q.steps_per_contact = s.steps_per_contact;
  q.dt_s = s.dt_s;
  q.force_dt = s.force_dt;
  try {
    return chooseTimeStep(q);
  } catch (const std::invalid_argument& e) {
    throw SceneError(s.file + ": [simulation] " + e.what());
  }
}

void refuseImpossibleStart(const World& world, const EngineScene& scene) {
  if (scene.allow_initial_overlap) return;
  for (const ContactRecord& c : world.contacts()) {
    double r = 0.5 * scene.grains[c.grain_i].diameter_m;
    if (c.grain_j >= 0) r = std::min(r, 0.5 * scene.grains[c.grain_j].diameter_m);
    if (c.overlap_m <= kMaxInitialOverlap * r) continue;
    const std::string other = c.grain_j >= 0 ? "[[grain]] #" + std::to_string(c.grain_j + 1) : "the wall '" + c.wall + "'";
    throw SceneError(scene.file + ": [[grain]] #" + std::to_string(c.grain_i + 1) + " starts inside " + other + " by " +
                     std::to_string(c.overlap_m / r) + " of its radius (at most " + std::to_string(kMaxInitialOverlap) +
                     " allowed); move it, or set [simulation] allow_initial_overlap = true to start so");
  }
}

World buildWorld(const EngineScene& s, double dt_s) {
  WorldSettings w = s.world;
  w.dt_s = dt_s;
  double dsum = 0;
  for (const GrainSpec& g : s.grains) dsum += g.diameter_m;
  if (!s.grains.empty()) w.length_unit_m = dsum / s.grains.size();
  World world(w);
  for (const Wall& wall : s.walls) world.addWall(wall);
  for (const GrainSpec& g : s.grains)
    world.addGrain(g.kind.shape(g.diameter_m), g.x_m, g.y_m, g.angle_rad, g.vx_m_s, g.vy_m_s, g.omega_rad_s);
  return world;
}

}  // namespace gc
