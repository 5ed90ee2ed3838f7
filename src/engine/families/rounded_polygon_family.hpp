// The rounded polygon family: the regular rounded polygon of k sides and rounding radius f d as a
// grain kind (RoundedPolygonKind), as a part (a prism over its exact area), and what the engine
// asks of a rounded polygon in a world (the interface of circle_family.hpp; the shape itself:
// rounded_polygon.hpp, its contacts: segment_core_contact.hpp, as every family of ContactKind
// Segments): its ends are its
// core's world vertices, each a disk of the rounding radius against a wall; its top is made of
// the tops of its corners; its overlap radius is the rounding radius (corners and faces touch as
// disks of that radius); its bounding circle; its outline the core polygon and circles of the
// rounding radius along every edge, as a capsule's.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/families/circle_family.hpp"
#include "engine/families/polygon_family.hpp"
#include "engine/families/rounded_polygon.hpp"

namespace gc {

/// A rounded polygon, its core's vertices in the body frame.
inline ShapePart roundedPolygonPart(const RoundedPolygon& polygon) {
  ShapePart p;
  p.family = ShapeFamily::RoundedPolygon;
  p.core = polygon.core;
  p.radius_m = polygon.radius_m;
  return p;
}

/// The regular rounded polygon of k sides and rounding radius f d with the circle's area
/// (rounded_polygon.hpp), and its kind (k = 3 ... 8, f in (0, 0.5); std::invalid_argument outside).
GrainShape roundedPolygonGrain(int sides, double rounding, double diameter_m);
GrainKind roundedPolygonKind(int sides, double rounding);

/// The rounding r/d, a key of the rounded polygon and the rounded rectangle.
inline constexpr KindParameter kRoundingKey{"rounding", false, 0.1, 0, 0.5, true, true};

struct RoundedPolygonKind : CornerKindDefaults<RoundedPolygonKind> {
  static constexpr GrainFamily kId = GrainFamily::RoundedPolygon;
  static constexpr ShapeFamily kShape = ShapeFamily::RoundedPolygon;
  static constexpr const char* kSceneShape = "rounded_polygon";
  static constexpr const char* kNameForm = "rounded<k>r<f> (k = 3 ... 8, f a number in (0, 0.5), e.g. rounded4r0.1)";
  /// sides: k; rounding: the rounding radius over d.
  static std::vector<KindParameter> parameters() {
    return {kSidesKey, kRoundingKey};
  }
  static GrainKind make(const std::vector<double>& v) { return roundedPolygonKind(static_cast<int>(v[0]), v[1]); }
  static bool parse(const std::string& name, GrainKind* kind);
  static int sides(const GrainKind& k) { return static_cast<int>(k.parameter(0)); }
  static double rounding(const GrainKind& k) { return k.parameter(1); }
  static std::string name(const GrainKind& k) { return "rounded" + std::to_string(sides(k)) + "r" + kindNumber(rounding(k)); }
  static GrainShape shape(const GrainKind& k, double d) { return roundedPolygonGrain(sides(k), rounding(k), d); }
};

struct RoundedPolygonFamily {
  static constexpr ShapeFamily kId = ShapeFamily::RoundedPolygon;
  static constexpr ContactKind kContact = ContactKind::Segments;
  static constexpr int kParaviewKind = 3;
  static constexpr const char* kParaviewName = "rounded_polygon";

  /// A prism over its exact area and polar moment (rounded_polygon.hpp).
  static MassProperties partMass(const ShapePart& p, double rho, MassModel model) {
    const RoundedPolygon rp{p.core, p.radius_m};
    return prismMass(roundedPolygonArea_m2(rp), roundedPolygonPolarMoment_m4(rp), rho, model);
  }
  static double partArea_m2(const ShapePart& p) { return roundedPolygonArea_m2({p.core, p.radius_m}); }
  /// Each corner of its core meets a wall as a disk, in a slot of its own.
  static int wallEnds(const ShapePart& p) { return p.core.count; }

  static int endCount(const GrainStore& g, std::size_t s) { return g.shape_poly_count[s]; }
  static Vec2 end(const GrainStore& g, std::size_t s, int e) {
    const int v = g.shape_poly_first[s] + e;
    return {g.poly_x_m[v], g.poly_y_m[v]};
  }
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_rounding_m[s]; }
  /// Its core's edges, swept by the rounding radius.
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return polygonEdges(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    for (int e = 0; e < endCount(g, s); ++e) {
      const Vec2 p = end(g, s, e);
      f(p.x, p.y + g.shape_rounding_m[s]);
    }
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    const double r = g.shape_rounding_m[s];
    *lo_m = 1e300;
    *hi_m = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i) {
      *lo_m = std::min(*lo_m, g.poly_x_m[i] - r);
      *hi_m = std::max(*hi_m, g.poly_x_m[i] + r);
    }
  }
  /// The overlap of its deepest corner.
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    double depth = 0;
    for (int e = 0; e < endCount(g, s); ++e) {
      const Vec2 p = end(g, s, e);
      depth = std::max(depth, planeOverlap(w, p.x, p.y, g.shape_rounding_m[s]));
    }
    return depth;
  }
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.shape_rounding_m[s]; }
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&& circle, P&& polygon) {
    const int first = g.shape_poly_first[s], n = g.shape_poly_count[s];
    polygon(&g.poly_x_m[first], &g.poly_y_m[first], n);
    const double r = g.shape_rounding_m[s];
    for (int i = 0; i < n; ++i) {
      const int j = first + (i + 1) % n;
      const double x0 = g.poly_x_m[first + i], y0 = g.poly_y_m[first + i];
      const double ex = g.poly_x_m[j] - x0, ey = g.poly_y_m[j] - y0;
      const int steps = static_cast<int>(std::ceil(4 * std::hypot(ex, ey) / r));
      for (int k = 0; k < steps; ++k) circle(x0 + ex * k / steps, y0 + ey * k / steps, r);
    }
  }
};

}  // namespace gc
