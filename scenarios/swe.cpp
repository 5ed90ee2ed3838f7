// swe SCENE --out DIR: the shallow-water model of thesis chapter 5 for a column of height h0 and
// width x0 released at t = 0 against a back wall at x = 0 (the symmetric half of a both-walls DEM
// column). Writes DIR/profiles.csv (h and u along x at the output times), DIR/front.csv (the front
// and the top at every output) and DIR/summary.csv: one row for the scene's column and one per
// value of [swe] aspect_ratios (columns of the same area, as a DEM study at fixed N), with the
// column names of collapse's summary.csv so that `scaling` fits the model beside the DEM.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

#include "experiments/command_errors.hpp"
#include "output/csv_writer.hpp"
#include "experiments/run_directory.hpp"
#include "output/output_folder.hpp"
#include "experiments/shallow_water/swe_run.hpp"
#include "scene/table_reader.hpp"
#include "experiments/shallow_water/swe_scene.hpp"
#include "engine/units.hpp"


int main(int argc, char** argv) {
  CLI::App app{"Shallow-water (Saint-Venant) collapse of a granular step with Coulomb friction."};
  std::string scene_file, out_dir;
  app.add_option("scene", scene_file, "scene file with a [swe] table (SI units)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder")->required();
  GC_PARSE(app, argc, argv);

  return gc::runReportingErrors(out_dir, [&]() {
    const gc::swe::SweScene scene = gc::swe::loadSweScene(scene_file);
    const double h0 = scene.h0_m, x0 = scene.x0_m;
    const gc::swe::Parameters& p = scene.physics;
    gc::swe::RunOptions o;
    o.cells_per_x0 = scene.cells_per_x0;
    o.length_m = scene.domain_length_m;
    o.max_time_s = scene.max_time_s;
    o.interval_s = scene.output_interval_s;
    o.front_threshold = scene.front_threshold;
    const std::vector<double>& ratios = scene.aspect_ratios;
    gc::OutputFolder folder(out_dir, "swe", gc::FolderUse::Fresh);
    std::printf("swe: h0 = %g m, x0 = %g m, mu = %g, K = %g, g = %g m/s^2\n", h0, x0, p.mu, p.K, p.g_m_s2);
    std::vector<gc::swe::RunResult> results;
    try {
      results.push_back(gc::swe::runColumn(p, h0, x0, o, out_dir, true));
      for (double a : ratios)
        results.push_back(gc::swe::runColumn(p, std::sqrt(h0 * x0 * a), std::sqrt(h0 * x0 / a), o, out_dir, false));
    } catch (const std::invalid_argument& e) {
      throw gc::SceneError(scene_file + ": " + e.what());  // a setting of the scene, named with its file
    }
    gc::CsvWriter sum(out_dir + "/summary.csv", {"shape", "a", "h0_m", "x0_m", "mu", "K", "g_over_g0", "slope_deg",
                                                 "cells", "x_inf_m", "x_star", "h_inf_m", "h_inf_over_h0",
                                                 "h_inf_over_x0", "t_rest_s", "at_rest", "volume_error"});
    for (const gc::swe::RunResult& r : results) {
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
