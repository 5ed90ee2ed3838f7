// gravity_study SCENE --out DIR: the gravity article's study. Columns of several aspect ratios are
// prepared once (at [column] prepare_gravity_g0 with the scene's friction) and each collapses at
// every friction mu and gravity g/g0 of the grid, from the same initial state. One collapse per
// core; finished runs are skipped, so an interrupted study resumes. DIR/summary.csv collects one
// row per run.
//
// --plan, --task ID and --collect run the same study as independent tasks (a Slurm job array:
// scenarios/slurm/); study_command_line.hpp lists the modes.
//
// The grid is the [study] table of the scene; without one it is the thesis's Table 4.1, and with
// --quick a small grid for a first look.
#include "output/command_line.hpp"
#include "study_command_line.hpp"

#include <cstdio>

#include "experiments/study/study_grid.hpp"
#include "scene/table_reader.hpp"
#include "engine/units.hpp"

namespace {

// Thesis Table 4.1. Its a row lists 10 columns although the text says 11; the 10 listed are used.
const std::vector<double> kThesisAspectRatios = {22.53, 14.63, 5.75, 4.55, 3.70, 3.08, 2.58, 2.20, 1.67, 1.50};
const std::vector<double> kThesisFriction = {0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95};
const std::vector<double> kThesisGravity = {0.1, 0.2, 0.3, 0.4, 0.5, 1.0, 10.0};

const std::vector<double> kQuickAspectRatios = {1.5, 3.0, 6.0};
const std::vector<double> kQuickFriction = {0.5, 0.95};
const std::vector<double> kQuickGravity = {0.1, 1.0, 10.0};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Collapses prepared columns at every friction and gravity of a grid, in parallel."};
  gc::StudyCommandLine cmd;
  cmd.addTo(app, "collapse scene with an optional [study] table", "a small grid (3 columns x 2 mu x 3 g) instead of Table 4.1");
  GC_PARSE(app, argc, argv);
  const std::string& scene_file = cmd.scene_file;
  const std::string& out_dir = cmd.out_dir;
  const bool quick = cmd.quick;
  const int threads = cmd.resolvedThreads();

  try {
    gc::TableReader r = gc::TableReader::open(scene_file);
    const gc::ColumnScene base = gc::readColumnScene(r);
    gc::TableReader study = r.table("study");
    const auto aspect = study.numbers("aspect_ratios", quick ? kQuickAspectRatios : kThesisAspectRatios, gc::Range::closed(0.01, 1000));
    const auto friction = study.numbers("friction", quick ? kQuickFriction : kThesisFriction, gc::Range::nonNegative());
    const auto gravity = study.numbers("gravity_g0", quick ? kQuickGravity : kThesisGravity, {0, 1000, true, false});
    // Packings per column (seeds seed ... seed + packings - 1): the scatter between packings is the
    // error bar of each column's mean (scaling fits through the means).
    const int packings = static_cast<int>(study.integer("packings", 1, 1, 1000));
    study.rejectUnknownKeys();
    r.rejectUnknownKeys();
    if (base.column.half_width_m > 0)
      throw gc::SceneError(scene_file + ": [column] half_width_m is set, but a study makes its columns from "
                                        "[study] aspect_ratios; remove half_width_m");

    gc::refuseDuplicates(aspect, study.name("aspect_ratios"));
    gc::refuseDuplicates(friction, study.name("friction"));
    gc::refuseDuplicates(gravity, study.name("gravity_g0"));
    const gc::StudyPlan plan = gc::gravityStudyPlan(base, aspect, friction, gravity, out_dir, packings);
    if (!cmd.plan && cmd.task < 0 && !cmd.collect)
      std::printf("%zu columns x %d packings x %zu mu x %zu g = %zu runs, %d at a time\n", aspect.size(), packings,
                  friction.size(), gravity.size(), plan.runs.size(), threads);
    return cmd.run(plan);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
