// The circle family: the circle and N_k (k circles glued in a line on one rigid body, the PRE
// article's elongated grains) as grain kinds (CircleKind, GluedKind: name, scene keys, shape,
// size), the circle as a part (its mass and area), and what the engine asks of a circle shape in
// a world: its one end (the centre, a disk of its radius against a wall), its top, x-extent, depth
// behind a wall, overlap radius, bounding capsule and outline. The interface every family unit
// answers (registry.hpp); the kinds' functions are in circle_family.cpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/geometry/segment_distance.hpp"
#include "engine/grain_kind.hpp"
#include "engine/grain_store.hpp"
#include "engine/units.hpp"
#include "engine/walls.hpp"

namespace gc {

/// A segment swept by a radius that holds a whole shape: what the deposit's clusters compare.
struct BoundingCapsule {
  Vec2 p, q;
  double radius_m = 0;
};

/// A segment of a shape's core: centre and half vector (the segment is c +- h).
struct CoreSegment {
  Vec2 c, h;
};

/// The edges of shape s's world vertices (a polygon's, a rounded polygon's core) as segments.
inline int polygonEdges(const GrainStore& g, std::size_t s, CoreSegment* out) {
  const int first = g.shape_poly_first[s], n = g.shape_poly_count[s];
  for (int i = 0; i < n; ++i) {
    const int j = first + (i + 1) % n;
    const Vec2 p = {g.poly_x_m[first + i], g.poly_y_m[first + i]}, q = {g.poly_x_m[j], g.poly_y_m[j]};
    out[i] = {0.5 * (p + q), 0.5 * (q - p)};
  }
  return n;
}

/// The bounding circle of shape s about its centre (shape_radius_m): a circle's, a polygon's and a
/// rounded polygon's bounding capsule.
inline BoundingCapsule boundingCircle(const GrainStore& g, std::size_t s) {
  const Vec2 c = {g.shape_x_m[s], g.shape_y_m[s]};
  return {c, c, g.shape_radius_m[s]};
}

/// The core of a circle or capsule as its one segment, centre +- half vector (zero for a circle).
inline int centreSegment(const GrainStore& g, std::size_t s, CoreSegment* out) {
  out[0] = {{g.shape_x_m[s], g.shape_y_m[s]}, {g.shape_hx_m[s], g.shape_hy_m[s]}};
  return 1;
}

/// A circle of radius r centred at (x, y) in the body frame.
inline ShapePart circlePart(double x_m, double y_m, double radius_m) {
  ShapePart p;
  p.family = ShapeFamily::Circle;
  p.x_m = x_m;
  p.y_m = y_m;
  p.radius_m = radius_m;
  return p;
}

/// The circle of diameter d, and k of them touching in a line along the body x axis, centred on the
/// middle one(s).
GrainShape circleGrain(double diameter_m);
GrainShape gluedGrain(int k, double diameter_m);

/// N_k, k = 1 ... GluedKind::kMaxSpheres (N1 is the circle); std::invalid_argument outside.
GrainKind gluedKind(int spheres);
/// The N_k of an elongated kind's length, rounded to whole spheres: the box of the PRE article's
/// comparison, in which capsules and N_k of one elongation are poured (gluedOfSameLength).
inline GrainKind gluedOfLength(const GrainKind& k) { return gluedKind(static_cast<int>(std::lround(k.lengthInDiameters()))); }

/// What a kind's unit answers (the interface of every kind, found by visitKind; what it does not
/// declare, KindDefaults answers). No parameters.
struct CircleKind : KindDefaults {
  static constexpr GrainFamily kId = GrainFamily::Circle;
  static constexpr ShapeFamily kShape = ShapeFamily::Circle;
  /// `[column] shape = "circle"`, and the form of its name for messages.
  static constexpr const char* kSceneShape = "circle";
  static constexpr const char* kNameForm = "\"circle\"";
  static std::vector<KindParameter> parameters() { return {}; }
  static GrainKind make(const std::vector<double>&) { return circleKind(); }
  /// The kind `name` is, when it is of this family's form (throws when it is of the form but out of
  /// range); false when it is not of the form.
  static bool parse(const std::string& name, GrainKind* kind);
  static std::string name(const GrainKind&) { return "circle"; }
  static GrainShape shape(const GrainKind&, double d) { return circleGrain(d); }
  // spheres, boundingInDiameters, gluedOfSameLength, planeArea_m2, top_m: KindDefaults'.
};

struct GluedKind : KindDefaults {
  static constexpr GrainFamily kId = GrainFamily::Glued;
  static constexpr ShapeFamily kShape = ShapeFamily::Circle;
  static constexpr int kMaxSpheres = 64;
  static constexpr const char* kSceneShape = "glued";
  static constexpr const char* kNameForm = "N<k> (k = 1 ... 64, N1 being the circle)";
  /// spheres: k of N_k.
  static std::vector<KindParameter> parameters() { return {{"spheres", true, 3, 2, kMaxSpheres, false, false}}; }
  static GrainKind make(const std::vector<double>& v) { return gluedKind(static_cast<int>(v[0])); }
  static bool parse(const std::string& name, GrainKind* kind);
  static std::string name(const GrainKind& k) { return "N" + std::to_string(spheres(k)); }
  static int spheres(const GrainKind& k) { return static_cast<int>(k.parameter(0)); }
  static GrainKind gluedOfSameLength(const GrainKind& k) { return k; }
  static double planeArea_m2(const GrainKind& k, double d) { return spheres(k) * kPi / 4 * d * d; }
  static GrainShape shape(const GrainKind& k, double d) { return gluedGrain(spheres(k), d); }
};

struct CircleFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Circle;
  static constexpr ContactKind kContact = ContactKind::Circle;
  /// ParaView's kind code and name (paraview_frames.hpp); a circle of a glued grain is told apart there.
  static constexpr int kParaviewKind = 0;
  static constexpr const char* kParaviewName = "circle";

