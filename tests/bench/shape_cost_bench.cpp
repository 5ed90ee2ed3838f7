// Cost per grain-step of columns of capsules and of N5 glued spheres relative to circles of the
// same N (settled, thesis material, Hertz + tangential history, a = 2):
//
//   ./build/tests/shape_cost_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter `grain_step` is seconds per grain per step (printed in ns).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"
#include "engine/units.hpp"

namespace {

using namespace gc;

enum Shape { kCircle = 0, kN5 = 1, kCapsule5 = 2 };
constexpr int kGrains = 1000;

ColumnScene scene(Shape shape) {
  ColumnScene s;
  s.column.grains = kGrains;
  s.column.aspect_ratio = 2.0;
  if (shape == kN5) s.column.grain = GrainKind::glued(5);
  if (shape == kCapsule5) s.column.grain = GrainKind::capsule(5);
  s.run.progress = false;
  s.run.pictures = false;
  s.engine.file = "(benchmark)";
  s.engine.world.gravity_m_s2 = kG0_m_s2;
  return s;
}

void BM_SettledColumnStep(benchmark::State& state) {
  const Shape shape = static_cast<Shape>(state.range(0));
  static std::map<int, Packing> cache;
  if (!cache.count(shape)) cache.emplace(shape, prepareColumn(scene(shape)));
  const Packing& p = cache.at(shape);
  const ColumnScene s = scene(shape);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()));
  World w = makeColumnWorld(s, p, dt.dt_s, kG0_m_s2, true);
  w.prepare();
  for (auto _ : state) w.step();
  state.SetLabel(shape == kCircle ? "circle" : shape == kN5 ? "N5" : "capsule5");
  state.counters["grain_step"] = benchmark::Counter(
      kGrains, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SettledColumnStep)->Arg(kCircle)->Arg(kN5)->Arg(kCapsule5)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
