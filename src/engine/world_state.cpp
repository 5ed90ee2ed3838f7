// A world's state in a checkpoint: what a step reads that earlier steps wrote. What the world was
// built from (shapes, masses, walls, the contact law) is not saved: the resuming run builds the
// world again from its scene and packing, and restoreState checks that the two agree.
#include <cmath>
#include <memory>
#include <string>

#include "engine/contact/narrow_phase.hpp"
#include "engine/world.hpp"

namespace gc {

namespace {

// The grains' motion and forces (the first half kick of the next step reads the forces). The
// shapes' world positions are not saved: updateShapePositions recomputes them from the poses,
// as the step that wrote them did.
void saveGrains(const GrainStore& g, StateWriter& w) {
  w.tag("grains");
  for (const std::vector<double>* v : {&g.x_m, &g.y_m, &g.angle_rad, &g.vx_m_s, &g.vy_m_s, &g.omega_rad_s, &g.fx_N,
                                       &g.fy_N, &g.torque_N_m})
    w.putVector(*v);
}

void restoreGrains(GrainStore& g, StateReader& r) {
  r.expectTag("grains");
  const std::size_t n = g.bodyCount();
  for (std::vector<double>* v : {&g.x_m, &g.y_m, &g.angle_rad, &g.vx_m_s, &g.vy_m_s, &g.omega_rad_s, &g.fx_N,
                                 &g.fy_N, &g.torque_N_m})
    *v = r.getVector<double>(n, "a grain array");
  for (const std::vector<double>* v : {&g.x_m, &g.y_m, &g.angle_rad, &g.vx_m_s, &g.vy_m_s, &g.omega_rad_s, &g.fx_N,
                                       &g.fy_N, &g.torque_N_m})
    for (double x : *v)
      if (!std::isfinite(x)) r.fail("finite grain positions, velocities and forces");
  g.updateShapePositions();
}

}  // namespace

void World::saveState(StateWriter& w) const {
  if (!ready_) throw std::logic_error("World::saveState before prepare()");
  w.tag("world");
  w.putString(kernel_name_);
  w.put<std::uint64_t>(grains_.bodyCount());
  w.put<std::uint64_t>(grains_.shapeCount());
  w.put(settings_.dt_s);
  w.put(time_s_);
  w.put(steps_);
  saveGrains(grains_, w);
  walls_.save(w);
  pairs_.save(w);
  broadphase_->save(w);
  freezer_.save(w);
  motion_.save(w);
}

void World::restoreState(StateReader& r) {
  if (!ready_) prepare();
  r.expectTag("world");
  if (r.getString() != kernel_name_) r.fail("the contact law '" + kernel_name_ + "'");
  if (r.get<std::uint64_t>() != grains_.bodyCount()) r.fail(std::to_string(grains_.bodyCount()) + " grains");
  if (r.get<std::uint64_t>() != grains_.shapeCount()) r.fail(std::to_string(grains_.shapeCount()) + " shapes");
  if (r.get<double>() != settings_.dt_s) r.fail("the time step of this run");
  time_s_ = r.get<double>();
  steps_ = r.get<long long>();
  // The clock is the steps taken: t = steps dt to round-off (a step count changed alone would end
  // the run at once, or never).
  if (!(steps_ >= 0 && std::isfinite(time_s_) &&
        std::fabs(time_s_ - static_cast<double>(steps_) * settings_.dt_s) <= 1e-6 * time_s_ + settings_.dt_s))
    r.fail("a time equal to its steps times the time step");
  restoreGrains(grains_, r);
  walls_.restore(r);
  pairs_.restore(r);
  // Every pair names two shapes of this world, and the kind their families touch by: the pass
  // that reads a pair indexes the shape arrays with them and takes the contact path its kind names.
  const int shapes = static_cast<int>(grains_.shapeCount());
  for (std::size_t k = 0; k < pairs_.shape_a.size(); ++k) {
    const int a = pairs_.shape_a[k], b = pairs_.shape_b[k];
    if (a < 0 || b >= shapes) r.fail("pairs of the world's " + std::to_string(shapes) + " shapes");
    if (pairs_.kind[k] != pairKind(grains_, a, b)) r.fail("pair kinds that match their two shapes' families");
  }
  // A new tree: its layout need not be the saved one's, only its fat AABBs (broadphase.cpp).
  broadphase_ = std::make_unique<Broadphase>(LengthScale{settings_.length_unit_m});
  broadphase_->restore(grains_, pairs_, r);
  freezer_.restore(r, grains_.bodyCount());
  freezer_.refresh(grains_, pairs_);
  motion_.restore(r);
}

}  // namespace gc
