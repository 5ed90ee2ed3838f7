#include "engine/world.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

#include "engine/contact/contact_assembler.hpp"
#include "engine/contact/contact_law.hpp"
#include "engine/contact/narrow_phase.hpp"
#include "engine/contact/polygon_contact.hpp"
#include "engine/integrator.hpp"

namespace gc {

namespace {

// A pair with a capsule, kept out of the circle-circle loop so that the common path stays small.
template <class Law, bool kRotation, class Out>
[[gnu::noinline]] ContactForce capsulePairForce(const ContactAssembler<Law, kRotation>& assemble,
                                                const typename Law::Params& gp, const GrainStore& g, int sa, int sb,
                                                bool touched, double* history, double* overlap,
                                                double* separation_m, const Out& out) {
  const int a = g.shape_body[sa], b = g.shape_body[sb];
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  const ContactPoints cp = capsulePair(g, sa, sb, separation_m, touched);
  *overlap = 0;
  if (cp.count == 1) {
    SingleContact one;  // crossing capsules, a capsule and a circle: one point, the simple path
    one.add(cp.point[0]);
    *overlap = cp.point[0].overlap_m;
    return assemble.template apply<false>(gp, a, b, ra, rb, one, history, out);
  }
  if (cp.count == 0) return {};
  for (int i = 0; i < cp.count; ++i) *overlap = std::max(*overlap, cp.point[i].overlap_m);
  return assemble.template apply<false>(gp, a, b, ra, rb, cp, history, out);
}

// A pair with a polygon: the area law, kept out of line as the capsule pairs.
template <class Law, bool kRotation, class Out>
[[gnu::noinline]] ContactForce polygonPairForce(const ContactAssembler<Law, kRotation>& assemble,
                                                const typename Law::Params& gp, const NormalHooke::Params& area,
                                                const GrainStore& g, int sa, int sb, double* history, double* overlap,
                                                const Out& out) {
  const PolygonContactResult r = polygonContact<typename Law::Tangential, typename Law::Rolling, kRotation>(
      g, area, gp.friction, gp.rolling_friction, assemble.dt_s(), sa, sb, nullptr, history, out);
  *overlap = r.depth_m;
  return {r.fn_N, r.ft_N};
}

// A polygon against a wall: the area law against the half-plane behind it, one slot per polygon.
// A polygon whose bounding circle does not reach the wall cannot touch it. Out of line, so that
// the wall loop of other shapes stays small.
template <class Law, bool kRotation>
[[gnu::noinline]] void polygonWallContact(GrainStore& g, const NormalHooke::Params& area, const typename Law::Params& wp,
                                          double dt_s, std::size_t s, const Wall& wall, double* history,
                                          double* overlap_out, double* fn_out, double* ft_out) {
  constexpr int H = Law::kHistory;
  const std::size_t slot = g.wallSlot(s, 0);
  PolygonContactResult r;
  if (planeOverlap(wall, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]) > 0) {
    const int body = g.shape_body[s];
    r = polygonContact<typename Law::Tangential, typename Law::Rolling, kRotation>(
        g, area, wp.friction, wp.rolling_friction, dt_s, s, s, &wall, H ? history + slot * H : nullptr,
        AddToBodies<kRotation, true>{g, body, -1});
  }
  if (r.depth_m <= 0) {
    if (overlap_out[slot] != 0) {
      overlap_out[slot] = 0;
      for (int h = 0; h < H; ++h) history[slot * H + h] = 0;
    }
    return;
  }
  overlap_out[slot] = r.depth_m;
  fn_out[slot] = r.fn_N;
  ft_out[slot] = r.ft_N;
}

// Grain pair k through the narrow phase of its kind: its forces go to `out` (body_forces.hpp) and
// it returns whether it pushes. It touches only pair k's own slots (history, overlap, fn, ft), so
// pairs can be computed on several threads at once. A free function, not a lambda of the kernel:
// a lambda shared with an OpenMP loop makes the serial loop keep its captures in memory (4% more
// instructions per circle step, measured with callgrind).
template <class Law, bool kRotation, class Out>
[[gnu::always_inline]] inline bool pairContact(const ContactAssembler<Law, kRotation>& assemble,
                                               const typename Law::Params& gp, const NormalHooke::Params& area,
                                               const GrainStore& g, PairList& p, const char* frozen,
                                               const double* motion_m, std::size_t k, int a, int b, const Out& out) {
  constexpr int H = Law::kHistory;
  const int sa = p.shape_a[k], sb = p.shape_b[k];
  // Two frozen grains: their contact keeps its last force and history.
  if (frozen && frozen[a] && frozen[b]) return false;
  double* history = H ? &p.history[k * H] : nullptr;
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  ContactForce f;
  double overlap = 0;
  if (p.kind[k] == PairKind::CircleCircle) {
    SingleContact cp;
    if (circleCircle(g, sa, sb, &cp)) {
      f = assemble.template apply<false>(gp, a, b, ra, rb, cp, history, out);
      overlap = cp.point[0].overlap_m;
    }
  } else if (p.kind[k] == PairKind::WithCapsule) {
    // A pair last found apart whose grains have since moved less than the gap it had is still
    // apart (motion_bound.hpp): its overlap is 0 and its history already forgotten.
    const double moved_m = motion_m[a] + motion_m[b];
    if (moved_m < p.apart_m[k]) return false;
    double separation_m = 0;  // stays 0 (compute it next step) when they touch
    // A pair that touched at the last step mostly still does: straight to its closest points,
    // without the tests that reject pairs apart (half the capsule pairs of a settled column touch).
    const bool touched = p.overlap_m[k] > 0;
    if (touched || !capsuleBoundsApart(g, sa, sb, &separation_m))
      f = capsulePairForce<Law, kRotation>(assemble, gp, g, sa, sb, touched, history, &overlap, &separation_m, out);
    // A small margin for the rounding of the shape positions (ulps of the coordinates).
    p.apart_m[k] = separation_m - moved_m - 1e-9 * (ra + rb);
  } else {
    f = polygonPairForce<Law, kRotation>(assemble, gp, area, g, sa, sb, history, &overlap, out);
  }
  if (overlap == 0) {
    // Not touching (fat AABBs still overlap): forget the history of this contact, once.
    if (p.overlap_m[k] == 0) return false;
    for (int h = 0; h < H; ++h) history[h] = 0;
  }
  p.overlap_m[k] = overlap;
  p.fn_N[k] = f.fn_N;
  p.ft_N[k] = f.ft_N;
  return overlap > 0;
}

// The pairs on several threads, each into its own slot (KeepInSlot); the caller then adds them
// to the bodies in pair order. Out of line, so that the serial loop is compiled apart from it.
template <class Law, bool kRotation>
[[gnu::noinline]] void parallelPairContacts(const ContactAssembler<Law, kRotation>& assemble,
                                            const typename Law::Params& gp, const NormalHooke::Params& area,
                                            const GrainStore& g, PairList& p, const char* frozen,
                                            const double* motion_m, int threads, BodyForces* forces, char* pushes) {
  const long long n_pairs = static_cast<long long>(p.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long long k = 0; k < n_pairs; ++k) {
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    pushes[k] = pairContact(assemble, gp, area, g, p, frozen, motion_m, static_cast<std::size_t>(k), a, b,
                            KeepInSlot{forces[k]});
  }
}

}  // namespace

