// liggghts_compare SCENE --out DIR: one collapse by both codes from the same packing.
// Prepares (or loads) the scene's packing, collapses it with this tool (DIR/this_tool/), writes a
// LIGGGHTS deck for exactly that packing and physics (DIR/liggghts/in.collapse, grains.data), runs
// LIGGGHTS when it is installed, measures its frames with this tool's own measurement code, and
// writes DIR/comparison_timeseries.csv, DIR/comparison_summary.csv and DIR/comparison.png.
// Without LIGGGHTS it writes the deck and says how to run it; run again once DIR/liggghts holds
// LIGGGHTS's dump and log, and the run of that same deck is measured instead of repeated.
// With --probes it runs the particle-level cross-checks instead (liggghts_probes.hpp) with the
// scene's materials: DIR/probes.csv, each code against theory.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include <unistd.h>

#include "output/new_file.hpp"
#include "output/output_folder.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/observers/sample_record.hpp"
#include "experiments/column/preparation.hpp"
#include "experiments/command_errors.hpp"
#include "experiments/liggghts/code_comparison.hpp"
#include "experiments/liggghts/liggghts_deck.hpp"
#include "experiments/liggghts/liggghts_dump.hpp"
#include "experiments/liggghts/liggghts_probes.hpp"
#include "experiments/liggghts/liggghts_process.hpp"
#include "experiments/liggghts/liggghts_replay.hpp"
#include "experiments/run_directory.hpp"
#include "output/child_process.hpp"
#include "output/csv_writer.hpp"

namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return in ? s.str() : std::string();
}

// Removes what an earlier LIGGGHTS run wrote into `dir`, before it runs again there (LIGGGHTS
// would follow a link planted under these names): only names this folder's ledger lists.
void removeEarlierOutput(const std::string& dir, const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    const std::string path = dir + "/" + n;
    if (gc::ledgerLists(path)) ::unlink(path.c_str());  // unlink removes a link, never its target
  }
}

// The probes: this tool, LIGGGHTS (when installed), theory, into DIR/probes.csv.
void runProbes(const gc::ColumnScene& scene, const std::string& out_dir, const std::string& program) {
  const std::string found = gc::findOnPath(program);
  gc::CsvWriter csv(out_dir + "/probes.csv", {"probe", "quantity", "dt_s", "theory", "this_tool", "liggghts",
                                              "this_tool_relative_error", "liggghts_relative_error"});
  std::printf("%-18s %-12s %12s %12s %12s\n", "probe", "quantity", "theory", "this_tool", "liggghts");
  for (const gc::LiggghtsProbe& p : gc::liggghtsProbes(scene)) {
    const std::string dir = out_dir + "/probes/" + p.name;
    gc::makeFolder(out_dir + "/probes");
    gc::makeFolder(dir);
    gc::writeFileAtomically(dir + "/" + p.name + ".data", p.data);
    gc::writeFileAtomically(dir + "/in." + p.name, p.deck);
    const gc::ProbeMeasure theory = gc::probeTheory(scene, p), here = gc::runProbeHere(scene, p);
    gc::ProbeMeasure there{NAN, NAN, NAN};
    if (!found.empty()) {
      removeEarlierOutput(dir, {"collapse.dump", "log." + p.name, "screen.txt"});
      gc::runLiggghts(found, dir, "in." + p.name, "log." + p.name);
      for (const std::string& f : std::vector<std::string>{"collapse.dump", "log." + p.name}) gc::recordCreated(dir + "/" + f);
      there = gc::measureProbeFrames(p, gc::readLiggghtsDump(dir + "/collapse.dump"));
    }
    auto row = [&](const char* quantity, double t, double a, double b) {
      csv << p.name << quantity << p.dt_s << t << a;
      if (std::isnan(b)) {
        csv.empty();
      } else {
        csv << b;
      }
      csv << (a - t) / t;
      if (std::isnan(b)) {
        csv.empty();
      } else {
        csv << (b - t) / t;
      }
      csv.endRow();
      std::printf("%-18s %-12s %12.6g %12.6g %12.6g\n", p.name.c_str(), quantity, t, a, b);
    };
    if (p.rolling) {
      row("t_roll_s", theory.t_roll_s, here.t_roll_s, there.t_roll_s);
      row("v_roll_m_s", theory.v_roll_m_s, here.v_roll_m_s, there.v_roll_m_s);
    } else {
      row("restitution", theory.restitution, here.restitution, there.restitution);
    }
  }
  csv.commit();
  if (found.empty())
    std::printf("LIGGGHTS (%s) is not installed: the decks are in %s/probes/*/ (apt-get install liggghts)\n",
                program.c_str(), out_dir.c_str());
  std::printf("files: %s/probes.csv\n", out_dir.c_str());
}

