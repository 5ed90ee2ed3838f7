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

/// How shapes of a family touch, declared by each family's unit (kContact): the pair kind of two
/// shapes follows from their two kinds (narrow_phase.hpp's pairKind), so a new family that touches
/// as a core of segments swept by a radius needs no new pair kind.
enum class ContactKind : unsigned char {
  Circle,    // a disk: the circle-circle fast path
  Capsule,   // one segment swept by a radius: the capsule path (capsule_contact.hpp)
  Area,      // the area law of sharp polygons (polygon_contact.hpp)
  Segments,  // a core of segments swept by a radius: the nearest pair of segments as capsules
             // (segment_core_contact.hpp), its ends disks against walls
};

}  // namespace gc
