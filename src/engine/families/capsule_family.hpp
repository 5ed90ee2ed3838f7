// What the engine asks of a capsule shape in a world (the interface of circle_family.hpp): its two
// core ends (each a disk of its radius against a wall), its top (at one of its ends), x-extent,
// depth behind a wall, overlap radius, bounding capsule (itself) and outline (circles along its
// core, a quarter radius apart). Its contacts: capsule_contact.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/families/circle_family.hpp"

namespace gc {

struct CapsuleFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Capsule;
  static constexpr ContactKind kContact = ContactKind::Capsule;
  static constexpr int kParaviewKind = 2;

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
