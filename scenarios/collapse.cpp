// collapse SCENE --out DIR: one column collapse. Prepares (or loads) the packing, releases it,
// measures it until the main deposit is at rest, and writes DIR/summary.csv, DIR/timeseries.csv,
// DIR/packing.csv, DIR/snapshots/, pictures and DIR/manifest.txt.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <optional>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "engine/guard.hpp"
#include "experiments/command_errors.hpp"
#include "experiments/run_directory.hpp"
#include "output/output_folder.hpp"
#include "scene/table_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Runs one granular column collapse and writes its CSV files and pictures."};
  std::string scene_file, out_dir, packing_file;
  bool quiet = false, no_pictures = false;
  app.add_option("scene", scene_file, "collapse scene file (TOML, SI units)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (created if needed)")->required();
  app.add_option("--packing", packing_file, "start from this packing.csv instead of preparing one "
                                            "(overrides [column] packing_file)");
  std::optional<std::uint64_t> seed;
  std::optional<double> run_to_tau;
  app.add_option("--seed", seed, "the seed of the packing (overrides [simulation] seed)");
  app.add_option("--run-to-tau", run_to_tau, "go on to this tau whether or not the deposit is at rest "
                                             "(overrides [run] max_tau and stop_at_rest)")
      ->check(CLI::PositiveNumber);
  std::optional<int> threads;
  app.add_option("--threads", threads, "threads for the contact forces (overrides [simulation] threads; "
                                       "0: the cores available; default 1); the results do not depend on it")
      ->check(CLI::Range(0, gc::kMaxThreads));
  app.add_flag("--quiet", quiet, "no progress lines");
  app.add_flag("--no-pictures", no_pictures, "write CSV files only");
  GC_PARSE(app, argc, argv);

  return gc::runReportingErrors(out_dir, [&]() {
    gc::ColumnScene scene = gc::loadColumnScene(scene_file);
    if (!packing_file.empty()) scene.column.packing_file = packing_file;
    if (seed && !scene.column.packing_file.empty())
      throw gc::SceneError("--seed " + std::to_string(*seed) + " has no effect on a run from a saved packing (" +
                           scene.column.packing_file + "): the seed only shapes a preparation; leave one of them out");
    if (seed) scene.engine.seed = *seed;
    if (run_to_tau) {
      scene.run.max_tau = *run_to_tau;
      scene.run.stop_at_rest = false;
    }
    if (threads) scene.engine.world.threads = *threads;
    if (quiet) scene.run.progress = false;
    if (no_pictures) scene.run.pictures = false;
    std::printf("%s: %d %s grains, %s\n", scene_file.c_str(), scene.column.grains, scene.column.grain.name().c_str(),
                scene.column.packing_file.empty() ? "preparing the column" : "loading the packing");
    gc::Packing packing;
    if (!scene.column.packing_file.empty()) {
      packing = gc::loadPacking(scene.column.packing_file, scene.column, scene.engine.allow_initial_overlap);
      std::printf("loaded %zu grains from %s\n", packing.grains.size(), scene.column.packing_file.c_str());
    }
    // The folder is this run's from here: created, or an earlier collapse run's whose files go;
    // a second process into it is refused.
    gc::OutputFolder folder(out_dir, "collapse", gc::FolderUse::Fresh);
    if (folder.removed() > 0)
      std::fprintf(stderr, "note: %s held an earlier run; the %d files and folders it wrote were removed\n",
                   out_dir.c_str(), folder.removed());
    gc::writeManifest(out_dir, scene_file, scene.engine.seed, gc::TimeStep{}, "status = incomplete (the run did not finish)");
    try {
      if (scene.column.packing_file.empty()) {
        gc::PreparationReport prep;
        packing = gc::prepareColumn(scene, &prep);
        std::printf("prepared %zu grains: settled after %.3f s simulated (%lld steps, dt = %.3g s) in %.1f s\n",
                    packing.grains.size(), prep.settle_time_s, prep.steps, prep.dt_s, prep.wall_s);
      }
    } catch (...) {
      folder.discard();  // only the unfinished manifest was written: nothing to keep
      throw;
    }
    gc::savePacking(packing, out_dir + "/packing.csv");
    std::printf("column: x0 = %.5g m, h0 = %.5g m, a = %.3f\n", packing.half_width_m, packing.height_m(),
                packing.aspectRatio());

    const gc::CollapseSummary s = gc::runCollapse(scene, packing, out_dir);
    gc::writeManifest(out_dir, scene_file, scene.engine.seed, s.time_step,
                      "packing = " + (scene.column.packing_file.empty() ? std::string("prepared")
                                                                        : scene.column.packing_file));
    if (s.at_rest)
      std::printf("deposit at rest from %.3f s (tau = %.2f); stopped at %.3f s", s.t_rest_s, s.tau_rest, s.t_end_s);
    else
      std::printf("NOT at rest: stopped at max_tau (%.3f s)", s.t_end_s);
    std::printf(", %lld steps in %.1f s (%.3f us per grain-step)\n", s.steps, s.wall_s, s.us_per_grain_step);
    std::printf("h_inf/h0 = %.4f   h_inf/x0 = %.4f   x* = %.4f   Edis* = %.4f\n", s.h_inf_over_h0,
                s.h_inf_over_x0, s.x_star, s.Edis_star);
    std::printf("outside the deposit: %d grains (%.2f%% of the mass); x* of the main cluster %.4f, of the "
                "farthest grain %.4f\n", s.escaped_grains, 100 * s.escaped_mass_fraction, s.x_star_cluster,
                s.x_star_farthest);
    // What this run wrote, as its options made it.
    std::string files = "summary.csv, timeseries.csv, packing.csv, manifest.txt, snapshots/";
    if (scene.run.pictures) files += ", height_runout.png";
    if (scene.run.pictures && scene.run.movie) files += ", collapse.gif";
    if (scene.run.paraview) files += ", paraview/collapse.pvd";
    std::printf("files: %s/%s\n", out_dir.c_str(), files.c_str());
  });
}