  /// A part's mass and moment of inertia about the body origin (the parallel-axis term m |r|^2
  /// included): a sphere of diameter d (m = rho pi d^3 / 6, I = m d^2 / 10) or a disk of thickness d.
  static MassProperties partMass(const ShapePart& c, double rho, MassModel model) {
    const double d = 2 * c.radius_m;
    double m = 0, i = 0;
    if (model == MassModel::Sphere) {
      m = rho * kPi * d * d * d / 6.0;
      i = m * d * d / 10.0;
    } else {
      m = rho * kPi * d * d / 4.0 * d;
      i = m * d * d / 8.0;
    }
    return {m, i + m * (c.x_m * c.x_m + c.y_m * c.y_m)};
  }
  static double partArea_m2(const ShapePart& c) { return kPi * c.radius_m * c.radius_m; }
  /// The wall contact slots a shape of this part needs (its ends).
  static int wallEnds(const ShapePart&) { return 1; }

  /// The points a plane touches the shape at, each a disk of contactRadius_m.
  static int endCount(const GrainStore&, std::size_t) { return 1; }
  static Vec2 end(const GrainStore& g, std::size_t s, int) { return {g.shape_x_m[s], g.shape_y_m[s]}; }
  /// The radius of curvature where it touches (the Hertz radius).
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its core as segments swept by contactRadius_m (at most ConvexPolygon::kMaxVertices): the centre.
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return centreSegment(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  /// The points its top is made of, each as f(x, top).
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    f(g.shape_x_m[s], g.shape_y_m[s] + g.shape_radius_m[s]);
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    *lo_m = g.shape_x_m[s] - g.shape_radius_m[s];
    *hi_m = g.shape_x_m[s] + g.shape_radius_m[s];
  }
  /// How deep it is behind wall w (> 0 when they touch).
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    return planeOverlap(w, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]);
  }
  /// The radius its overlaps are measured against (the numerical guard).
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its outline for pictures, as circle(x_m, y_m, radius_m) and polygon(x_m*, y_m*, count) parts.
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&& circle, P&&) {
    circle(g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]);
  }
};

}  // namespace gc
