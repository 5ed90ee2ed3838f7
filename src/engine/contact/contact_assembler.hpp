// The one place where a contact becomes forces: lever arms -> relative velocity at the contact
// point -> the law's slots -> force and torque on both bodies (or on the grain alone against a
// wall, a body of infinite mass at rest). Grain-grain and grain-wall contacts, single points and
// the weighted points of nearly parallel capsules all go through apply().
//
// Each point carries its weighted share of the normal force at its own place; the tangential and
// rolling slots see the weighted sums of the normal slot's outputs (contact_input.hpp) and act at
// the weighted centre of the points, along their mean normal. For one point this is the usual
// single contact, computed with the same arithmetic.
#pragma once

#include <cmath>

#include "engine/contact/body_forces.hpp"
#include "engine/contact/contact_input.hpp"
#include "engine/contact/contact_points.hpp"
#include "engine/grain_store.hpp"

namespace gc {

struct ContactForce {
  double fn_N = 0, ft_N = 0;
};

template <class Law, bool kRotation>
class ContactAssembler {
  using N = typename Law::Normal;
  using T = typename Law::Tangential;
  using R = typename Law::Rolling;

 public:
  ContactAssembler(const GrainStore& g, double dt_s) : g_(g), dt_(dt_s) {}
  double dt_s() const { return dt_; }

  /// Contact between body a (shape radius ra) and body b (rb); b < 0 is a wall. The forces on the
  /// bodies go to `out.take(BodyForces)` once (body_forces.hpp: added to the bodies at once, or
  /// kept in the pair's slot to be added later); the history is advanced.
  template <bool kWall, int kMax, class Out>
  [[gnu::always_inline]] inline ContactForce apply(const typename Law::Params& lp, int a, int b, double ra, double rb,
                     const ContactPointSet<kMax>& cp, double* history, const Out& out) const {
    const GrainStore& g = g_;
    ContactInput c;
    c.Rstar_m = kWall ? ra : ra * rb / (ra + rb);
    c.mstar_kg = kWall ? g.mass_kg[a] : 1.0 / (g.inv_mass_1_kg[a] + g.inv_mass_1_kg[b]);
    c.dt_s = dt_;
    const double wa = kRotation ? g.omega_rad_s[a] : 0.0;
    const double wb = kRotation && !kWall ? g.omega_rad_s[b] : 0.0;
    c.spin_rad_s = wa - wb;
    // Relative velocity of a with respect to b at the point (px, py).
    auto velocityAt = [&](double px, double py, double* rvx, double* rvy) {
      const double rax = px - g.x_m[a], ray = py - g.y_m[a];
      *rvx = g.vx_m_s[a];
      *rvy = g.vy_m_s[a];
      if (!kWall) {
        *rvx -= g.vx_m_s[b];
        *rvy -= g.vy_m_s[b];
      }
      if constexpr (kRotation && kWall) {
        *rvx += -wa * ray;
        *rvy += wa * rax;
      } else if constexpr (kRotation) {
        const double rbx = px - g.x_m[b], rby = py - g.y_m[b];
        *rvx += -wa * ray + wb * rby;
        *rvy += wa * rax - wb * rbx;
      }
    };
    // Force (fx, fy) on a at (px, py), its opposite on b; `couple` is a pure torque on a.
    // A single point hands its forces over as they are; the points of a multi-point contact are
    // summed first, and the sum handed over once.
    BodyForces f;
    auto push = [&](double px, double py, double fx, double fy, double couple) {
      const double ta = kRotation ? (px - g.x_m[a]) * fy - (py - g.y_m[a]) * fx + couple : 0.0;
      const double tb = kRotation && !kWall ? (px - g.x_m[b]) * fy - (py - g.y_m[b]) * fx + couple : 0.0;
      if constexpr (kMax == 1) {
        out.take(BodyForces{fx, fy, ta, tb});
      } else {
        f.fx_N += fx;
        f.fy_N += fy;
        f.torque_a_N_m += ta;
        f.torque_b_N_m += tb;
      }
    };
    // The contact point of a point (contact_points.hpp's contactPointOf).
    auto place = [&](const ContactPoint& q, double* px, double* py) {
      const Vec2 at = contactPointOf(q, ra);
      *px = at.x;
      *py = at.y;
    };

    if constexpr (kMax == 1) {
      const ContactPoint& q = cp.point[0];
      double px, py, rvx, rvy;
      place(q, &px, &py);
      velocityAt(px, py, &rvx, &rvy);
      const double nx = q.normal.x, ny = q.normal.y, tx = -ny, ty = nx;
      c.overlap_m = q.overlap_m;
      c.approach_m_s = rvx * nx + rvy * ny;
      c.slide_m_s = rvx * tx + rvy * ty;
      const NormalOutput no = N::force(lp.normal, c);
      const double ft = T::force(history, c, no, lp.friction);
      const double mr = R::torque(history + Law::kRollingOffset, c, no, lp.rolling_friction);
      push(px, py, -no.fn_N * nx + ft * tx, -no.fn_N * ny + ft * ty, mr);
      return {no.fn_N, ft};
    } else {
      NormalOutput sum{0, 0, 0, 0};
      double cx = 0, cy = 0, mx = 0, my = 0;
      for (int i = 0; i < cp.count; ++i) {
        const ContactPoint& q = cp.point[i];
        double px, py, rvx, rvy;
        place(q, &px, &py);
        velocityAt(px, py, &rvx, &rvy);
        c.overlap_m = q.overlap_m;
        c.approach_m_s = rvx * q.normal.x + rvy * q.normal.y;
        const NormalOutput no = N::force(lp.normal, c);
        const double fn = q.weight * no.fn_N;
        push(px, py, -fn * q.normal.x, -fn * q.normal.y, 0.0);
        sum.fn_N += fn;
        sum.kn_tangent_N_m += q.weight * no.kn_tangent_N_m;
        sum.kt_N_m += q.weight * no.kt_N_m;
        sum.gamma_t_kg_s += q.weight * no.gamma_t_kg_s;
        cx += q.weight * px;
        cy += q.weight * py;
        mx += q.weight * q.normal.x;
        my += q.weight * q.normal.y;
      }
      const Vec2 n = meanNormal(mx, my, cp.point[0]);
      const double nx = n.x, ny = n.y, tx = -ny, ty = nx;
      double rvx, rvy;
      velocityAt(cx, cy, &rvx, &rvy);
      c.slide_m_s = rvx * tx + rvy * ty;
      const double ft = T::force(history, c, sum, lp.friction);
      const double mr = R::torque(history + Law::kRollingOffset, c, sum, lp.rolling_friction);
      push(cx, cy, ft * tx, ft * ty, mr);
      out.take(f);
      return {sum.fn_N, ft};
    }
  }

  /// Elastic energy of a contact: sum W_i E(d_i) (the same weights as the force).
  template <bool kWall, int kMax>
  static double energy(const typename Law::Params& lp, const GrainStore& g, int a, int b, double ra, double rb,
                       const ContactPointSet<kMax>& cp) {
    const double rstar = kWall ? ra : ra * rb / (ra + rb);
    const double mstar = kWall ? g.mass_kg[a] : 1.0 / (g.inv_mass_1_kg[a] + g.inv_mass_1_kg[b]);
    double e = 0;
    for (int i = 0; i < cp.count; ++i) e += cp.point[i].weight * N::energy(lp.normal, cp.point[i].overlap_m, rstar, mstar);
    return e;
  }

 private:
  const GrainStore& g_;
  double dt_;
};

}  // namespace gc
