#include "world.hpp"

#include <cmath>
#include <stdexcept>

#include "contact/contact_input.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/normal_hooke.hpp"
#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"
#include "integrator.hpp"

namespace gc {

World::World(const WorldSettings& settings)
    : settings_(settings),
      grain_pair_(combine(settings.grain, settings.grain)),
      wall_pair_(combine(settings.grain, settings.wall)),
      broadphase_(std::make_unique<Broadphase>(LengthScale{settings.length_unit_m})) {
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
  walls_.resizeHistory(grains_.shapeCount(), pairs_.keep_tangential, pairs_.keep_rolling);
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
  halfKick(grains_, settings_.dt_s, rotation_);
  drift(grains_, settings_.dt_s, rotation_);
}

void World::updateContacts() {
  grains_.updateShapePositions();
  broadphase_->update(grains_, pairs_);
}

void World::computeForces() { (this->*force_kernel_)(); }

void World::finalKick() {
  halfKick(grains_, settings_.dt_s, rotation_);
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
  GrainStore& g = grains_;
  PairList& p = pairs_;
  const double dt = settings_.dt_s;
  const double mu = grain_pair_.friction, mu_r = grain_pair_.rolling_friction;
  const std::size_t count = p.size();
  for (std::size_t k = 0; k < count; ++k) {
    const int sa = p.shape_a[k], sb = p.shape_b[k];
    const double dx = g.shape_x_m[sb] - g.shape_x_m[sa];
    const double dy = g.shape_y_m[sb] - g.shape_y_m[sa];
    const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
    const double rsum = ra + rb;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) {
      // Not touching (fat AABBs still overlap): forget the history of this contact.
      if (p.overlap_m[k] != 0) {  // it touched at the last step: reset once
        if (T::kHasHistory) p.tangential_spring_m[k] = 0;
        if (R::kHasHistory) p.rolling_torque_N_m[k] = 0;
        p.overlap_m[k] = 0;
        p.fn_N[k] = 0;
        p.ft_N[k] = 0;
      }
      continue;
    }
    const double dist = std::sqrt(d2);
    const double inv_dist = 1.0 / dist;
    const double nx = dx * inv_dist, ny = dy * inv_dist;
    const double tx = -ny, ty = nx;
    const double overlap = rsum - dist;
    const int a = g.shape_body[sa], b = g.shape_body[sb];
    // Contact point: on the line of centres, in the middle of the overlap.
    const double reach = ra - 0.5 * overlap;
    const double cx = g.shape_x_m[sa] + nx * reach, cy = g.shape_y_m[sa] + ny * reach;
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
    c.Rstar_m = ra * rb / rsum;
    c.mstar_kg = 1.0 / (g.inv_mass_1_kg[a] + g.inv_mass_1_kg[b]);
    c.dt_s = dt;
    const NormalOutput no = N::force(np, c);
    const double ft = T::force(T::kHasHistory ? &p.tangential_spring_m[k] : nullptr, c, no, mu);
    const double mr = R::torque(R::kHasHistory ? &p.rolling_torque_N_m[k] : nullptr, c, no, mu_r);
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
  const std::size_t count = g.shapeCount();
  for (std::size_t s = 0; s < count; ++s) {
    const double r = g.shape_radius_m[s];
    const double dist = wall.nx * g.shape_x_m[s] + wall.ny * g.shape_y_m[s] - wall.offset_m;
    if (dist >= r) {
      if (T::kHasHistory && tspring[s] != 0) tspring[s] = 0;
      if (R::kHasHistory && rspring[s] != 0) rspring[s] = 0;
      continue;
    }
    const double overlap = r - dist;
    const int a = g.shape_body[s];
    const double reach = r - 0.5 * overlap;
    const double rax = g.shape_x_m[s] + nx * reach - g.x_m[a];
    const double ray = g.shape_y_m[s] + ny * reach - g.y_m[a];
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
    const double ft = T::force(T::kHasHistory ? tspring + s : nullptr, c, no, mu);
    const double mr = R::torque(R::kHasHistory ? rspring + s : nullptr, c, no, mu_r);
    const double fx = -no.fn_N * nx + ft * tx;
    const double fy = -no.fn_N * ny + ft * ty;
    g.fx_N[a] += fx;
    g.fy_N[a] += fy;
    if (kRotation) g.torque_N_m[a] += rax * fy - ray * fx + mr;
    fn_out[s] = no.fn_N;
    ft_out[s] = ft;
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
    for (std::size_t s = 0; s < g.shapeCount(); ++s) {
      const double overlap =
          g.shape_radius_m[s] - (w.nx * g.shape_x_m[s] + w.ny * g.shape_y_m[s] - w.offset_m);
      if (overlap > 0)
        e += N::energy(wp, overlap, g.shape_radius_m[s], g.mass_kg[g.shape_body[s]]);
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
    for (std::size_t s = 0; s < grains_.shapeCount(); ++s) {
      const double overlap = grains_.shape_radius_m[s] -
                             (w.nx * grains_.shape_x_m[s] + w.ny * grains_.shape_y_m[s] - w.offset_m);
      if (overlap <= 0) continue;
      ContactRecord r;
      r.grain_i = grains_.shape_body[s];
      r.wall = w.name;
      r.overlap_m = overlap;
      r.fn_N = walls_.fn_N[wi][s];
      r.ft_N = walls_.ft_N[wi][s];
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace gc
