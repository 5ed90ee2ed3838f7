#include "experiments/column/collapse_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/units.hpp"
#include "scene/table_reader.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/deposit.hpp"
#include "experiments/column/inertial_number.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/rest_test.hpp"
#include "experiments/column/observers/guard_check.hpp"
#include "experiments/column/packing_structure.hpp"
#include "experiments/column/observers/movie_frames.hpp"
#include "experiments/column/observers/paraview_frames.hpp"
#include "experiments/column/observers/progress_report.hpp"
#include "experiments/column/observers/snapshot_files.hpp"
#include "experiments/column/observers/summary_files.hpp"
#include "experiments/column/observers/timeseries_csv.hpp"

namespace gc {

namespace {

std::string tauName(double tau) {
  char b[32];
  std::snprintf(b, sizeof b, "tau_%.2f", tau);
  return b;
}

// The measurements of one sample (README "Definitions").
class CollapseMeter {
 public:
  CollapseMeter(const ColumnScene& scene, const Packing& packing, const World& world, double t_unit)
      : world_(world), t_unit_(t_unit) {
    const GrainStore& g = world.grains();
    for (std::size_t s = 0; s < g.shapeCount(); ++s)
      solid_area_ += kPi * g.shape_radius_m[s] * g.shape_radius_m[s] + 4 * g.shape_half_length_m[s] * g.shape_radius_m[s];
    // The initial total energy: the column starts at rest, with the elastic energy of its contacts.
    e0_ = world.potentialEnergy_J() + world.elasticEnergy_J();
    d_ = scene.column.diameter_m;
    // PRE Eq. 2: d_eff = d sqrt(k) for N_k; a capsule of the same elongation is given the same.
    d_eff_ = d_ * std::sqrt(scene.column.grain.lengthInDiameters());
    symmetric_ = packing.release == Release::BothWalls;
    h0_ = packing.height_m();
    x0_ = packing.half_width_m;
    g_ = scene.engine.world.gravity_m_s2;
    // Grains closer than 0.05 d count as connected: it keeps the front of a flowing deposit from
    // flickering as its grains touch and part. The rest speed is given in sqrt(g d), the escape
    // and settle times in tau.
    tracker_ = DepositTracker({0.05 * d_, scene.run.rest_speed * std::sqrt(g_ * d_), scene.run.escape_time_tau * t_unit,
                               scene.run.settle_time_tau * t_unit, scene.run.rest_moving_fraction});
  }

  /// One sample; `state` receives what the rest test reads of it.
  CollapseSample measure(DepositState* state) {
    const World& w = world_;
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
    *state = {s.t_s, s.h_m, s.x_front_m, s.moving_fraction, surfaceProfile(w, dep.bodies, d_)};
    for (double top : state->profile.top_m) s.deposit_top_m = std::max(s.deposit_top_m, top);
    return s;
  }

