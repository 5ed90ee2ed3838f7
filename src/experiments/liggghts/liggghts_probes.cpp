#include "experiments/liggghts/liggghts_probes.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/families/registry.hpp"
#include "engine/time_step.hpp"
#include "engine/world.hpp"
#include "experiments/liggghts/liggghts_deck.hpp"
#include "output/number_format.hpp"

namespace gc {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double grainMass_kg(const ColumnScene& s) {
  return massProperties(circleGrain(s.column.diameter_m), s.engine.world.grain.density_kg_m3, MassModel::Sphere).mass_kg;
}

// A head-on pair: grain 1 at -x moving +v/2, grain 2 at +x moving -v/2, a gap of 1% of d.
struct Start {
  double x_m, y_m, vx_m_s;
};
std::vector<Start> probeStart(const ColumnScene& s, const LiggghtsProbe& p) {
  const double d = s.column.diameter_m;
  // The sliding grain touches the floor at zero overlap and settles onto it in the first contact
  // times (a 2.5e-7 m drop for thesis grains): its contact begins during the run. Started at the
  // static overlap instead, LIGGGHTS's first step takes 2.8e-3 m/s from v0 = 0.2 m/s (51 steps of
  // friction): it computes the forces of a run's setup without updating the tangential history, so
  // a contact sliding at t = 0 gets the dashpot gamma_t vt uncapped for the first half-step. In a
  // collapse every grain starts at rest, and nothing of it shows.
  if (p.rolling) return {{0.0, 0.5 * d, p.v_m_s}};
  const double x = 0.5 * (d + 0.01 * d);
  return {{-x, d, 0.5 * p.v_m_s}, {x, d, -0.5 * p.v_m_s}};
}

long long probeSteps(const ColumnScene& s, const LiggghtsProbe& p) {
  if (p.rolling) {
    const double mu = s.engine.world.wall.friction;
    return std::llround(2.0 * (2 * p.v_m_s / (7 * mu * s.engine.world.gravity_m_s2)) / p.dt_s);  // twice t_roll
  }
  return std::llround(3.0 * s.engine.steps_per_contact) + 10;  // through the contact and out
}

LiggghtsProbe makeProbe(const ColumnScene& s, const std::string& name, double v, bool rolling) {
  LiggghtsProbe p;
  p.name = name;
  p.v_m_s = v;
  p.rolling = rolling;
  const double d = s.column.diameter_m;
  const Material& gm = s.engine.world.grain;
  const Material& wm = s.engine.world.wall;
  const double m = grainMass_kg(s);
  // The contact time of the probe's contact at its speed: a pair (m* = m/2, R* = r/2) or a grain on
  // the floor (m* = m, R* = r).
  const double tc = rolling ? hertzContactTime_s(m, 0.5 * d, combine(gm, wm).Ystar_Pa, 0.1)
                            : hertzContactTime_s(0.5 * m, 0.25 * d, combine(gm, gm).Ystar_Pa, v);
  p.dt_s = tc / s.engine.steps_per_contact;
  std::vector<LiggghtsAtom> atoms;
  for (const Start& a : probeStart(s, p)) atoms.push_back({d, a.x_m, a.y_m});
  p.data = liggghtsDataText("probe " + name + " of the granular column collapse tool", atoms, gm.density_kg_m3,
                            0.5 + 4 * d, d, 4 * d);
  std::ostringstream k;
  k << "# LIGGGHTS 3.8 deck written by liggghts_compare --probes for " << liggghtsCommentText(s.engine.file) << ": probe " << name << "\n\n"
    << liggghtsDeckPreamble(gm, wm, 0.5 * d, p.dt_s, name + ".data") << liggghtsSlabPlanes(0.5 * d);
  const std::vector<Start> start = probeStart(s, p);
  for (std::size_t i = 0; i < start.size(); ++i)
    k << "set            atom " << i + 1 << " vx " << shortestNumber(start[i].vx_m_s) << " vy 0 vz 0\n";  // spins start at 0 (read_data)
  if (rolling) {
    k << "fix floor  all wall/gran model hertz tangential history primitive type 2 zplane 0.0\n"
      << "fix gravi  all gravity " << shortestNumber(s.engine.world.gravity_m_s2) << " vector 0.0 0.0 -1.0\n";
  }
  k << "fix integr all nve/sphere\n\n" << liggghtsFrameDump(1) << "run            " << probeSteps(s, p) << "\n";
  p.deck = k.str();
  return p;
}

// The restitution of a head-on pair from its state after the contact.
double reboundRatio(double vx1, double vx2, double v) { return (vx2 - vx1) / v; }

// The first time the contact point stops slipping (|vx + omega r| < 1e-3 v0) and the speed then.
struct Roll {
  double t_s = kNaN, v_m_s = kNaN;
};

}  // namespace