// The column: the scene's packing file, or one prepared now; saved as out_dir/packing.csv, the
// packing both codes start from.
gc::Packing columnPacking(const gc::ColumnScene& scene, const std::string& out_dir) {
  gc::Packing packing;
  if (!scene.column.packing_file.empty()) {
    packing = gc::loadPacking(scene.column.packing_file, scene.column, scene.engine.allow_initial_overlap);
  } else {
    gc::PreparationReport prep;
    packing = gc::prepareColumn(scene, &prep);
    std::printf("prepared %zu grains: settled after %.3f s simulated in %.1f s\n", packing.grains.size(),
                prep.settle_time_s, prep.wall_s);
  }
  gc::savePacking(packing, out_dir + "/packing.csv");
  std::printf("column: %zu grains, x0 = %.5g m, h0 = %.5g m, a = %.3f\n", packing.grains.size(), packing.half_width_m,
              packing.height_m(), packing.aspectRatio());
  return packing;
}

// LIGGGHTS on the deck of this packing and step, in theirs_dir: a finished run of the same deck
// already there (LIGGGHTS run by hand, or an earlier call) is measured, not repeated. Returns its
// frames and loop time, or nothing when LIGGGHTS is not installed (the deck is then written and the
// way to run it printed).
struct LiggghtsResult {
  std::vector<gc::LiggghtsFrame> frames;
  gc::LiggghtsLoopTime cost;
};
std::optional<LiggghtsResult> liggghtsRun(const gc::ColumnScene& scene, const gc::Packing& packing,
                                          const gc::LiggghtsRunSpec& spec, const std::string& theirs_dir,
                                          const std::string& program) {
  const std::string deck = gc::liggghtsCollapseDeck(scene, packing, spec, "grains.data");
  const std::string deck_path = theirs_dir + "/in.collapse", log = "log.collapse";
  const bool same_deck = fileText(deck_path) == deck;
  const std::string dump_path = theirs_dir + "/collapse.dump";
  const std::optional<gc::LiggghtsLoopTime> earlier = gc::readLiggghtsLoopTime(theirs_dir + "/" + log);
  // An earlier run of the same deck is reused only when its dump reaches the run's last frame (an
  // interrupted LIGGGHTS logs a loop time for every planned step all the same); the frames read
  // to tell are the ones measured.
  std::vector<gc::LiggghtsFrame> earlier_frames;
  if (same_deck && earlier && std::filesystem::exists(dump_path)) {
    try {
      earlier_frames = gc::readLiggghtsDump(dump_path);
    } catch (const std::runtime_error&) {
      // a frame cut short by the interruption: run it again
    }
  }
  const bool reuse = !earlier_frames.empty() && spec.finishedAt(earlier_frames.back().step);
  std::optional<gc::LiggghtsLoopTime> cost = earlier;
  if (!reuse) {
    removeEarlierOutput(theirs_dir, {"collapse.dump", "log.collapse", "screen.txt"});
    gc::writeFileAtomically(theirs_dir + "/grains.data", gc::liggghtsDataFile(scene, packing));
    gc::writeFileAtomically(deck_path, deck);
    const std::string found = gc::findOnPath(program);
    if (found.empty()) {
      std::printf("LIGGGHTS (%s) is not installed: wrote %s and grains.data. Install it (apt-get install "
                  "liggghts, about 1.3 GB), or run it elsewhere:\n  cd %s && liggghts -in in.collapse -log "
                  "log.collapse\nthen run this command again: it measures that run.\n",
                  program.c_str(), deck_path.c_str(), theirs_dir.c_str());
      return std::nullopt;
    }
    std::printf("running %s -in in.collapse in %s (%.3f s simulated, %lld steps)\n", found.c_str(),
                theirs_dir.c_str(), spec.duration_s, spec.steps());
    cost = gc::runLiggghts(found, theirs_dir, "in.collapse", log);
    for (const char* f : {"collapse.dump", "log.collapse"}) gc::recordCreated(theirs_dir + "/" + f);
  } else {
    std::printf("measuring the LIGGGHTS run already in %s (same deck)\n", theirs_dir.c_str());
  }
  LiggghtsResult r{reuse ? std::move(earlier_frames) : gc::readLiggghtsDump(dump_path), *cost};
  if (!spec.finishedAt(r.frames.back().step))
    throw std::runtime_error(dump_path + " ends at step " + std::to_string(r.frames.back().step) + " of the " +
                             std::to_string(spec.steps()) + " the deck runs: LIGGGHTS stopped early");
  return r;
}

