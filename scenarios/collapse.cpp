// collapse SCENE --out DIR: one column collapse. Prepares (or loads) the packing, releases it,
// measures it until the main deposit is at rest, and writes DIR/summary.csv, DIR/timeseries.csv,
// DIR/packing.csv, DIR/snapshots/, pictures and DIR/manifest.txt. Stopped by SIGTERM or Ctrl-C
// it writes DIR/checkpoint.bin and exits 4; collapse --resume DIR goes on from there to the files
// the uninterrupted run writes.
#include <sys/stat.h>

#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/stop_request.hpp"
#include "experiments/column/preparation.hpp"
#include "engine/guard.hpp"
#include "experiments/command_errors.hpp"
#include "experiments/run_directory.hpp"
#include "output/output_folder.hpp"
#include "scene/table_reader.hpp"

namespace {

// What a run was started with beyond its scene file, kept in its checkpoint so that
// `collapse --resume DIR` rebuilds the same run: the options, then the scene's text.
struct RunOptions {
  std::string scene_file, packing_file;
  std::optional<std::uint64_t> seed;
  std::optional<double> run_to_tau;
  std::optional<int> threads;
  bool quiet = false, no_pictures = false;
};

constexpr const char* kSceneSeparator = "--- scene file ---\n";

std::string describe(const RunOptions& o, const std::string& scene_text) {
  std::ostringstream s;
  s.precision(17);
  s << "scene_file=" << o.scene_file << "\npacking_file=" << o.packing_file << "\nseed="
    << (o.seed ? std::to_string(*o.seed) : "") << "\nrun_to_tau=";
  if (o.run_to_tau) s << *o.run_to_tau;
  s << "\nquiet=" << o.quiet << "\nno_pictures=" << o.no_pictures << "\n" << kSceneSeparator << scene_text;
  return s.str();
}

// The inverse of describe(), for a note this tool wrote; throws SceneError on anything else.
RunOptions parseNote(const std::string& note, const std::string& source, std::string* scene_text) {
  const std::size_t sep = note.find(kSceneSeparator);
  if (sep == std::string::npos) throw gc::SceneError(source + ": its note holds no scene");
  *scene_text = note.substr(sep + std::string(kSceneSeparator).size());
  RunOptions o;
  std::istringstream in(note.substr(0, sep));
  for (std::string line; std::getline(in, line);) {
    const std::size_t eq = line.find('=');
    const std::string key = line.substr(0, eq), value = eq == std::string::npos ? "" : line.substr(eq + 1);
    if (key == "scene_file") o.scene_file = value;
    else if (key == "packing_file") o.packing_file = value;
    else if (key == "seed") { if (!value.empty()) o.seed = std::stoull(value); }
    else if (key == "run_to_tau") { if (!value.empty()) o.run_to_tau = std::stod(value); }
    else if (key == "quiet") o.quiet = value == "1";
    else if (key == "no_pictures") o.no_pictures = value == "1";
    else throw gc::SceneError(source + ": unknown option '" + key + "' in its note");
  }
  return o;
}

// The scene as the options make it.
void applyOptions(const RunOptions& o, gc::ColumnScene* scene) {
  if (!o.packing_file.empty()) scene->column.packing_file = o.packing_file;
  if (o.seed && !scene->column.packing_file.empty())
    throw gc::SceneError("--seed " + std::to_string(*o.seed) + " has no effect on a run from a saved packing (" +
                         scene->column.packing_file + "): the seed only shapes a preparation; leave one of them out");
  if (o.seed) scene->engine.seed = *o.seed;
  if (o.run_to_tau) {
    scene->run.max_tau = *o.run_to_tau;
    scene->run.stop_at_rest = false;
  }
  if (o.quiet) scene->run.progress = false;
  if (o.no_pictures) scene->run.pictures = false;
}

void printResult(const gc::ColumnScene& scene, const gc::CollapseSummary& s, const std::string& out_dir) {
  if (s.at_rest)
    std::printf("deposit at rest from %.3f s (tau = %.2f); stopped at %.3f s", s.t_rest_s, s.tau_rest, s.t_end_s);
  else
    std::printf("NOT at rest: stopped at max_tau (%.3f s; the deposit numbers below are of the %d grains at rest "
                "so far, the flow's front is the farthest grain's)",
                s.t_end_s, s.deposit_grains);
  std::printf(", %lld steps in %.1f s (%.3f us per grain-step)\n", s.steps, s.wall_s, s.us_per_grain_step);
  std::printf("h_inf/h0 = %.4f   h_inf/x0 = %.4f   x* = %.4f   Edis* = %.4f\n", s.h_inf_over_h0,
              s.h_inf_over_x0, s.x_star, s.Edis_star);
  std::printf("outside the deposit: %d grains (%.2f%% of the mass); x* of the main cluster %.4f, of the "
              "farthest grain %.4f\n", s.escaped_grains, 100 * s.escaped_mass_fraction, s.x_star_cluster,
              s.x_star_farthest);
  // Disks that leave the front roll on the floor for ever without rolling resistance
  // (docs/end_of_collapse.md): the run-out of the deposit then leaves them out, and a user who
  // compares it with experiments should know how much.
  if (s.at_rest && s.escaped_mass_fraction > 0.05 && scene.engine.world.grain.rolling_friction == 0)
    std::fprintf(stderr,
                 "warning: %.1f%% of the mass left the deposit (more than 5%%): grains rolling away on the floor, "
                 "which without rolling resistance never stop. [material] rolling_friction (mu_r, with [contact] "
                 "rolling = \"elastic_plastic\") stops them; docs/end_of_collapse.md\n",
                 100 * s.escaped_mass_fraction);
  // What this run wrote, as its options made it.
  std::string files = "summary.csv, timeseries.csv, packing.csv, manifest.txt, snapshots/";
  if (scene.run.pictures) files += ", height_runout.png";
  if (scene.run.pictures && scene.run.movie) files += ", collapse.gif";
  if (scene.run.paraview) files += ", paraview/collapse.pvd";
  std::printf("files: %s/%s\n", out_dir.c_str(), files.c_str());
}

// Runs the collapse into the locked folder; a stop leaves a checkpoint and a manifest that says so.
int collapseInto(const gc::ColumnScene& scene, const gc::Packing& packing, const RunOptions& o,
                 const std::string& scene_text, const std::string& out_dir, gc::CheckpointPolicy policy) {
  policy.note = describe(o, scene_text);
  const std::string packing_note = "packing = " + (scene.column.packing_file.empty() ? std::string("prepared")
                                                                                      : scene.column.packing_file);
  try {
    const gc::CollapseSummary s = gc::runCollapse(scene, packing, out_dir, "collapse", {}, policy);
    gc::writeManifestWithText(out_dir, o.scene_file, scene_text, scene.engine.seed, s.time_step, packing_note);
    printResult(scene, s, out_dir);
  } catch (const gc::RunStopped& e) {
    gc::writeManifestWithText(out_dir, o.scene_file, scene_text, scene.engine.seed, e.time_step(),
                              packing_note + "\nstatus = stopped at step " + std::to_string(e.step()) +
                          " (checkpoint.bin: collapse --resume " + out_dir + " goes on)");
    std::fprintf(stderr, "%s\nresume with: collapse --resume %s\n", e.what(), out_dir.c_str());
    return gc::kExitStopped;
  }
  return gc::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs one granular column collapse and writes its CSV files and pictures."};
  RunOptions o;
  std::string out_dir, resume_dir;
  auto* scene_opt = app.add_option("scene", o.scene_file, "collapse scene file (TOML, SI units)")->check(CLI::ExistingFile);
  auto* out_opt = app.add_option("--out", out_dir, "output folder (created if needed)");
  auto* packing_opt = app.add_option("--packing", o.packing_file, "start from this packing.csv instead of preparing one "
                                                                  "(overrides [column] packing_file)");
  auto* seed_opt = app.add_option("--seed", o.seed, "the seed of the packing (overrides [simulation] seed)")
                       ->check(gc::kDecimalDigits);
  auto* tau_opt = app.add_option("--run-to-tau", o.run_to_tau, "go on to this tau whether or not the deposit is at rest "
                                                               "(overrides [run] max_tau and stop_at_rest)")
                      ->check(CLI::PositiveNumber);
  app.add_option("--threads", o.threads, "threads for the contact forces (overrides [simulation] threads; "
                                         "0: the cores available; default 1); the results do not depend on it")
      ->check(CLI::Range(0, gc::kMaxThreads));
  auto* quiet_opt = app.add_flag("--quiet", o.quiet, "no progress lines");
  auto* pictures_opt = app.add_flag("--no-pictures", o.no_pictures, "write CSV files only");
  app.add_option("--resume", resume_dir, "go on with the stopped run in this folder from its checkpoint.bin, "
                                         "with the scene and options it was started with")
      ->excludes(scene_opt)
      ->excludes(out_opt)
      ->excludes(packing_opt)
      ->excludes(seed_opt)
      ->excludes(tau_opt)
      ->excludes(quiet_opt)
      ->excludes(pictures_opt);
  GC_PARSE(app, argc, argv);
  if (resume_dir.empty() && (o.scene_file.empty() || out_dir.empty())) {
    std::fprintf(stderr, "usage: collapse SCENE --out DIR [options], or collapse --resume DIR (--help: all options)\n");
    return gc::kExitUsage;
  }
  // SIGTERM and Ctrl-C from now on end the run with a checkpoint between two steps.
  gc::installStopHandler();

  if (!resume_dir.empty()) {
    return gc::runReportingExitCode(resume_dir, [&]() -> int {
      // Only a folder a collapse wrote: --resume makes nothing (a typo'd path is an error, not a
      // new empty folder with this tool's marker in it).
      struct stat st;
      if (::lstat((resume_dir + "/" + gc::kMarkerFile).c_str(), &st) != 0)
        throw gc::SceneError("collapse --resume " + resume_dir + ": not the folder of a stopped run (" +
                             (::stat(resume_dir.c_str(), &st) == 0 ? "it holds no " + std::string(gc::kMarkerFile)
                                                                   : std::string("no such folder")) +
                             ")");
      // The folder is held (refused when another process runs in it) and kept as it is.
      gc::OutputFolder folder(resume_dir, "collapse", gc::FolderUse::Resume);
      const std::string source = resume_dir + "/" + gc::kCheckpointFile;
      std::string scene_text;
      const std::optional<int> threads = o.threads;
      o = parseNote(gc::checkpointNote(resume_dir), source, &scene_text);
      gc::ColumnScene scene = gc::parseColumnScene(scene_text, o.scene_file + " (its copy in " + source + ")");
      applyOptions(o, &scene);
      if (threads) scene.engine.world.threads = *threads;
      // The packing the run started from: prepared or loaded, packing.csv holds it exactly.
      const gc::Packing packing =
          gc::loadPacking(resume_dir + "/packing.csv", scene.column, scene.engine.allow_initial_overlap);
      std::printf("resuming %s (%s, %zu grains) from %s\n", resume_dir.c_str(), o.scene_file.c_str(),
                  packing.grains.size(), source.c_str());
      gc::CheckpointPolicy policy;
      policy.resume = true;
      return collapseInto(scene, packing, o, scene_text, resume_dir, policy);
    });
  }

  return gc::runReportingExitCode(out_dir, [&]() -> int {
    gc::ColumnScene scene = gc::loadColumnScene(o.scene_file);
    applyOptions(o, &scene);
    if (o.threads) scene.engine.world.threads = *o.threads;
    std::printf("%s: %d %s grains, %s\n", o.scene_file.c_str(), scene.column.grains, scene.column.grain.name().c_str(),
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
    gc::writeManifest(out_dir, o.scene_file, scene.engine.seed, gc::TimeStep{}, "status = incomplete (the run did not finish)");
    try {
      if (scene.column.packing_file.empty()) {
        gc::PreparationReport prep;
        packing = gc::prepareColumn(scene, &prep);
        std::printf("prepared %zu grains: settled after %.3f s simulated (%lld steps, dt = %.3g s) in %.1f s\n",
                    packing.grains.size(), prep.settle_time_s, prep.steps, prep.dt_s, prep.wall_s);
      }
    } catch (const gc::RunStopped& e) {
      folder.discard();  // nothing to go on from: the folder holds only the unfinished manifest
      std::fprintf(stderr, "%s\n", e.what());
      return gc::kExitStopped;
    } catch (...) {
      folder.discard();  // only the unfinished manifest was written: nothing to keep
      throw;
    }
    gc::savePacking(packing, out_dir + "/packing.csv");
    std::printf("column: x0 = %.5g m, h0 = %.5g m, a = %.3f\n", packing.half_width_m, packing.height_m(),
                packing.aspectRatio());
    return collapseInto(scene, packing, o, gc::sceneFileText(o.scene_file), out_dir, gc::CheckpointPolicy{});
  });
}