World::World(const WorldSettings& settings)
    : settings_(settings),
      grain_pair_(combine(settings.grain, settings.grain)),
      wall_pair_(combine(settings.grain, settings.wall)),
      area_grain_(NormalHooke::params(grain_pair_, settings.contact)),
      area_wall_(NormalHooke::params(wall_pair_, settings.contact)),
      broadphase_(std::make_unique<Broadphase>(LengthScale{settings.length_unit_m})),
      freezer_(settings.freeze) {
  if (settings_.threads <= 0) settings_.threads = std::max(1u, std::thread::hardware_concurrency());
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
  // A wall put back later starts without memory of old contacts.
  if (!active) walls_.forget(w);
}

template <class Law>
void World::bindLaw() {
  // Rotation follows from the law (a tangential or rolling slot) and from the shapes (off-centre
  // circles, capsules): normal forces at a capsule's end caps turn it even without friction.
  rotation_ = Law::kTorque || grains_.normalForcesMakeTorque();
  if constexpr (Law::kTorque) {
    force_kernel_ = &World::forceKernel<Law, true>;
  } else {
    force_kernel_ = rotation_ ? &World::forceKernel<Law, true> : &World::forceKernel<Law, false>;
  }
  elastic_energy_ = &World::elasticEnergyOf<Law>;
  pairs_.setHistorySize(Law::kHistory);  // before the broadphase lists the first pair
  kernel_name_ = Law::name() + (rotation_ ? ", rotation" : ", no rotation");
}

