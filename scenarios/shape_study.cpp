// shape_study SCENE --out DIR: the PRE article's study of elongated grains. Columns of several
// grain types (N1 circles, N3, N5, N8 glued spheres, capsules of elongation 3, 5, 8) over a range
// of aspect ratios, one collapse each, one per core, resumable; DIR/summary.csv collects one row
// per run (collapse's columns, with shape and elongation) for `scaling`.
//
// N_k grains and capsules of the same elongation are poured into the same box: the same N and
// the same x0 (the x0 that N_k grains need for the target a), so that they compare directly;
// capsules, of larger area, then stand taller, and each run reports the a it measured.
#include "study_command_line.hpp"

#include <cstdio>

#include "experiments/column/preparation.hpp"
#include "experiments/study/study.hpp"
#include "scene/table_reader.hpp"

namespace {

// The PRE article: a in [0.3, 15] for N1, N3, N5 and a few N8 columns.
const std::vector<double> kAspectRatios = {0.3, 0.6, 1.0, 1.5, 2.5, 4.0, 6.0, 9.0, 15.0};
const std::vector<std::string> kShapes = {"N1", "N3", "N5", "N8", "capsule3", "capsule5", "capsule8"};
const std::vector<double> kQuickAspectRatios = {0.6, 2.0, 6.0};
const std::vector<std::string> kQuickShapes = {"N1", "N3", "capsule3"};

// "N<k>" or "capsule<e>" into a [column] of that grain type; throws SceneError otherwise.
void applyShape(const std::string& name, const std::string& where, gc::ColumnSpec& c) {
  try {
    if (name.rfind("N", 0) == 0) {
      const int k = std::stoi(name.substr(1));
      if (k < 1 || k > 64) throw std::out_of_range(name);
      c.shape = k == 1 ? "circle" : "glued";
      c.spheres = k;
      return;
    }
    if (name.rfind("capsule", 0) == 0) {
      const double e = std::stod(name.substr(7));
      if (e < 1 || e > 64) throw std::out_of_range(name);
      c.shape = "capsule";
      c.elongation = e;
      return;
    }
  } catch (const std::logic_error&) {
  }
  throw gc::SceneError(where + " holds \"" + name + "\"; a grain type is N<k> (k = 1 ... 64) or capsule<e> (e = 1 ... 64)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Collapses columns of circles, glued spheres N_k and capsules over a range of a, in parallel."};
  gc::StudyCommandLine cmd;
  cmd.addTo(app, "collapse scene with an optional [study] table", "a small grid (N1, N3, capsule3 at a = 0.6, 2, 6)");
  CLI11_PARSE(app, argc, argv);
  const std::string& scene_file = cmd.scene_file;
  const std::string& out_dir = cmd.out_dir;
  const bool quick = cmd.quick;
  const int threads = cmd.resolvedThreads();

  try {
    gc::TableReader r = gc::TableReader::open(scene_file);
    const gc::ColumnScene base = gc::readColumnScene(r);
    gc::TableReader study = r.table("study");
    const auto aspect = study.numbers("aspect_ratios", quick ? kQuickAspectRatios : kAspectRatios, gc::Range::positive());
    std::vector<std::string> shapes = quick ? kQuickShapes : kShapes;
    if (study.has("shapes")) {
      shapes.clear();
      const std::string csv = study.text("shapes", "");
      for (std::size_t start = 0; start <= csv.size();) {
        const std::size_t comma = std::min(csv.find(',', start), csv.size());
        std::string item = csv.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (!item.empty()) shapes.push_back(item);
        start = comma + 1;
      }
    }
    study.rejectUnknownKeys();
    r.rejectUnknownKeys();

    std::vector<gc::StudyColumn> columns;
    std::vector<gc::StudyRun> runs;
    for (const std::string& shape : shapes)
      for (double a : aspect) {
        gc::StudyColumn c;
        char name[64];
        std::snprintf(name, sizeof name, "%s_a%.2f", shape.c_str(), a);
        c.name = name;
        c.scene = base;
        applyShape(shape, study.name("shapes"), c.scene.column);
        c.scene.column.aspect_ratio = a;
        // The box of N_k grains of the same length, for N_k and capsules alike.
        gc::ColumnSpec box = c.scene.column;
        box.shape = box.lengthInDiameters() > 1 ? "glued" : "circle";
        box.spheres = static_cast<int>(std::lround(box.lengthInDiameters()));
        c.scene.column.half_width_m = gc::columnHalfWidth(box);
        c.packing_path = out_dir + "/packings/" + c.name + ".csv";
        columns.push_back(c);
        runs.push_back({c.name, c.scene, c.packing_path});
      }
    std::printf("%zu grain types x %zu aspect ratios = %zu runs, %d at a time\n", shapes.size(), aspect.size(),
                runs.size(), threads);
    return gc::printStudyReport(gc::runStudy(columns, runs, out_dir, threads));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
