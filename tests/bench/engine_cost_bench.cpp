// Cost per grain-step of the engine on a settled column (thesis parameters, Hertz + tangential
// history), split into its phases: broadphase (shape positions + b2BroadPhase + pair list),
// forces, and integration (both velocity Verlet halves). Also the whole step just after release.
//
//   ./build/tests/engine_cost_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The counter `grain_step` is seconds per grain per step (printed in ns).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "experiments/column/column_world.hpp"
#include "experiments/column/preparation.hpp"
#include "scene/engine_scene.hpp"
#include "engine/units.hpp"

namespace {

using namespace gc;

ColumnScene columnScene(int grains) {
  ColumnScene s;
  s.column.grains = grains;
  s.column.aspect_ratio = 2.0;
  s.run.progress = false;
  s.run.pictures = false;
  s.engine.file = "(benchmark)";
  s.engine.world.gravity_m_s2 = kG0_m_s2;
  return s;
}

// One settled packing per size, prepared once per process.
const Packing& settled(int grains) {
  static std::map<int, Packing> cache;
  auto it = cache.find(grains);
  if (it == cache.end()) it = cache.emplace(grains, prepareColumn(columnScene(grains))).first;
  return it->second;
}

std::unique_ptr<World> settledWorld(int grains, bool released, int threads = 1) {
  ColumnScene s = columnScene(grains);
  s.engine.world.threads = threads;
  const Packing& p = settled(grains);
  const TimeStep dt = sceneTimeStep(s.engine, s.column.diameter_m, std::sqrt(2 * kG0_m_s2 * p.height_m()));
  auto w = std::make_unique<World>(makeColumnWorld(s, p, dt.dt_s, !released));
  w->prepare();
  if (released)
    for (int i = 0; i < 200; ++i) w->step();  // flowing, not resting
  return w;
}

void perGrain(benchmark::State& state, int grains) {
  state.counters["grain_step"] = benchmark::Counter(
      static_cast<double>(grains), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// How often the timed steps touched Box2D's tree (broadphase.hpp): proxies re-inserted per step
// (of the grains' shapes, one per circle) and the fraction of steps that walked the pair list for
// separated pairs. Counts, not times: the same on a busy machine.
void treeCounters(benchmark::State& state, const World& w, const BroadphaseCounts& before) {
  const BroadphaseCounts& now = w.broadphaseCounts();
  const double steps = static_cast<double>(now.updates - before.updates);
  state.counters["reinserted_per_step"] = static_cast<double>(now.reinserted - before.reinserted) / steps;
  state.counters["prunes_per_step"] = static_cast<double>(now.prunes - before.prunes) / steps;
}

void BM_StepResting(benchmark::State& state) {
  auto w = settledWorld(static_cast<int>(state.range(0)), false);
  const BroadphaseCounts before = w->broadphaseCounts();
  for (auto _ : state) w->step();
  perGrain(state, static_cast<int>(state.range(0)));
  treeCounters(state, *w, before);
}

void BM_StepJustReleased(benchmark::State& state) {
  auto w = settledWorld(static_cast<int>(state.range(0)), true, static_cast<int>(state.range(1)));
  const BroadphaseCounts before = w->broadphaseCounts();
  for (auto _ : state) w->step();
  perGrain(state, static_cast<int>(state.range(0)));
  treeCounters(state, *w, before);
}

void BM_Broadphase(benchmark::State& state) {
  auto w = settledWorld(static_cast<int>(state.range(0)), false);
  for (auto _ : state) w->updateContacts();
  perGrain(state, static_cast<int>(state.range(0)));
}

void BM_Forces(benchmark::State& state) {
  auto w = settledWorld(static_cast<int>(state.range(0)), false, static_cast<int>(state.range(1)));
  for (auto _ : state) w->computeForces();
  perGrain(state, static_cast<int>(state.range(0)));
}

void BM_Integration(benchmark::State& state) {
  auto w = settledWorld(static_cast<int>(state.range(0)), false);
  for (auto _ : state) {
    w->kickAndDrift();
    w->finalKick();
  }
  perGrain(state, static_cast<int>(state.range(0)));
}

BENCHMARK(BM_StepResting)->Arg(2000)->Arg(5000)->Unit(benchmark::kMicrosecond);
// Args: grains, threads (the results do not depend on the threads: thread_count_test.cpp).
BENCHMARK(BM_StepJustReleased)->Args({2000, 1})->Args({2000, 2})->Args({5000, 1})->Args({5000, 2})->Unit(benchmark::kMicrosecond);
// Cost against N: the just-released step from 500 to 20000 grains, one thread. The
// 20000-grain packing takes a few minutes to prepare: run it on its own,
//   ./build/tests/engine_cost_bench --benchmark_filter=AgainstN --benchmark_repetitions=3
BENCHMARK(BM_StepJustReleased)->Name("AgainstN")->Args({500, 1})->Args({1000, 1})->Args({2000, 1})->Args({5000, 1})->Args({20000, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Broadphase)->Arg(2000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Forces)->Args({2000, 1})->Args({2000, 2})->Args({5000, 1})->Args({5000, 2})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Integration)->Arg(2000)->Arg(5000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
