// What every slot of a contact law sees of one contact, and what the normal slot gives the others.
#pragma once

namespace gc {

/// Geometry and kinematics of one touching contact, in the contact frame.
/// n points from grain a to grain b (for a wall contact, a is the grain and n points into the wall);
/// t = (-n_y, n_x).
struct ContactInput {
  double overlap_m;        // > 0
  double approach_m_s;     // (v_a - v_b) . n at the contact point; > 0 while closing
  double slide_m_s;        // (v_a - v_b) . t at the contact point
  double spin_rad_s;       // omega_a - omega_b, the relative rolling rate
  double Rstar_m;          // effective radius
  double mstar_kg;         // effective mass
  double dt_s;
};

/// What the normal slot gives the other slots: the normal force and the stiffnesses the
/// tangential and rolling springs derive from it (as LIGGGHTS does). For a contact of several
/// weighted points (nearly parallel capsules) each field is the weighted sum over the points.
struct NormalOutput {
  double fn_N;            // repulsive magnitude (may be < 0 at the end of a damped contact)
  double kn_tangent_N_m;  // dFn/d(overlap) of the elastic part, for rolling stiffness
  double kt_N_m;          // tangential spring stiffness
  double gamma_t_kg_s;    // tangential damping coefficient
};

}  // namespace gc
