#include "experiments/column/collapse_run.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "experiments/dimensionless_time.hpp"
#include "scene/table_reader.hpp"
#include "experiments/column/collapse_meter.hpp"
#include "output/output_schema.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/observers/guard_check.hpp"
#include "experiments/column/packing_structure.hpp"
#include "experiments/column/stop_request.hpp"
#include "experiments/step_loop.hpp"
#include "experiments/column/observers/movie_frames.hpp"
#include "experiments/column/observers/paraview_frames.hpp"
#include "experiments/column/observers/progress_report.hpp"
#include "experiments/column/observers/snapshot_files.hpp"
#include "experiments/column/observers/summary_files.hpp"
#include "experiments/column/observers/timeseries_csv.hpp"

namespace gc {

CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& dir,
                            const std::string& label, const std::vector<CollapseObserver*>& extra,
                            const CheckpointPolicy& checkpoint) {
  const ColumnSpec& c = scene.column;
  const RunSpec& run = scene.run;
  refuseColumnsBeyondMemory(c, scene.engine.file);
  const double g = scene.engine.world.gravity_m_s2;
  const double h0 = packing.height_m(), x0 = packing.half_width_m;
  const double t_unit = tauUnit_s(h0, g);
  double dmin = 1e300;
  for (const PackedGrain& p : packing.grains) dmin = std::min(dmin, p.diameter_m);
  const TimeStep dt = sceneTimeStep(scene.engine, dmin, std::sqrt(2 * g * h0), scene.column.grain.isPolygon());

  World world = makeColumnWorld(scene, packing, dt.dt_s, /*walls_up=*/false);
  world.prepare();
  const double psi6 = bondOrientationalOrder(world.contacts(), static_cast<int>(packing.grains.size()));
  const CollapseContext context{scene, packing, world, dir, label, h0, x0, t_unit, run.max_tau * t_unit};

  // The outputs the scene asks for, then the caller's observers.
  std::vector<std::unique_ptr<CollapseObserver>> own;
  own.push_back(std::make_unique<GuardCheck>(dt.bound_s));
  own.push_back(std::make_unique<TimeSeriesCsv>());
  own.push_back(std::make_unique<SnapshotFiles>(run.pictures, run.picture_frame == "run"));
  if (run.paraview) own.push_back(std::make_unique<ParaViewFrames>(run.paraview_interval_tau));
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

  // Checkpoints: the header says what the run is made from (the world as released), the rest where
  // it stands; a resumed run reads them back in the same order (collapse_checkpoint.hpp).
  const double interval_s = checkpoint.interval_s < 0 ? run.checkpoint_interval_s : checkpoint.interval_s;
  StateWriter header;
  writeCheckpointHeader(header, scene, world, checkpoint.note);
  CollapseSample last;
  double wall_before_s = 0;  // of the run's earlier parts, before its last checkpoint
  auto saveCheckpoint = [&](double wall_s) {
    StateWriter w = header;
    w.tag("loop");
    w.put(world.steps());
    w.put(wall_s);
    w.put(last);
    w.put<std::uint64_t>(next_snapshot);
    meter.save(w);
    rest.save(w);
    w.put<std::uint64_t>(observers.size());
    for (CollapseObserver* o : observers) o->save(w);
    world.saveState(w);
    writeCheckpoint(dir, w);
  };

  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return wall_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  DepositState state;
  if (checkpoint.resume) {
    StateReader r = readCheckpoint(dir);
    checkCheckpointHeader(r, scene, world);
    r.expectTag("loop");
    const long long steps = r.get<long long>();
    wall_before_s = r.get<double>();
    last = r.get<CollapseSample>();
    next_snapshot = static_cast<std::size_t>(r.get<std::uint64_t>());
    meter.restore(r);
    rest.restore(r);
    if (r.get<std::uint64_t>() != observers.size()) r.fail(std::to_string(observers.size()) + " observers");
    for (CollapseObserver* o : observers) o->resume(context, r);
    world.restoreState(r);
    if (world.steps() != steps || !r.atEnd()) r.fail("a world at step " + std::to_string(steps) + " and nothing after");
  } else {
    for (CollapseObserver* o : observers) o->start(context);
    last = meter.measure(world, &state);
    emit(last);
    frames(0.0);
  }
  double next_checkpoint_s = interval_s > 0 ? elapsed_s() + interval_s : 1e300;
  // Between two steps: a checkpoint when one is due, and the end of the run when it was asked to stop.
  auto beforeStep = [&] {
    const int signal = stopRequested();
    const bool stop = signal != 0 || world.steps() == checkpoint.stop_before_step;
    if (stop || (interval_s > 0 && world.steps() % 64 == 0 && elapsed_s() >= next_checkpoint_s)) {
      saveCheckpoint(elapsed_s());
      next_checkpoint_s = elapsed_s() + interval_s;
      if (stop) {
        char what[256];
        std::snprintf(what, sizeof what, "%s at step %lld (t = %.6g s, tau = %.3f): checkpoint written",
                      signal == SIGTERM ? "stopped by SIGTERM" : signal == SIGINT ? "stopped by SIGINT" : "stopped",
                      world.steps(), world.time_s(), context.tau());
        throw RunStopped(std::string(what) + " to " + dir + "/" + kCheckpointFile, world.steps(), dt);
      }
    }
  };
  // The loop's parts, in the order they look after a step: the observers' own checks (the guard),
  // the snapshot frames, then every `every` steps the sample and the rest test, which ends the run.
  std::vector<std::unique_ptr<StepPart>> parts;
  for (CollapseObserver* o : observers)
    if (o->checkInterval() > 0)
      parts.push_back(std::make_unique<FunctionPart>(o->checkInterval(), [&context, o](World&) {
        o->check(context);
        return false;
      }));
  parts.push_back(std::make_unique<FunctionPart>(1, [&](World&) {
    frames(context.tau());
    return false;
  }));
  parts.push_back(std::make_unique<FunctionPart>(every, [&](World& w) {
    // The observers' checks (the guard) before a measurement too: the measurements index bins by
    // the grains' coordinates, which the guard first finds finite and inside the domain.
    for (CollapseObserver* o : observers)
      if (o->checkInterval() > 0 && w.steps() % o->checkInterval() != 0) o->check(context);
    last = meter.measure(w, &state);
    emit(last);
    return rest.update(last, std::move(state)) && run.stop_at_rest;
  }));
  std::vector<StepPart*> looking;
  for (auto& p : parts) looking.push_back(p.get());
  runStepLoop(world, max_steps, looking, beforeStep);
  for (CollapseObserver* o : observers) o->frame(context, "final");  // the deposit
  if (world.steps() % every != 0) {
    last = meter.measure(world, &state);
    emit(last);
  }
  const double wall = elapsed_s();

  // The deposit as the rest test saw it when it passed (the last sample, unless the run went on).
  CollapseSummary s = summariseCollapse(scene, packing, dt, rest.sampleAtRest() ? *rest.sampleAtRest() : last,
                                        world.time_s(), world.steps());
  s.psi6 = psi6;
  rest.finish(&s, "max_tau", world.time_s());
  s.wall_s = wall;
  s.us_per_grain_step = 1e6 * wall / (static_cast<double>(world.steps()) * s.grains);
  for (CollapseObserver* o : observers) o->finish(context, s);
  removeCheckpoint(dir);  // the run's files are complete: nothing to go on from
  return s;
}

}  // namespace gc
