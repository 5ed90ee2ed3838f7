#include "engine/world.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/contact/contact_input.hpp"
#include "engine/contact/normal_hertz.hpp"
#include "engine/contact/normal_hooke.hpp"
#include "engine/contact/rolling_resistance.hpp"
#include "engine/contact/tangential_history.hpp"
#include "engine/integrator.hpp"

namespace gc {

World::World(const WorldSettings& settings)
    : settings_(settings),
      grain_pair_(combine(settings.grain, settings.grain)),
      wall_pair_(combine(settings.grain, settings.wall)),
      broadphase_(std::make_unique<Broadphase>(LengthScale{settings.length_unit_m})),
      freezer_(settings.freeze) {
  pairs_.keep_tangential = settings.contact.tangential == TangentialLaw::History;
  pairs_.keep_rolling = settings.contact.rolling == RollingLaw::ElasticPlastic;
}

int World::addGrain(const GrainShape& shape, double x, double y, double angle, double vx, double vy,
                    double omega) {
  const int id = grains_.addGrain(shape, massProperties(shape, settings_.grain.density_kg_m3,
                                                        settings_.mass_model),
                                  x, y, angle);
  grains_.vx_m_s[id] = vx;
  grains_.vy_m_s[id] = vy;
  grains_.omega_rad_s[id] = omega;
  ready_ = false;
  return id;
}

int World::addWall(const Wall& wall) {
  if (walls_.find(wall.name) >= 0) throw std::invalid_argument("two walls named '" + wall.name + "'");
  ready_ = false;
  return walls_.add(wall);
}

void World::setWallActive(const std::string& name, bool active) {
  const int w = walls_.find(name);
  if (w < 0) throw std::invalid_argument("no wall named '" + name + "'");
  walls_.walls[w].active = active;
  if (!active) {
    // A wall put back later starts without memory of old contacts.
    for (double& s : walls_.tangential_spring_m[w]) s = 0;
    for (double& s : walls_.rolling_torque_N_m[w]) s = 0;
  }
}

void World::selectForceKernel() {
  const ContactModel& m = settings_.contact;
  // Rotation is integrated only when something makes a torque.
  rotation_ = m.tangential == TangentialLaw::History || m.rolling == RollingLaw::ElasticPlastic ||
              grains_.has_offset_shapes;
  const int code = (m.normal == NormalLaw::Hooke ? 8 : 0) +
                   (m.tangential == TangentialLaw::History ? 4 : 0) +
                   (m.rolling == RollingLaw::ElasticPlastic ? 2 : 0) + (rotation_ ? 1 : 0);
  using H = NormalHertz;
  using K = NormalHooke;
  using T0 = TangentialNone;
  using T1 = TangentialHistory;
  using R0 = RollingNone;
  using R1 = RollingElasticPlastic;
  switch (code) {
    case 0: force_kernel_ = &World::forceKernel<H, T0, R0, false>; break;
    case 1: force_kernel_ = &World::forceKernel<H, T0, R0, true>; break;
    case 3: force_kernel_ = &World::forceKernel<H, T0, R1, true>; break;
    case 5: force_kernel_ = &World::forceKernel<H, T1, R0, true>; break;
    case 7: force_kernel_ = &World::forceKernel<H, T1, R1, true>; break;
    case 8: force_kernel_ = &World::forceKernel<K, T0, R0, false>; break;
    case 9: force_kernel_ = &World::forceKernel<K, T0, R0, true>; break;
    case 11: force_kernel_ = &World::forceKernel<K, T0, R1, true>; break;
    case 13: force_kernel_ = &World::forceKernel<K, T1, R0, true>; break;
    case 15: force_kernel_ = &World::forceKernel<K, T1, R1, true>; break;
    default: throw std::logic_error("no force kernel for this contact model");
  }
}

void World::prepare() {
  selectForceKernel();
  grains_.updateShapePositions();
  broadphase_->addShapes(grains_);
  broadphase_->update(grains_, pairs_);
  walls_.resizeHistory(grains_.shapeCount() * (grains_.has_capsules ? 2 : 1), pairs_.keep_tangential,
                       pairs_.keep_rolling);
  (this->*force_kernel_)();
  ready_ = true;
}

void World::step() {
  if (!ready_) prepare();
  kickAndDrift();
  updateContacts();
  computeForces();
  finalKick();
}

void World::kickAndDrift() {
  halfKick(grains_, settings_.dt_s, rotation_, freezer_.frozen());
  drift(grains_, settings_.dt_s, rotation_, freezer_.frozen());
}

void World::updateContacts() {
  grains_.updateShapePositions();
  broadphase_->update(grains_, pairs_, freezer_.frozen());
}

void World::computeForces() { (this->*force_kernel_)(); }

void World::finalKick() {
  halfKick(grains_, settings_.dt_s, rotation_, freezer_.frozen());
  freezer_.update(grains_, pairs_, steps_ + 1);
  ++steps_;
  time_s_ = steps_ * settings_.dt_s;  // a product, not a running sum: no drift over 10^6 steps
}

template <class N, class T, class R, bool kRotation>
void World::forceKernel() {
  GrainStore& g = grains_;
  const std::size_t n = g.bodyCount();
  const double gravity = settings_.gravity_m_s2;
  for (std::size_t i = 0; i < n; ++i) {
    g.fx_N[i] = 0;
    g.fy_N[i] = -gravity * g.mass_kg[i];
  }
  if (kRotation) std::fill(g.torque_N_m.begin(), g.torque_N_m.end(), 0.0);
  const ContactModel& m = settings_.contact;
  pairForces<N, T, R, kRotation>(N::params(grain_pair_, m.clamp_normal_force, m.hooke_velocity_m_s));
  const typename N::Params wall_params =
      N::params(wall_pair_, m.clamp_normal_force, m.hooke_velocity_m_s);
  for (std::size_t w = 0; w < walls_.walls.size(); ++w)
    if (walls_.walls[w].active) wallForces<N, T, R, kRotation>(wall_params, static_cast<int>(w));
}

template <class N, class T, class R, bool kRotation>
void World::pairForces(const typename N::Params& np) {
  if (grains_.has_capsules) {
    pairForcesGeneral<N, T, R, kRotation>(np);
    return;
  }
  GrainStore& g = grains_;
  PairList& p = pairs_;
  const char* frozen = freezer_.frozen();
  const std::size_t count = p.size();
  for (std::size_t k = 0; k < count; ++k) {
    const int sa = p.shape_a[k], sb = p.shape_b[k];
    // Two frozen grains: their contact keeps its last force and history.
    if (frozen && frozen[g.shape_body[sa]] && frozen[g.shape_body[sb]]) continue;
    const double dx = g.shape_x_m[sb] - g.shape_x_m[sa];
    const double dy = g.shape_y_m[sb] - g.shape_y_m[sa];
    const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
    const double rsum = ra + rb;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) {
      forgetPair<T, R>(k);
      continue;
    }
    const double dist = std::sqrt(d2);
    const double inv_dist = 1.0 / dist;
    applyContact<N, T, R, kRotation>(np, k, sa, sb, g.shape_x_m[sa], g.shape_y_m[sa], dx * inv_dist,
                                     dy * inv_dist, rsum - dist);
  }
}

