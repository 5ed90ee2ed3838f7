// What a world reports of itself for output and measurements: its kinetic and potential
// energies and the touching contacts of the last force evaluation.
#include "engine/world.hpp"

#include <cmath>

#include "engine/contact/contact_frame.hpp"
#include "engine/shape_geometry.hpp"

namespace gc {

double World::translationalKineticEnergy_J() const {
  double e = 0;
  for (std::size_t i = 0; i < grains_.bodyCount(); ++i)
    e += 0.5 * grains_.mass_kg[i] *
         (grains_.vx_m_s[i] * grains_.vx_m_s[i] + grains_.vy_m_s[i] * grains_.vy_m_s[i]);
  return e;
}

double World::rotationalKineticEnergy_J() const {
  double e = 0;
  for (std::size_t i = 0; i < grains_.bodyCount(); ++i)
    e += 0.5 * grains_.omega_rad_s[i] * grains_.omega_rad_s[i] / grains_.inv_inertia_1_kg_m2[i];
  return e;
}

double World::potentialEnergy_J() const {
  double e = 0;
  for (std::size_t i = 0; i < grains_.bodyCount(); ++i)
    e += grains_.mass_kg[i] * settings_.gravity_m_s2 * grains_.y_m[i];
  return e;
}

namespace {

// A contact the last force pass found touching whose shapes have since moved apart (a frame taken
// after the last kick) keeps its branch's midpoint and direction.
void setFrame(bool found, const ContactFrame& f, ContactRecord* r) {
  if (!found) {
    const double dx = r->bx_m - r->ax_m, dy = r->by_m - r->ay_m, len = std::hypot(dx, dy);
    r->px_m = 0.5 * (r->ax_m + r->bx_m);
    r->py_m = 0.5 * (r->ay_m + r->by_m);
    r->nx = len > 0 ? dx / len : 0.0;
    r->ny = len > 0 ? dy / len : 0.0;
    return;
  }
  r->px_m = f.point.x;
  r->py_m = f.point.y;
  r->nx = f.normal.x;
  r->ny = f.normal.y;
}

}  // namespace

std::vector<ContactRecord> World::contacts(ContactDetail detail) const {
  const bool frames = detail == ContactDetail::WithFrames;
  const GrainStore& g = grains_;
  std::vector<ContactRecord> out;
  ContactFrame frame;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairs_.overlap_m[k] <= 0) continue;
    ContactRecord r;
    const int sa = pairs_.shape_a[k], sb = pairs_.shape_b[k];
    r.grain_i = g.shape_body[sa];
    r.grain_j = g.shape_body[sb];
    r.overlap_m = pairs_.overlap_m[k];
    r.fn_N = pairs_.fn_N[k];
    r.ft_N = pairs_.ft_N[k];
    r.ax_m = g.shape_x_m[sa];
    r.ay_m = g.shape_y_m[sa];
    r.bx_m = g.shape_x_m[sb];
    r.by_m = g.shape_y_m[sb];
    if (frames) setFrame(pairContactFrame(g, pairs_.kind[k], sa, sb, area_grain_, &frame), frame, &r);
    out.push_back(r);
  }
  for (std::size_t wi = 0; wi < walls_.walls.size(); ++wi) {
    const Wall& w = walls_.walls[wi];
    if (!w.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s)
      for (int end = 0; end < endCount(g, s); ++end) {
        const std::size_t slot = g.wallSlot(s, end);
        if (walls_.overlap_m[wi][slot] <= 0) continue;
        ContactRecord r;
        r.grain_i = g.shape_body[s];
        r.wall = w.name;
        r.overlap_m = walls_.overlap_m[wi][slot];
        r.fn_N = walls_.fn_N[wi][slot];
        r.ft_N = walls_.ft_N[wi][slot];
        const Vec2 p = endPoint(g, s, end);
        const double dist = w.nx * p.x + w.ny * p.y - w.offset_m;
        r.ax_m = p.x;
        r.ay_m = p.y;
        r.bx_m = r.ax_m - w.nx * dist;
        r.by_m = r.ay_m - w.ny * dist;
        if (frames) setFrame(wallContactFrame(g, w, s, end, area_wall_, &frame), frame, &r);
        out.push_back(r);
      }
  }
  return out;
}

}  // namespace gc
