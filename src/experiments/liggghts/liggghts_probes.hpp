// Particle-level cross-checks of the two codes through the path liggghts_compare uses for a
// column (the deck's preamble and slab, the frame dump, the dump reader), each code against
// theory (Chung & Ooi 2011, benchmarks 3 and 4):
//   - a head-on collision of two grains of the scene's material at 0.1 and 1 m/s: the restitution,
//     against the scene's e;
//   - a grain launched sliding without spin on the floor: it rolls from t = 2 v0 / (7 mu g) on at
//     5 v0 / 7 (spheres, I = 2/5 m r^2).
// Both codes run at one dt: the Hertz contact time at the probe's speed over the scene's
// [simulation] steps_per_contact (20 by default), the dt of a column.
#pragma once

#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"
#include "experiments/liggghts/liggghts_dump.hpp"

namespace gc {

struct LiggghtsProbe {
  std::string name;      // "collision_0.1_m_s", "collision_1_m_s", "slide_to_roll"
  std::string deck;      // in.<name>, reading <name>.data and writing collapse.dump every step
  std::string data;
  double dt_s = 0;
  double v_m_s = 0;      // the collision's relative speed, or the sliding grain's v0
  bool rolling = false;
};

/// The three probes for the scene's grain and wall materials.
std::vector<LiggghtsProbe> liggghtsProbes(const ColumnScene& scene);

/// What a probe measured (NaN where it does not apply).
struct ProbeMeasure {
  double restitution = 0;     // collisions
  double t_roll_s = 0, v_roll_m_s = 0;  // slide_to_roll
};

/// The probe run by this tool.
ProbeMeasure runProbeHere(const ColumnScene& scene, const LiggghtsProbe& probe);
/// The probe measured from LIGGGHTS's frames (every step).
ProbeMeasure measureProbeFrames(const LiggghtsProbe& probe, const std::vector<LiggghtsFrame>& frames);
/// Theory: e, or t_roll = 2 v0 / (7 mu g) and v_roll = 5 v0 / 7.
ProbeMeasure probeTheory(const ColumnScene& scene, const LiggghtsProbe& probe);

}  // namespace gc