template <class T, class R>
void World::forgetPair(std::size_t k) {
  PairList& p = pairs_;
  // Not touching (fat AABBs still overlap): forget the history of this contact, once.
  if (p.overlap_m[k] == 0) return;
  if (T::kHasHistory) p.tangential_spring_m[k] = 0;
  if (R::kHasHistory) p.rolling_torque_N_m[k] = 0;
  p.overlap_m[k] = 0;
  p.fn_N[k] = 0;
  p.ft_N[k] = 0;
}

template <class N, class T, class R, bool kRotation>
void World::applyContact(const typename N::Params& np, std::size_t k, int sa, int sb, double pax, double pay,
                         double nx, double ny, double overlap) {
  GrainStore& g = grains_;
  PairList& p = pairs_;
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  const double tx = -ny, ty = nx;
  const int a = g.shape_body[sa], b = g.shape_body[sb];
  // Contact point: along the normal from a's core point, in the middle of the overlap.
  const double reach = ra - 0.5 * overlap;
  const double cx = pax + nx * reach, cy = pay + ny * reach;
  const double rax = cx - g.x_m[a], ray = cy - g.y_m[a];
  const double rbx = cx - g.x_m[b], rby = cy - g.y_m[b];
  double rvx = g.vx_m_s[a] - g.vx_m_s[b], rvy = g.vy_m_s[a] - g.vy_m_s[b];
  if (kRotation) {
    const double wa = g.omega_rad_s[a], wb = g.omega_rad_s[b];
    rvx += -wa * ray + wb * rby;
    rvy += wa * rax - wb * rbx;
  }
  ContactInput c;
  c.overlap_m = overlap;
  c.approach_m_s = rvx * nx + rvy * ny;
  c.slide_m_s = rvx * tx + rvy * ty;
  c.spin_rad_s = kRotation ? g.omega_rad_s[a] - g.omega_rad_s[b] : 0.0;
  c.Rstar_m = ra * rb / (ra + rb);
  c.mstar_kg = 1.0 / (g.inv_mass_1_kg[a] + g.inv_mass_1_kg[b]);
  c.dt_s = settings_.dt_s;
  const NormalOutput no = N::force(np, c);
  const double ft = T::force(T::kHasHistory ? &p.tangential_spring_m[k] : nullptr, c, no, grain_pair_.friction);
  const double mr = R::torque(R::kHasHistory ? &p.rolling_torque_N_m[k] : nullptr, c, no,
                              grain_pair_.rolling_friction);
  // Force on a; b gets the opposite.
  const double fx = -no.fn_N * nx + ft * tx;
  const double fy = -no.fn_N * ny + ft * ty;
  g.fx_N[a] += fx;
  g.fy_N[a] += fy;
  g.fx_N[b] -= fx;
  g.fy_N[b] -= fy;
  if (kRotation) {
    g.torque_N_m[a] += rax * fy - ray * fx + mr;
    g.torque_N_m[b] -= rbx * fy - rby * fx + mr;
  }
  p.overlap_m[k] = overlap;
  p.fn_N[k] = no.fn_N;
  p.ft_N[k] = ft;
}

