#include "experiments/step_loop.hpp"

namespace gc {

LoopEnd runStepLoop(World& world, long long max_steps, const std::vector<StepPart*>& parts,
                    const std::function<void()>& before_step) {
  // The parts' intervals are read once: a part's interval is part of what it is.
  std::vector<long long> intervals;
  intervals.reserve(parts.size());
  for (const StepPart* p : parts) intervals.push_back(p->interval());
  while (world.steps() < max_steps) {
    if (before_step) before_step();
    world.step();
    const long long k = world.steps();
    bool end = false;
    for (std::size_t i = 0; i < parts.size(); ++i)
      if (intervals[i] > 0 && k % intervals[i] == 0) end = parts[i]->after(world) || end;
    if (end) return {k, true};
  }
  return {world.steps(), false};
}

}  // namespace gc
