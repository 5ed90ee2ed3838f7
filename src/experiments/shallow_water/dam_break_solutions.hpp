// Closed-form solutions of the 1D shallow-water equations of shallow_water.hpp, and the thesis's
// printed self-similar solution, for verification.
//
// Thesis Eqs. 5.30-5.31, h = mu^2/(9 g K) ((x - x_f)/t)^2, u = 2/3 mu x/t, x_f = x0 + 9 g t^2/(2 mu),
// do not satisfy Eq. 5.1: their volume int_0^x_f h dx = mu^2 x_f^3/(27 g K t^2) grows like t^4
// instead of staying x0 h0, and the front accelerates although the friction decelerates the flow.
// The reason is the one the thesis notes itself: with the similarity variable of Eq. 5.12 the
// friction term Pi_3 = (a K^2)^(1/3) t^(4/3) (Eq. 5.14) depends on time, but Eqs. 5.19-5.24 integrate
// it as a constant, so xi_f grows with t and the similarity form stops conserving mass.
// The tests show the residual (shallow_water_test.cpp). The correct similarity solution of
// the dam break with Coulomb friction is that of Mangeney, Heinrich & Roche (2000): in the frame
// accelerating with m = g cos(theta) (tan(theta) - mu) the equations lose their source term and
// Ritter's frictionless solution holds, so with c0 = sqrt(g cos(theta) K h0) and X = x - x_dam,
//   u = 2/3 (X/t + c0 + m t),  h = (2 c0 - X/t + m t/2)^2 / (9 g cos(theta) K),
// for -c0 t + m t^2/2 <= X <= 2 c0 t + m t^2/2 (front x_f = x_dam + 2 c0 t + m t^2/2), h = h0 and
// u = m t behind, dry ahead. It holds while every grain moves (u > 0: on a bed steeper than the
// friction angle, m >= 0) and before the wave reflected from the back wall arrives.
// On a flat floor (m < 0) material at rest behind the rarefaction is not accelerated backwards,
// so the formula fails there; only the solver gives the collapse of a finite column.
#pragma once

namespace gc::swe {

struct Point {
  double h_m, u_m_s;
};

/// Ritter's dam break (no friction, flat bed): a reservoir of depth h0 for x < x_dam, dry beyond.
Point ritter(double x_m, double t_s, double h0_m, double x_dam_m, double g_m_s2, double K);

/// Mangeney et al. (2000): the dam break on a bed inclined by theta with Coulomb friction mu.
Point mangeney(double x_m, double t_s, double h0_m, double x_dam_m, double g_m_s2, double K, double mu,
               double slope_rad);

/// The thesis's Eqs. 5.30-5.31 as printed (for the record and its test; it is not a solution).
Point thesisSelfSimilar(double x_m, double t_s, double x0_m, double g_m_s2, double K, double mu);

}  // namespace gc::swe
