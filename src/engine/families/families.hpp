// The registry of shape families: visitFamily(f, fn) calls fn with the unit of family f
// (circle_family.hpp and the others), so that a question about one shape is answered by its
// family's unit, e.g.
//   visitFamily(g.shape_family[s], [&](auto family) { return decltype(family)::wallDepth_m(w, g, s); });
// A new family is its unit and one case here (and its enum value in shape_family.hpp).
#pragma once

#include "engine/families/capsule_family.hpp"
#include "engine/families/circle_family.hpp"
#include "engine/families/polygon_family.hpp"
#include "engine/families/rounded_polygon_family.hpp"
#include "engine/families/shape_family.hpp"

namespace gc {

template <class F>
decltype(auto) visitFamily(ShapeFamily family, F&& fn) {
  switch (family) {
    case ShapeFamily::Capsule: return fn(CapsuleFamily{});
    case ShapeFamily::Polygon: return fn(PolygonFamily{});
    case ShapeFamily::RoundedPolygon: return fn(RoundedPolygonFamily{});
    case ShapeFamily::Circle: break;
  }
  return fn(CircleFamily{});
}

}  // namespace gc
