// The one loop every experiment runs (the collapse, a column's settling, a dem scene): step the
// world, and after each step let every part whose interval has come look at it: write a sample,
// check the guard, test for rest, report progress. A part ends the loop by returning true. The
// experiments differ only in their parts, so a new experiment (a heap poured on a floor, a chute)
// is a world, a few parts and a call to runStepLoop (docs/experiments.md).
#pragma once

#include <functional>
#include <vector>

#include "engine/world.hpp"

namespace gc {

class StepPart {
 public:
  virtual ~StepPart() = default;
  /// Steps between two calls of after(): after step k when k % interval() == 0 (0: never).
  virtual long long interval() const = 0;
  /// Looks at the world after a step; true ends the loop after this step (the later parts of the
  /// step still look).
  virtual bool after(World& world) = 0;
};

/// A part made of a function, for parts with no state of their own worth a class.
class FunctionPart : public StepPart {
 public:
  FunctionPart(long long interval, std::function<bool(World&)> f) : interval_(interval), f_(std::move(f)) {}
  long long interval() const override { return interval_; }
  bool after(World& world) override { return f_(world); }

 private:
  long long interval_;
  std::function<bool(World&)> f_;
};

struct LoopEnd {
  long long steps;  // the world's step count at the end
  bool by_part;     // a part ended the loop (else the world reached max_steps)
};

/// Steps `world` until its step count reaches `max_steps` or a part ends the loop. `before_step`,
/// when given, runs before every step (a checkpoint, a stop request: it may throw).
LoopEnd runStepLoop(World& world, long long max_steps, const std::vector<StepPart*>& parts,
                    const std::function<void()>& before_step = {});

}  // namespace gc
