// The summary of one collapse: its inputs and results, one row of summary.csv.
#pragma once

#include <cstdint>
#include <string>

#include "engine/time_step.hpp"
#include "output/csv_writer.hpp"

namespace gc {

struct CollapseSummary {
  // Inputs.
  int grains = 0;
  std::string shape;
  int spheres = 1;
  double elongation = 1;  // grain length / d: 1 circle, k for N_k, L / d for a capsule
  double diameter_m = 0, polydispersity = 0;
  std::string release;
  // How the column was made: "lattice" or "random" (the scene's [column] preparation, also for a
  // study's runs, whose packings the study prepared so), or "file" (a packing the user gave).
  std::string preparation;
  double x0_m = 0, h0_m = 0, a = 0;
  double mu = 0, e = 0, g_over_g0 = 0, dt_s = 0;
  std::uint64_t seed = 0;
  // The column released (packing_structure.hpp): solid fraction and bond-orientational order psi_6.
  double solid_fraction = 0, psi6 = 0;
  // Results.
  double h_inf_m = 0, h_inf_over_h0 = 0, h_inf_over_x0 = 0, x_inf_m = 0, x_star = 0;
  double t_rest_s = 0, tau_rest = 0;
  bool at_rest = false;
  std::string end_reason;  // "deposit" (the deposit at rest, rest_test.hpp) or "max_tau"
  double Ep_star = 0, Ek_star = 0, Edis_star = 0;
  int deposit_grains = 0, escaped_grains = 0;
  double escaped_mass_fraction = 0;
  double x_star_cluster = 0, x_star_farthest = 0;  // x* of the main cluster's and of the farthest grain's front
  // The run-out where the deposit's continuous thickness falls below one diameter (the field's
  // definition, surface_profile.hpp: thicknessFront), and its x*.
  double x_inf_thickness_m = 0, x_star_thickness = 0;
  double t_end_s = 0;      // when the run stopped: t_rest_s + the rest window, or max_tau
  double wall_s = 0;
  long long steps = 0;
  double us_per_grain_step = 0;
  TimeStep time_step;  // how dt was chosen (for the manifest)
};

/// The columns of schema::summaryColumns(), appended to the writer's current row.
void writeSummaryColumns(CsvWriter& w, const CollapseSummary& s);

/// One row of summary.csv (its columns: schema::summaryColumns()).
void writeSummaryRow(CsvWriter& w, const CollapseSummary& s);

/// Reads back the first row of a summary.csv written by runCollapse (the fields a study compares);
/// throws SceneError naming the file on a malformed one.
CollapseSummary readSummary(const std::string& path);

}  // namespace gc
