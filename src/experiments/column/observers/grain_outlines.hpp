// What a picture draws of the grains of a world, each coloured by its grain's speed: one circle
// per circle of a glued grain, a capsule as overlapping circles along its core, a polygon as its
// outline in the world frame.
#pragma once

#include "engine/world.hpp"
#include "output/figures.hpp"

namespace gc {

GrainOutlines grainOutlines(const World& world);

/// Checkpoints (collapse_checkpoint.hpp): outlines kept for pictures drawn at the end of a run.
void saveOutlines(StateWriter& w, const GrainOutlines& o);
GrainOutlines restoreOutlines(StateReader& r);

}  // namespace gc
