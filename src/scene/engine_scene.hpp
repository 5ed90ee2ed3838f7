// The engine part of every scene file: simulation settings, materials, the contact law, walls and
// (for collision set-ups) grains listed one by one. Every key is SI and documented in
// scenarios/scenes/README.md with its default and allowed range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/grain_kind.hpp"
#include "engine/time_step.hpp"
#include "engine/walls.hpp"
#include "engine/units.hpp"
#include "engine/world.hpp"
#include "scene/table_reader.hpp"

namespace gc {

struct GrainSpec {
  GrainKind kind;
  double diameter_m = 0.9e-3;
  double x_m = 0, y_m = 0, angle_rad = 0;
  double vx_m_s = 0, vy_m_s = 0, omega_rad_s = 0;
};

/// The keys shape ("circle", "glued", "capsule"), spheres (k of N_k) and elongation (L / d of a
/// capsule) of a table, as one grain kind; spheres and elongation only where they mean something.
GrainKind readGrainKind(TableReader& t);

struct EngineScene {
  std::string file;
  WorldSettings world;  // gravity is stored once, in SI, as world.gravity_m_s2
  /// Gravity as g / g0, derived from the world's (what a summary reports).
  double gravity_g0() const { return world.gravity_m_s2 / kG0_m_s2; }
  void setGravity_g0(double g_over_g0) { world.gravity_m_s2 = g_over_g0 * kG0_m_s2; }
  double duration_s = 0.01;         // a dem scene's simulated time
  double output_interval_s = 0;     // 0: duration_s / 100
  double steps_per_contact = kDefaultStepsPerContact;
  double dt_s = 0;  // 0: derived from the contact time
  bool force_dt = false;
  double impact_speed_m_s = 0;  // 0: estimated from the grains' speeds and heights
  std::uint64_t seed = 1;
  bool allow_initial_overlap = false;  // dem scenes: start with grains deep in each other or in walls
  std::vector<Wall> walls;
  std::vector<GrainSpec> grains;
};

/// Reads [simulation], [material], [wall_material], [contact], [[wall]] and [[grain]] from `r`,
/// validating every key. Other tables are left to the caller, who calls rejectUnknownKeys() on `r`.
EngineScene readEngineScene(TableReader& r);

/// A whole scene file of the `dem` executable (no other tables allowed).
EngineScene loadEngineScene(const std::string& file);

/// The contact law the scene's effects need: tangential history is dropped when no material has
/// friction, rolling resistance when no material has a rolling coefficient.
ContactModel effectiveContactModel(const ContactModel& asked, const Material& grain,
                                   const Material& wall);

/// The largest relative speed listed grains can reach: twice the fastest grain, plus the speed
/// of a fall from the highest grain to the lowest floor.
double estimatedImpactSpeed(const EngineScene& s);

/// The time step of a scene: from its requested dt, or from the contact time at `impact_speed`
/// (`polygons`: the scene has polygon grains, whose area law has a contact time of its own).
TimeStep sceneTimeStep(const EngineScene& s, double smallest_diameter_m, double impact_speed_m_s,
                       bool polygons = false);

/// Grains that start overlapping another grain or a wall by more than this fraction of the smaller
/// radius are refused unless [simulation] allow_initial_overlap = true: such a start releases its
/// elastic energy at once (a grain 5 mm behind a wall left at 250 m/s).
inline constexpr double kMaxInitialOverlap = 0.1;

/// Throws SceneError naming the file, the grains (or wall) and the overlap; `world` is prepared.
void refuseImpossibleStart(const World& world, const EngineScene& scene);

/// Builds the world of a scene (grains and walls) with the given time step.
World buildWorld(const EngineScene& s, double dt_s);

}  // namespace gc
