// Units of the engine.
//
// Grain state, forces and every input and output are SI (metres, seconds, kilograms).
// Box2D is used only for its broadphase, and its tolerances (AABB margin 0.1, linear slop 0.005)
// are compiled for objects of about 1 length unit, so the broadphase sees lengths in units of the
// mean grain diameter: LengthScale converts between the two.
#pragma once

namespace gc {

/// Standard gravity, the unit of the scene key `gravity_g0` (thesis Table 4.1: g0 = 9.81 m/s^2).
inline constexpr double kG0_m_s2 = 9.81;

inline constexpr double kPi = 3.14159265358979323846;

/// Metres <-> Box2D length units (one unit = the reference grain diameter).
struct LengthScale {
  double grain_diameter_m = 1.0;
  double toBox2d(double length_m) const { return length_m / grain_diameter_m; }
  double toMetres(double length_box2d) const { return length_box2d * grain_diameter_m; }
};

}  // namespace gc
