// Cost per grain-step of columns of capsules, of N_k glued spheres and of polygons (squares,
// hexagons, rectangles of elongation 3: the area law) relative to circles of the same N (settled,
// thesis material, Hertz + tangential history, a = 2), and of a circle column with one capsule laid
// on top (per-pair dispatch: its circle pairs stay on the circle path):
//
//   ./build/tests/shape_cost_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter `grain_step` is seconds per grain per step (printed in ns).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"

namespace {

using namespace gc;

enum Shape {
  kCircle = 0, kN5 = 1, kCapsule5 = 2, kN3 = 3, kCapsule3 = 4, kCirclesAndOneCapsule = 5,
  kSquare = 6, kHexagon = 7, kRectangle3 = 8
};
const char* kLabels[] = {"circle", "N5", "capsule5", "N3", "capsule3", "circles + 1 capsule", "polygon4", "polygon6",
                         "rectangle3"};
constexpr int kGrains = 1000;

ColumnScene scene(Shape shape) {
  ColumnScene s;
  s.column.grains = kGrains;
  s.column.aspect_ratio = 2.0;
  if (shape == kN5) s.column.grain = gluedKind(5);
  if (shape == kCapsule5) s.column.grain = capsuleKind(5);
  if (shape == kN3) s.column.grain = gluedKind(3);
  if (shape == kCapsule3) s.column.grain = capsuleKind(3);
  if (shape == kSquare) s.column.grain = polygonKind(4);
  if (shape == kHexagon) s.column.grain = polygonKind(6);
  if (shape == kRectangle3) s.column.grain = rectangleKind(3);
  s.run.progress = false;
  s.run.pictures = false;
  s.engine.file = "(benchmark)";
  s.engine.world.gravity_m_s2 = kG0_m_s2;
  return s;
}

void BM_SettledColumnStep(benchmark::State& state) {
  const Shape shape = static_cast<Shape>(state.range(0));
  static std::map<int, Packing> cache;
  const Shape base = shape == kCirclesAndOneCapsule ? kCircle : shape;
  if (!cache.count(base)) cache.emplace(base, prepareColumn(scene(base)));
  const Packing& p = cache.at(base);
  const ColumnScene s = scene(base);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()),
                                    s.column.grain.isPolygon());
  World w = makeColumnWorld(s, p, dt.dt_s, true);
  if (shape == kCirclesAndOneCapsule)
    w.addGrain(capsuleKind(3).shape(s.column.diameter_m), 0.0, p.height_m() + s.column.diameter_m, 0.0);
  w.prepare();
  for (auto _ : state) w.step();
  state.SetLabel(kLabels[shape]);
  state.counters["grain_step"] = benchmark::Counter(
      kGrains, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SettledColumnStep)->Arg(kCircle)->Arg(kN3)->Arg(kCapsule3)->Arg(kN5)->Arg(kCapsule5)->Arg(kCirclesAndOneCapsule)->Arg(kSquare)->Arg(kHexagon)->Arg(kRectangle3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