std::vector<LiggghtsProbe> liggghtsProbes(const ColumnScene& scene) {
  return {makeProbe(scene, "collision_0.1_m_s", 0.1, false), makeProbe(scene, "collision_1_m_s", 1.0, false),
          makeProbe(scene, "slide_to_roll", 0.2, true)};
}

ProbeMeasure probeTheory(const ColumnScene& s, const LiggghtsProbe& p) {
  if (!p.rolling) return {s.engine.world.grain.restitution, kNaN, kNaN};
  const double mu = s.engine.world.wall.friction, g = s.engine.world.gravity_m_s2;
  return {kNaN, 2 * p.v_m_s / (7 * mu * g), 5 * p.v_m_s / 7};
}

ProbeMeasure runProbeHere(const ColumnScene& s, const LiggghtsProbe& p) {
  WorldSettings w = s.engine.world;
  w.dt_s = p.dt_s;
  w.length_unit_m = s.column.diameter_m;
  w.mass_model = MassModel::Sphere;
  if (!p.rolling) w.gravity_m_s2 = 0;
  World world(w);
  if (p.rolling) world.addWall(floorWall(0.0));
  for (const Start& a : probeStart(s, p)) world.addGrain(circleGrain(s.column.diameter_m), a.x_m, a.y_m, 0, a.vx_m_s);
  const GrainStore& g = world.grains();
  const double r = 0.5 * s.column.diameter_m;
  const long long steps = probeSteps(s, p);
  for (long long k = 0; k < steps; ++k) {
    world.step();
    if (p.rolling && g.vx_m_s[0] + g.omega_rad_s[0] * r < 1e-3 * p.v_m_s) return {kNaN, world.time_s(), g.vx_m_s[0]};
  }
  if (p.rolling) return {kNaN, kNaN, kNaN};
  return {reboundRatio(g.vx_m_s[0], g.vx_m_s[1], p.v_m_s), kNaN, kNaN};
}

ProbeMeasure measureProbeFrames(const LiggghtsProbe& p, const std::vector<LiggghtsFrame>& frames) {
  if (frames.empty()) throw std::runtime_error("the probe " + p.name + "'s dump holds no frame");
  const std::size_t atoms = p.rolling ? 1 : 2;
  for (const LiggghtsFrame& f : frames)
    if (f.size() != atoms) throw std::runtime_error("the probe " + p.name + "'s dump does not hold its grains");
  if (!p.rolling) {
    const LiggghtsFrame& f = frames.back();
    return {reboundRatio(f.vx_m_s[0], f.vx_m_s[1], p.v_m_s), kNaN, kNaN};
  }
  for (const LiggghtsFrame& f : frames) {
    // Frames every step, as this tool checks every step.
    if (f.step > 0 && f.vx_m_s[0] + f.omega_rad_s[0] * f.radius_m[0] < 1e-3 * p.v_m_s)
      return {kNaN, static_cast<double>(f.step) * p.dt_s, f.vx_m_s[0]};
  }
  return {kNaN, kNaN, kNaN};
}

}  // namespace gc