 private:
  const World& world_;
  double t_unit_;  // sqrt(2 h0 / g)
  DepositTracker tracker_{DepositRule{}};
  double solid_area_ = 0, e0_ = 0, d_ = 0, d_eff_ = 0, h0_ = 0, x0_ = 0, g_ = 0;
  bool symmetric_ = false;
};

CollapseSummary summarise(const ColumnScene& scene, const Packing& packing, const World& world, const TimeStep& dt,
                          const CollapseSample& last) {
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
  s.x0_m = packing.half_width_m;
  s.h0_m = packing.height_m();
  s.a = s.h0_m / s.x0_m;
  s.mu = scene.engine.world.grain.friction;
  s.e = scene.engine.world.grain.restitution;
  s.g_over_g0 = scene.engine.gravity_g0;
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
  s.t_end_s = world.time_s();
  s.steps = world.steps();
  return s;
}

}  // namespace

CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& dir,
                            const std::string& label, const std::vector<CollapseObserver*>& extra) {
  const ColumnSpec& c = scene.column;
  const RunSpec& run = scene.run;
  refuseColumnsBeyondMemory(c, scene.engine.file);
  const double g = scene.engine.world.gravity_m_s2;
  const double h0 = packing.height_m(), x0 = packing.half_width_m;
  const double t_unit = std::sqrt(2 * h0 / g);  // tau = t / sqrt(2 h0 / g) (gravity article Eq. 5)
  double dmin = 1e300;
  for (const PackedGrain& p : packing.grains) dmin = std::min(dmin, p.diameter_m);
  const TimeStep dt = sceneTimeStep(scene.engine, dmin, std::sqrt(2 * g * h0));

  World world = makeColumnWorld(scene, packing, dt.dt_s, g, /*walls_up=*/false);
  world.prepare();
  const double psi6 = bondOrientationalOrder(world.contacts(), static_cast<int>(packing.grains.size()));
  const CollapseContext context{scene, packing, world, dir, label, h0, x0, t_unit, run.max_tau * t_unit};

  // The outputs the scene asks for, then the caller's observers.
  std::vector<std::unique_ptr<CollapseObserver>> own;
  own.push_back(std::make_unique<GuardCheck>(dt.bound_s));
  own.push_back(std::make_unique<TimeSeriesCsv>());
  own.push_back(std::make_unique<SnapshotFiles>(run.pictures));
  if (run.paraview) own.push_back(std::make_unique<ParaViewFrames>());
  if (run.movie && run.pictures) own.push_back(std::make_unique<MovieFrames>(run.movie_interval_tau));
  if (run.progress) own.push_back(std::make_unique<ProgressReport>(label));
  own.push_back(std::make_unique<SummaryFiles>(run.pictures));
  std::vector<CollapseObserver*> observers;
  for (auto& o : own) observers.push_back(o.get());
  observers.insert(observers.end(), extra.begin(), extra.end());

  CollapseMeter meter(scene, packing, world, t_unit);
  const double d = c.diameter_m;
  DepositRestTest rest({run.rest_window_tau * t_unit, run.rest_profile_tolerance_d * d, run.rest_top_tolerance_d * d,
                        run.rest_front_tolerance_d * d, run.rest_moving_fraction});
  long long max_steps = 0;
  try {
    max_steps = checkedStepCount(run.max_tau * t_unit, dt.dt_s,
                                 scene.engine.file + ": [run] max_tau with [simulation] gravity_g0 and the time step");
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what());
  }
  const long long every = std::max(1LL, std::llround(run.output_interval_tau * t_unit / dt.dt_s));
  std::vector<double> snapshots = run.snapshot_tau;
  std::sort(snapshots.begin(), snapshots.end());
  std::size_t next_snapshot = 0;
  auto frames = [&](double tau) {
    for (; next_snapshot < snapshots.size() && tau >= snapshots[next_snapshot]; ++next_snapshot)
      for (CollapseObserver* o : observers) o->frame(context, tauName(snapshots[next_snapshot]));
  };
  auto emit = [&](const CollapseSample& s) {
    for (CollapseObserver* o : observers) o->sample(context, s);
  };

  const auto start = std::chrono::steady_clock::now();
  for (CollapseObserver* o : observers) o->start(context);
  DepositState state;
  CollapseSample last = meter.measure(&state);
  emit(last);
  frames(0.0);
  bool at_rest = false;
  double rest_since_s = 0;
  while (world.steps() < max_steps) {
    world.step();
    for (CollapseObserver* o : observers)
      if (o->checkInterval() > 0 && world.steps() % o->checkInterval() == 0) o->check(context);
    frames(context.tau());
    if (world.steps() % every != 0) continue;
    last = meter.measure(&state);
    emit(last);
    // The column cannot be at rest before its top had time to fall (tau = 1).
    if (!at_rest && last.tau > 1 && rest.update(std::move(state))) {
      at_rest = true;
      rest_since_s = rest.since_s();
      if (run.stop_at_rest) break;
    }
  }
  for (CollapseObserver* o : observers) o->frame(context, "final");  // the deposit
  if (world.steps() % every != 0) {
    last = meter.measure(&state);
    emit(last);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  CollapseSummary s = summarise(scene, packing, world, dt, last);
  s.psi6 = psi6;
  s.at_rest = at_rest;
  s.end_reason = at_rest ? "deposit" : "max_tau";
  s.t_rest_s = at_rest ? rest_since_s : world.time_s();
  s.tau_rest = s.t_rest_s / t_unit;
  s.wall_s = wall;
  s.us_per_grain_step = 1e6 * wall / (static_cast<double>(world.steps()) * s.grains);
  for (CollapseObserver* o : observers) o->finish(context, s);
  return s;
}

}  // namespace gc