// The comparison's files (comparison_timeseries.csv, comparison_summary.csv, comparison.png) and
// its table on the terminal.
void reportComparison(const gc::ColumnScene& scene, const std::string& scene_file, const std::string& out_dir,
                      const gc::CodeRun& a, const gc::CodeRun& b, double h0, double x0, double t_unit) {
  const gc::CurveGap gap = gc::largestCurveGap(a, b, h0, x0);
  gc::writeComparisonTimeSeries(out_dir + "/comparison_timeseries.csv", a, b, h0, x0);
  // The height has settled once it stays within the rest test's top tolerance ([run] rest_top_tolerance_d).
  const double settle_tol = scene.run.rest_top_tolerance_d * scene.column.diameter_m;
  gc::writeComparisonSummary(out_dir + "/comparison_summary.csv", a, b, gap, settle_tol, t_unit);
  if (scene.run.pictures)
    gc::plotComparison(out_dir + "/comparison.png", out_dir + "/comparison_timeseries.csv", a, b,
                       scene_file + ": this tool and LIGGGHTS from one packing");
  std::printf("%-10s %10s %8s %10s %8s %14s %14s\n", "code", "h_inf/h0", "x*", "t_rest_s", "at_rest",
              "tau_h_settled", "us/grain-step");
  for (const gc::CodeRun* r : {&a, &b})
    std::printf("%-10s %10.4f %8.4f %10.3f %8d %14.2f %14.3f\n", r->code.c_str(), r->summary.h_inf_over_h0,
                r->summary.x_star, r->summary.t_rest_s, r->summary.at_rest ? 1 : 0,
                gc::heightSettledTime_s(r->samples, settle_tol) / t_unit, r->summary.us_per_grain_step);
  const double t_common = std::min(a.samples.back().t_s, b.samples.back().t_s);
  for (const gc::CodeRun* r : {&a, &b}) {
    const gc::CollapseSample& at = gc::sampleAt(r->samples, t_common);
    std::printf("%-10s at t = %.3f s: h/h0 = %.4f, x* = %.4f\n", r->code.c_str(), t_common, at.h_m / h0,
                (at.x_front_m - x0) / x0);
  }
  std::printf("largest gap: |dh*| = %.4f at tau = %.2f, |dx*| = %.4f at tau = %.2f\n", gap.h_star, gap.tau_h,
              gap.x_star, gap.tau_x);
  std::printf("files: %s/comparison_summary.csv, comparison_timeseries.csv, comparison.png\n", out_dir.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Collapses one column with this tool and with LIGGGHTS from the same packing and compares them."};
  std::string scene_file, out_dir, packing_file, program = "liggghts";
  double duration_factor = 1.5, dump_interval_tau = 0.05;
  bool quiet = false, probes = false;
  app.add_option("scene", scene_file, "collapse scene file (TOML, SI units)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (created if needed)")->required();
  app.add_option("--packing", packing_file, "start from this packing.csv instead of preparing one");
  std::optional<std::uint64_t> seed;
  app.add_option("--seed", seed, "the seed of the packing (overrides [simulation] seed)")->check(gc::kDecimalDigits);
  app.add_option("--liggghts", program, "the LIGGGHTS executable (default: liggghts on PATH)");
  app.add_option("--duration-factor", duration_factor,
                 "LIGGGHTS runs this many times this tool's simulated time (default 1.5), so that its deposit "
                 "can come to rest later")
      ->check(CLI::Range(1.0, 10.0));
  app.add_option("--dump-interval-tau", dump_interval_tau, "LIGGGHTS's frames every this much tau (default 0.05)")
      ->check(CLI::Range(0.001, 1.0));
  app.add_flag("--quiet", quiet, "no progress lines");
  app.add_flag("--probes", probes, "run the particle-level cross-checks (a binary collision at 0.1 and 1 m/s, "
                                   "sliding to rolling) with the scene's materials instead of the collapse");
  GC_PARSE(app, argc, argv);

  return gc::runReportingErrors(out_dir, [&]() {
    gc::ColumnScene scene = gc::loadColumnScene(scene_file);
    gc::checkLiggghtsCanRun(scene);  // before anything runs
    if (!packing_file.empty()) scene.column.packing_file = packing_file;
    if (seed) scene.engine.seed = *seed;
    if (quiet) scene.run.progress = false;
    // The folder keeps a LIGGGHTS run made earlier from the same deck (it is measured, not run
    // again), so an earlier comparison's files are replaced one by one, not all removed first.
    gc::OutputFolder folder(out_dir, "liggghts_compare", gc::FolderUse::Resume);
    if (probes) {
      runProbes(scene, out_dir, program);
      return;
    }
    const std::string ours_dir = out_dir + "/this_tool", theirs_dir = out_dir + "/liggghts";
    const gc::OutputFolder ours_folder(ours_dir, "collapse", gc::FolderUse::Fresh);
    gc::makeFolder(theirs_dir);

    const gc::Packing packing = columnPacking(scene, out_dir);
    const double h0 = packing.height_m(), x0 = packing.half_width_m;

    // This tool.
    gc::SampleRecord ours;
    const gc::CollapseSummary s = gc::runCollapse(scene, packing, ours_dir, "this tool", {&ours});
    gc::writeManifest(ours_dir, scene_file, scene.engine.seed, s.time_step, "packing = " + out_dir + "/packing.csv");
    std::printf("this tool: h_inf/h0 = %.4f, x* = %.4f, at rest from %.3f s; %lld steps of %.3g s, %.3f us per "
                "grain-step\n", s.h_inf_over_h0, s.x_star, s.t_rest_s, s.steps, s.dt_s, s.us_per_grain_step);

    // LIGGGHTS, at this tool's step for duration_factor times its simulated time.
    const double t_unit = std::sqrt(2 * h0 / scene.engine.world.gravity_m_s2);
    const gc::LiggghtsRunSpec spec{s.dt_s, duration_factor * s.t_end_s,
                                   std::max(1LL, std::llround(dump_interval_tau * t_unit / s.dt_s))};
    const std::optional<LiggghtsResult> theirs = liggghtsRun(scene, packing, spec, theirs_dir, program);
    if (!theirs) return;
    const gc::LiggghtsMeasurement m = gc::measureLiggghtsFrames(scene, packing, s.time_step, theirs->frames);
    gc::CodeRun a{"this_tool", ours.samples, s};
    gc::CodeRun b{"liggghts", m.samples, m.summary};
    b.summary.wall_s = theirs->cost.seconds;
    b.summary.us_per_grain_step = theirs->cost.usPerGrainStep();
    b.summary.steps = theirs->cost.steps;
    reportComparison(scene, scene_file, out_dir, a, b, h0, x0, t_unit);
  });
}
