#include "experiments/liggghts/liggghts_replay.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "experiments/column/collapse_meter.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/packing_structure.hpp"
#include "experiments/dimensionless_time.hpp"

namespace gc {

namespace {

// The world of one frame: the packing's grains (kinds, diameters, angles) at the frame's positions
// and velocities, the column released, the clock at the frame's time.
World frameWorld(const ColumnScene& scene, const Packing& packing, const TimeStep& dt, const LiggghtsFrame& f) {
  Packing at = packing;
  for (std::size_t i = 0; i < at.grains.size(); ++i) {
    at.grains[i].x_m = f.x_m[i];
    at.grains[i].y_m = f.y_m[i];
  }
  World w = makeColumnWorld(scene, at, dt.dt_s, /*walls_up=*/false);
  GrainStore& g = w.grains();
  for (std::size_t i = 0; i < at.grains.size(); ++i) {
    g.vx_m_s[i] = f.vx_m_s[i];
    g.vy_m_s[i] = f.vy_m_s[i];
    g.omega_rad_s[i] = f.omega_rad_s[i];
  }
  w.prepare();
  w.setClock(static_cast<double>(f.step) * dt.dt_s, f.step);
  return w;
}

void checkFrame(const Packing& packing, const LiggghtsFrame& f) {
  if (f.size() != packing.grains.size())
    throw std::runtime_error("a LIGGGHTS frame (step " + std::to_string(f.step) + ") holds " + std::to_string(f.size()) +
                             " grains, the packing " + std::to_string(packing.grains.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::fabs(2 * f.radius_m[i] - packing.grains[i].diameter_m) > 1e-8 * packing.grains[i].diameter_m)
      throw std::runtime_error("grain id " + std::to_string(i + 1) + " of the LIGGGHTS frame at step " +
                               std::to_string(f.step) + " has radius " + std::to_string(f.radius_m[i]) +
                               " m, not the packing's: the dump is of another packing");
}

}  // namespace

LiggghtsMeasurement measureLiggghtsFrames(const ColumnScene& scene, const Packing& packing, const TimeStep& dt,
                                          const std::vector<LiggghtsFrame>& frames) {
  if (frames.empty() || frames.front().step != 0)
    throw std::runtime_error("the LIGGGHTS dump does not start at the release (step 0)");
  for (const LiggghtsFrame& f : frames) checkFrame(packing, f);
  // The first frame is the packing (as written to 10 digits) at rest.
  const LiggghtsFrame& f0 = frames.front();
  for (std::size_t i = 0; i < f0.size(); ++i) {
    const double tol = 1e-9 * std::max(1.0, std::fabs(packing.grains[i].x_m) + std::fabs(packing.grains[i].y_m)) + 1e-12;
    if (std::fabs(f0.x_m[i] - packing.grains[i].x_m) > tol || std::fabs(f0.y_m[i] - packing.grains[i].y_m) > tol ||
        f0.vx_m_s[i] != 0 || f0.vy_m_s[i] != 0)
      throw std::runtime_error("grain id " + std::to_string(i + 1) +
                               " of the LIGGGHTS dump's first frame is not the packing's grain at rest");
  }
  const double t_unit = tauUnit_s(packing.height_m(), scene.engine.world.gravity_m_s2);
  // The initial energy is this tool's packing at rest, as in runCollapse.
  World initial = makeColumnWorld(scene, packing, dt.dt_s, /*walls_up=*/false);
  initial.prepare();
  CollapseMeter meter(scene, packing, initial, t_unit);
  RestWatch rest(scene, t_unit);  // as runCollapse's
  LiggghtsMeasurement m;
  for (const LiggghtsFrame& f : frames) {
    const World w = frameWorld(scene, packing, dt, f);
    DepositState state;
    m.samples.push_back(meter.measure(w, &state));
    if (rest.update(m.samples.back(), std::move(state)) && scene.run.stop_at_rest) break;
  }
  const CollapseSample& last = m.samples.back();
  m.summary = summariseCollapse(scene, packing, dt, last, last.t_s, frames[m.samples.size() - 1].step);
  m.summary.psi6 = bondOrientationalOrder(initial.contacts(), static_cast<int>(packing.grains.size()));
  rest.finish(&m.summary, "end_of_dump", last.t_s);
  return m;
}

}  // namespace gc
