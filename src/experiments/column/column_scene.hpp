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

/// How a column's grains are poured before they settle (preparation.hpp).
enum class Preparation {
  Lattice,  // one grain per cell of a square lattice, jittered (cells as wide as a grain's length)
  Random,   // at random without overlap in a box pour_height_ratio times the column (random_pour.hpp)
};

struct ColumnSpec {
  int grains = 1000;
  double diameter_m = 0.9e-3;      // mean diameter (thesis: 0.9 mm)
  double polydispersity = 0.0;     // diameters uniform in d (1 +- p), dimensionless
  GrainKind grain;                 // scene keys shape, spheres, elongation
  double half_width_m = 0;         // x0; 0 = derive it from aspect_ratio
  double aspect_ratio = 2.0;       // target a = h0/x0 when half_width_m = 0
  double packing_fraction = 0.82;  // solid area fraction used to estimate x0 from a target a
  Release release = Release::BothWalls;
  Preparation preparation = Preparation::Lattice;
  double pour_height_ratio = 2.3;  // random: insertion box height / expected column height (LIGGGHTS decks)
  std::string packing_file;        // load this settled packing instead of preparing one
  double settle_energy = 1e-6;     // settled when translational energy < this x N m g d
  double settle_max_time_s = 3.0;
  double prepare_gravity_g0 = 1.0; // gravity while pouring and settling
  double max_aspect_ratio = 100;   // a column estimated taller than this cannot hold its grains
};

struct RunSpec {
  // Stop at this tau = t / sqrt(2 h0 / g) at the latest: about twice the latest end measured on
  // thesis columns (tau 16.0 over 12 seeds of the default column, 14.0 over the 10-column study).
  double max_tau = 30;
  double output_interval_tau = 0.02;
  // The end of the run (rest_test.hpp, deposit.hpp), in dimensionless terms so that one test
  // holds at every gravity and column size.
  double rest_speed = 0.01;              // a grain is still below this speed, in sqrt(g d)
  double escape_time_tau = 0.5;          // outside the deposit for this long: escaped (deposit.hpp)
  double settle_time_tau = 0.5;          // in the deposit for this long: counts for the front (deposit.hpp)
  double rest_moving_fraction = 0.05;    // at most this fraction of the deposit's grains moves ...
  double rest_window_tau = 1.0;          // ... over a window this long, in which
  double rest_profile_tolerance_d = 0.5; // its profile h(x) moves by at most this (in d) in any bin,
  double rest_top_tolerance_d = 0.1;     // its top near the axis by at most this
  double rest_front_tolerance_d = 0.5;   // and its front by at most this
  bool stop_at_rest = true;              // false: go on to max_tau (the summary still says when it came to rest)
  std::vector<double> snapshot_tau = {0, 0.3, 0.6, 1.5, 3};
  // Wall time between two checkpoints of the run (collapse_checkpoint.hpp); 0: only when the run
  // is asked to stop (SIGTERM, SIGINT). It changes no result, so no fingerprint holds it.
  double checkpoint_interval_s = 600;
  bool pictures = true;
  // "run": every snapshot picture of a run on one frame (the union of the column and every
  // snapshot's deposit), so that they tile; "deposit": each framed on its own deposit (a tall
  // column's flat deposit then fills its picture).
  std::string picture_frame = "run";
  bool movie = false;               // collapse.gif (observers/movie_frames.hpp)
  double movie_interval_tau = 0.1;  // ... one frame this often
  bool paraview = false;  // ParaView frames at the snapshot times (observers/paraview_frames.hpp)
  double paraview_interval_tau = 0;  // ... and one this often besides (0: only those)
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
/// The same for a scene's text kept elsewhere (a checkpoint's copy); `file` names it in messages.
ColumnScene parseColumnScene(const std::string& text, const std::string& file);

}  // namespace gc
