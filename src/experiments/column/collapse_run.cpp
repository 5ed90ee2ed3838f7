#include "experiments/column/collapse_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "scene/table_reader.hpp"
#include "experiments/column/collapse_meter.hpp"
#include "output/output_schema.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/observers/guard_check.hpp"
#include "experiments/column/packing_structure.hpp"
#include "experiments/column/observers/movie_frames.hpp"
#include "experiments/column/observers/paraview_frames.hpp"
#include "experiments/column/observers/progress_report.hpp"
#include "experiments/column/observers/snapshot_files.hpp"
#include "experiments/column/observers/summary_files.hpp"
#include "experiments/column/observers/timeseries_csv.hpp"

namespace gc {

CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& dir,
                            const std::string& label, const std::vector<CollapseObserver*>& extra) {
  const ColumnSpec& c = scene.column;
  const RunSpec& run = scene.run;
  refuseColumnsBeyondMemory(c, scene.engine.file);
  // The summary reports g / g0 and the world runs at gravity_m_s2: a scene whose two disagree
  // (one set without the other, not through setGravity_g0) would report the wrong g.
  if (std::fabs(scene.engine.world.gravity_m_s2 - scene.engine.gravity_g0 * kG0_m_s2) >
      1e-12 * std::max(1.0, scene.engine.world.gravity_m_s2))
    throw std::logic_error("the run's gravity (" + std::to_string(scene.engine.world.gravity_m_s2) +
                           " m/s^2) is not its g/g0 (" + std::to_string(scene.engine.gravity_g0) + ") times g0");
  const double g = scene.engine.world.gravity_m_s2;
  const double h0 = packing.height_m(), x0 = packing.half_width_m;
  const double t_unit = std::sqrt(2 * h0 / g);  // tau = t / sqrt(2 h0 / g) (gravity article Eq. 5)
  double dmin = 1e300;
  for (const PackedGrain& p : packing.grains) dmin = std::min(dmin, p.diameter_m);
  const TimeStep dt = sceneTimeStep(scene.engine, dmin, std::sqrt(2 * g * h0), scene.column.grain.isPolygon());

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
  RestWatch rest(scene, t_unit);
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
      for (CollapseObserver* o : observers) o->frame(context, schema::snapshotName(snapshots[next_snapshot]));
  };
  auto emit = [&](const CollapseSample& s) {
    for (CollapseObserver* o : observers) o->sample(context, s);
  };

  const auto start = std::chrono::steady_clock::now();
  for (CollapseObserver* o : observers) o->start(context);
  DepositState state;
  CollapseSample last = meter.measure(world, &state);
  emit(last);
  frames(0.0);
  while (world.steps() < max_steps) {
    world.step();
    for (CollapseObserver* o : observers)
      if (o->checkInterval() > 0 && world.steps() % o->checkInterval() == 0) o->check(context);
    frames(context.tau());
    if (world.steps() % every != 0) continue;
    last = meter.measure(world, &state);
    emit(last);
    if (rest.update(last, std::move(state)) && run.stop_at_rest) break;
  }
  for (CollapseObserver* o : observers) o->frame(context, "final");  // the deposit
  if (world.steps() % every != 0) {
    last = meter.measure(world, &state);
    emit(last);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  CollapseSummary s = summariseCollapse(scene, packing, dt, last, world.time_s(), world.steps());
  s.psi6 = psi6;
  rest.finish(&s, "max_tau", world.time_s());
  s.wall_s = wall;
  s.us_per_grain_step = 1e6 * wall / (static_cast<double>(world.steps()) * s.grains);
  for (CollapseObserver* o : observers) o->finish(context, s);
  return s;
}

}  // namespace gc
