// The 1D shallow-water (Saint-Venant) model of a granular collapse, thesis chapter 5 (Eqs. 5.1-5.4):
//   h_t + (h u)_x = 0,
//   u_t + u u_x + g K h_x = s,  s = -g mu sgn(u) (Coulomb basal friction),
// on a bed that may be inclined by theta (x along the bed, h normal to it: gravity g cos(theta) in
// the pressure and the friction, g sin(theta) along the bed; theta = 0 is the thesis's floor).
// Solved in conservative form (h, q = h u) by a finite-volume scheme: HLL fluxes, MUSCL (minmod)
// reconstruction, SSP Runge-Kutta 2, and a semi-implicit friction step that brings a cell to rest
// exactly when the driving force per unit mass is below g cos(theta) mu: a pile whose slope has
// K |h_x| < mu stays at rest, and the flow stops in a finite time. The friction is applied after
// each Runge-Kutta stage (a full dt after the first, dt/2 after the average), so that a state at
// rest goes through both stages unchanged; and a face between two cells at rest whose pressure
// difference the friction can hold carries no mass (HLL's numerical diffusion would otherwise
// spread a pile that friction holds, the well-balancing that hydrostatic reconstruction gives a
// lake at rest over topography).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gc::swe {

struct Parameters {
  double g_m_s2 = 9.81;
  double K = 1.0;           // earth pressure coefficient (thesis: K = 1)
  double mu = 0.5;          // basal friction tan(delta)
  double slope_rad = 0.0;   // bed inclination theta
};

struct Grid {
  double length_m = 1;  // domain [0, length]
  int cells = 400;
  double cfl = 0.45;
  int order = 2;        // 1: first order (piecewise constant), 2: MUSCL-minmod
  bool wall_at_zero = true;  // reflecting wall at x = 0 (the back wall); else open (outflow)
  double dry_depth_m = 1e-12;  // below this a cell is dry (no velocity)
  // Faces between cells at rest that friction can hold carry no mass (see above); false sends
  // every face through the HLL flux (for testing the flux itself).
  bool friction_held_faces = true;
};

/// The state: cell averages of h and q = h u.
struct State {
  std::vector<double> h_m, q_m2_s;
  double t_s = 0;
};

class Solver {
 public:
  Solver(const Parameters& p, const Grid& g);
  /// Cell centres.
  double x(int i) const { return (i + 0.5) * dx_; }
  double dx() const { return dx_; }
  int cells() const { return grid_.cells; }

  /// A step of the column: h0 on 0 <= x <= x0, dry beyond, at rest.
  State column(double h0_m, double x0_m) const;

  /// Advances `s` by one time step chosen from the CFL condition, not beyond t_end; returns dt.
  double step(State& s, double t_end) const;

  /// Total volume per unit width, sum h dx.
  double volume(const State& s) const;
  /// Front: the right edge of the last cell with h > threshold.
  double front(const State& s, double h_threshold_m) const;
  /// Largest |u| over wet cells.
  double maxSpeed(const State& s) const;

 private:
  void rates(const State& s, std::vector<double>& dh, std::vector<double>& dq) const;
  void friction(State& s, double dt) const;
  Parameters p_;
  Grid grid_;
  double dx_;
  double h_dry_;  // = grid.dry_depth_m
};

}  // namespace gc::swe