// Pairs of circles and capsules (contact/capsule_contact.hpp): one contact point, or up to three
// weighted points for nearly parallel capsules. With several points each carries its share of
// the normal force at its own place; the tangential spring of the pair acts at their
// force-weighted centre, along the mean normal, capped by mu times the total normal force.
template <class N, class T, class R, bool kRotation>
void World::pairForcesGeneral(const typename N::Params& np) {
  GrainStore& g = grains_;
  PairList& p = pairs_;
  const char* frozen = freezer_.frozen();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int sa = p.shape_a[k], sb = p.shape_b[k];
    if (frozen && frozen[g.shape_body[sa]] && frozen[g.shape_body[sb]]) continue;
    const ContactPoints cp = capsuleContact({g.shape_x_m[sa], g.shape_y_m[sa]}, {g.shape_hx_m[sa], g.shape_hy_m[sa]},
                                            g.shape_radius_m[sa], {g.shape_x_m[sb], g.shape_y_m[sb]},
                                            {g.shape_hx_m[sb], g.shape_hy_m[sb]}, g.shape_radius_m[sb]);
    if (cp.count == 0) {
      forgetPair<T, R>(k);
    } else if (cp.count == 1 && cp.point[0].weight == 1.0) {
      const ContactPoint& q = cp.point[0];
      applyContact<N, T, R, kRotation>(np, k, sa, sb, q.on_a.x, q.on_a.y, q.normal.x, q.normal.y, q.overlap_m);
    } else {
      applyWeightedContacts<N, T, R, kRotation>(np, k, sa, sb, cp);
    }
  }
}

