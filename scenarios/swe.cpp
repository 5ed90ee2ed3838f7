// swe SCENE --out DIR: the shallow-water model of thesis chapter 5 for a column of height h0 and
// width x0 released at t = 0 against a back wall at x = 0 (the symmetric half of a both-walls DEM
// column). Writes DIR/profiles.csv (h and u along x at the output times), DIR/front.csv (the front
// and the top at every output) and DIR/summary.csv: one row for the scene's column and one per
// value of [swe] aspect_ratios (columns of the same area, as a DEM study at fixed N), with the
// column names of collapse's summary.csv so that `scaling` fits the model beside the DEM.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

#include "experiments/command_errors.hpp"
#include "output/csv_writer.hpp"
#include "experiments/run_directory.hpp"
#include "experiments/shallow_water/swe_scene.hpp"
#include "engine/units.hpp"

namespace {

struct Options {
  double cells_per_x0 = 100, length_m = 0, max_time_s = 10, interval_s = 0.01, front_threshold = 1e-3;
};

struct Result {
  double h0 = 0, x0 = 0, x_inf = 0, h_inf = 0, t_stop = 0;
  bool stopped = false;
  double volume_error = 0;
  int cells = 0;
};

// One column until at rest (or max_time_s); profiles.csv and front.csv go into dir when `write`.
Result runColumn(const gc::swe::Parameters& p, double h0, double x0, const Options& o, const std::string& dir,
                 bool write) {
  // Long enough for the run-out: the friction dam break travels at most 2 K h0 / mu.
  gc::swe::Grid grid;
  grid.length_m = o.length_m > 0 ? o.length_m : 3 * x0 + 4 * p.K * h0 / std::max(p.mu, 0.05);
  grid.cells = static_cast<int>(std::ceil(grid.length_m / x0 * o.cells_per_x0));
  grid.dry_depth_m = 1e-9 * h0;
  const gc::swe::Solver solver(p, grid);
  gc::swe::State s = solver.column(h0, x0);
  const double volume0 = solver.volume(s);
  const double t_unit = std::sqrt(2 * h0 / p.g_m_s2);
  auto top = [&]() {
    double m = 0;
    for (double h : s.h_m) m = std::max(m, h);
    return m;
  };
  std::unique_ptr<gc::CsvWriter> profiles, front;
  if (write) {
    profiles = std::make_unique<gc::CsvWriter>(dir + "/profiles.csv",
                                               std::vector<std::string>{"t_s", "tau", "x_m", "h_m", "u_m_s"});
    front = std::make_unique<gc::CsvWriter>(
        dir + "/front.csv",
        std::vector<std::string>{"t_s", "tau", "x_front_m", "x_star", "h_top_m", "h_star", "max_speed_m_s"});
  }
  auto record = [&]() {
    if (!write) return;
    for (int i = 0; i < solver.cells(); ++i) {
      *profiles << s.t_s << s.t_s / t_unit << solver.x(i) << s.h_m[i]
                << (s.h_m[i] > grid.dry_depth_m ? s.q_m2_s[i] / s.h_m[i] : 0.0);
      profiles->endRow();
    }
    const double xf = solver.front(s, o.front_threshold * h0);
    *front << s.t_s << s.t_s / t_unit << xf << (xf - x0) / x0 << top() << top() / h0 << solver.maxSpeed(s);
    front->endRow();
  };
  record();
  Result r;
  double next = o.interval_s;
  while (s.t_s < o.max_time_s) {
    solver.step(s, std::min(next, o.max_time_s));
    if (s.t_s >= next - 1e-15) {
      record();
      next += o.interval_s;
      if (solver.maxSpeed(s) == 0) {
        r.stopped = true;
        break;
      }
    }
  }
  r.h0 = h0;
  r.x0 = x0;
  r.x_inf = solver.front(s, o.front_threshold * h0);
  r.h_inf = top();
  r.t_stop = s.t_s;
  r.volume_error = solver.volume(s) / volume0 - 1;
  r.cells = grid.cells;
  if (r.x_inf > grid.length_m - 2 * solver.dx())
    throw std::runtime_error("the flow reached the end of the domain (" + std::to_string(grid.length_m) +
                             " m); set [swe] domain_length_m larger");
  if (write) {
    profiles->commit();
    front->commit();
  }
  std::printf("  a = %7.3f: %s at t = %.4f s, x* = %.4f, h_inf/h0 = %.4f, volume error %.1e (%d cells)\n", h0 / x0,
              r.stopped ? "at rest" : "NOT at rest (max_time_s)", r.t_stop, (r.x_inf - x0) / x0, r.h_inf / h0,
              r.volume_error, r.cells);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Shallow-water (Saint-Venant) collapse of a granular step with Coulomb friction."};
  std::string scene_file, out_dir;
  app.add_option("scene", scene_file, "scene file with a [swe] table (SI units)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder")->required();
  CLI11_PARSE(app, argc, argv);

  return gc::runReportingErrors(out_dir, [&]() {
    const gc::swe::SweScene scene = gc::swe::loadSweScene(scene_file);
    const double h0 = scene.h0_m, x0 = scene.x0_m;
    const gc::swe::Parameters& p = scene.physics;
    Options o;
    o.cells_per_x0 = scene.cells_per_x0;
    o.length_m = scene.domain_length_m;
    o.max_time_s = scene.max_time_s;
    o.interval_s = scene.output_interval_s;
    o.front_threshold = scene.front_threshold;
    const std::vector<double>& ratios = scene.aspect_ratios;
    gc::prepareOutputDirectory(out_dir);
    std::printf("swe: h0 = %g m, x0 = %g m, mu = %g, K = %g, g = %g m/s^2\n", h0, x0, p.mu, p.K, p.g_m_s2);
    std::vector<Result> results = {runColumn(p, h0, x0, o, out_dir, true)};
    for (double a : ratios)
      results.push_back(runColumn(p, std::sqrt(h0 * x0 * a), std::sqrt(h0 * x0 / a), o, out_dir, false));
    gc::CsvWriter sum(out_dir + "/summary.csv", {"shape", "a", "h0_m", "x0_m", "mu", "K", "g_over_g0", "slope_deg",
                                                 "cells", "x_inf_m", "x_star", "h_inf_m", "h_inf_over_h0",
                                                 "h_inf_over_x0", "t_rest_s", "at_rest", "volume_error"});
    for (const Result& r : results) {
      sum << "swe" << r.h0 / r.x0 << r.h0 << r.x0 << p.mu << p.K << p.g_m_s2 / gc::kG0_m_s2
          << p.slope_rad * 180 / gc::kPi << r.cells << r.x_inf << (r.x_inf - r.x0) / r.x0 << r.h_inf
          << r.h_inf / r.h0 << r.h_inf / r.x0 << r.t_stop << (r.stopped ? 1 : 0) << r.volume_error;
      sum.endRow();
    }
    sum.commit();
    gc::writeManifest(out_dir, scene_file, 0, gc::TimeStep{},
                      "model = shallow water (thesis ch. 5): HLL + MUSCL-minmod + SSP-RK2, Coulomb friction");
    std::printf("files: %s/front.csv, profiles.csv, summary.csv\n", out_dir.c_str());
  });
}
