// Contacts of polygon grains: the energy-conserving area law of Feng & Owen (2004) and
// Feng, Han & Owen (2012). The normal force derives from a potential of the overlap area S,
//   W(S) = k S^2 / (2 l^2),   Fn = W'(S) L = k S L / l^2,
// acting along the normal to the chord joining the two boundary crossings (length L), on the line
// through the chord's midpoint (polygon_overlap.hpp: the derivative of S under rigid motions), so
// that force and energy stay continuous as polygons turn from corner to edge. l is the longest
// edge of the two shapes, a constant of the pair: a face pressed flat over a length L = l and by a
// depth delta (S = l delta) is a linear spring of stiffness k, and every other contact is softer.
// k is the stiffness NormalHooke gives the pair at the scene's characteristic speed ([contact]
// hooke_velocity_m_s), from Y* and the radii and masses of the circles of the grains' areas, so
// that polygons and circles of one material touch on similar time scales.
//
// Damping and tangential slots as for a linear spring of the current stiffness k_eff = k L^2 / l^2
// (NormalHooke): gamma_n = -2 beta sqrt(m* k_eff), exactly the restitution e for a flat impact,
// whose L does not change; kt = 2/7 k_eff with the same damping ratio; the scene's tangential and
// rolling slots then act at the chord's midpoint along the chord.
//
// Circles and capsules meeting a polygon take part as polygons (a circle as the 24-gon of its area,
// a capsule as the stadium of 12 segments per cap, turning with their grains): the area law needs
// an overlap polygon, and the error of the approximation (the 24-gon's radius differs by 0.6% from
// the circle's) is far below what the law's constants carry. A wall is the half-plane behind it.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/contact/body_forces.hpp"
#include "engine/contact/contact_input.hpp"
#include "engine/contact/normal_hooke.hpp"
#include "engine/geometry/polygon_overlap.hpp"
#include "engine/grain_store.hpp"
#include "engine/units.hpp"
#include "engine/walls.hpp"