template <class N, class T, class R, bool kRotation>
void World::applyWeightedContacts(const typename N::Params& np, std::size_t k, int sa, int sb,
                                  const ContactPoints& cp) {
  GrainStore& g = grains_;
  PairList& p = pairs_;
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  const int a = g.shape_body[sa], b = g.shape_body[sb];
  ContactInput c;
  c.Rstar_m = ra * rb / (ra + rb);
  c.mstar_kg = 1.0 / (g.inv_mass_1_kg[a] + g.inv_mass_1_kg[b]);
  c.dt_s = settings_.dt_s;
  c.spin_rad_s = kRotation ? g.omega_rad_s[a] - g.omega_rad_s[b] : 0.0;
  auto relativeVelocity = [&](double cx, double cy, double* vx, double* vy) {
    *vx = g.vx_m_s[a] - g.vx_m_s[b];
    *vy = g.vy_m_s[a] - g.vy_m_s[b];
    if (kRotation) {
      *vx += -g.omega_rad_s[a] * (cy - g.y_m[a]) + g.omega_rad_s[b] * (cy - g.y_m[b]);
      *vy += g.omega_rad_s[a] * (cx - g.x_m[a]) - g.omega_rad_s[b] * (cx - g.x_m[b]);
    }
  };
  auto push = [&](double cx, double cy, double fx, double fy) {
    g.fx_N[a] += fx;
    g.fy_N[a] += fy;
    g.fx_N[b] -= fx;
    g.fy_N[b] -= fy;
    if (kRotation) {
      g.torque_N_m[a] += (cx - g.x_m[a]) * fy - (cy - g.y_m[a]) * fx;
      g.torque_N_m[b] -= (cx - g.x_m[b]) * fy - (cy - g.y_m[b]) * fx;
    }
  };
  double fn_total = 0, fn_weight = 0, ex = 0, ey = 0, mx = 0, my = 0, deepest = 0, dx = 0, dy = 0;
  NormalOutput stiffest{};
  for (int i = 0; i < cp.count; ++i) {
    const ContactPoint& q = cp.point[i];
    const double reach = ra - 0.5 * q.overlap_m;
    const double px = q.on_a.x + q.normal.x * reach, py = q.on_a.y + q.normal.y * reach;
    double vx, vy;
    relativeVelocity(px, py, &vx, &vy);
    c.overlap_m = q.overlap_m;
    c.approach_m_s = vx * q.normal.x + vy * q.normal.y;
    const NormalOutput no = N::force(np, c);
    const double fn = q.weight * no.fn_N;
    push(px, py, -fn * q.normal.x, -fn * q.normal.y);
    fn_total += fn;
    fn_weight += std::fabs(fn);
    ex += std::fabs(fn) * px;
    ey += std::fabs(fn) * py;
    mx += q.weight * q.normal.x;
    my += q.weight * q.normal.y;
    if (q.overlap_m > deepest) deepest = q.overlap_m, stiffest = no, dx = px, dy = py;
  }
  // The tangential part acts at the force-weighted centre of the points, along the mean normal.
  const double cx = fn_weight > 0 ? ex / fn_weight : dx, cy = fn_weight > 0 ? ey / fn_weight : dy;
  const double norm = std::sqrt(mx * mx + my * my);
  const double nx = norm > 0 ? mx / norm : cp.point[0].normal.x, ny = norm > 0 ? my / norm : cp.point[0].normal.y;
  const double tx = -ny, ty = nx;
  double vx, vy;
  relativeVelocity(cx, cy, &vx, &vy);
  c.overlap_m = deepest;
  c.slide_m_s = vx * tx + vy * ty;
  NormalOutput total = stiffest;
  total.fn_N = fn_total;
  const double ft = T::force(T::kHasHistory ? &p.tangential_spring_m[k] : nullptr, c, total, grain_pair_.friction);
  const double mr = R::torque(R::kHasHistory ? &p.rolling_torque_N_m[k] : nullptr, c, total,
                              grain_pair_.rolling_friction);
  push(cx, cy, ft * tx, ft * ty);
  if (kRotation) {
    g.torque_N_m[a] += mr;
    g.torque_N_m[b] -= mr;
  }
  p.overlap_m[k] = deepest;
  p.fn_N[k] = fn_total;
  p.ft_N[k] = ft;
}

template <class N, class T, class R, bool kRotation>
void World::wallForces(const typename N::Params& np, int w) {
  GrainStore& g = grains_;
  const Wall& wall = walls_.walls[w];
  double* tspring = T::kHasHistory ? walls_.tangential_spring_m[w].data() : nullptr;
  double* rspring = R::kHasHistory ? walls_.rolling_torque_N_m[w].data() : nullptr;
  double* fn_out = walls_.fn_N[w].data();
  double* ft_out = walls_.ft_N[w].data();
  const double dt = settings_.dt_s;
  const double mu = wall_pair_.friction, mu_r = wall_pair_.rolling_friction;
  // Contact normal from the grain into the wall.
  const double nx = -wall.nx, ny = -wall.ny;
  const double tx = -ny, ty = nx;
  // One contact per circle, at its centre; a capsule touches a plane with its end caps (the closest
  // points of a segment to a line are its ends), so it has two, each with its own history slot.
  auto touch = [&](std::size_t s, std::size_t slot, double px, double py) {
    const double r = g.shape_radius_m[s];
    const double dist = wall.nx * px + wall.ny * py - wall.offset_m;
    if (dist >= r) {
      if (T::kHasHistory && tspring[slot] != 0) tspring[slot] = 0;
      if (R::kHasHistory && rspring[slot] != 0) rspring[slot] = 0;
      return;
    }
    const double overlap = r - dist;
    const int a = g.shape_body[s];
    const double reach = r - 0.5 * overlap;
    const double rax = px + nx * reach - g.x_m[a];
    const double ray = py + ny * reach - g.y_m[a];
    double rvx = g.vx_m_s[a], rvy = g.vy_m_s[a];
    if (kRotation) {
      rvx += -g.omega_rad_s[a] * ray;
      rvy += g.omega_rad_s[a] * rax;
    }
    ContactInput c;
    c.overlap_m = overlap;
    c.approach_m_s = rvx * nx + rvy * ny;
    c.slide_m_s = rvx * tx + rvy * ty;
    c.spin_rad_s = kRotation ? g.omega_rad_s[a] : 0.0;
    c.Rstar_m = r;
    c.mstar_kg = g.mass_kg[a];
    c.dt_s = dt;
    const NormalOutput no = N::force(np, c);
    const double ft = T::force(T::kHasHistory ? tspring + slot : nullptr, c, no, mu);
    const double mr = R::torque(R::kHasHistory ? rspring + slot : nullptr, c, no, mu_r);
    const double fx = -no.fn_N * nx + ft * tx;
    const double fy = -no.fn_N * ny + ft * ty;
    g.fx_N[a] += fx;
    g.fy_N[a] += fy;
    if (kRotation) g.torque_N_m[a] += rax * fy - ray * fx + mr;
    fn_out[slot] = no.fn_N;
    ft_out[slot] = ft;
  };
  const std::size_t count = g.shapeCount();
  const char* frozen = freezer_.frozen();
  if (!g.has_capsules) {
    for (std::size_t s = 0; s < count; ++s)
      if (!frozen || !frozen[g.shape_body[s]]) touch(s, s, g.shape_x_m[s], g.shape_y_m[s]);
    return;
  }
  for (std::size_t s = 0; s < count; ++s) {
    if (frozen && frozen[g.shape_body[s]]) continue;
    touch(s, 2 * s, g.shape_x_m[s] - g.shape_hx_m[s], g.shape_y_m[s] - g.shape_hy_m[s]);
    if (g.isCapsule(s)) touch(s, 2 * s + 1, g.shape_x_m[s] + g.shape_hx_m[s], g.shape_y_m[s] + g.shape_hy_m[s]);
  }
}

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

