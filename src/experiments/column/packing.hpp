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
  std::string shape = "circle";
  int spheres = 1;
  double elongation = 1;  // L / d of a capsule
  double diameter_m = 0;
  /// Length in diameters: k of N_k, L / d of a capsule, 1 for a circle.
  double lengthInDiameters() const { return shape == "glued" ? spheres : shape == "capsule" ? elongation : 1.0; }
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
};

/// Writes the packing as CSV (columns id, shape, spheres, diameter_m, x_m, y_m, angle_rad, x0_m,
/// release), every value with 17 digits so that it loads back to the identical state.
void savePacking(const Packing& p, const std::string& path);

/// Reads a packing and checks it against the scene's [column] (count, shape, diameters, walls);
/// throws SceneError naming the file and what does not match.
Packing loadPacking(const std::string& path, const ColumnSpec& expected);

}  // namespace gc
