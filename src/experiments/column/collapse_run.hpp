// One collapse: release a packed column, measure it at every output interval, stop when the main
// deposit is at rest (or at max_tau), and write timeseries.csv, summary.csv, snapshots and pictures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "output/csv_writer.hpp"
#include "engine/time_step.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

struct CollapseSummary {
  // Inputs.
  int grains = 0;
  std::string shape;
  int spheres = 1;
  double elongation = 1;  // grain length / d: 1 circle, k for N_k, L / d for a capsule
  double diameter_m = 0, polydispersity = 0;
  std::string release;
  double x0_m = 0, h0_m = 0, a = 0;
  double mu = 0, e = 0, g_over_g0 = 0, dt_s = 0;
  std::uint64_t seed = 0;
  // Results.
  double h_inf_m = 0, h_inf_over_h0 = 0, h_inf_over_x0 = 0, x_inf_m = 0, x_star = 0;
  double t_rest_s = 0, tau_rest = 0;
  bool at_rest = false;
  std::string end_reason;  // "energy" or "shape" (the rest criterion met, deposit.hpp), or "max_tau"
  double Ep_star = 0, Ek_star = 0, Edis_star = 0;
  int deposit_grains = 0;
  double wall_s = 0;
  long long steps = 0;
  double us_per_grain_step = 0;
  TimeStep time_step;  // how dt was chosen (for the manifest)
};

/// The columns of summary.csv, in order (a contract: users' scripts select them by name).
const std::vector<std::string>& summaryColumns();
void writeSummaryRow(CsvWriter& w, const CollapseSummary& s);

/// Reads back the first row of a summary.csv written by runCollapse (the fields a study compares);
/// throws SceneError naming the file on a malformed one.
CollapseSummary readSummary(const std::string& path);

/// Runs the collapse of `packing` with the physics of `scene`, writing into out_dir (which must
/// exist). `label` names the run in progress lines.
CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& out_dir,
                            const std::string& label = "collapse");

}  // namespace gc
