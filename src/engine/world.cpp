// A world's construction and its step: the phases in order, the contact law bound once
// (bindLaw), the pair pass (pair_pass.hpp) and the wall pass (wall_pass.hpp) of the forces. What a
// world reports of itself (energies, contacts) is in world_measures.cpp, its checkpoint state in
// world_state.cpp.
#include "engine/world.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

#include "engine/contact/contact_law.hpp"
#include "engine/elastic_energy.hpp"
#include "engine/index_list.hpp"
#include "engine/integrator.hpp"
#include "engine/pair_pass.hpp"
#include "engine/wall_pass.hpp"

namespace gc {

World::World(const WorldSettings& settings)
    : settings_(settings),
      pair_materials_(scenePairs(settings.grain, settings.wall)),
      area_grain_(NormalHooke::params(pair_materials_.grain_grain, settings.contact)),
      area_wall_(NormalHooke::params(pair_materials_.grain_wall, settings.contact)),
      broadphase_(std::make_unique<Broadphase>(LengthScale{settings.length_unit_m})),
      freezer_(settings.freeze) {
  // 0: every core. More threads than cores only wait on each other (a step of 1024 threads on 2
  // cores took seconds), and every count gives the same sums (pair_pass.hpp), so the count is
  // capped at the cores.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (settings_.threads <= 0 || settings_.threads > cores) settings_.threads = cores;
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
  freezer_.refresh(grains_, pairs_);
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

// Each phase walks only the grains, shapes and pairs that are awake (freezing.hpp), and refreshes
// the freezer's lists after changing the pair list or the frozen set.
void World::kickAndDrift() {
  halfKick(grains_, settings_.dt_s, rotation_, freezer_.awakeBodies());
  drift(grains_, settings_.dt_s, rotation_, freezer_.awakeBodies());
}

void World::updateContacts() {
  grains_.updateShapePositions(freezer_.awakeBodies());
  broadphase_->update(grains_, pairs_, freezer_.awakeShapes());
  freezer_.refresh(grains_, pairs_);
  if (grains_.has_capsules && motion_.update(grains_)) {
    pairs_.forgetSeparations();
    walls_.forgetSeparations();
  }
}

void World::computeForces() {
  freezer_.wake(grains_, pairs_);
  freezer_.refresh(grains_, pairs_);
  (this->*force_kernel_)();
}

void World::finalKick() {
  halfKick(grains_, settings_.dt_s, rotation_, freezer_.awakeBodies());
  freezer_.freeze(grains_, pairs_, steps_ + 1);
  freezer_.refresh(grains_, pairs_);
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
  const double* motion_m = motion_.moved_m();  // read by capsule pairs only

  // Grain pairs, each through the narrow phase of its kind (pairContact): every pair, or those with
  // an awake grain when grains freeze.
  const typename Law::Params gp = Law::params(pair_materials_.grain_grain, settings_.contact);
  PairList& p = pairs_;
  const IndexList walk = IndexList::of(freezer_.activePairs(p), p.size());
  const int threads = settings_.threads;
  if (threads <= 1) {
    for (std::size_t j = 0; j < walk.size(); ++j) {
      const std::size_t k = walk[j];
      const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
      pass::pairContact(assemble, gp, area_grain_, g, p, motion_m, k, a, b, AddToBodies<kRotation>{g, a, b});
    }
  } else {
    // The pairs in parallel, each into its own slot; then their forces added to the bodies in
    // pair order, as the serial loop above adds them (each thread gathering onto its own bodies):
    // the same sums for any number of threads.
    pair_forces_.resize(p.size());
    pair_pushes_.resize(p.size());
    pass::parallelPairContacts(assemble, gp, area_grain_, g, p, motion_m, walk, threads, pair_forces_.data(),
                               pair_pushes_.data());
    pass::parallelGather<kRotation>(g, p, walk, threads, pair_forces_.data(), pair_pushes_.data());
  }

  // Walls: every end of every shape not frozen (wall_pass.hpp), shared out by whole grains on
  // several threads.
  const typename Law::Params wp = Law::params(pair_materials_.grain_wall, settings_.contact);
  const IndexList shapes = IndexList::of(freezer_.awakeShapes(), g.shapeCount());
  if (threads <= 1) {
    pass::wallPass<Law, kRotation>(assemble, wp, area_wall_, settings_.dt_s, g, walls_, shapes, motion_m);
  } else {
    pass::parallelWallPass<Law, kRotation>(assemble, wp, area_wall_, settings_.dt_s, g, walls_, shapes, motion_m,
                                           threads);
  }
}

template <class Law>
double World::elasticEnergyOf() const {
  return pass::elasticEnergy<Law>(grains_, pairs_, walls_, Law::params(pair_materials_.grain_grain, settings_.contact),
                                  Law::params(pair_materials_.grain_wall, settings_.contact), area_grain_, area_wall_);
}

double World::elasticEnergy_J() const {
  if (!elastic_energy_) throw std::logic_error("World::elasticEnergy_J before prepare()");
  return (this->*elastic_energy_)();
}

}  // namespace gc