void World::prepare() {
  visitLaw(settings_.contact, [&](auto law) { bindLaw<decltype(law)>(); });
  if (settings_.freeze.enabled) freezer_.resize(grains_.bodyCount());
  grains_.updateShapePositions();
  broadphase_->addShapes(grains_);
  broadphase_->update(grains_, pairs_);
  walls_.resize(grains_.wallSlotCount(), grains_.shapeCount(), pairs_.historySize());
  if (grains_.has_capsules) {
    // Anchors reset when a grain has moved a twentieth of the smallest radius: by then the
    // margins stored in the epoch have shrunk by as much (motion_bound.hpp).
    double smallest_m = 1e300;
    for (std::size_t s = 0; s < grains_.shapeCount(); ++s) smallest_m = std::min(smallest_m, grains_.shape_radius_m[s]);
    motion_.reset(grains_, 0.05 * smallest_m);
    pairs_.forgetSeparations();
    walls_.forgetSeparations();
  }
  // The forces of the current state; the history stays as it is, so that step 1 advances it once.
  const std::vector<double> pair_history = pairs_.history;
  const std::vector<std::vector<double>> wall_history = walls_.history;
  (this->*force_kernel_)();
  pairs_.history = pair_history;
  walls_.history = wall_history;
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
  if (grains_.has_capsules && motion_.update(grains_)) {
    pairs_.forgetSeparations();
    walls_.forgetSeparations();
  }
}

void World::computeForces() {
  freezer_.wake(grains_, pairs_);
  (this->*force_kernel_)();
}

void World::finalKick() {
  halfKick(grains_, settings_.dt_s, rotation_, freezer_.frozen());
  freezer_.freeze(grains_, pairs_, steps_ + 1);
  ++steps_;
  time_s_ = steps_ * settings_.dt_s;  // a product, not a running sum: no drift over 10^6 steps
}

