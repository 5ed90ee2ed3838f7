#include "experiments/column/collapse_meter.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/units.hpp"
#include "experiments/column/inertial_number.hpp"
#include "experiments/column/packing_structure.hpp"
#include "experiments/column/surface_profile.hpp"

namespace gc {

CollapseMeter::CollapseMeter(const ColumnScene& scene, const Packing& packing, const World& initial, double t_unit)
    : t_unit_(t_unit) {
  const GrainStore& g = initial.grains();
  for (double a : g.shape_area_m2) solid_area_ += a;
  // The initial total energy: the column starts at rest, with the elastic energy of its contacts.
  e0_ = initial.potentialEnergy_J() + initial.elasticEnergy_J();
  d_ = scene.column.diameter_m;
  // PRE Eq. 2: d_eff = d sqrt(k) for N_k; a capsule of the same elongation is given the same.
  d_eff_ = d_ * std::sqrt(scene.column.grain.lengthInDiameters());
  symmetric_ = packing.release == Release::BothWalls;
  h0_ = packing.height_m();
  x0_ = packing.half_width_m;
  g_ = scene.engine.world.gravity_m_s2;
  for (int b = 0; b < static_cast<int>(g.bodyCount()); ++b) all_bodies_.push_back(b);
  // Grains closer than 0.05 d count as connected: it keeps the front of a flowing deposit from
  // flickering as its grains touch and part. The rest speed is given in sqrt(g d), the escape
  // and settle times in tau.
  tracker_ = DepositTracker({0.05 * d_, scene.run.rest_speed * std::sqrt(g_ * d_), scene.run.escape_time_tau * t_unit,
                             scene.run.settle_time_tau * t_unit, scene.run.rest_moving_fraction});
}

CollapseSample CollapseMeter::measure(const World& w, DepositState* state) {
  CollapseSample s;
  s.t_s = w.time_s();
  s.tau = s.t_s / t_unit_;
  s.h_m = topNearAxis(w, 0.0, 2 * d_);
  const Deposit dep = tracker_.update(w);
  // Both walls removed: the column spreads to both sides; the front is the half extent.
  s.x_right_m = dep.deposit.right_m;
  s.x_left_m = dep.deposit.left_m;
  s.x_front_m = dep.deposit.front_m(symmetric_);
  s.x_cluster_m = dep.cluster.front_m(symmetric_);
  s.x_farthest_m = dep.all.front_m(symmetric_);
  s.Ep_star = w.potentialEnergy_J() / e0_;
  s.Ek_star = (w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J()) / e0_;
  s.Eel_star = w.elasticEnergy_J() / e0_;
  s.I = inertialNumber({d_eff_, s.x_front_m, x0_, s.h_m, h0_, s.t_s, solid_area_, g_});
  const PairList& p = w.pairs();
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.overlap_m[k] > 0) {
      ++s.contacts;
      s.max_overlap_over_d = std::max(s.max_overlap_over_d, p.overlap_m[k] / d_);
    }
  s.deposit_grains = static_cast<int>(dep.bodies.size());
  s.escaped_grains = dep.escaped_grains;
  s.escaped_mass_fraction = dep.escaped_mass_fraction;
  s.moving_fraction = dep.moving_fraction;
  s.x_thickness_m = thicknessFront(surfaceProfile(w, all_bodies_, d_), d_).front_m(symmetric_);
  *state = {s.t_s, s.h_m, s.x_front_m, s.moving_fraction, surfaceProfile(w, dep.bodies, d_)};
  for (double top : state->profile.top_m) s.deposit_top_m = std::max(s.deposit_top_m, top);
  return s;
}

bool RestWatch::update(const CollapseSample& s, DepositState state) {
  if (at_rest_ || s.tau <= 1 || !rest_.update(std::move(state))) return false;
  at_rest_ = true;
  since_s_ = rest_.since_s();
  at_rest_sample_ = s;
  return true;
}

void RestWatch::finish(CollapseSummary* s, const std::string& otherwise, double t_end_s) const {
  s->at_rest = at_rest_;
  s->end_reason = at_rest_ ? "deposit" : otherwise;
  s->t_rest_s = at_rest_ ? since_s_ : t_end_s;
  s->tau_rest = s->t_rest_s / t_unit_s_;
}

RestRule collapseRestRule(const ColumnScene& scene, double t_unit_s) {
  const RunSpec& run = scene.run;
  const double d = scene.column.diameter_m;
  return {run.rest_window_tau * t_unit_s, run.rest_profile_tolerance_d * d, run.rest_top_tolerance_d * d,
          run.rest_front_tolerance_d * d, run.rest_moving_fraction};
}

CollapseSummary summariseCollapse(const ColumnScene& scene, const Packing& packing, const TimeStep& dt,
                                  const CollapseSample& last, double t_end_s, long long steps) {
  const ColumnSpec& c = scene.column;
  CollapseSummary s;
  s.grains = static_cast<int>(packing.grains.size());
  // The grain type as the PRE article names it (N_k), capsules with their elongation ("capsule5").
  s.shape = c.grain.name();
  s.spheres = c.grain.spheres();
  s.elongation = c.grain.lengthInDiameters();
  s.diameter_m = c.diameter_m;
  s.polydispersity = c.polydispersity;
  s.release = packing.release == Release::BothWalls ? "both_walls" : "gate";
  s.preparation = !c.packing_file.empty()                    ? "file"
                  : c.preparation == Preparation::Random ? "random"
                                                         : "lattice";
  s.x0_m = packing.half_width_m;
  s.h0_m = packing.height_m();
  s.a = s.h0_m / s.x0_m;
  s.mu = scene.engine.world.grain.friction;
  s.e = scene.engine.world.grain.restitution;
  s.g_over_g0 = scene.engine.gravity_g0();
  s.dt_s = dt.dt_s;
  s.time_step = dt;
  s.seed = scene.engine.seed;
  s.solid_fraction = solidFraction(packing);
  s.h_inf_m = last.h_m;
  s.h_inf_over_h0 = last.h_m / s.h0_m;
  s.h_inf_over_x0 = last.h_m / s.x0_m;
  s.x_inf_m = last.x_front_m;
  s.x_star = (last.x_front_m - s.x0_m) / s.x0_m;
  s.Ep_star = last.Ep_star;
  s.Ek_star = last.Ek_star;
  s.Edis_star = last.Edis_star();
  s.deposit_grains = last.deposit_grains;
  s.escaped_grains = last.escaped_grains;
  s.escaped_mass_fraction = last.escaped_mass_fraction;
  s.x_star_cluster = (last.x_cluster_m - s.x0_m) / s.x0_m;
  s.x_star_farthest = (last.x_farthest_m - s.x0_m) / s.x0_m;
  s.x_inf_thickness_m = last.x_thickness_m;
  s.x_star_thickness = (last.x_thickness_m - s.x0_m) / s.x0_m;
  s.t_end_s = t_end_s;
  s.steps = steps;
  return s;
}

void RestWatch::save(StateWriter& w) const {
  w.tag("rest watch");
  rest_.save(w);
  w.put<char>(at_rest_);
  w.put(since_s_);
  w.put(at_rest_sample_);
}

void RestWatch::restore(StateReader& r) {
  r.expectTag("rest watch");
  rest_.restore(r);
  at_rest_ = r.get<char>() != 0;
  since_s_ = r.get<double>();
  at_rest_sample_ = r.get<CollapseSample>();
}

}  // namespace gc
