// The capsule family: the capsule of elongation L/d as a grain kind (CapsuleKind), as a part (a
// spherocylinder's mass and area), and what the engine asks of a capsule shape in a world (the
// interface of circle_family.hpp): its two core ends (each a disk of its radius against a wall), its top (at one of its ends), x-extent,
// depth behind a wall, overlap radius, bounding capsule (itself) and outline (circles along its
// core, a quarter radius apart). Its contacts: capsule_contact.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/families/circle_family.hpp"

namespace gc {

/// A capsule whose core segment is centred at (x, y) along axis_rad with half length h, swept by
/// radius r; one of no core length is the circle of radius r.
inline ShapePart capsulePart(double x_m, double y_m, double axis_rad, double half_length_m, double radius_m) {
  ShapePart p = circlePart(x_m, y_m, radius_m);
  if (half_length_m > 0) p.family = ShapeFamily::Capsule;
  p.axis_rad = axis_rad;
  p.half_length_m = half_length_m;
  return p;
}

/// A capsule of width d and elongation L / d >= 1, along the body x axis (elongation 1 is a circle).
GrainShape capsuleGrain(double elongation, double diameter_m);
/// The capsule of elongation e in [1, CapsuleKind::kMaxElongation] (1 is the circle);
/// std::invalid_argument outside.
GrainKind capsuleKind(double elongation);

struct CapsuleKind : KindDefaults {
  static constexpr GrainFamily kId = GrainFamily::Capsule;
  static constexpr ShapeFamily kShape = ShapeFamily::Capsule;
  static constexpr double kMaxElongation = 64;
  static constexpr const char* kSceneShape = "capsule";
  static constexpr const char* kNameForm = "capsule<e> (e a number in [1, 64], e.g. capsule5 or capsule2.5)";
  /// elongation: L / d.
  static std::vector<KindParameter> parameters() { return {{"elongation", false, 3.0, 1, kMaxElongation, false, false}}; }
  static GrainKind make(const std::vector<double>& v) { return capsuleKind(v[0]); }
  static bool parse(const std::string& name, GrainKind* kind);
  static std::string name(const GrainKind& k) { return "capsule" + kindNumber(k.lengthInDiameters()); }
  static GrainKind gluedOfSameLength(const GrainKind& k) { return gluedOfLength(k); }
  /// Two caps and the core.
  static double planeArea_m2(const GrainKind& k, double d) { return (kPi / 4 + k.lengthInDiameters() - 1) * d * d; }
  static GrainShape shape(const GrainKind& k, double d) { return capsuleGrain(k.lengthInDiameters(), d); }
};

struct CapsuleFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Capsule;
  static constexpr ContactKind kContact = ContactKind::Capsule;
  static constexpr int kParaviewKind = 2;
  static constexpr const char* kParaviewName = "capsule";

  /// Mass and moment of inertia about the body origin (with the parallel-axis term m |r|^2), Lc the
  /// core length, both the circle's values for Lc = 0:
  ///   sphere model: cylinder m_c (r^2/4 + Lc^2/12) plus two hemispheres m_h (83/320 r^2 + (Lc/2 + 3r/8)^2),
  ///   disk model: rectangle m_r (Lc^2 + 4 r^2)/12 plus two half disks m_s (r^2/2 - (4r/3pi)^2 + (Lc/2 + 4r/3pi)^2).
  static MassProperties partMass(const ShapePart& c, double rho, MassModel model) {
    const double r = c.radius_m, lc = 2 * c.half_length_m;
    MassProperties p;
    if (model == MassModel::Sphere) {
      const double mc = rho * kPi * r * r * lc, mh = rho * 2.0 / 3.0 * kPi * r * r * r;
      const double arm = 0.5 * lc + 3.0 * r / 8.0;
      p.mass_kg = mc + 2 * mh;
      p.inertia_kg_m2 = mc * (r * r / 4 + lc * lc / 12) + 2 * mh * (83.0 / 320.0 * r * r + arm * arm);
    } else {
      const double t = 2 * r;  // thickness d
      const double mr = rho * t * 2 * r * lc, ms = rho * t * kPi * r * r / 2;
      const double e = 4 * r / (3 * kPi), arm = 0.5 * lc + e;
      p.mass_kg = mr + 2 * ms;
      p.inertia_kg_m2 = mr * (lc * lc + 4 * r * r) / 12 + 2 * ms * (r * r / 2 - e * e + arm * arm);
    }
    return {p.mass_kg, p.inertia_kg_m2 + p.mass_kg * (c.x_m * c.x_m + c.y_m * c.y_m)};
  }
  static double partArea_m2(const ShapePart& c) {
    return kPi * c.radius_m * c.radius_m + 4 * c.half_length_m * c.radius_m;
  }
  static int wallEnds(const ShapePart&) { return 2; }

  /// e = 0: centre - half vector, e = 1: centre + half vector (the wall slots wallSlot(s, e)).
  static int endCount(const GrainStore&, std::size_t) { return 2; }
  static Vec2 end(const GrainStore& g, std::size_t s, int e) {
    return {g.shape_x_m[s] + (e == 0 ? -g.shape_hx_m[s] : g.shape_hx_m[s]),
            g.shape_y_m[s] + (e == 0 ? -g.shape_hy_m[s] : g.shape_hy_m[s])};
  }
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return centreSegment(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return {end(g, s, 0), end(g, s, 1), g.shape_radius_m[s]}; }
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    for (int e = 0; e < 2; ++e) {
      const Vec2 p = end(g, s, e);
      f(p.x, p.y + g.shape_radius_m[s]);
    }
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    const double reach = std::fabs(g.shape_hx_m[s]) + g.shape_radius_m[s];
    *lo_m = g.shape_x_m[s] - reach;
    *hi_m = g.shape_x_m[s] + reach;
  }
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    const Vec2 p = end(g, s, 0), q = end(g, s, 1);
    return std::max(planeOverlap(w, p.x, p.y, g.shape_radius_m[s]), planeOverlap(w, q.x, q.y, g.shape_radius_m[s]));
  }
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&& circle, P&&) {
    const double r = g.shape_radius_m[s];
    const double h = g.shape_half_length_m[s];
    const int steps = static_cast<int>(std::ceil(8 * h / r));
    for (int k = 0; k <= steps; ++k) {
      const double f = 2.0 * k / steps - 1;
      circle(g.shape_x_m[s] + f * g.shape_hx_m[s], g.shape_y_m[s] + f * g.shape_hy_m[s], r);
    }
  }
};

}  // namespace gc
