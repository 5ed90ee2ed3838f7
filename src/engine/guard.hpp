// The runtime check that stops a run going bad, with a message naming the step, the time, the
// grain and the likely cause, instead of writing NaNs.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/world.hpp"

namespace gc {

class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(const std::string& message, long long step, int grain)
      : std::runtime_error(message), step_(step), grain_(grain) {}
  long long step() const { return step_; }
  int grain() const { return grain_; }

 private:
  long long step_;
  int grain_;
};

struct GuardLimits {
  /// Largest overlap allowed, as a fraction of the smaller radius of the contact.
  double max_overlap_fraction = 0.5;
  /// Grains must stay inside this box (metres).
  double x_min_m = -1e300, x_max_m = 1e300, y_min_m = -1e300, y_max_m = 1e300;
  /// For the "likely cause" line: the time step bound of the stiffest contact.
  double dt_bound_s = 0;
  /// The system only dissipates: its total energy (kinetic + potential + elastic) must stay below
  /// this. 0 disables the check. See energyCeiling().
  double energy_ceiling_J = 0;
};

/// Total energy of the world: kinetic (translation and rotation) + potential + elastic.
double totalEnergy_J(const World& world);

/// The ceiling for a world that starts now: its total energy plus `tolerance` times the energy it
/// can release, measured from the lowest grain (so that the origin of heights does not matter).
double energyCeiling(const World& world, double tolerance);

/// Throws InstabilityError when a value is not finite, a contact overlaps beyond the bound, or a
/// grain left the box. Cost: one pass over grains and pairs; call it every few hundred steps.
void checkWorld(const World& world, const GuardLimits& limits);

}  // namespace gc
