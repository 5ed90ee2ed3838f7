// Candidate contact pairs from Box2D's b2BroadPhase (a dynamic AABB tree with fat AABBs).
//
// Measured on this machine kind (Box2D 2.4.1, 2 cores): MoveProxy for every shape each step plus UpdatePairs
// costs about as little as a hand-made cell list, where stepping a full b2World costs 6x more.
// UpdatePairs reports only pairs of proxies whose fat AABB was re-inserted, and re-reports pairs
// that exist already, so the persistent PairList deduplicates, and pairs whose fat AABBs no longer
// overlap are pruned here.
#pragma once

#include <box2d/b2_broad_phase.h>

#include <utility>
#include <vector>

#include "engine/grain_store.hpp"
#include "engine/pair_list.hpp"
#include "engine/state_stream.hpp"
#include "engine/units.hpp"

namespace gc {

/// What the broadphase has done since it was made: how often Box2D's tree was really touched. A
/// proxy re-enters the tree only when its shape leaves its fat box (the skin Box2D puts around
/// it, b2_aabbMargin), so most steps re-insert few proxies and skip the prune of separated pairs.
struct BroadphaseCounts {
  long long updates = 0;      // calls of update (one per step)
  long long proxies_moved = 0;  // proxies whose box was checked (the awake shapes), summed over updates
  long long reinserted = 0;   // proxies re-inserted into the tree (their fat box changed)
  long long prunes = 0;       // updates that walked the pair list for separated pairs
};

class Broadphase {
 public:
  explicit Broadphase(LengthScale scale) : scale_(scale) {}
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  /// Creates one proxy per shape of `grains` not yet known here.
  void addShapes(const GrainStore& grains);

  /// Moves every proxy to its shape's current AABB, lists new candidate pairs (never two shapes
  /// of one body) and prunes pairs whose fat AABBs separated. Only the shapes in `moving` (the
  /// shapes of grains not frozen, ascending) are moved when it is not null: the others stayed put.
  void update(const GrainStore& grains, PairList& pairs, const std::vector<int>* moving = nullptr);

  const BroadphaseCounts& counts() const { return counts_; }

  /// Checkpoints (world_state.cpp): every proxy's fat AABB and displacement hint, between steps.
  void save(StateWriter& w) const;
  /// Into a broadphase with no proxies yet: one proxy per shape of `grains` with its saved fat
  /// AABB, so that every later step moves and re-inserts proxies as the saved run's did. `pairs`
  /// (restored before) must be exactly the pairs the fat AABBs make; a checkpoint whose two parts
  /// disagree is refused.
  void restore(const GrainStore& grains, const PairList& pairs, StateReader& r);

 private:
  b2AABB tightAabb(const GrainStore& g, int shape) const;

  LengthScale scale_;
  b2BroadPhase tree_;
  std::vector<int> proxy_;
  std::vector<char> moved_;         // re-inserted (or new) since the last prune
  bool any_moved_ = false;
  std::vector<float> last_x_, last_y_;  // Box2D units, for the displacement hint
  std::vector<std::pair<int, int>> found_;  // scratch: the pairs UpdatePairs reports
  BroadphaseCounts counts_;
};

}  // namespace gc
