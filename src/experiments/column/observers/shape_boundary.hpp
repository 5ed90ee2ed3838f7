// The boundary of a shape as one closed polygon, for viewers that draw cells (ParaView): every
// family's shape is convex (a disk, a capsule, a convex polygon, a convex polygon swept by a disk),
// so its boundary is the convex hull of the parts its family draws for pictures
// (forEachOutlinePart: circles and polygons), each circle taken as a regular polygon of
// kBoundarySides around it. One function for every family: a new family's outline is enough.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/grain_store.hpp"

namespace gc {

inline constexpr int kBoundarySides = 32;

/// Shape s's boundary, counter-clockwise, into x_m and y_m (replaced).
void shapeBoundary(const GrainStore& g, std::size_t s, std::vector<double>* x_m, std::vector<double>* y_m);

}  // namespace gc
