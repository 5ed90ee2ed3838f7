#include "experiments/column/column_world.hpp"

#include <algorithm>

namespace gc {

World makeColumnWorld(const ColumnScene& scene, const Packing& packing, double dt_s, bool walls_up) {
  WorldSettings w = scene.engine.world;
  w.dt_s = dt_s;
  w.length_unit_m = scene.column.diameter_m;
  World world(w);
  world.addWall(floorWall(0.0, kFloor));
  const ColumnGeometry column = packing.geometry();
  world.addWall(verticalWall(column.backWall_m(), true, kLeftWall));
  world.addWall(verticalWall(column.frontWall_m(), false, kRightWall));
  for (const PackedGrain& g : packing.grains) world.addGrain(g.kind.shape(g.diameter_m), g.x_m, g.y_m, g.angle_rad);
  if (!walls_up) releaseColumn(world, packing.release);
  return world;
}

void releaseColumn(World& world, Release release) {
  world.setWallActive(kRightWall, false);
  if (release == Release::BothWalls) world.setWallActive(kLeftWall, false);
}

GuardLimits columnGuardLimits(const Packing& packing, double dt_bound_s) {
  GuardLimits l;
  const double h = std::max(packing.height_m(), packing.half_width_m);
  // Nothing can rise above the pour height or run out further than many column heights.
  l.y_min_m = 0.0;  // a centre below the floor means a grain went through it
  l.y_max_m = 3 * h;
  l.x_min_m = -packing.half_width_m - 200 * h;
  l.x_max_m = packing.half_width_m + 200 * h;
  l.dt_bound_s = dt_bound_s;
  return l;
}

}  // namespace gc
