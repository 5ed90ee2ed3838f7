#include "experiments/shallow_water/shallow_water.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gc::swe {

namespace {

double minmod(double a, double b) {
  if (a * b <= 0) return 0.0;
  return std::fabs(a) < std::fabs(b) ? a : b;
}

}  // namespace

Solver::Solver(const Parameters& p, const Grid& g) : p_(p), grid_(g), dx_(g.length_m / g.cells), h_dry_(g.dry_depth_m) {
  if (g.cells < 2) throw std::invalid_argument("a shallow-water grid needs at least 2 cells");
}

State Solver::column(double h0, double x0) const {
  State s;
  s.h_m.assign(grid_.cells, 0.0);
  s.q_m2_s.assign(grid_.cells, 0.0);
  for (int i = 0; i < grid_.cells; ++i) {
    // Cell average of the step: exact for a cell cut by x0.
    s.h_m[i] = h0 * std::clamp((x0 - i * dx_) / dx_, 0.0, 1.0);
  }
  return s;
}

double Solver::volume(const State& s) const {
  double v = 0;
  for (double h : s.h_m) v += h * dx_;
  return v;
}

double Solver::front(const State& s, double threshold) const {
  for (int i = grid_.cells - 1; i >= 0; --i)
    if (s.h_m[i] > threshold) return (i + 1) * dx_;
  return 0.0;
}

double Solver::maxSpeed(const State& s) const {
  double v = 0;
  for (int i = 0; i < grid_.cells; ++i)
    if (s.h_m[i] > h_dry_) v = std::max(v, std::fabs(s.q_m2_s[i] / s.h_m[i]));
  return v;
}

// dh/dt and dq/dt of the hyperbolic part (fluxes) plus the along-bed gravity g sin(theta) h.
void Solver::rates(const State& s, std::vector<double>& dh, std::vector<double>& dq) const {
  const int n = grid_.cells;
  const double gc = p_.g_m_s2 * std::cos(p_.slope_rad) * p_.K;  // pressure: 1/2 g cos K h^2
  // Primitive variables with one ghost cell on each side.
  std::vector<double> h(n + 4), u(n + 4);
  for (int i = 0; i < n; ++i) {
    h[i + 2] = s.h_m[i];
    u[i + 2] = s.h_m[i] > h_dry_ ? s.q_m2_s[i] / s.h_m[i] : 0.0;
  }
  // Left: a reflecting wall (mirror, u -> -u) or open; right: open (copy).
  for (int k = 0; k < 2; ++k) {
    h[1 - k] = h[2 + k];
    u[1 - k] = grid_.wall_at_zero ? -u[2 + k] : u[2 + k];
    h[n + 2 + k] = h[n + 1 - k];
    u[n + 2 + k] = u[n + 1 - k];
  }
  // Interface states by MUSCL-minmod on h and u (order 2) or piecewise constant (order 1).
  std::vector<double> flux_h(n + 1), flux_q(n + 1);
  const double gs = p_.g_m_s2 * std::sin(p_.slope_rad);
  const double hold = p_.g_m_s2 * std::cos(p_.slope_rad) * p_.mu;  // friction per unit mass
  for (int f = 0; f <= n; ++f) {
    const int l = f + 1, r = f + 2;  // cells left and right of face f (with ghosts)
    // A face between two cells at rest whose pressure difference friction can hold carries no
    // mass: HLL's numerical diffusion would otherwise spread a pile that friction keeps still.
    if (grid_.friction_held_faces && u[l] == 0 && u[r] == 0 && h[l] > h_dry_ && h[r] > h_dry_ &&
        std::fabs(gs - gc * (h[r] - h[l]) / dx_) <= hold) {
      flux_h[f] = 0;
      flux_q[f] = 0.25 * gc * (h[l] * h[l] + h[r] * h[r]);
      continue;
    }
    double hl = h[l], ul = u[l], hr = h[r], ur = u[r];
    if (grid_.order == 2) {
      hl += 0.5 * minmod(h[l] - h[l - 1], h[l + 1] - h[l]);
      ul += 0.5 * minmod(u[l] - u[l - 1], u[l + 1] - u[l]);
      hr -= 0.5 * minmod(h[r] - h[r - 1], h[r + 1] - h[r]);
      ur -= 0.5 * minmod(u[r] - u[r - 1], u[r + 1] - u[r]);
    }
    if (hl <= h_dry_) hl = 0, ul = 0;
    if (hr <= h_dry_) hr = 0, ur = 0;
    const double cl = std::sqrt(gc * hl), cr = std::sqrt(gc * hr);
    // HLL with the dry-front speeds of Toro: u -+ c, and u + 2c / u - 2c next to a dry state.
    double sl = std::min(ul - cl, ur - cr), sr = std::max(ul + cl, ur + cr);
    if (hl == 0) sl = ur - 2 * cr;
    if (hr == 0) sr = ul + 2 * cl;
    const double fhl = hl * ul, fql = hl * ul * ul + 0.5 * gc * hl * hl;
    const double fhr = hr * ur, fqr = hr * ur * ur + 0.5 * gc * hr * hr;
    if (hl == 0 && hr == 0) {
      flux_h[f] = flux_q[f] = 0;
    } else if (sl >= 0) {
      flux_h[f] = fhl, flux_q[f] = fql;
    } else if (sr <= 0) {
      flux_h[f] = fhr, flux_q[f] = fqr;
    } else {
      flux_h[f] = (sr * fhl - sl * fhr + sl * sr * (hr - hl)) / (sr - sl);
      flux_q[f] = (sr * fql - sl * fqr + sl * sr * (hr * ur - hl * ul)) / (sr - sl);
    }
  }
  if (grid_.wall_at_zero) flux_h[0] = 0;  // no mass through the wall (the mirror gives it to round-off)
  dh.resize(n);
  dq.resize(n);
  for (int i = 0; i < n; ++i) {
    dh[i] = -(flux_h[i + 1] - flux_h[i]) / dx_;
    dq[i] = -(flux_q[i + 1] - flux_q[i]) / dx_ + gs * s.h_m[i];
  }
}

