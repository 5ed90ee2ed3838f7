// Freezing resting grains: a grain at rest among resting neighbours is taken out of the step
// until something touches it (in the spirit of Box2D's sleeping bodies, done here per grain for
// soft contacts, where a deposit never comes to an exact rest).
//
// A grain that has moved slower than `speed_m_s` for `after_steps` steps (its centre, and its tip:
// omega times its farthest point), and whose touching neighbours are all resting too, is frozen:
// its velocity is set to zero and the step neither integrates it nor computes its contacts with
// other frozen grains (their forces balance) or with walls. A frozen grain wakes as soon as a
// grain touching it moves faster than `wake_speed_m_s`; the wake test runs before the forces are
// computed, so a woken grain's first kick uses all its contacts. In a deposit whose core has
// stopped this saves most of the work; what it costs in accuracy is measured by accuracy_cost
// (variant "freeze resting grains").
//
// Frozen grains are taken out of what the step walks, as Box2D moves sleeping bodies out of its
// solver arrays: the freezer keeps the grains and shapes that are awake, and the pairs with at
// least one awake grain, as ascending index lists (index_list.hpp), rebuilt only when a grain
// freezes or wakes or the pair list changes. The integrator, the shape positions, the
// broadphase, the pair and wall passes and the freezer's own tests walk those lists, so a
// deposit that is 98% frozen costs the step its 2% (effects_cost_bench, docs/performance.md).
#pragma once

#include "engine/state_stream.hpp"

#include <cstdint>
#include <vector>

#include "engine/grain_store.hpp"
#include "engine/pair_list.hpp"

namespace gc {

struct FreezeSettings {
  bool enabled = false;
  double speed_m_s = 1e-4;       // resting below this speed (centre and tip)
  double wake_speed_m_s = 1e-3;  // a touching grain faster than this wakes a frozen one
  int after_steps = 2000;        // resting this long before freezing
};

class Freezer {
 public:
  explicit Freezer(const FreezeSettings& s) : s_(s) {}

  /// Makes room for `bodies` grains, awake; World::prepare calls it whenever grains were added,
  /// before any phase reads the flags.
  void resize(std::size_t bodies);
  /// Before the forces of a step: wakes frozen grains touched by fast ones.
  void wake(const GrainStore& g, const PairList& pairs);
  /// After a step: counts resting steps and freezes grains that qualify (every kInterval steps).
  void freeze(GrainStore& g, const PairList& pairs, long long step);

  /// Per body: 1 while frozen; nullptr when freezing is off (the step then tests nothing).
  const char* frozen() const { return s_.enabled && !frozen_.empty() ? frozen_.data() : nullptr; }
  int frozenCount() const { return frozen_count_; }

  /// Rebuilds the lists below when a grain froze or woke, or the pair list changed, since they
  /// were last built. The world calls it after every phase that can change either.
  void refresh(const GrainStore& g, const PairList& pairs);
  /// The bodies, and the shapes, not frozen (ascending); null when freezing is off (walk all).
  const std::vector<int>* awakeBodies() const { return frozen() ? &awake_bodies_ : nullptr; }
  const std::vector<int>* awakeShapes() const { return frozen() ? &awake_shapes_ : nullptr; }
  /// The pairs with at least one grain not frozen (ascending); null when freezing is off. Throws
  /// std::logic_error when `pairs` changed since the last refresh (a phase forgot to call it).
  const std::vector<int>* activePairs(const PairList& pairs) const;

  static constexpr int kInterval = 10;

  /// Checkpoints (world_state.cpp): which grains are frozen and how long each has rested.
  void save(StateWriter& w) const;
  void restore(StateReader& r, std::size_t bodies);

 private:
  bool resting(const GrainStore& g, std::size_t body) const;
  FreezeSettings s_;
  std::vector<char> frozen_;
  std::vector<int> still_;        // resting steps (counted kInterval at a time)
  std::vector<char> disturbed_;   // scratch: a touching neighbour moves
  int frozen_count_ = 0;
  // The lists refresh() keeps, and what they were built from.
  std::vector<int> awake_bodies_, awake_shapes_, active_pairs_;
  // A grain froze or woke since the lists were built; true until the first refresh(), which so
  // builds every list once.
  bool set_changed_ = true;
  std::uint64_t pair_generation_ = 0;  // PairList::generation() the pair list was built at
};

}  // namespace gc
