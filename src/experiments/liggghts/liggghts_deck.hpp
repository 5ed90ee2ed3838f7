// A LIGGGHTS 3.8 input deck for exactly one collapse of this tool: the same packing, grains,
// materials, walls, gravity and time step, so that the two codes can be compared from the same
// initial state (liggghts_compare).
//
// The quasi-2D set-up of the gravity article's LIGGGHTS runs (the reference decks the project was given with the thesis):
// spheres with their centres in the plane y = 0 between two frictionless, undamped (e = 1) planes
// y = +-r_max, the column's plane (x, y) of this tool being LIGGGHTS's (x, z). Contacts between
// centres in one plane have normals in that plane, so the grains never leave it and spin about y
// alone. The contact law is `gran model hertz tangential history`, LIGGGHTS's defaults
// (tangential damping on, Fn not clamped): the law of this tool's default contact model, whose
// every slot follows LIGGGHTS's source (normal_hertz.hpp, tangential_history.hpp).
//
// Atom types: 1 the grains, 2 the floor and (gate release) the back wall, of the scene's wall
// material, 3 the two confining planes. Released as this tool releases: the side walls are not
// there at t = 0, the grains start at rest with no contact history.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

struct LiggghtsRunSpec {
  double dt_s = 0;            // this tool's time step for the run
  double duration_s = 0;      // simulated time after the release
  long long dump_every = 0;   // steps between the frames of collapse.dump
  /// The steps of the deck's `run` command.
  long long steps() const { return std::llround(duration_s / dt_s); }
  /// True when `last_frame_step`, the step of a dump's last frame, is the run's last frame: a
  /// LIGGGHTS stopped by a signal writes a forced restart and a loop-time line that names every
  /// planned step, so the log cannot tell a finished run from an interrupted one; the dump can.
  bool finishedAt(long long last_frame_step) const { return last_frame_step + dump_every > steps(); }
};

/// Throws SceneError naming the scene file and the key when the scene asks for something LIGGGHTS's
/// `hertz tangential history` does not do the same way: grains other than circles, the disk mass
/// model, a Hooke normal law, rolling resistance, a clamped normal force, freezing.
void checkLiggghtsCanRun(const ColumnScene& scene);

/// The data file (read_data, atom_style granular: id type diameter density x y z) of the packing.
std::string liggghtsDataFile(const ColumnScene& scene, const Packing& packing);

/// The input deck that reads `data_file` (a name relative to the deck's folder) and writes
/// collapse.dump (id x z vx vz omegay radius every dump_every steps, step 0 included) and its log.
std::string liggghtsCollapseDeck(const ColumnScene& scene, const Packing& packing, const LiggghtsRunSpec& run,
                                 const std::string& data_file);

/// `text` as it may stand in a deck's comment: LIGGGHTS's parser ends a comment at a line break,
/// joins a line ending in '&' to the next and substitutes '$' variables, and quotes change where a
/// '#' starts one; so only letters, digits, space and . _ / + = , : ( ) - are kept, every other
/// byte becomes '?'. A scene path thus never becomes a command.
std::string liggghtsCommentText(const std::string& text);

/// Throws std::invalid_argument unless `name` is a plain file name LIGGGHTS reads as one word
/// (letters, digits, . _ -; not starting with '-'): the decks name their data files only so.
void checkLiggghtsFileName(const std::string& name);

// The parts every deck is made of (the collapse's here, the probes' in liggghts_probes.cpp).
struct LiggghtsAtom {
  double diameter_m = 0, x_m = 0, y_m = 0;  // this tool's plane
};
/// A data file of type-1 spheres of one density in the box [-L, L] x [-t, t] x [0, top].
std::string liggghtsDataText(const std::string& title, const std::vector<LiggghtsAtom>& atoms, double density_kg_m3,
                             double half_length_m, double half_thickness_m, double top_m);
/// Settings, the data file, the three types' materials, the pair style and dt.
std::string liggghtsDeckPreamble(const Material& grain, const Material& wall, double skin_m, double dt_s,
                                 const std::string& data_file);
/// The two frictionless, undamped planes y = +-t that keep the grains in the plane.
std::string liggghtsSlabPlanes(double half_thickness_m);
/// The dump of collapse.dump every `every` steps that readLiggghtsDump reads.
std::string liggghtsFrameDump(long long every);

/// The lateral half-size of LIGGGHTS's (fixed) box: grains beyond it are lost. 100 column heights
/// beyond the column, as this tool's numerical guard allows 200.
double liggghtsBoxHalfLength_m(const Packing& packing);

}  // namespace gc
