// The world of a column: its grains from a packing, the floor at y = 0 and the walls that hold it.
#pragma once

#include "engine/guard.hpp"
#include "engine/world.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// Names of the walls a column world has.
inline constexpr const char* kFloor = "floor";
inline constexpr const char* kLeftWall = "left";    // at -x0 (both_walls) or the back wall at 0 (gate)
inline constexpr const char* kRightWall = "right";  // at +x0: a side wall or the gate

/// Grains at the packing's positions, at rest and without contact history, in the scene's world
/// (its gravity, materials and contact law: a preparation passes a scene with its own gravity).
World makeColumnWorld(const ColumnScene& scene, const Packing& packing, double dt_s, bool walls_up);

/// The walls removed at release: both side walls, or only the gate.
void releaseColumn(World& world, Release release);

/// Guard limits for a column: grains stay above the floor and within a wide box around it.
GuardLimits columnGuardLimits(const Packing& packing, double dt_bound_s);

}  // namespace gc