template <class Law, bool kRotation>
void World::forceKernel() {
  GrainStore& g = grains_;
  const std::size_t n = g.bodyCount();
  const double gravity = settings_.gravity_m_s2;
  for (std::size_t i = 0; i < n; ++i) {
    g.fx_N[i] = 0;
    g.fy_N[i] = -gravity * g.mass_kg[i];
  }
  if (kRotation) std::fill(g.torque_N_m.begin(), g.torque_N_m.end(), 0.0);
  const ContactAssembler<Law, kRotation> assemble(g, settings_.dt_s);
  const char* frozen = freezer_.frozen();
  const double* motion_m = motion_.moved_m();  // read by capsule pairs only
  constexpr int H = Law::kHistory;

  // Grain pairs, each through the narrow phase of its kind (pairContact).
  const typename Law::Params gp = Law::params(grain_pair_, settings_.contact);
  PairList& p = pairs_;
  const std::size_t count = p.size();
  const int threads = settings_.threads;
  if (threads <= 1) {
    for (std::size_t k = 0; k < count; ++k) {
      const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
      pairContact(assemble, gp, area_grain_, g, p, frozen, motion_m, k, a, b, AddToBodies<kRotation>{g, a, b});
    }
  } else {
    // The pairs in parallel, each into its own slot; then their forces added to the bodies in
    // pair order, as the serial loop above adds them: the same sums for any number of threads.
    pair_forces_.resize(count);
    pair_pushes_.resize(count);
    parallelPairContacts(assemble, gp, area_grain_, g, p, frozen, motion_m, threads, pair_forces_.data(),
                         pair_pushes_.data());
    for (std::size_t k = 0; k < count; ++k)
      if (pair_pushes_[k])
        AddToBodies<kRotation>{g, g.shape_body[p.shape_a[k]], g.shape_body[p.shape_b[k]]}.take(pair_forces_[k]);
  }

  // Walls: every end of every shape (a circle's centre, a capsule's two core ends), each end with
  // its own slot.
  const typename Law::Params wp = Law::params(wall_pair_, settings_.contact);
  const std::size_t shapes = g.shapeCount();
  for (std::size_t w = 0; w < walls_.walls.size(); ++w) {
    const Wall& wall = walls_.walls[w];
    if (!wall.active) continue;
    double* history = walls_.history[w].data();
    double* overlap_out = walls_.overlap_m[w].data();
    double* fn_out = walls_.fn_N[w].data();
    double* ft_out = walls_.ft_N[w].data();
    double* apart_out = walls_.apart_m[w].data();
    // One end per shape and slot = shape for circles; two ends (slots 2s, 2s + 1) for capsules.
    // Always inlined: g++ compiled it out of line, and its call for every shape end and wall was
    // 11% of a settled N3 column's instructions (callgrind).
    auto touch = [&](std::size_t s, std::size_t slot, bool hit, const SingleContact& cp) __attribute__((always_inline)) {
      if (!hit) {
        if (overlap_out[slot] != 0) {
          overlap_out[slot] = 0;
          for (int h = 0; h < H; ++h) history[slot * H + h] = 0;
        }
        return;
      }
      const int body = g.shape_body[s];
      const ContactForce f = assemble.template apply<true>(wp, body, -1, g.shape_radius_m[s], 0.0, cp,
                                                           H ? history + slot * H : nullptr,
                                                           AddToBodies<kRotation, true>{g, body, -1});
      overlap_out[slot] = cp.point[0].overlap_m;
      fn_out[slot] = f.fn_N;
      ft_out[slot] = f.ft_N;
    };
    if (!g.has_capsules && !g.has_polygons) {
      for (std::size_t s = 0; s < shapes; ++s) {
        if (frozen && frozen[g.shape_body[s]]) continue;
        SingleContact cp;
        touch(s, s, planeCircle(wall, g, s, &cp), cp);
      }
      continue;
    }
    for (std::size_t s = 0; s < shapes; ++s) {
      if (frozen && frozen[g.shape_body[s]]) continue;
      if (g.has_polygons && g.isPolygon(s)) {
        polygonWallContact<Law, kRotation>(g, area_wall_, wp, settings_.dt_s, s, wall, history, overlap_out, fn_out,
                                           ft_out);
        continue;
      }
      if (g.isCapsule(s)) {
        // A capsule whose grain has moved less than its ends' gap to the wall when last found
        // apart is still apart (motion_bound.hpp): both slots hold overlap 0 and no history.
        const double moved_m = motion_m[g.shape_body[s]];
        if (moved_m < apart_out[s]) continue;
        // Both core ends (slots 2s, 2s + 1: grain_store.hpp's endX/endY and wallSlot), written
        // out: the loop over endCount(s) ends cost a settled capsule column 13% of its step
        // (callgrind, shape_cost_bench's column).
        const double x = g.shape_x_m[s], y = g.shape_y_m[s], hx = g.shape_hx_m[s], hy = g.shape_hy_m[s];
        const double r = g.shape_radius_m[s];
        const double o0 = planeOverlap(wall, x - hx, y - hy, r), o1 = planeOverlap(wall, x + hx, y + hy, r);
        SingleContact cp;
        touch(s, 2 * s, planeAt(wall, x - hx, y - hy, r, &cp), cp);
        touch(s, 2 * s + 1, planeAt(wall, x + hx, y + hy, r, &cp), cp);
        // The gap of the nearer end (-overlap), with the pairs' margin for rounding.
        apart_out[s] = o0 <= 0 && o1 <= 0 ? -std::max(o0, o1) - moved_m - 1e-9 * r : 0.0;
      } else {
        SingleContact cp;
        touch(s, g.wallSlot(s, 0), planeCircle(wall, g, s, &cp), cp);
      }
    }
  }
}