// Coulomb friction -g cos(theta) mu h sgn(u) over dt, implicit in its sign: a cell whose momentum
// it could reverse within the step is brought to rest instead.
void Solver::friction(State& s, double dt) const {
  if (p_.mu == 0) return;
  const double a = p_.g_m_s2 * std::cos(p_.slope_rad) * p_.mu * dt;
  for (int i = 0; i < grid_.cells; ++i) {
    const double cap = a * s.h_m[i];
    double& q = s.q_m2_s[i];
    q = std::fabs(q) <= cap ? 0.0 : q - std::copysign(cap, q);
  }
}

double Solver::step(State& s, double t_end) const {
  const double gc = p_.g_m_s2 * std::cos(p_.slope_rad) * p_.K;
  double smax = 0;
  for (int i = 0; i < grid_.cells; ++i) {
    if (s.h_m[i] <= h_dry_) continue;
    // 2c bounds the dry-front speed.
    smax = std::max(smax, std::fabs(s.q_m2_s[i] / s.h_m[i]) + 2 * std::sqrt(gc * s.h_m[i]));
  }
  double dt = smax > 0 ? grid_.cfl * dx_ / smax : t_end - s.t_s;
  dt = std::min(dt, t_end - s.t_s);
  if (dt <= 0) return 0;
  // SSP-RK2 (Heun), friction after each stage.
  std::vector<double> dh, dq;
  State s1 = s;
  rates(s, dh, dq);
  for (int i = 0; i < grid_.cells; ++i) {
    s1.h_m[i] = std::max(0.0, s.h_m[i] + dt * dh[i]);
    s1.q_m2_s[i] = s.q_m2_s[i] + dt * dq[i];
  }
  friction(s1, dt);
  rates(s1, dh, dq);
  for (int i = 0; i < grid_.cells; ++i) {
    s.h_m[i] = std::max(0.0, 0.5 * (s.h_m[i] + s1.h_m[i] + dt * dh[i]));
    s.q_m2_s[i] = 0.5 * (s.q_m2_s[i] + s1.q_m2_s[i] + dt * dq[i]);
    if (s.h_m[i] <= h_dry_) s.q_m2_s[i] = 0;
  }
  friction(s, 0.5 * dt);  // the second half of the Heun average of the friction impulse
  s.t_s += dt;
  return dt;
}

}  // namespace gc::swe
