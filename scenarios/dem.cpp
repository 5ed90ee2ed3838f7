// dem SCENE --out DIR: runs any scene of listed grains (collision set-ups, boxes, ...) and writes
// DIR/grains.csv and DIR/contacts.csv at the scene's output interval.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "engine/guard.hpp"
#include "experiments/command_errors.hpp"
#include "experiments/step_loop.hpp"
#include "output/csv_writer.hpp"
#include "output/progress.hpp"
#include "scene/engine_scene.hpp"
#include "scene/table_reader.hpp"
#include "experiments/run_directory.hpp"
#include "output/number_format.hpp"
#include "output/output_folder.hpp"

namespace {

void writeState(const gc::World& w, gc::CsvWriter& grains, gc::CsvWriter& contacts) {
  const gc::GrainStore& g = w.grains();
  for (std::size_t i = 0; i < g.bodyCount(); ++i) {
    grains << w.time_s() << static_cast<long long>(i) << g.x_m[i] << g.y_m[i] << g.angle_rad[i]
           << g.vx_m_s[i] << g.vy_m_s[i] << g.omega_rad_s[i];
    grains.endRow();
  }
  for (const gc::ContactRecord& c : w.contacts()) {
    contacts << w.time_s() << c.grain_i << c.grain_j << c.wall << c.overlap_m << c.fn_N << c.ft_N;
    contacts.endRow();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs a DEM scene of listed grains and writes grains.csv and contacts.csv."};
  std::string scene_file, out_dir;
  bool quiet = false;
  app.add_option("scene", scene_file, "scene file (TOML, SI units)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (created if needed)")->required();
  app.add_flag("--quiet", quiet, "no progress lines");
  GC_PARSE(app, argc, argv);

  return gc::runReportingErrors(out_dir, [&]() {
    const gc::EngineScene scene = gc::loadEngineScene(scene_file);
    double dmin = 1e300;
    bool polygons = false;  // the area law of polygon grains has a contact time of its own
    for (const auto& g : scene.grains) {
      dmin = std::min(dmin, g.diameter_m);
      polygons = polygons || g.kind.isPolygon();
    }
    const gc::TimeStep dt = gc::sceneTimeStep(scene, dmin, gc::estimatedImpactSpeed(scene), polygons);
    gc::World world = gc::buildWorld(scene, dt.dt_s);
    world.prepare();
    gc::refuseImpossibleStart(world, scene);
    long long total = 0;
    try {
      total = gc::checkedStepCount(scene.duration_s, dt.dt_s, scene_file + ": [simulation] duration_s and dt_s");
    } catch (const std::invalid_argument& e) {
      throw gc::SceneError(e.what());
    }
    const long long every = std::max(1LL, std::llround(scene.output_interval_s / dt.dt_s));
    // grains.csv holds a row per grain per output: bounded before anything runs, as swe's profiles.
    const double rows = (static_cast<double>(total / every) + 2) * static_cast<double>(scene.grains.size());
    if (rows > gc::kMaxOutputRows)
      throw gc::SceneError(scene_file + ": [simulation] output_interval_s = " + gc::shortestNumber(scene.output_interval_s) +
                           " would write " + gc::shortestNumber(rows) + " rows of grains.csv (at most " +
                           gc::shortestNumber(gc::kMaxOutputRows) + "): give an interval of at least " +
                           gc::shortestNumber(scene.duration_s * static_cast<double>(scene.grains.size()) / gc::kMaxOutputRows) + " s");
    gc::OutputFolder folder(out_dir, "dem", gc::FolderUse::Fresh);
    std::printf("%s: %zu grains, %s\n%s\n", scene_file.c_str(), scene.grains.size(),
                gc::describe(scene.world.contact).c_str(), dt.describe().c_str());

    gc::writeManifest(out_dir, scene_file, scene.seed, dt);
    gc::CsvWriter grains(out_dir + "/grains.csv", {"t_s", "id", "x_m", "y_m", "angle_rad", "vx_m_s",
                                                   "vy_m_s", "omega_rad_s"});
    gc::CsvWriter contacts(out_dir + "/contacts.csv",
                           {"t_s", "i", "j", "wall", "overlap_m", "fn_N", "ft_N"});
    gc::GuardLimits limits;
    limits.dt_bound_s = dt.bound_s;
    gc::Progress progress("dem", 5.0, !quiet);
    world.prepare();
    limits.energy_ceiling_J = gc::energyCeiling(world, 0.01);
    writeState(world, grains, contacts);
    // The loop's parts: the guard every 200 steps, the rows written every `every` (and at the end), progress.
    gc::FunctionPart guard(200, [&](gc::World& w) {
      gc::checkWorld(w, limits);
      return false;
    });
    gc::FunctionPart written(every, [&](gc::World& w) {
      gc::checkWorld(w, limits);
      writeState(w, grains, contacts);
      return false;
    });
    gc::FunctionPart report(1, [&](gc::World& w) {
      progress.update(w.time_s(), scene.duration_s);
      return false;
    });
    gc::runStepLoop(world, total, {&guard, &written, &report});
    if (total % every != 0) {
      gc::checkWorld(world, limits);
      writeState(world, grains, contacts);
    }
    grains.commit();
    contacts.commit();
    std::printf("wrote %s/grains.csv and %s/contacts.csv (%lld steps, %.2f s)\n", out_dir.c_str(),
                out_dir.c_str(), total, progress.elapsed_s());
  });
}
