// A world's state in a checkpoint: what a step reads that earlier steps wrote. What the world was
// built from (shapes, masses, walls, the contact law) is not saved: the resuming run builds the
// world again from its scene and packing, and restoreState checks that the two agree.
#include <memory>
#include <string>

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
  restoreGrains(grains_, r);
  walls_.restore(r);
  pairs_.restore(r);
  // A new tree: its layout need not be the saved one's, only its fat AABBs (broadphase.cpp).
  broadphase_ = std::make_unique<Broadphase>(LengthScale{settings_.length_unit_m});
  broadphase_->restore(grains_, pairs_, r);
  freezer_.restore(r, grains_.bodyCount());
  freezer_.refresh(grains_, pairs_);
  motion_.restore(r);
}

}  // namespace gc
