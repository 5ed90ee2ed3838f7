// One DEM world: grains, walls, the broadphase and the contact law, stepped by velocity Verlet.
//
// One step: kick - drift - broadphase - forces - kick. The contact law is assembled at compile time
// from the slots the scene asks for (contact/contact_law.hpp); prepare() binds the one
// instantiation the scene needs, so there is no virtual call per contact, and an effect the scene
// does not ask for is not computed: no history without friction or rolling resistance, no angular
// integration when neither the law nor the shapes make a torque.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/broadphase.hpp"
#include "engine/contact/body_forces.hpp"
#include "engine/contact/contact_model.hpp"
#include "engine/freezing.hpp"
#include "engine/contact/normal_hooke.hpp"
#include "engine/grain_store.hpp"
#include "engine/material.hpp"
#include "engine/motion_bound.hpp"
#include "engine/pair_list.hpp"
#include "engine/shapes.hpp"
#include "engine/state_stream.hpp"
#include "engine/walls.hpp"

namespace gc {

struct WorldSettings {
  Material grain;
  Material wall;
  ContactModel contact;
  MassModel mass_model = MassModel::Sphere;
  double gravity_m_s2 = 9.81;  // magnitude, pointing to -y
  double dt_s = 1e-6;
  double length_unit_m = 1e-3;  // the mean grain diameter: Box2D's length unit
  FreezeSettings freeze;         // freezing resting grains (off by default), freezing.hpp
  // Threads for the contact forces (OpenMP); 0: the cores available. Any count gives bit-identical
  // results (world.cpp: pairs computed in parallel, added to the grains in pair order).
  int threads = 1;
};

/// The most threads a scene or a command line may ask for (libgomp fails far above it, and no
/// machine this runs on has more cores).
inline constexpr int kMaxThreads = 1024;

/// One touching contact, for output.
struct ContactRecord {
  int grain_i = 0;
  int grain_j = -1;     // -1 for a wall
  std::string wall;     // wall name when grain_j == -1
  double overlap_m = 0, fn_N = 0, ft_N = 0;
  // The branch it joins: from the centre of grain i's shape (a capsule's core end or centre)
  // to that of grain j's, or to the wall (what a force-chain picture draws).
  double ax_m = 0, ay_m = 0, bx_m = 0, by_m = 0;
  // Where it acts and its unit normal from i to j (or into the wall), as the force pass found them
  // (contact_frame.hpp): the normal force on j is fn_N (nx, ny), the tangential force on i
  // ft_N (-ny, nx). Only when asked for (ContactDetail::WithFrames); 0 otherwise.
  double px_m = 0, py_m = 0, nx = 0, ny = 0;
};

/// What World::contacts() reports: each contact's forces and branch, or also its point and normal,
/// which the narrow phase must run again to find (ParaView frames ask for them; the pictures,
/// psi6 and the tests that count contacts do not pay for them).
enum class ContactDetail { Forces, WithFrames };

class World {
 public:
  explicit World(const WorldSettings& settings);

  int addGrain(const GrainShape& shape, double x_m, double y_m, double angle_rad = 0,
               double vx_m_s = 0, double vy_m_s = 0, double omega_rad_s = 0);
  int addWall(const Wall& wall);
  /// Activates or removes (inactive walls cost nothing) the wall named `name`; throws if unknown.
  void setWallActive(const std::string& name, bool active);

  /// Advances one time step: the four phases below, in order.
  void step();

  // The phases of a step, public so that benchmarks can time each one.
  void kickAndDrift();    // v += dt/2 F/m, x += dt v (velocity Verlet, first half)
  void updateContacts();  // shape positions and broadphase pairs
  void computeForces();   // gravity, pair and wall contacts (frozen grains touched by fast ones wake first)
  void finalKick();       // v += dt/2 F/m (second half); advances the clock

  double time_s() const { return time_s_; }
  /// Sets the clock of a world built from a state another run reached (a LIGGGHTS frame measured
  /// by liggghts_compare): only the clock, nothing is integrated.
  void setClock(double time_s, long long steps) {
    time_s_ = time_s;
    steps_ = steps;
  }
  long long steps() const { return steps_; }
  double dt_s() const { return settings_.dt_s; }
  const WorldSettings& settings() const { return settings_; }
  /// Whether angular velocity is integrated (after prepare()).
  bool rotationActive() const { return rotation_; }
  /// The instantiation prepare() bound: "hertz + tangential history + rolling none, rotation".
  const std::string& kernelName() const { return kernel_name_; }

  GrainStore& grains() { return grains_; }
  const GrainStore& grains() const { return grains_; }
  const PairList& pairs() const { return pairs_; }
  const WallSet& walls() const { return walls_; }
  /// Grains frozen at rest (0 when freezing is off).
  int frozenCount() const { return freezer_.frozenCount(); }
  /// The frozen grains and the lists of what is awake that the step walks (freezing.hpp).
  const Freezer& freezer() const { return freezer_; }
  /// How often the broadphase touched Box2D's tree (broadphase.hpp): benchmarks report it.
  const BroadphaseCounts& broadphaseCounts() const { return broadphase_->counts(); }

  // Energies, SI. Potential energy is m g y of the centre of mass (y = 0 at the origin).
  double translationalKineticEnergy_J() const;
  double rotationalKineticEnergy_J() const;
  double potentialEnergy_J() const;
  /// Energy stored in the normal springs of touching contacts: sum over contacts of the normal
  /// slot's energy, weighted as the force is (contact_assembler.hpp).
  double elasticEnergy_J() const;

  /// Touching contacts of the last force evaluation.
  std::vector<ContactRecord> contacts(ContactDetail detail = ContactDetail::Forces) const;

  /// Binds the contact law and computes the forces of the current state without advancing any
  /// contact history (done automatically before the first step).
  void prepare();

  /// Checkpoints (world_state.cpp): everything a step reads that earlier steps wrote (the clock,
  /// the grains' motion and forces, every contact's history and last evaluation, the broadphase's
  /// fat AABBs, frozen grains, motion bounds), between two steps.
  void saveState(StateWriter& w) const;
  /// Continues a saved run in this world, which must have been built and prepared as the saved
  /// one was (the same grains, walls and contact law; the checkpoint's counts are checked): every
  /// later step gives bit for bit what the saved run's would have. Throws StateError otherwise.
  void restoreState(StateReader& r);

 private:
  template <class Law>
  void bindLaw();
  template <class Law, bool kRotation>
  void forceKernel();
  template <class Law>
  double elasticEnergyOf() const;

  WorldSettings settings_;
  ScenePairs pair_materials_;  // grain-grain and grain-wall constants, mixed once (material.hpp)
  // The area law of polygon contacts takes its stiffness from the Hooke slot's (polygon_contact.hpp).
  NormalHooke::Params area_grain_, area_wall_;
  GrainStore grains_;
  WallSet walls_;
  PairList pairs_;
  std::unique_ptr<Broadphase> broadphase_;
  void (World::*force_kernel_)() = nullptr;
  double (World::*elastic_energy_)() const = nullptr;
  std::string kernel_name_;
  Freezer freezer_;
  MotionBound motion_;  // scenes with capsules: skips the pairs known to be apart (world.cpp)
  std::vector<BodyForces> pair_forces_;  // per pair, when threads > 1 (world.cpp)
  std::vector<char> pair_pushes_;
  bool rotation_ = false;
  bool ready_ = false;
  double time_s_ = 0;
  long long steps_ = 0;
};

}  // namespace gc
