// The polygon family: the regular polygon and the rectangle as grain kinds (PolygonKind,
// RectangleKind), a sharp convex polygon as a part (a prism's mass), and what the engine asks of a
// sharp convex polygon in a world (the interface of circle_family.hpp):
// its top (its centre with its highest vertex), x-extent and depth behind a wall from its world
// vertices, the radius of the circle of its area as its overlap radius (its bounding radius would
// let a rectangle sink by half its length; its overlap is the area law's depth S / L), its
// bounding circle, and its vertices as outline. It meets a wall through the area law
// (polygon_contact.hpp), not at ends: its one "end" is its centre, for the contact lists.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/families/capsule_family.hpp"
#include "engine/families/circle_family.hpp"

namespace gc {

/// A sharp convex polygon, its vertices in the body frame.
inline ShapePart polygonPart(const ConvexPolygon& polygon) {
  ShapePart p;
  p.family = ShapeFamily::Polygon;
  p.core = polygon;
  return p;
}

/// A regular polygon of k sides (3 ... 8) with the area of the circle of diameter d, a vertex on the
/// body x axis; and a rectangle of length L = e d with the area of the capsule of the same
/// elongation (width (pi/4 + e - 1) d / e, a little less than d): the polygon grains, sized to
/// compare with circles and capsules.
GrainShape regularPolygonGrain(int sides, double diameter_m);
GrainShape rectangleGrain(double elongation, double diameter_m);
/// The regular polygon of k = 3 ... 8 sides and the rectangle of elongation e in (1, 64];
/// std::invalid_argument outside.
GrainKind polygonKind(int sides);
GrainKind rectangleKind(double elongation);

/// The highest vertex of a grain's polygon parts' cores plus their sweep radius, the grain lying at
/// (x, y) turned by angle.
double highestCorner_m(const GrainShape& shape, double x_m, double y_m, double angle_rad);

/// The defaults of the kinds whose parts have polygon cores (sharp or rounded): their top is their
/// highest corner. Kind is the unit deriving from it (its shape).
template <class Kind>
struct CornerKindDefaults : KindDefaults {
  static double top_m(const GrainKind& k, double d, double x_m, double y_m, double angle_rad) {
    return highestCorner_m(Kind::shape(k, d), x_m, y_m, angle_rad);
  }
};

/// Scene keys two kinds share, declared once: a regular polygon's sides (the polygon, the rounded
/// polygon) and an elongation above 1 (the rectangle, the rounded rectangle).
inline constexpr KindParameter kSidesKey{"sides", true, 4, 3, 8, false, false};
inline constexpr KindParameter kOpenElongationKey{"elongation", false, 3.0, 1, CapsuleKind::kMaxElongation, true, false};

struct PolygonKind : CornerKindDefaults<PolygonKind> {
  static constexpr GrainFamily kId = GrainFamily::Polygon;
  static constexpr ShapeFamily kShape = ShapeFamily::Polygon;
  static constexpr const char* kSceneShape = "polygon";
  static constexpr const char* kNameForm = "polygon<k> (k = 3 ... 8)";
  /// sides: k.
  static std::vector<KindParameter> parameters() { return {kSidesKey}; }
  static GrainKind make(const std::vector<double>& v) { return polygonKind(static_cast<int>(v[0])); }
  static bool parse(const std::string& name, GrainKind* kind);
  static int sides(const GrainKind& k) { return static_cast<int>(k.parameter(0)); }
  static std::string name(const GrainKind& k) { return "polygon" + std::to_string(sides(k)); }
  // gluedOfSameLength: the circle (a regular polygon is as long as its circumscribed circle, a
  // little more than a circle of its area); planeArea_m2: the circle's (KindDefaults).
  static GrainShape shape(const GrainKind& k, double d) { return regularPolygonGrain(sides(k), d); }
};

struct RectangleKind : CornerKindDefaults<RectangleKind> {
  static constexpr GrainFamily kId = GrainFamily::Rectangle;
  static constexpr ShapeFamily kShape = ShapeFamily::Polygon;
  static constexpr const char* kSceneShape = "rectangle";
  static constexpr const char* kNameForm = "rectangle<e> (e a number in (1, 64])";
  /// elongation: L / d.
  static std::vector<KindParameter> parameters() { return {kOpenElongationKey}; }
  static GrainKind make(const std::vector<double>& v) { return rectangleKind(v[0]); }
  static bool parse(const std::string& name, GrainKind* kind);
  static std::string name(const GrainKind& k) { return "rectangle" + kindNumber(k.lengthInDiameters()); }
  /// Its diagonal.
  static double boundingInDiameters(const GrainKind& k) {
    const double e = k.lengthInDiameters(), width = (kPi / 4 + e - 1) / e;  // rectangleGrain's
    return std::hypot(e, width);
  }
  static GrainKind gluedOfSameLength(const GrainKind& k) { return gluedOfLength(k); }
  /// The capsule's area, by construction.
  static double planeArea_m2(const GrainKind& k, double d) { return CapsuleKind::planeArea_m2(k, d); }
  static GrainShape shape(const GrainKind& k, double d) { return rectangleGrain(k.lengthInDiameters(), d); }
};

struct PolygonFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Polygon;
  static constexpr ContactKind kContact = ContactKind::Area;
  static constexpr int kParaviewKind = 4;
  static constexpr const char* kParaviewName = "polygon";

  /// A prism over its area (prismMass), its vertices already about the body origin.
  static MassProperties partMass(const ShapePart& p, double rho, MassModel model) {
    return prismMass(polygonArea_m2(p.core), polygonPolarMoment_m4(p.core), rho, model);
  }
  static double partArea_m2(const ShapePart& p) { return polygonArea_m2(p.core); }
  /// It meets walls through the area law, in one slot.
  static int wallEnds(const ShapePart&) { return 1; }

  static int endCount(const GrainStore&, std::size_t) { return 1; }
  static Vec2 end(const GrainStore& g, std::size_t s, int) { return {g.shape_x_m[s], g.shape_y_m[s]}; }
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its edges (swept by nothing: the area law, not these, makes its contacts).
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return polygonEdges(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    double top = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i)
      top = std::max(top, g.poly_y_m[i]);
    f(g.shape_x_m[s], top);
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    *lo_m = 1e300;
    *hi_m = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i) {
      *lo_m = std::min(*lo_m, g.poly_x_m[i]);
      *hi_m = std::max(*hi_m, g.poly_x_m[i]);
    }
  }
  /// The depth of its deepest vertex.
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    double depth = 0;
    for (int v = g.shape_poly_first[s]; v < g.shape_poly_first[s] + g.shape_poly_count[s]; ++v)
      depth = std::max(depth, w.offset_m - (w.nx * g.poly_x_m[v] + w.ny * g.poly_y_m[v]));
    return depth;
  }
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.areaRadius_m(s); }
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&&, P&& polygon) {
    const int first = g.shape_poly_first[s];
    polygon(&g.poly_x_m[first], &g.poly_y_m[first], g.shape_poly_count[s]);
  }
};

}  // namespace gc
