#include "experiments/liggghts/liggghts_deck.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "output/number_format.hpp"
#include "scene/table_reader.hpp"

namespace gc {

namespace {

double largestRadius_m(const Packing& p) {
  double r = 0;
  for (const PackedGrain& g : p.grains) r = std::max(r, 0.5 * g.diameter_m);
  return r;
}

// The top of LIGGGHTS's box: grains above it are lost. Nothing in a collapse rises above the column;
// three heights, as this tool's guard (column_world.cpp) allows.
double boxTop_m(const Packing& p) { return 3 * std::max(p.height_m(), p.half_width_m); }

}  // namespace

std::string liggghtsCommentText(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       std::string(" ._/+=,:()-").find(c) != std::string::npos;
    out += plain ? c : '?';
  }
  return out;
}

void checkLiggghtsFileName(const std::string& name) {
  bool ok = !name.empty() && name[0] != '-';
  for (char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-');
  if (!ok) throw std::invalid_argument("a LIGGGHTS deck names its files with letters, digits, . _ - only, not: " + name);
}

double liggghtsBoxHalfLength_m(const Packing& p) { return p.half_width_m + 100 * p.height_m(); }

void checkLiggghtsCanRun(const ColumnScene& scene) {
  const std::string& f = scene.engine.file;
  auto refuse = [&](const std::string& key, const std::string& why) {
    throw SceneError(f + ": " + key + " " + why + "; LIGGGHTS's gran model hertz tangential history would run "
                     "another model (liggghts_compare compares the same physics)");
  };
  const WorldSettings& w = scene.engine.world;
  if (scene.column.grain.spheres() != 1 || scene.column.grain.lengthInDiameters() != 1)
    refuse("[column] grain = \"" + scene.column.grain.name() + "\"", "is not a circle (LIGGGHTS-PUBLIC has spheres only)");
  if (w.mass_model != MassModel::Sphere) refuse("[simulation] mass_model", "is \"disk\" (LIGGGHTS's grains are spheres)");
  if (w.contact.normal != NormalLaw::Hertz) refuse("[contact] normal", "is not \"hertz\"");
  if (w.contact.rolling != RollingLaw::None) refuse("[contact] rolling", "is not \"none\"");
  if (w.contact.clamp_normal_force) refuse("[contact] clamp_normal_force", "is true (LIGGGHTS's default does not clamp)");
  if (w.freeze.enabled) refuse("[simulation] freeze_resting", "is true (LIGGGHTS integrates every grain)");
}

std::string liggghtsDataText(const std::string& title, const std::vector<LiggghtsAtom>& atoms, double density_kg_m3,
                             double half_length_m, double half_thickness_m, double top_m) {
  std::ostringstream s;
  s << "LIGGGHTS data file: " << liggghtsCommentText(title) << "\n\n" << atoms.size() << " atoms\n3 atom types\n\n"
    << shortestNumber(-half_length_m) << " " << shortestNumber(half_length_m) << " xlo xhi\n"
    << shortestNumber(-half_thickness_m) << " " << shortestNumber(half_thickness_m) << " ylo yhi\n"
    << "0 " << shortestNumber(top_m) << " zlo zhi\n\nAtoms\n\n";
  // id type diameter density x y z: this tool's (x, y) is LIGGGHTS's (x, z).
  for (std::size_t i = 0; i < atoms.size(); ++i)
    s << i + 1 << " 1 " << shortestNumber(atoms[i].diameter_m) << " " << shortestNumber(density_kg_m3) << " "
      << shortestNumber(atoms[i].x_m) << " 0 " << shortestNumber(atoms[i].y_m) << "\n";
  return s.str();
}

std::string liggghtsDeckPreamble(const Material& gm, const Material& wm, double skin_m, double dt_s,
                                 const std::string& data_file) {
  auto n = [](double v) { return shortestNumber(v); };
  checkLiggghtsFileName(data_file);
  std::ostringstream s;
  s << "atom_style     granular\natom_modify    map array\n"
    << "boundary       f f f        # a fixed box; grains leaving it are lost (the measurement names them)\n"
    << "newton         off\ncommunicate    single vel yes\nunits          si\n"
    << "soft_particles yes          # LIGGGHTS refuses Y < 5e6 Pa in SI units without it\n"
    << "processors     * 1 1\n\n"
    << "read_data      " << data_file << "\n\n"
    << "neighbor       " << n(skin_m) << " bin\n"
    << "neigh_modify   delay 0\n\n"
    << "# Types: 1 grains, 2 floor (and back wall) of the wall material, 3 the confining planes y = +-r_max.\n"
    << "fix m1 all property/global youngsModulus peratomtype " << n(gm.youngs_modulus_Pa) << " "
    << n(wm.youngs_modulus_Pa) << " " << n(gm.youngs_modulus_Pa) << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype " << n(gm.poisson_ratio) << " " << n(wm.poisson_ratio)
    << " " << n(gm.poisson_ratio) << "\n"
    // A grain-wall pair has the wall's restitution and friction (material.hpp: combine); the
    // confining planes are frictionless and undamped.
    << "fix m3 all property/global coefficientRestitution peratomtypepair 3 " << n(gm.restitution) << " "
    << n(wm.restitution) << " 1 " << n(wm.restitution) << " " << n(wm.restitution) << " 1 1 1 1\n"
    << "fix m4 all property/global coefficientFriction peratomtypepair 3 " << n(gm.friction) << " " << n(wm.friction)
    << " 0 " << n(wm.friction) << " " << n(wm.friction) << " 0 0 0 0\n\n"
    << "pair_style     gran model hertz tangential history\npair_coeff     * *\n"
    << "timestep       " << n(dt_s) << "   # this tool's dt for the run\n\n";
  return s.str();
}

std::string liggghtsSlabPlanes(double half_thickness_m) {
  return "fix yfront all wall/gran model hertz tangential history primitive type 3 yplane " +
         shortestNumber(-half_thickness_m) + "\nfix yback  all wall/gran model hertz tangential history primitive type 3 yplane " +
         shortestNumber(half_thickness_m) + "\n";
}

std::string liggghtsFrameDump(long long every) {
  return "# The frames liggghts_compare measures: this tool's (x, y, vx, vy) are (x, z, vx, vz); its angular\n"
         "# velocity about its z axis (out of the plane, towards the viewer) is -omegay.\n"
         "dump           frames all custom " + std::to_string(every) + " collapse.dump id x z vx vz omegay radius\n"
         "dump_modify    frames sort id format \"%d %.10g %.10g %.8g %.8g %.8g %.10g\"\n\n";
}

std::string liggghtsDataFile(const ColumnScene& scene, const Packing& packing) {
  std::vector<LiggghtsAtom> atoms;
  for (const PackedGrain& g : packing.grains) atoms.push_back({g.diameter_m, g.x_m, g.y_m});
  // The ids are the packing's rows + 1, so dumps sorted by id list the grains in this tool's order.
  return liggghtsDataText("a packing of the granular column collapse tool (" + std::to_string(packing.grains.size()) +
                              " grains, x0 = " + shortestNumber(packing.half_width_m) + " m)",
                          atoms, scene.engine.world.grain.density_kg_m3, liggghtsBoxHalfLength_m(packing),
                          2 * largestRadius_m(packing), boxTop_m(packing));
}

std::string liggghtsCollapseDeck(const ColumnScene& scene, const Packing& packing, const LiggghtsRunSpec& run,
                                 const std::string& data_file) {
  checkLiggghtsCanRun(scene);
  const double r = largestRadius_m(packing);
  const long long steps = run.steps();
  auto n = [](double v) { return shortestNumber(v); };
  std::ostringstream s;
  s << "# LIGGGHTS 3.8 deck written by liggghts_compare for " << liggghtsCommentText(scene.engine.file) << ": the collapse of its packing\n"
    << "# (" << packing.grains.size() << " grains, x0 = " << n(packing.half_width_m) << " m, h0 = "
    << n(packing.height_m()) << " m) with this tool's materials, walls and time step.\n"
    << "# Run: liggghts -in in.collapse -log log.collapse   (then liggghts_compare again: it measures this run)\n\n"
    // The skin: half a diameter, as the reference decks.
    << liggghtsDeckPreamble(scene.engine.world.grain, scene.engine.world.wall, r, run.dt_s, data_file)
    << "fix floor  all wall/gran model hertz tangential history primitive type 2 zplane 0.0\n";
  if (packing.release == Release::Gate)
    s << "fix back   all wall/gran model hertz tangential history primitive type 2 xplane 0.0   # the gate release keeps its back wall\n";
  s << liggghtsSlabPlanes(r)
    << "fix gravi  all gravity " << n(scene.engine.world.gravity_m_s2) << " vector 0.0 0.0 -1.0\n"
    << "fix integr all nve/sphere\n\n"
    << "compute        rke all erotate/sphere\n"
    << "thermo_style   custom step atoms time ke c_rke cpu\n"
    << "thermo         " << std::max(1LL, steps / 20) << "\nthermo_modify  lost ignore norm no\n\n"
    << liggghtsFrameDump(run.dump_every) << "run            " << steps << "\n";
  return s.str();
}

}  // namespace gc
