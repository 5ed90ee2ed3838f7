// Planar walls: the floor and the side walls (or gate) that hold a column until its release.
//
// A wall is a half-plane of infinite mass and radius: the contact with a circle of radius r has
// R* = r and m* = the grain's mass (thesis section 4.3: walls of the grain material unless the
// scene says otherwise). Walls are tested against every shape end analytically
// (narrow_phase.hpp); they are not in the broadphase, and a removed wall costs nothing.
#pragma once

#include "engine/contact_memory.hpp"
#include "engine/state_stream.hpp"

#include <string>
#include <vector>

namespace gc {

struct Wall {
  std::string name;  // "floor", "left", "right", "gate", ... as the scene names it
  double nx = 0, ny = 1;  // unit normal pointing into the region where grains live
  double offset_m = 0;    // the wall is the line n . p = offset
  bool active = true;
};

/// A floor y = y0 with grains above it.
Wall floorWall(double y_m, std::string name = "floor");
/// A vertical wall at x = x_w; grains live at x > x_w when `grains_on_positive_side`.
Wall verticalWall(double x_m, bool grains_on_positive_side, std::string name);

struct GrainStore;

/// Overlap of a disc of radius r centred at (x, y) with the wall; > 0 when they touch.
inline double planeOverlap(const Wall& w, double x_m, double y_m, double radius_m) {
  return radius_m - (w.nx * x_m + w.ny * y_m - w.offset_m);
}

/// Overlap of end e of shape s (grain_store.hpp: a circle's centre, a capsule's core ends) with
/// the wall; > 0 when they touch.
double wallOverlap(const Wall& w, const GrainStore& g, std::size_t s, int e);

/// The walls and, per wall and per contact slot (GrainStore::wallSlot), the contact history
/// (history_size doubles a slot) and the last evaluation (overlap 0: not touching).
struct WallSet {
  std::vector<Wall> walls;
  std::vector<std::vector<double>> history;
  std::vector<std::vector<double>> overlap_m, fn_N, ft_N;
  // Per wall and per shape (not per slot), for capsules: as PairList::apart_m, the gap of both
  // ends to the wall when last found apart less the grain's motion bound then (motion_bound.hpp);
  // 0: compute them.
  std::vector<std::vector<double>> apart_m;

  int add(const Wall& w);
  /// Index of the wall named `name`, or -1.
  int find(const std::string& name) const;
  /// Makes sure every array holds `slots` slots (and `shapes` separations).
  void resize(std::size_t slots, std::size_t shapes, int history_size);
  /// Clears the history and the separations of wall w (a wall taken away or put back).
  void forget(int w);
  /// Every shape computed against every wall at the next step (the motion bounds were reset).
  void forgetSeparations();
  int historySize() const { return history_size_; }
  /// Wall w's slots as the wall pass writes them (contact_memory.hpp).
  ContactMemory memory(std::size_t w) { return {history[w].data(), overlap_m[w].data(), fn_N[w].data(), ft_N[w].data()}; }

  /// Checkpoints (world_state.cpp): which walls are active and every slot's history and last
  /// evaluation; restore() takes a saved set of the same walls and slots.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  int history_size_ = 0;
};

}  // namespace gc
