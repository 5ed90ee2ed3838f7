// The families of shapes a grain store holds, one name each: what a shape's contacts and geometry
// are computed as. Each family answers the rest of the engine's questions about its shapes in a
// unit of its own (circle_family.hpp, capsule_family.hpp, polygon_family.hpp,
// rounded_polygon_family.hpp), found by visitFamily (families.hpp).
#pragma once

namespace gc {

enum class ShapeFamily : unsigned char {
  Circle,          // a disk of shape_radius_m
  Capsule,         // core segment centre +- (shape_hx_m, shape_hy_m) swept by shape_radius_m
  Polygon,         // a sharp convex polygon (the area law, polygon_contact.hpp)
  RoundedPolygon,  // a convex core polygon swept by shape_rounding_m (rounded_polygon.hpp)
};

}  // namespace gc
