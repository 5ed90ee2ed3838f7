// A column collapse scene: the engine tables plus [column] (what to pour and how), [run] (when to
// stop and what to measure) and [output]. Keys, defaults and ranges are listed in
// scenarios/scenes/README.md; the defaults are the thesis's (section 4.3, Table 4.1).
#pragma once

#include <string>
#include <vector>

#include "engine/grain_kind.hpp"
#include "experiments/column/column_geometry.hpp"
#include "scene/engine_scene.hpp"

namespace gc {

struct ColumnSpec {
  int grains = 1000;
  double diameter_m = 0.9e-3;      // mean diameter (thesis: 0.9 mm)
  double polydispersity = 0.0;     // diameters uniform in d (1 +- p), dimensionless
  GrainKind grain;                 // scene keys shape, spheres, elongation
  double half_width_m = 0;         // x0; 0 = derive it from aspect_ratio
  double aspect_ratio = 2.0;       // target a = h0/x0 when half_width_m = 0
  double packing_fraction = 0.82;  // solid area fraction used to estimate x0 from a target a
  Release release = Release::BothWalls;
  std::string packing_file;        // load this settled packing instead of preparing one
  double settle_energy = 1e-6;     // settled when translational energy < this x N m g d
  double settle_max_time_s = 3.0;
  double prepare_gravity_g0 = 1.0; // gravity while pouring and settling
  double max_aspect_ratio = 100;   // a column estimated taller than this cannot hold its grains
};

struct RunSpec {
  double max_tau = 20;              // stop at this tau = t / sqrt(2 h0 / g) at the latest
  double output_interval_tau = 0.02;
  double rest_energy = 1e-6;        // main deposit at rest: translational energy < this x N m g d
  double rest_duration_tau = 0.5;   // ... for this long
  // Shape criterion (deposit.hpp): top and front move less than these (in mean diameters) over
  // rest_shape_window_tau. 0 disables it, leaving the energy criterion alone.
  double rest_top_tolerance_d = 0.2;
  double rest_front_tolerance_d = 0.5;
  double rest_shape_window_tau = 1.0;
  std::vector<double> snapshot_tau = {0, 0.3, 0.6, 1.5, 3};
  bool pictures = true;
  bool paraview = false;  // ParaView frames at the snapshot times (observers/paraview_frames.hpp)
  bool progress = true;
};

struct ColumnScene {
  EngineScene engine;
  ColumnSpec column;
  RunSpec run;
};

/// Reads and validates the tables of a collapse scene from `r`; the caller may read more tables
/// (a study's [study]) and then calls r.rejectUnknownKeys().
ColumnScene readColumnScene(TableReader& r);

/// Reads and validates a whole collapse scene file (no other tables allowed).
ColumnScene loadColumnScene(const std::string& file);

}  // namespace gc
