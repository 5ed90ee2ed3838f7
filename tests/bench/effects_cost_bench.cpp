// What each effect of the contact law costs: the step of a settled 2000-grain column (thesis
// material, a = 2) with the effects switched on and off, one line each:
//
//   ./build/tests/effects_cost_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter `grain_step` is seconds per grain per step (printed in ns).
#include <benchmark/benchmark.h>

#include <memory>

#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"
#include "engine/units.hpp"

namespace {

using namespace gc;

constexpr int kGrains = 2000;

enum Variant { kHertzHistory, kHertzNoFriction, kHertzHistoryRolling, kHookeHistory, kHertzClamped, kFrozen };

const char* label(Variant v) {
  switch (v) {
    case kHertzHistory: return "hertz + tangential history (default)";
    case kHertzNoFriction: return "hertz, no tangential force, no rotation";
    case kHertzHistoryRolling: return "hertz + history + rolling resistance";
    case kHookeHistory: return "hooke + history";
    case kHertzClamped: return "hertz (Fn clamped) + history";
    case kFrozen: return "hertz + history, resting grains frozen";
  }
  return "";
}

ColumnScene scene(Variant v) {
  ColumnScene s;
  s.column.grains = kGrains;
  s.column.aspect_ratio = 2.0;
  s.run.progress = false;
  s.engine.file = "(benchmark)";
  s.engine.world.gravity_m_s2 = kG0_m_s2;
  ContactModel& m = s.engine.world.contact;
  if (v == kHertzNoFriction) s.engine.world.grain.friction = s.engine.world.wall.friction = 0;
  if (v == kHertzHistoryRolling) {
    s.engine.world.grain.rolling_friction = s.engine.world.wall.rolling_friction = 0.1;
    m.rolling = RollingLaw::ElasticPlastic;
  }
  if (v == kHookeHistory) m.normal = NormalLaw::Hooke;
  if (v == kHertzClamped) m.clamp_normal_force = true;
  if (v == kFrozen) s.engine.world.freeze.enabled = true;
  m = effectiveContactModel(m, s.engine.world.grain, s.engine.world.wall);
  return s;
}

void BM_ColumnStep(benchmark::State& state) {
  const Variant v = static_cast<Variant>(state.range(0));
  // One settled packing (default physics) for every variant: the same contacts, other laws.
  static const Packing packing = prepareColumn(scene(kHertzHistory));
  const ColumnScene s = scene(v);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * packing.height_m()));
  World w = makeColumnWorld(s, packing, dt.dt_s, true);
  w.prepare();
  // Let freezing take hold (a no-op for the other variants) before timing.
  if (v == kFrozen)
    for (int i = 0; i < 30000; ++i) w.step();
  for (auto _ : state) w.step();
  state.SetLabel(label(v));
  state.counters["frozen"] = static_cast<double>(w.frozenCount()) / kGrains;
  state.counters["grain_step"] = benchmark::Counter(
      kGrains, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_ColumnStep)
    ->Arg(kHertzHistory)
    ->Arg(kHertzNoFriction)
    ->Arg(kHertzHistoryRolling)
    ->Arg(kHookeHistory)
    ->Arg(kHertzClamped)
    ->Arg(kFrozen)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
