// The circles a picture draws for the grains of a world: one per circle of a glued grain, a capsule
// as overlapping circles along its core, each coloured by its grain's speed.
#pragma once

#include <vector>

#include "engine/world.hpp"
#include "output/figures.hpp"

namespace gc {

std::vector<CircleSample> grainCircles(const World& world);

}  // namespace gc
