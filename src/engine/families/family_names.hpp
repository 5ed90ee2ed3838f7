// The names of the families, one line each: the grain kinds a scene can ask for (GrainFamily), the
// families of shapes a grain store holds (ShapeFamily) and how shapes touch (ContactKind). Each
// family answers every question about its kinds and shapes in a unit of its own
// (circle_family.hpp, capsule_family.hpp, polygon_family.hpp, rounded_polygon_family.hpp and
// rounded_rectangle_family.hpp, a rounded polygon's grain kind), found
// by visitKind and visitFamily (registry.hpp). A new family is its unit, its names here and its
// cases in registry.hpp.
#pragma once

namespace gc {

/// What a grain is, as a scene names it: a kind's parameters, name, shape and size (GrainKind).
enum class GrainFamily : unsigned char {
  Circle,           // one sphere of diameter d (the thesis's grain)
  Glued,            // N_k: k spheres glued in a line (the PRE article's elongated grains)
  Capsule,          // a spherocylinder of elongation L/d
  Polygon,          // a regular polygon of k sides with the circle's area
  Rectangle,        // a rectangle of elongation L/d with the capsule's area
  RoundedPolygon,   // a regular polygon of k sides swept by a disk, with the circle's area
  RoundedRectangle, // a rectangle of the capsule's length and width with round corners
};
/// How many GrainFamily names there are: a new family raises it, and registry.hpp's static_assert
/// then asks for its unit.
inline constexpr int kGrainFamilies = 7;

/// What the engine computes a shape's contacts and geometry as (the parts of a grain).
enum class ShapeFamily : unsigned char {
  Circle,          // a disk of shape_radius_m
  Capsule,         // core segment centre +- (shape_hx_m, shape_hy_m) swept by shape_radius_m
  Polygon,         // a sharp convex polygon (the area law, polygon_contact.hpp)
  RoundedPolygon,  // a convex core polygon swept by shape_rounding_m (rounded_polygon.hpp)
};
/// How many ShapeFamily names there are (as kGrainFamilies).
inline constexpr int kShapeFamilies = 4;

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
