// shape_study SCENE --out DIR: the PRE article's study of elongated grains. Columns of several
// grain types (N1 circles, N3, N5, N8 glued spheres, capsules of elongation 3, 5, 8) over a range
// of aspect ratios, one collapse each, one per core, resumable; DIR/summary.csv collects one row
// per run (collapse's columns, with shape and elongation) for `scaling`. --plan, --task ID and
// --collect run it as independent tasks (a Slurm job array: scenarios/slurm/).
//
// N_k grains and capsules of the same elongation are poured into the same box: the same N and
// the same x0 (the x0 that N_k grains need for the target a), so that they compare directly;
// capsules, of larger area, then stand taller, and each run reports the a it measured.
#include "output/command_line.hpp"
#include "study_command_line.hpp"

#include <cstdio>

#include "experiments/column/preparation.hpp"
#include "experiments/study/study_grid.hpp"
#include "scene/table_reader.hpp"

namespace {

// The PRE article: a in [0.3, 15] for N1, N3, N5 and a few N8 columns.
const std::vector<double> kAspectRatios = {0.3, 0.6, 1.0, 1.5, 2.5, 4.0, 6.0, 9.0, 15.0};
const std::vector<std::string> kShapes = {"N1", "N3", "N5", "N8", "capsule3", "capsule5", "capsule8"};
const std::vector<double> kQuickAspectRatios = {0.6, 2.0, 6.0};
const std::vector<std::string> kQuickShapes = {"N1", "N3", "capsule3"};


}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Collapses columns of circles, glued spheres N_k and capsules over a range of a, in parallel."};
  gc::StudyCommandLine cmd;
  cmd.addTo(app, "collapse scene with an optional [study] table", "a small grid (N1, N3, capsule3 at a = 0.6, 2, 6)");
  GC_PARSE(app, argc, argv);
  const std::string& scene_file = cmd.scene_file;
  const std::string& out_dir = cmd.out_dir;
  const bool quick = cmd.quick;
  const int threads = cmd.resolvedThreads();

  try {
    gc::TableReader r = gc::TableReader::open(scene_file);
    const gc::ColumnScene base = gc::readColumnScene(r);
    gc::TableReader study = r.table("study");
    const auto aspect = study.numbers("aspect_ratios", quick ? kQuickAspectRatios : kAspectRatios, gc::Range::closed(0.01, 1000));
    std::vector<std::string> shapes = quick ? kQuickShapes : kShapes;
    if (study.has("shapes")) {
      shapes.clear();
      const std::string csv = study.text("shapes", "");
      for (std::size_t start = 0; start <= csv.size();) {
        const std::size_t comma = std::min(csv.find(',', start), csv.size());
        std::string item = csv.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        // An empty item ("N3,", "N3,,N5") is a typo, not a list of one: refused, as any other.
        if (item.empty())
          throw gc::SceneError(study.name("shapes") + " = \"" + csv +
                               "\" has an empty item: list grain kinds separated by single commas (\"N1, N3, capsule3\")");
        shapes.push_back(item);
        start = comma + 1;
      }
    }
    // Packings per column (seeds seed ... seed + packings - 1), averaged by scaling.
    const int packings = static_cast<int>(study.integer("packings", 1, 1, 1000));
    study.rejectUnknownKeys();
    r.rejectUnknownKeys();

    gc::refuseDuplicates(aspect, study.name("aspect_ratios"));
    if (shapes.empty()) throw gc::SceneError(study.name("shapes") + " lists no grain kind");
    std::vector<gc::GrainKind> kinds;
    for (const std::string& s : shapes) {
      try {
        kinds.push_back(gc::GrainKind::parse(s));
      } catch (const std::invalid_argument& e) {
        throw gc::SceneError(study.name("shapes") + ": " + e.what());
      }
      for (std::size_t k = 0; k + 1 < kinds.size(); ++k)
        if (kinds[k] == kinds.back()) throw gc::SceneError(study.name("shapes") + " lists " + s + " twice");
    }
    const gc::StudyPlan plan = gc::shapeStudyPlan(base, kinds, aspect, out_dir, packings);
    if (!cmd.plan && cmd.task < 0 && !cmd.collect)
      std::printf("%zu grain types x %zu aspect ratios x %d packings = %zu runs, %d at a time\n", shapes.size(),
                  aspect.size(), packings, plan.runs.size(), threads);
    return cmd.run(plan);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
