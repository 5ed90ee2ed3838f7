// One DEM world: grains, walls, the broadphase and the contact law, stepped by velocity Verlet.
//
// One step: kick - drift - broadphase - forces - kick. The contact law is assembled at compile time
// from the slots the scene asks for (normal x tangential x rolling, see contact/); the step picks
// the matching instantiation once, so there is no virtual call per contact, and an effect the scene
// does not ask for is not computed (no history arrays without friction, no angular integration
// when nothing makes a torque).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/broadphase.hpp"
#include "engine/contact/capsule_contact.hpp"
#include "engine/contact/contact_model.hpp"
#include "engine/freezing.hpp"
#include "engine/grain_store.hpp"
#include "engine/material.hpp"
#include "engine/pair_list.hpp"
#include "engine/shapes.hpp"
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
};

/// One touching contact, for output.
struct ContactRecord {
  int grain_i = 0;
  int grain_j = -1;     // -1 for a wall
  std::string wall;     // wall name when grain_j == -1
  double overlap_m = 0, fn_N = 0, ft_N = 0;
};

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
  void computeForces();   // gravity, pair and wall contacts
  void finalKick();       // v += dt/2 F/m (second half); advances the clock

  double time_s() const { return time_s_; }
  long long steps() const { return steps_; }
  double dt_s() const { return settings_.dt_s; }
  const WorldSettings& settings() const { return settings_; }
  bool rotationActive() const { return rotation_; }

  GrainStore& grains() { return grains_; }
  const GrainStore& grains() const { return grains_; }
  const PairList& pairs() const { return pairs_; }
  const WallSet& walls() const { return walls_; }
  /// Grains frozen at rest (0 when freezing is off).
  int frozenCount() const { return freezer_.frozenCount(); }

  // Energies, SI. Potential energy is m g y of the centre of mass (y = 0 at the origin).
  double translationalKineticEnergy_J() const;
  double rotationalKineticEnergy_J() const;
  double potentialEnergy_J() const;
  /// Energy stored in the normal springs of touching contacts (for energy-conservation checks).
  double elasticEnergy_J() const;

  /// Touching contacts of the last force evaluation.
  std::vector<ContactRecord> contacts() const;

  /// Computes forces for the current state (done automatically before the first step).
  void prepare();

 private:
  template <class N, class T, class R, bool kRotation>
  void forceKernel();
  template <class N, class T, class R, bool kRotation>
  void pairForces(const typename N::Params& np);
  template <class N, class T, class R, bool kRotation>
  void pairForcesGeneral(const typename N::Params& np);
  template <class T, class R>
  void forgetPair(std::size_t k);
  template <class N, class T, class R, bool kRotation>
  void applyContact(const typename N::Params& np, std::size_t k, int sa, int sb, double pax, double pay,
                    double nx, double ny, double overlap);
  template <class N, class T, class R, bool kRotation>
  void applyWeightedContacts(const typename N::Params& np, std::size_t k, int sa, int sb,
                             const ContactPoints& cp);
  template <class N, class T, class R, bool kRotation>
  void wallForces(const typename N::Params& np, int wall);
  void selectForceKernel();

  WorldSettings settings_;
  PairMaterial grain_pair_, wall_pair_;
  GrainStore grains_;
  WallSet walls_;
  PairList pairs_;
  std::unique_ptr<Broadphase> broadphase_;
  void (World::*force_kernel_)() = nullptr;
  Freezer freezer_;
  bool rotation_ = false;
  bool ready_ = false;
  double time_s_ = 0;
  long long steps_ = 0;
};

}  // namespace gc