template <class Law>
double World::elasticEnergyOf() const {
  using Assembler = ContactAssembler<Law, false>;
  const GrainStore& g = grains_;
  const typename Law::Params gp = Law::params(grain_pair_, settings_.contact);
  double e = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairs_.overlap_m[k] <= 0) continue;
    const int sa = pairs_.shape_a[k], sb = pairs_.shape_b[k];
    const int a = g.shape_body[sa], b = g.shape_body[sb];
    const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
    if (pairs_.kind[k] == PairKind::CircleCircle) {
      SingleContact cp;
      if (circleCircle(g, sa, sb, &cp)) e += Assembler::template energy<false>(gp, g, a, b, ra, rb, cp);
    } else if (pairs_.kind[k] == PairKind::WithCapsule) {
      double separation_m = 0;  // not needed here
      e += Assembler::template energy<false>(gp, g, a, b, ra, rb, capsulePair(g, sa, sb, &separation_m));
    } else {
      e += polygonEnergy_J(g, area_grain_, sa, sb, nullptr);
    }
  }
  const typename Law::Params wp = Law::params(wall_pair_, settings_.contact);
  for (const Wall& w : walls_.walls) {
    if (!w.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s) {
      if (g.isPolygon(s)) {
        if (planeOverlap(w, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]) > 0)
          e += polygonEnergy_J(g, area_wall_, s, s, &w);
        continue;
      }
      for (int end = 0; end < g.endCount(s); ++end) {
        SingleContact cp;
        if (planeContact(w, g, s, end, &cp))
          e += Assembler::template energy<true>(wp, g, g.shape_body[s], -1, g.shape_radius_m[s], 0.0, cp);
      }
    }
  }
  return e;
}

double World::elasticEnergy_J() const {
  if (!elastic_energy_) throw std::logic_error("World::elasticEnergy_J before prepare()");
  return (this->*elastic_energy_)();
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

std::vector<ContactRecord> World::contacts() const {
  const GrainStore& g = grains_;
  std::vector<ContactRecord> out;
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
    out.push_back(r);
  }
  for (std::size_t wi = 0; wi < walls_.walls.size(); ++wi) {
    const Wall& w = walls_.walls[wi];
    if (!w.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s)
      for (int end = 0; end < g.endCount(s); ++end) {
        const std::size_t slot = g.wallSlot(s, end);
        if (walls_.overlap_m[wi][slot] <= 0) continue;
        ContactRecord r;
        r.grain_i = g.shape_body[s];
        r.wall = w.name;
        r.overlap_m = walls_.overlap_m[wi][slot];
        r.fn_N = walls_.fn_N[wi][slot];
        r.ft_N = walls_.ft_N[wi][slot];
        const double dist = w.nx * g.endX(s, end) + w.ny * g.endY(s, end) - w.offset_m;
        r.ax_m = g.endX(s, end);
        r.ay_m = g.endY(s, end);
        r.bx_m = r.ax_m - w.nx * dist;
        r.by_m = r.ay_m - w.ny * dist;
        out.push_back(r);
      }
  }
  return out;
}

}  // namespace gc
