// The time step, from the contact time of the stiffest contact a scene can produce.
#pragma once

#include <string>

#include "engine/contact/contact_model.hpp"
#include "engine/contact/normal_hertz.hpp"  // hertzContactTime_s, which the time step is chosen from
#include "engine/material.hpp"
#include "engine/shapes.hpp"

namespace gc {

/// Rayleigh time pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)): the criterion
/// LIGGGHTS' fix check/timestep/gran reports, printed for comparison.
double rayleighTime_s(double radius_m, double density_kg_m3, double youngs_Pa, double poisson);

/// The default step: a twentieth of the shortest contact time (docs/accuracy_cost.md: the
/// restitution of a binary collision within 1.5%).
inline constexpr double kDefaultStepsPerContact = 20;

struct TimeStepRequest {
  Material grain, wall;
  ContactModel contact;
  MassModel mass_model = MassModel::Sphere;
  double smallest_diameter_m = 0;
  double impact_speed_m_s = 1;  // the largest relative speed the scene can produce
  double steps_per_contact = kDefaultStepsPerContact;
  double dt_s = 0;              // requested step; 0 = derive it
  bool force_dt = false;        // accept a requested dt beyond the bound
  bool polygons = false;        // polygon grains: their area law's contact time counts too
};

struct TimeStep {
  double dt_s = 0;
  double contact_time_s = 0;  // shortest contact time (grain-grain or grain-wall)
  double rayleigh_time_s = 0;
  double bound_s = 0;         // coarsest dt accepted without force: contact_time / kMinStepsPerContact
  std::string describe() const;
};

/// Fewer steps per contact than this is refused unless forced: below it the restitution error of a
/// binary collision passes several percent (see accuracy_cost) and the integration drifts.
inline constexpr double kMinStepsPerContact = 5.0;

/// The most steps one run may take: 1e10 steps of a 1000-grain column take about 8 days here; a
/// count beyond it is a mistaken input (dt_s = 1e-30, max_tau = 1e16, gravity_g0 = 1e-300).
inline constexpr double kMaxSteps = 1e10;

/// ceil(time / dt) when it is finite and at most kMaxSteps; else std::invalid_argument naming
/// `what` (the keys that set the time) and the count.
long long checkedStepCount(double time_s, double dt_s, const std::string& what);

/// Throws std::invalid_argument (naming the bound) when a requested dt exceeds it without force_dt.
TimeStep chooseTimeStep(const TimeStepRequest& r);

}  // namespace gc
