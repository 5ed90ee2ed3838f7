// The random insertion of a column's grains, as LIGGGHTS's `fix insert/pack` makes the gravity
// article's columns: every grain at a uniformly random position (and, if elongated, orientation)
// in a box above the floor, without overlapping any grain placed before it (random sequential
// addition), at rest. The box is [column] pour_height_ratio times as tall as the settled column is
// expected to be (LIGGGHTS decks for the thesis column: about 2.3); elongated grains are placed by their
// bounding circle (diameter L), and the box is made tall enough that those circles fill at most
// 40% of it (random sequential addition of disks jams at 54.7%), so placement always succeeds.
#pragma once

#include <random>
#include <vector>

#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// The height of the insertion box for `c` in a column of width `width_m` whose settled height is
/// expected to be `column_height_m` (preparation.cpp estimates it from packing_fraction), in m.
double randomPourHeight_m(const ColumnSpec& c, double width_m, double column_height_m);

/// c.grains grains between x = left_m and left_m + width_m, 0 < y < height_m, none overlapping
/// another (bounding circles) or the walls and floor. Diameters uniform in d (1 +- p). Throws
/// SceneError if a grain finds no free place in 100000 tries.
std::vector<PackedGrain> randomPour(const ColumnSpec& c, double left_m, double width_m, double height_m,
                                    std::mt19937_64& rng);

}  // namespace gc
