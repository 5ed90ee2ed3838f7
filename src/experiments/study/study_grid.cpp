#include "experiments/study/study_grid.hpp"

#include <algorithm>

#include "output/number_format.hpp"
#include "output/output_schema.hpp"

#include "engine/units.hpp"
#include "experiments/column/preparation.hpp"
#include "scene/engine_scene.hpp"
#include "scene/table_reader.hpp"

namespace gc {

std::string gridLabel(const std::string& prefix, double v) { return prefix + shortestNumber(v); }

void refuseDuplicates(const std::vector<double>& values, const std::string& key) {
  if (values.empty()) throw SceneError(key + " is empty: a study needs at least one value");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end())
    throw SceneError(key + " lists " + shortestNumber(*twice) + " twice: each value is one set of runs");
}

namespace {

// Packing p (0-based) of a column: its name and seed. One packing keeps the plain name, so that a
// study without [study] packings names its runs as before.
void setPacking(StudyColumn* c, const ColumnScene& base, int p, int packings) {
  if (packings > 1) c->name += schema::packingToken(p + 1);
  c->scene.engine.seed = base.engine.seed + static_cast<std::uint64_t>(p);
}

}  // namespace

StudyPlan gravityStudyPlan(const ColumnScene& base, const std::vector<double>& aspect_ratios,
                           const std::vector<double>& friction, const std::vector<double>& gravity_g0,
                           const std::string& out_dir, int packings) {
  StudyPlan plan;
  for (double a : aspect_ratios)
    for (int p = 0; p < packings; ++p) {
      StudyColumn c;
      c.name = gridLabel("a", a);
      c.scene = base;
      c.scene.column.aspect_ratio = a;
      setPacking(&c, base, p, packings);
      c.packing_path = out_dir + "/" + schema::kPackingsFolder + "/" + c.name + ".csv";
      plan.columns.push_back(c);
      for (double mu : friction)
        for (double g : gravity_g0) {
          StudyRun run;
          run.name = c.name + "_" + gridLabel("mu", mu) + "_" + gridLabel("g", g);
          run.scene = c.scene;
          // Walls of the grain material, as in the thesis (section 4.3).
          run.scene.engine.world.grain.friction = mu;
          run.scene.engine.world.wall.friction = mu;
          run.scene.engine.world.contact = effectiveContactModel(base.engine.world.contact, run.scene.engine.world.grain,
                                                                 run.scene.engine.world.wall);
          run.scene.engine.setGravity_g0(g);
          run.packing_path = c.packing_path;
          plan.runs.push_back(run);
        }
    }
  return plan;
}

StudyPlan shapeStudyPlan(const ColumnScene& base, const std::vector<GrainKind>& kinds,
                         const std::vector<double>& aspect_ratios, const std::string& out_dir, int packings) {
  StudyPlan plan;
  for (const GrainKind& kind : kinds)
    for (double a : aspect_ratios)
      for (int p = 0; p < packings; ++p) {
        StudyColumn c;
        c.name = kind.name() + "_" + gridLabel("a", a);
        c.scene = base;
        setPacking(&c, base, p, packings);
        c.scene.column.grain = kind;
        c.scene.column.aspect_ratio = a;
        ColumnSpec box = c.scene.column;
        box.grain = kind.gluedOfSameLength();
        c.scene.column.half_width_m = columnHalfWidth(box);
        c.packing_path = out_dir + "/" + schema::kPackingsFolder + "/" + c.name + ".csv";
        plan.columns.push_back(c);
        plan.runs.push_back({c.name, c.scene, c.packing_path});
      }
  return plan;
}

}  // namespace gc
