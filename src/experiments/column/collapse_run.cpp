#include "experiments/column/collapse_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>


#include "output/csv_reader.hpp"
#include "output/figures.hpp"
#include "scene/table_reader.hpp"
#include "output/progress.hpp"
#include "engine/units.hpp"
#include "experiments/column/column_world.hpp"
#include "experiments/column/deposit.hpp"
#include "experiments/column/inertial_number.hpp"

namespace gc {

const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> c = {
      "N", "shape", "spheres", "elongation", "d_m", "polydispersity", "release", "x0_m", "h0_m", "a", "mu", "e",
      "g_over_g0", "dt_s", "seed", "h_inf_m", "h_inf_over_h0", "h_inf_over_x0", "x_inf_m", "x_star",
      "t_rest_s", "tau_rest", "at_rest", "end_reason", "Ep_star_final", "Ek_star_final",
      "Edis_star_final", "deposit_grains", "steps", "wall_s", "us_per_grain_step"};
  return c;
}

void writeSummaryRow(CsvWriter& w, const CollapseSummary& s) {
  w << s.grains << s.shape << s.spheres << s.elongation << s.diameter_m << s.polydispersity << s.release << s.x0_m
    << s.h0_m << s.a << s.mu << s.e << s.g_over_g0 << s.dt_s << static_cast<long long>(s.seed)
    << s.h_inf_m << s.h_inf_over_h0 << s.h_inf_over_x0 << s.x_inf_m << s.x_star << s.t_rest_s
    << s.tau_rest << (s.at_rest ? 1 : 0) << s.end_reason << s.Ep_star << s.Ek_star << s.Edis_star
    << s.deposit_grains << s.steps << s.wall_s << s.us_per_grain_step;
  w.endRow();
}

CollapseSummary readSummary(const std::string& path) {
  CollapseSummary s;
  try {
    io::CSVReader<12, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(path);
    in.read_header(io::ignore_extra_column, "N", "shape", "a", "dt_s", "h_inf_over_h0", "x_star", "Ep_star_final",
                   "at_rest", "steps", "wall_s", "us_per_grain_step", "h0_m");
    int at_rest = 0;
    if (!in.read_row(s.grains, s.shape, s.a, s.dt_s, s.h_inf_over_h0, s.x_star, s.Ep_star, at_rest, s.steps,
                     s.wall_s, s.us_per_grain_step, s.h0_m))
      throw SceneError(path + ": no row");
    s.at_rest = at_rest != 0;
  } catch (const io::error::base& e) {
    throw SceneError(path + ": " + e.what());
  }
  return s;
}

namespace {

struct Sample {
  double h_m, x_front_m, x_right_m, x_left_m, Ep_star, Ek_star, Eel_star;
  int contacts;
  double max_overlap_over_d;
  std::vector<int> cluster;
};

std::string tauName(double tau) {
  char b[32];
  std::snprintf(b, sizeof b, "tau_%.2f", tau);
  return b;
}

}  // namespace

CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& dir,
                            const std::string& label) {
  const ColumnSpec& c = scene.column;
  const RunSpec& run = scene.run;
  const double g = scene.engine.world.gravity_m_s2;
  const double h0 = packing.height_m(), x0 = packing.half_width_m;
  const double t_unit = std::sqrt(2 * h0 / g);  // tau = t / sqrt(2 h0 / g) (gravity article Eq. 5)
  double dmin = 1e300;
  for (const PackedGrain& p : packing.grains) dmin = std::min(dmin, p.diameter_m);
  const TimeStep dt = sceneTimeStep(scene.engine, dmin, std::sqrt(2 * g * h0));

  World world = makeColumnWorld(scene, packing, dt.dt_s, g, /*walls_up=*/false);
  GuardLimits limits = columnGuardLimits(packing, dt.bound_s);
  world.prepare();
  limits.energy_ceiling_J = energyCeiling(world, 0.01);
  const GrainStore& gs = world.grains();
  double mass = 0, solid_area = 0;
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) mass += gs.mass_kg[i];
  for (std::size_t s = 0; s < gs.shapeCount(); ++s)
    solid_area += kPi * gs.shape_radius_m[s] * gs.shape_radius_m[s] +
                  4 * gs.shape_half_length_m[s] * gs.shape_radius_m[s];
  // The initial total energy: the column starts at rest, with the elastic energy of its contacts.
  const double e0 = world.potentialEnergy_J() + world.elasticEnergy_J();
  // Grains closer than this count as connected when finding the main deposit (see deposit.hpp).
  const double cluster_gap = 0.05 * c.diameter_m;
  // PRE Eq. 2: d_eff = d sqrt(k) for N_k; a capsule of the same elongation is given the same.
  const double d_eff = c.diameter_m * std::sqrt(c.grain.lengthInDiameters());
  const bool symmetric = packing.release == Release::BothWalls;

  auto measure = [&]() {
    Sample s;
    s.h_m = topNearAxis(world, 0.0, 2 * c.diameter_m);
    s.cluster = mainCluster(world, cluster_gap);
    const Fronts f = clusterFronts(world, s.cluster);
    s.x_right_m = f.right_m;
    s.x_left_m = f.left_m;
    // Both walls removed: the column spreads to both sides; the front is the half extent.
    s.x_front_m = symmetric ? 0.5 * (f.right_m - f.left_m) : f.right_m;
    s.Ep_star = world.potentialEnergy_J() / e0;
    s.Ek_star = (world.translationalKineticEnergy_J() + world.rotationalKineticEnergy_J()) / e0;
    s.Eel_star = world.elasticEnergy_J() / e0;
    s.contacts = 0;
    s.max_overlap_over_d = 0;
    const PairList& p = world.pairs();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.overlap_m[k] > 0) {
        ++s.contacts;
        s.max_overlap_over_d = std::max(s.max_overlap_over_d, p.overlap_m[k] / c.diameter_m);
      }
    return s;
  };

  CsvWriter ts(dir + "/timeseries.csv",
               {"t_s", "tau", "h_m_m", "h_star", "dh_star", "x_front_m", "x_star", "x_front_right_m",
                "x_front_left_m", "Ep_star", "Ek_star", "Eel_star", "Edis_star", "I", "contacts", "max_overlap_over_d",
                "deposit_grains"});
  auto writeRow = [&](const Sample& s) {
    const double t = world.time_s();
    ts << t << t / t_unit << s.h_m << s.h_m / h0 << 1 - s.h_m / h0 << s.x_front_m
       << (s.x_front_m - x0) / x0 << s.x_right_m << s.x_left_m << s.Ep_star << s.Ek_star
       << s.Eel_star << 1 - s.Ep_star - s.Ek_star - s.Eel_star;
    const auto I = inertialNumber({d_eff, s.x_front_m, x0, s.h_m, h0, t, solid_area, g});
    if (I) ts << *I; else ts.empty();
    ts << s.contacts << s.max_overlap_over_d << static_cast<int>(s.cluster.size());
    ts.endRow();
  };

  std::vector<double> snapshots = run.snapshot_tau;
  std::sort(snapshots.begin(), snapshots.end());
  std::size_t next_snapshot = 0;
  std::filesystem::create_directories(dir + "/snapshots");
  auto writeSnapshot = [&](double tau_asked) {
    const std::string base =
        dir + "/snapshots/grains_" + (tau_asked < 0 ? std::string("final") : tauName(tau_asked));
    CsvWriter w(base + ".csv", {"t_s", "tau", "id", "shape", "x_m", "y_m", "angle_rad", "vx_m_s",
                                "vy_m_s", "omega_rad_s", "speed_m_s"});
    std::vector<CircleSample> circles;
    for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
      const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
      w << world.time_s() << world.time_s() / t_unit << static_cast<long long>(i) << packing.grains[i].kind.name()
        << gs.x_m[i] << gs.y_m[i] << gs.angle_rad[i] << gs.vx_m_s[i] << gs.vy_m_s[i] << gs.omega_rad_s[i] << v;
      w.endRow();
      for (int s = gs.first_shape[i]; s < gs.first_shape[i] + gs.shape_count[i]; ++s) {
        // A capsule is drawn as overlapping circles along its core, a quarter radius apart.
        const double r = gs.shape_radius_m[s], h = gs.shape_half_length_m[s];
        const int steps = h > 0 ? static_cast<int>(std::ceil(8 * h / r)) : 0;
        for (int k = 0; k <= steps; ++k) {
          const double f = steps > 0 ? 2.0 * k / steps - 1 : 0.0;
          circles.push_back({gs.shape_x_m[s] + f * gs.shape_hx_m[s], gs.shape_y_m[s] + f * gs.shape_hy_m[s], r, v});
        }
      }
    }
    w.commit();
    if (run.pictures) {
      char title[160];
      std::snprintf(title, sizeof title, "%s  tau = %.2f  (t = %.4f s)", label.c_str(),
                    world.time_s() / t_unit, world.time_s());
      // One colour scale for every picture of a run (half the free-fall speed of the column top),
      // so that they compare; faster grains saturate at red.
      plotGrains(base + ".png", circles, title, 0.5 * std::sqrt(2 * g * h0));
    }
  };

  const long long max_steps = static_cast<long long>(std::ceil(run.max_tau * t_unit / dt.dt_s));
  const long long every = std::max(1LL, std::llround(run.output_interval_tau * t_unit / dt.dt_s));
  RestDetector rest(run.rest_energy * mass * g * c.diameter_m, run.rest_duration_tau * t_unit);
  ShapeRestDetector shape_rest(run.rest_top_tolerance_d * c.diameter_m,
                               run.rest_front_tolerance_d * c.diameter_m,
                               run.rest_shape_window_tau * t_unit);
  const bool shape_criterion = run.rest_top_tolerance_d > 0 && run.rest_front_tolerance_d > 0;
  std::string end_reason = "max_tau";
  double t_rest = 0;
  Progress progress(label, 5.0, run.progress);
  const auto start = std::chrono::steady_clock::now();

  Sample last = measure();
  writeRow(last);
  while (next_snapshot < snapshots.size() && snapshots[next_snapshot] <= 0) writeSnapshot(snapshots[next_snapshot++]);
  bool at_rest = false;
  while (world.steps() < max_steps) {
    world.step();
    if (world.steps() % 500 == 0) checkWorld(world, limits);
    const double tau = world.time_s() / t_unit;
    while (next_snapshot < snapshots.size() && tau >= snapshots[next_snapshot])
      writeSnapshot(snapshots[next_snapshot++]);
    if (world.steps() % every == 0) {
      last = measure();
      writeRow(last);
      // The column cannot be at rest before its top had time to fall (tau = 1).
      if (tau > 1) {
        const bool still = rest.update(world.time_s(), translationalKineticEnergy_J(world, last.cluster));
        const bool set = shape_rest.update(world.time_s(), last.h_m, last.x_front_m);
        if (still || (shape_criterion && set)) {
          at_rest = true;
          end_reason = still ? "energy" : "shape";
          t_rest = still ? rest.since_s() : shape_rest.since_s();
          break;
        }
      }
      char extra[96];
      std::snprintf(extra, sizeof extra, "tau = %.2f, h* = %.3f, x* = %.3f, Ek* = %.2e", tau,
                    last.h_m / h0, (last.x_front_m - x0) / x0, last.Ek_star);
      progress.update(world.time_s(), max_steps * dt.dt_s, extra);
    }
  }
  checkWorld(world, limits);
  writeSnapshot(-1);  // the deposit
  if (world.steps() % every != 0) {
    last = measure();
    writeRow(last);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ts.commit();

  CollapseSummary s;
  s.grains = static_cast<int>(packing.grains.size());
  // The grain type as the PRE article names it (N_k), capsules with their elongation ("capsule5").
  s.shape = c.grain.name();
  s.spheres = c.grain.spheres();
  s.elongation = c.grain.lengthInDiameters();
  s.diameter_m = c.diameter_m;
  s.polydispersity = c.polydispersity;
  s.release = symmetric ? "both_walls" : "gate";
  s.x0_m = x0;
  s.h0_m = h0;
  s.a = h0 / x0;
  s.mu = scene.engine.world.grain.friction;
  s.e = scene.engine.world.grain.restitution;
  s.g_over_g0 = scene.engine.gravity_g0;
  s.dt_s = dt.dt_s;
  s.time_step = dt;
  s.seed = scene.engine.seed;
  s.h_inf_m = last.h_m;
  s.h_inf_over_h0 = last.h_m / h0;
  s.h_inf_over_x0 = last.h_m / x0;
  s.x_inf_m = last.x_front_m;
  s.x_star = (last.x_front_m - x0) / x0;
  s.at_rest = at_rest;
  s.end_reason = end_reason;
  s.t_rest_s = at_rest ? t_rest : world.time_s();
  s.tau_rest = s.t_rest_s / t_unit;
  s.Ep_star = last.Ep_star;
  s.Ek_star = last.Ek_star;
  s.Edis_star = 1 - last.Ep_star - last.Ek_star - last.Eel_star;
  s.deposit_grains = static_cast<int>(last.cluster.size());
  s.steps = world.steps();
  s.wall_s = wall;
  s.us_per_grain_step = 1e6 * wall / (static_cast<double>(world.steps()) * s.grains);

  CsvWriter sum(dir + "/summary.csv", summaryColumns());
  writeSummaryRow(sum, s);
  sum.commit();
  if (run.pictures) {
    char title[128];
    std::snprintf(title, sizeof title, "%s: a = %.2f, mu = %.2f, g = %.2f g0", label.c_str(), s.a, s.mu,
                  s.g_over_g0);
    plotHeightAndRunout(dir + "/height_runout.png", dir + "/timeseries.csv", title);
  }
  return s;
}

}  // namespace gc