namespace gc {

namespace polygon_detail {

constexpr int kCircleSides = 24, kCapSides = 12;
// The overlap of a stadium (2 (kCapSides + 1) points) and the largest grain polygon (8 sides) must
// fit in a ConvexPolygon: with fewer slots a circle or capsule touching a polygon wrote past it.
static_assert(2 * (kCapSides + 1) + 8 <= ConvexPolygon::kMaxVertices, "ConvexPolygon too small for a capsule");
static_assert(kCircleSides + 8 <= ConvexPolygon::kMaxVertices, "ConvexPolygon too small for a circle");

/// Shape s as a polygon in the world: itself, or the approximation of a circle or capsule.
inline ConvexPolygon asPolygon(const GrainStore& g, std::size_t s) {
  if (g.isPolygon(s)) return g.worldPolygon(s);
  ConvexPolygon p;
  const double r = g.shape_radius_m[s], angle = g.angle_rad[g.shape_body[s]];
  const Vec2 c = {g.shape_x_m[s], g.shape_y_m[s]};
  if (!g.isCapsule(s)) {
    // The 24-gon of the circle's area: (k/2) R^2 sin(2 pi / k) = pi r^2.
    const double R = r * std::sqrt(2 * kPi / (kCircleSides * std::sin(2 * kPi / kCircleSides)));
    for (int i = 0; i < kCircleSides; ++i) {
      const double t = angle + 2 * kPi * i / kCircleSides;
      p.add({c.x + R * std::cos(t), c.y + R * std::sin(t)});
    }
    return p;
  }
  const Vec2 h = {g.shape_hx_m[s], g.shape_hy_m[s]};
  const double axis = std::atan2(h.y, h.x);
  for (int cap = 0; cap < 2; ++cap) {
    const Vec2 end = cap == 0 ? c + h : c - 1.0 * h;
    for (int i = 0; i <= kCapSides; ++i) {
      const double t = axis - kPi / 2 + cap * kPi + kPi * i / kCapSides;
      p.add({end.x + r * std::cos(t), end.y + r * std::sin(t)});
    }
  }
  return p;
}

/// The longest edge of shape s as the area law sees it (a circle's or capsule's polygon's).
inline double longestEdgeOf_m(const GrainStore& g, std::size_t s, const ConvexPolygon& as_polygon) {
  return g.isPolygon(s) ? g.shape_longest_edge_m[s] : polygonLongestEdge_m(as_polygon);
}

}  // namespace polygon_detail

/// The area law's constants for one pair: k and l (the potential W(S) = k S^2 / (2 l^2)).
struct AreaLawPair {
  double k_N_m = 0, l_m = 0;
  double W(double S_m2) const { return 0.5 * k_N_m * S_m2 * S_m2 / (l_m * l_m); }
};

inline AreaLawPair areaLawPair(const NormalHooke::Params& hooke, double Rstar_m, double mstar_kg, double l_m) {
  return {NormalHooke::stiffness(hooke, Rstar_m, mstar_kg), l_m};
}

/// The geometry of a polygon contact: the overlap and the pair's constants. b < 0 for a wall.
struct PolygonGeometry {
  PolygonOverlap overlap;
  AreaLawPair law;
  int a = 0, b = -1;
  double Rstar_m = 0, mstar_kg = 0;
};

inline PolygonGeometry polygonGeometry(const GrainStore& g, const NormalHooke::Params& hooke, std::size_t sa,
                                       std::size_t sb, const Wall* wall) {
  using namespace polygon_detail;
  PolygonGeometry r;
  r.a = g.shape_body[sa];
  if (!wall) {
    // Most candidate pairs do not touch: their bounding circles reject them before any clipping.
    const double dx = g.shape_x_m[sb] - g.shape_x_m[sa], dy = g.shape_y_m[sb] - g.shape_y_m[sa];
    const double reach = g.shape_radius_m[sa] + g.shape_half_length_m[sa] + g.shape_radius_m[sb] + g.shape_half_length_m[sb];
    if (dx * dx + dy * dy >= reach * reach) return r;
  }
  const ConvexPolygon pa = asPolygon(g, sa);
  double l = 0;
  if (wall) {
    // The wall's solid as a polygon: a square behind the wall line, much larger than the grain,
    // counter-clockwise for any wall (t is n turned by +90 degrees: along +t on the wall line, then
    // into the wall, back along -t).
    const Vec2 n = {wall->nx, wall->ny}, t = {-wall->ny, wall->nx};
    const Vec2 at = {g.shape_x_m[sa], g.shape_y_m[sa]};
    const Vec2 foot = at - (dot(n, at) - wall->offset_m) * n;
    const double H = 10 * g.shape_radius_m[sa];
    ConvexPolygon w;
    w.add(foot - H * t);
    w.add(foot + H * t);
    w.add(foot + H * t - 2 * H * n);
    w.add(foot - H * t - 2 * H * n);
    r.overlap = polygonOverlap(pa, w);  // the normal from the grain into the wall, as for other wall contacts
    l = longestEdgeOf_m(g, sa, pa);
    r.Rstar_m = g.areaRadius_m(sa);
    r.mstar_kg = g.mass_kg[r.a];
  } else {
    r.b = g.shape_body[sb];
    const ConvexPolygon pb = asPolygon(g, sb);
    r.overlap = polygonOverlap(pa, pb);
    l = std::max(longestEdgeOf_m(g, sa, pa), longestEdgeOf_m(g, sb, pb));
    const double ra = g.areaRadius_m(sa), rb = g.areaRadius_m(sb);
    r.Rstar_m = ra * rb / (ra + rb);
    r.mstar_kg = 1.0 / (g.inv_mass_1_kg[r.a] + g.inv_mass_1_kg[r.b]);
  }
  if (r.overlap.touching()) r.law = areaLawPair(hooke, r.Rstar_m, r.mstar_kg, l);
  return r;
}

/// The elastic energy W(S) of a polygon contact (0 when apart).
inline double polygonEnergy_J(const GrainStore& g, const NormalHooke::Params& hooke, std::size_t sa, std::size_t sb,
                              const Wall* wall) {
  const PolygonGeometry q = polygonGeometry(g, hooke, sa, sb, wall);
  return q.overlap.touching() ? q.law.W(q.overlap.area_m2) : 0.0;
}

/// What a polygon contact did: its equivalent depth S / L (the pair list's overlap: > 0 while
/// touching), normal and tangential force.
struct PolygonContactResult {
  double depth_m = 0, fn_N = 0, ft_N = 0;
};

/// The contact of shapes sa and sb (or sa and a wall when `wall` is given): forces to `out`,
/// history advanced by the law's tangential and rolling slots T and R.
template <class T, class R, bool kRotation, class Out>
inline PolygonContactResult polygonContact(const GrainStore& g, const NormalHooke::Params& hooke, double friction,
                                           double rolling_friction, double dt_s, std::size_t sa, std::size_t sb,
                                           const Wall* wall, double* history, const Out& out) {
  PolygonContactResult res;
  const PolygonGeometry q = polygonGeometry(g, hooke, sa, sb, wall);
  if (!q.overlap.touching()) return res;
  const int a = q.a, b = q.b;
  const double S = q.overlap.area_m2, L = q.overlap.chord_m, l = q.law.l_m;
  const double k_eff = q.law.k_N_m * L * L / (l * l);
  const Vec2 p = q.overlap.load_point, n = q.overlap.normal, t = {-n.y, n.x};
  // Relative velocity of a with respect to b at p.
  const double wa = kRotation ? g.omega_rad_s[a] : 0.0, wb = kRotation && b >= 0 ? g.omega_rad_s[b] : 0.0;
  double rvx = g.vx_m_s[a] - wa * (p.y - g.y_m[a]), rvy = g.vy_m_s[a] + wa * (p.x - g.x_m[a]);
  if (b >= 0) {
    rvx -= g.vx_m_s[b] - wb * (p.y - g.y_m[b]);
    rvy -= g.vy_m_s[b] + wb * (p.x - g.x_m[b]);
  }
  ContactInput c;
  c.overlap_m = S / L;
  c.approach_m_s = rvx * n.x + rvy * n.y;
  c.slide_m_s = rvx * t.x + rvy * t.y;
  c.spin_rad_s = wa - wb;
  c.Rstar_m = q.Rstar_m;
  c.mstar_kg = q.mstar_kg;
  c.dt_s = dt_s;
  const double beta = hooke.beta;
  double fn = q.law.k_N_m * S * L / (l * l) - 2.0 * beta * std::sqrt(q.mstar_kg * k_eff) * c.approach_m_s;
  if (hooke.clamp) fn = std::max(fn, 0.0);
  const double kt = 2.0 / 7.0 * k_eff;
  const NormalOutput no{fn, k_eff, kt, -2.0 * beta * std::sqrt(q.mstar_kg * kt)};
  const double ft = T::force(history, c, no, friction);
  const double mr = R::torque(history ? history + T::kHistory : nullptr, c, no, rolling_friction);
  const double fx = -fn * n.x + ft * t.x, fy = -fn * n.y + ft * t.y;
  BodyForces f;
  f.fx_N = fx;
  f.fy_N = fy;
  if (kRotation) {
    f.torque_a_N_m = (p.x - g.x_m[a]) * fy - (p.y - g.y_m[a]) * fx + mr;
    if (b >= 0) f.torque_b_N_m = (p.x - g.x_m[b]) * fy - (p.y - g.y_m[b]) * fx + mr;
  }
  out.take(f);
  res.depth_m = S / L;
  res.fn_N = fn;
  res.ft_N = ft;
  return res;
}

}  // namespace gc
