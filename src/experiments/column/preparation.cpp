#include "experiments/column/preparation.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <limits>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/contact/normal_hertz.hpp"
#include "engine/families/registry.hpp"
#include "engine/guard.hpp"
#include "engine/units.hpp"
#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/stop_request.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/random_pour.hpp"
#include "experiments/step_loop.hpp"
#include "output/progress.hpp"

namespace gc {

namespace {

double meanSolidArea(const ColumnSpec& c) {
  // E[d^2] for d uniform in d0 (1 +- p) is d0^2 (1 + p^2 / 3); the area scales as d^2.
  const double p = c.polydispersity;
  return c.grain.planeArea_m2(c.diameter_m) * (1 + p * p / 3);
}

std::vector<PackedGrain> latticePour(const ColumnSpec& c, const ColumnGeometry& column, const std::string& file,
                                     std::mt19937_64& rng) {
  const double x0 = column.x0_m, width = column.width_m();
  const double dmax = c.diameter_m * (1 + c.polydispersity);
  // Grains are placed one per cell of a square lattice, jittered at random inside their cell;
  // an elongated grain of length L gets an L x L cell, so any orientation fits.
  const double cell = dmax * c.grain.boundingInDiameters() * 1.02;
  const int columns = static_cast<int>(std::floor(width / cell));
  if (columns < 1) {
    std::ostringstream s;
    s << file << ": the column (x0 = " << x0 << " m, width " << width
      << " m) is narrower than one grain cell (" << cell << " m)";
    throw SceneError(s.str());
  }
  const double left = column.backWall_m();
  const double margin = 0.5 * (width - columns * cell);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<PackedGrain> grains;
  for (int i = 0; i < c.grains; ++i) {
    PackedGrain g;
    g.kind = c.grain;
    g.diameter_m = c.diameter_m * (1 + c.polydispersity * (2 * unit(rng) - 1));
    const int row = i / columns, col = i % columns;
    const double free = cell - g.diameter_m * g.kind.boundingInDiameters();
    g.x_m = left + margin + (col + 0.5) * cell + free * (unit(rng) - 0.5);
    g.y_m = (row + 0.5) * cell + free * (unit(rng) - 0.5);
    g.angle_rad = g.kind != circleKind() ? kPi * unit(rng) : 0.0;  // random orientations
    grains.push_back(g);
  }
  return grains;
}

// Settles the poured grains under gravity between the column's walls until their translational
// energy is below settle_energy x N m g d.
Packing settle(const ColumnScene& scene, const Packing& pour, PreparationReport* report) {
  const ColumnSpec& c = scene.column;
  const std::string& file = scene.engine.file;
  // The pour settles under its own gravity ([column] prepare_gravity_g0), which the world takes
  // from the scene as every world does.
  ColumnScene settling = scene;
  settling.engine.world.gravity_m_s2 = c.prepare_gravity_g0 * kG0_m_s2;
  const double g_prepare = settling.engine.world.gravity_m_s2;
  const double pour_top = pour.height_m();
  const TimeStep dt = sceneTimeStep(scene.engine, c.diameter_m * (1 - c.polydispersity),
                                    std::sqrt(2 * g_prepare * pour_top), c.grain.isPolygon());
  World world = makeColumnWorld(settling, pour, dt.dt_s, /*walls_up=*/true);
  GuardLimits limits = columnGuardLimits(pour, dt.bound_s);

  double mass = 0;
  for (double m : world.grains().mass_kg) mass += m;
  const double threshold = c.settle_energy * mass * g_prepare * c.diameter_m;
  // Settling cannot be over before the top grains had time to fall to the floor.
  const double earliest = std::sqrt(2 * pour_top / g_prepare);
  const auto start = std::chrono::steady_clock::now();
  Progress progress("prepare", 5.0, scene.run.progress);
  try {
    checkedStepCount(c.settle_max_time_s, dt.dt_s, file + ": [column] settle_max_time_s with the time step");
  } catch (const std::invalid_argument& e) {
    throw SceneError(e.what());
  }
  world.prepare();
  limits.energy_ceiling_J = energyCeiling(world, 0.01);
  // The loop's parts: the guard every 1000 steps; every 100, the energy test (with the progress
  // line), which ends the settling, then the time limit.
  bool settled = false;
  FunctionPart guard(1000, [&](World& w) {
    checkWorld(w, limits);
    return false;
  });
  FunctionPart energy(100, [&](World& w) {
    const double ek = w.translationalKineticEnergy_J();
    progress.update(w.time_s(), c.settle_max_time_s, "kinetic energy / threshold = " + std::to_string(ek / threshold));
    settled = w.time_s() > earliest && ek < threshold;
    return settled;
  });
  FunctionPart time_limit(100, [&](World& w) { return w.time_s() >= c.settle_max_time_s; });
  // SIGTERM or SIGINT (stop_request.hpp) after any step: a preparation is not resumable (it is
  // minutes where a collapse is hours), so it stops cleanly with nothing written, and the same
  // command prepares it again.
  FunctionPart stop(1, [&](World& w) -> bool {
    if (const int signal = stopRequested()) {
      char what[256];
      std::snprintf(what, sizeof what,
                    "stopped by %s while preparing the column, at settling step %lld (t = %.4g s): a preparation "
                    "has no checkpoint; the same command prepares it again",
                    signal == SIGINT ? "SIGINT" : "SIGTERM", w.steps(), w.time_s());
      throw RunStopped(what, w.steps());
    }
    return false;
  });
  runStepLoop(world, std::numeric_limits<long long>::max(), {&guard, &energy, &time_limit, &stop});
  if (!settled) {
    std::ostringstream s;
    s << "the column did not settle within settle_max_time_s = " << c.settle_max_time_s << " s ("
      << world.steps() << " steps of dt = " << dt.dt_s << " s; translational energy "
      << world.translationalKineticEnergy_J() << " J, threshold " << threshold
      << " J); raise [column] settle_max_time_s or settle_energy";
    throw std::runtime_error(s.str());
  }
  checkWorld(world, limits);

  Packing packed = pour;
  const GrainStore& gs = world.grains();
  for (std::size_t i = 0; i < packed.grains.size(); ++i) {
    packed.grains[i].x_m = gs.x_m[i];
    packed.grains[i].y_m = gs.y_m[i];
    packed.grains[i].angle_rad = gs.angle_rad[i];
  }
  if (report) {
    report->settle_time_s = world.time_s();
    report->steps = world.steps();
    report->dt_s = dt.dt_s;
    report->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return packed;
}

// The grains at the base of the column carry its weight: a column of h / d grains above them, each
// of mass rho pi d^3 / 6 (the thesis's quasi-2D spheres), F = rho g h pi d^2 / 6 per contact. Two
// spheres of diameter d pressed by F overlap (Hertz) delta = (3 F / (4 E* sqrt(d / 4)))^(2/3), with
// E* = Y / (2 (1 - nu^2)) (material.hpp). The guard stops a run whose overlap passes half the
// smaller radius; a grain that sinks a quarter of its smallest radius under the static load alone
// leaves no room for the collapse's impacts, so such a stiffness is refused before any step, with the
// Young's modulus that would do (the thesis's 4 MPa is 150 times the bound of a 1000-grain column).
void refuseGrainsTooSoftForTheirWeight(const ColumnScene& scene, double column_height_m, const std::string& file) {
  const ColumnSpec& c = scene.column;
  const Material& m = scene.engine.world.grain;
  const double g = std::max(c.prepare_gravity_g0, scene.engine.gravity_g0()) * kG0_m_s2;
  const double d = c.diameter_m;
  const double load_N = m.density_kg_m3 * g * column_height_m * kPi * d * d / 6;
  const double e_star_Pa = combine(m, m).Ystar_Pa;  // Y / (2 (1 - nu^2)) for two grains alike
  const double overlap_m = std::pow(3 * load_N / (4 * e_star_Pa * std::sqrt(d / 4)), 2.0 / 3.0);
  const double bound_m = 0.25 * 0.5 * d * (1 - c.polydispersity);
  if (overlap_m <= bound_m) return;
  // delta scales as 1 / E*^(2/3): the modulus at which delta is the bound.
  const double needed_Pa = m.youngs_modulus_Pa * std::pow(overlap_m / bound_m, 1.5);
  std::ostringstream s;
  s << file << ": [material] youngs_modulus_Pa = " << m.youngs_modulus_Pa << " is too soft for the column's weight: "
    << "the grains at its base (about " << column_height_m << " m of grains above them at " << g / kG0_m_s2
    << " g0) would sink " << overlap_m / (0.5 * d) << " of a radius into each other under the static load alone; "
    << "at least " << needed_Pa << " Pa holds them within a quarter of the smallest radius (fewer grains, a wider "
    << "column or a lower gravity_g0 lower the bound)";
  throw SceneError(s.str());
}

// A rounded grain touches through the radius r of its corners. Poured on a lattice, a grain falls
// about two cells (its length l) onto the one below, v = sqrt(4 g l); two corners then meet with
// R* = r / 2, m* = m / 2 (m = rho A d, its area A over a slab of depth d) and overlap at most
// delta = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (Hertz). The guard stops a run past half the smaller
// radius; a corner whose estimated impact overlap passes 0.4 r is refused before any step, naming
// the rounding that would do. The estimate separates what was measured: rounded rectangles of
// elongation 2.5 at r = 0.02-0.1 d (0.46 ... 1.5 r estimated) went unstable while settling and at
// 0.25 d (0.15 r) settle; rounded squares at 0.1 d (0.22 r) settle, at 0.01-0.02 d (1.5 r) do not.
void refuseCornersTooSharpForThePour(const ColumnScene& scene, const std::string& file) {
  const ColumnSpec& c = scene.column;
  const double d = c.diameter_m * (1 - c.polydispersity);
  double r = 0;
  for (const ShapePart& p : c.grain.shape(d).parts)
    if (p.family == ShapeFamily::RoundedPolygon) r = r == 0 ? p.radius_m : std::min(r, p.radius_m);
  if (!(r > 0)) return;  // no rounded corners: circles, capsules, sharp polygons
  const Material& m = scene.engine.world.grain;
  const double g = c.prepare_gravity_g0 * kG0_m_s2;
  const double v_m_s = std::sqrt(4 * g * c.grain.lengthInDiameters() * d);
  const double mass = m.density_kg_m3 * c.grain.planeArea_m2(d) * d;
  const double e_star_Pa = combine(m, m).Ystar_Pa;  // Y / (2 (1 - nu^2)) for two grains alike
  const double overlap_m = hertzMaxOverlap_m(0.5 * mass, 0.5 * r, e_star_Pa, v_m_s);
  if (overlap_m <= 0.4 * r) return;
  // delta / r goes as r^(-6/5): the rounding at which it is 0.4.
  const double rounding = r / d;
  const double needed = rounding * std::pow(overlap_m / (0.4 * r), 1.0 / 1.2);
  std::ostringstream s;
  s << file << ": [column] rounding = " << rounding << " is too sharp for these grains: their corners (r = " << r
    << " m) would sink about " << overlap_m / r << " of their radius into each other on the impacts of the "
    << "pour (the guard stops a run at 0.5); a rounding of at least " << needed
    << " holds them, or a stiffer youngs_modulus_Pa or a lower prepare_gravity_g0 (docs/numerical_stability.md)";
  throw SceneError(s.str());
}

}  // namespace

double columnHalfWidth(const ColumnSpec& c) {
  if (c.half_width_m > 0) return c.half_width_m;
  // Solid area N A_grain = phi * width * h0 with h0 = a x0.
  const double solid = c.grains * meanSolidArea(c);
  return std::sqrt(solid / (ColumnGeometry{c.release, 1.0}.widthsPerX0() * c.packing_fraction * c.aspect_ratio));
}

Packing prepareColumn(const ColumnScene& scene, PreparationReport* report) {
  const ColumnSpec& c = scene.column;
  const std::string& file = scene.engine.file;
  refuseColumnsBeyondMemory(c, file);
  const ColumnGeometry column{c.release, columnHalfWidth(c)};
  const double x0 = column.x0_m, width = column.width_m();
  const double expected_height = c.grains * meanSolidArea(c) / (c.packing_fraction * width);
  const double estimated_a = expected_height / x0;
  if (estimated_a > c.max_aspect_ratio) {
    std::ostringstream s;
    s << file << ": [column] half_width_m = " << x0 << " m cannot hold " << c.grains
      << " grains: they would stand as a column of aspect ratio about " << estimated_a
      << ", above max_aspect_ratio = " << c.max_aspect_ratio << " (widen the column or pour fewer grains)";
    throw SceneError(s.str());
  }
  refuseGrainsTooSoftForTheirWeight(scene, expected_height, file);
  refuseCornersTooSharpForThePour(scene, file);
  std::mt19937_64 rng(scene.engine.seed);
  Packing pour;
  pour.half_width_m = x0;
  pour.release = c.release;
  if (c.preparation == Preparation::Random)
    pour.grains = randomPour(c, column.backWall_m(), width, randomPourHeight_m(c, width, expected_height), rng);
  else
    pour.grains = latticePour(c, column, file, rng);
  return settle(scene, pour, report);
}


}  // namespace gc