template <class N>
double springEnergy(const typename N::Params& gp, const typename N::Params& wp, const GrainStore& g,
                    const PairList& p, const WallSet& walls) {
  double e = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.overlap_m[k] <= 0) continue;
    const int sa = p.shape_a[k], sb = p.shape_b[k];
    const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
    const double ma = g.mass_kg[g.shape_body[sa]], mb = g.mass_kg[g.shape_body[sb]];
    e += N::energy(gp, p.overlap_m[k], ra * rb / (ra + rb), ma * mb / (ma + mb));
  }
  for (const Wall& w : walls.walls) {
    if (!w.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s)
      for (int end = 0; end < g.endCount(s); ++end) {
        const double overlap = wallOverlap(w, g, s, end);
        if (overlap > 0) e += N::energy(wp, overlap, g.shape_radius_m[s], g.mass_kg[g.shape_body[s]]);
      }
  }
  return e;
}

}  // namespace

double World::elasticEnergy_J() const {
  const ContactModel& m = settings_.contact;
  if (m.normal == NormalLaw::Hooke)
    return springEnergy<NormalHooke>(NormalHooke::params(grain_pair_, false, m.hooke_velocity_m_s),
                                     NormalHooke::params(wall_pair_, false, m.hooke_velocity_m_s),
                                     grains_, pairs_, walls_);
  return springEnergy<NormalHertz>(NormalHertz::params(grain_pair_, false, 0),
                                   NormalHertz::params(wall_pair_, false, 0), grains_, pairs_,
                                   walls_);
}

std::vector<ContactRecord> World::contacts() const {
  std::vector<ContactRecord> out;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairs_.overlap_m[k] <= 0) continue;
    ContactRecord r;
    r.grain_i = grains_.shape_body[pairs_.shape_a[k]];
    r.grain_j = grains_.shape_body[pairs_.shape_b[k]];
    r.overlap_m = pairs_.overlap_m[k];
    r.fn_N = pairs_.fn_N[k];
    r.ft_N = pairs_.ft_N[k];
    out.push_back(r);
  }
  // The step writes a wall contact's forces only while it touches, so they are read only there.
  for (std::size_t wi = 0; wi < walls_.walls.size(); ++wi) {
    const Wall& w = walls_.walls[wi];
    if (!w.active) continue;
    for (std::size_t s = 0; s < grains_.shapeCount(); ++s)
      for (int end = 0; end < grains_.endCount(s); ++end) {
        const double overlap = wallOverlap(w, grains_, s, end);
        if (overlap <= 0) continue;
        ContactRecord r;
        r.grain_i = grains_.shape_body[s];
        r.wall = w.name;
        r.overlap_m = overlap;
        r.fn_N = walls_.fn_N[wi][grains_.wallSlot(s, end)];
        r.ft_N = walls_.ft_N[wi][grains_.wallSlot(s, end)];
        out.push_back(r);
      }
  }
  return out;
}

}  // namespace gc
