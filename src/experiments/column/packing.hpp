// A settled column: what preparation produces and every collapse of that column starts from.
//
// The gravity study collapses "each column ... starting from the same initial state" at several mu
// and g, so a packing is saved once and loaded again. A collapse always starts from the packing's
// positions and angles with zero velocity and no contact history, whether the packing was just
// prepared or loaded, so both paths give the identical run.
#pragma once

#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"

namespace gc {

struct PackedGrain {
  GrainKind kind;
  double diameter_m = 0;
  double x_m = 0, y_m = 0, angle_rad = 0;
};

struct Packing {
  double half_width_m = 0;  // x0
  Release release = Release::BothWalls;
  std::vector<PackedGrain> grains;

  /// Initial height h0: the top of the highest grain (thesis section 4.3).
  double height_m() const;
  /// a = h0 / x0.
  double aspectRatio() const { return height_m() / half_width_m; }
  ColumnGeometry geometry() const { return {release, half_width_m}; }
};

/// Writes the packing as CSV (columns id, shape (the grain kind's name), spheres, elongation,
/// diameter_m, x_m, y_m, angle_rad, x0_m, release), every value in the shortest form that loads
/// back to the identical state.
void savePacking(const Packing& p, const std::string& path);

/// Reads a packing and checks every field and its agreement with the scene's [column] (count,
/// grain kind, diameters, walls, one x0 and one release mode for all rows, ids 0 ... N-1 in order,
/// grains inside the column); throws SceneError naming the file, the line and the column. Unless
/// `allow_initial_overlap` ([simulation] allow_initial_overlap), it also refuses what no settled
/// column holds, as dem refuses such a start: two circles overlapping by more than
/// kMaxInitialOverlap of a radius, a grain whose centre is beyond a wall, and a grain more than one
/// diameter from every other grain and the floor (lifted above the column, it would set h0).
Packing loadPacking(const std::string& path, const ColumnSpec& expected, bool allow_initial_overlap = false);

}  // namespace gc
