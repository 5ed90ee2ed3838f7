// The output schema: the file names, folder layout and column names that the writers of the
// experiments and the readers of analysis/ share. A column renamed here is renamed on both sides.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gc::schema {

// Files of one collapse run (and of every run of a study, under runs/<name>/).
inline constexpr const char* kSummaryFile = "summary.csv";
inline constexpr const char* kTimeSeriesFile = "timeseries.csv";
inline constexpr const char* kPackingFile = "packing.csv";
inline constexpr const char* kSnapshotsFolder = "snapshots";
inline constexpr const char* kFinalSnapshotFile = "grains_final.csv";  // in kSnapshotsFolder: the deposit
inline constexpr const char* kParaViewFolder = "paraview";
// The name of the snapshot at tau in the file names of snapshots/ and paraview/: "tau_0.30".
inline std::string snapshotName(double tau) {
  char b[64];
  std::snprintf(b, sizeof b, "tau_%.2f", tau);
  return b;
}
/// True for the frame names a collapse writes: "tau_<d>.<dd>" (snapshotName), "step_<n>" (a
/// ParaView interval frame) and "final". A name read back from a checkpoint is one of these or the
/// checkpoint is refused: a name is joined to the run folder's path, and "../x" would leave it.
inline bool isFrameName(const std::string& name) {
  auto digits = [&](std::size_t from, std::size_t to) {
    if (from >= to) return false;
    for (std::size_t i = from; i < to; ++i)
      if (name[i] < '0' || name[i] > '9') return false;
    return true;
  };
  if (name == "final") return true;
  if (name.rfind("step_", 0) == 0) return digits(5, name.size());
  if (name.rfind("tau_", 0) == 0) {
    const std::size_t dot = name.find('.');
    return dot != std::string::npos && digits(4, dot) && dot + 3 == name.size() && digits(dot + 1, name.size());
  }
  return false;
}
inline constexpr const char* kParaViewCollection = "collapse.pvd";
// A study folder: runs/<run>/ (each a collapse run), packings/<column>.csv, summary.csv.
inline constexpr const char* kRunsFolder = "runs";
inline constexpr const char* kPackingsFolder = "packings";
inline constexpr const char* kRunColumn = "run";  // first column of a study's summary.csv

// A study with [study] packings = K > 1 prepares K packings of each column (seeds seed ... seed+K-1)
// named <column>_p1 ... <column>_pK, and its runs <column>_pP_<rest>. The column a run belongs to
// is its name without the packing token: analysis/ averages the packings of one column there.
inline std::string packingToken(int packing) { return "_p" + std::to_string(packing); }
inline std::string columnOfRun(const std::string& run) {
  for (std::size_t at = run.find("_p"); at != std::string::npos; at = run.find("_p", at + 1)) {
    std::size_t end = at + 2;
    while (end < run.size() && run[end] >= '0' && run[end] <= '9') ++end;
    if (end > at + 2 && (end == run.size() || run[end] == '_')) return run.substr(0, at) + run.substr(end);
  }
  return run;
}

/// summary.csv of a collapse, in order (a contract: users' scripts select them by name).
inline const std::vector<std::string>& summaryColumns() {
  static const std::vector<std::string> c = {
      "N", "shape", "spheres", "elongation", "d_m", "polydispersity", "release", "preparation", "x0_m", "h0_m", "a", "mu", "e",
      "g_over_g0", "dt_s", "seed", "tool_version", "solid_fraction", "psi6", "h_inf_m", "h_inf_over_h0", "h_inf_over_x0", "x_inf_m", "x_star",
      "t_rest_s", "tau_rest", "at_rest", "end_reason", "Ep_star_final", "Ek_star_final",
      "Edis_star_final", "deposit_grains", "escaped_grains", "escaped_mass_fraction", "x_star_cluster",
      "x_star_farthest", "x_inf_thickness_m", "x_star_thickness", "t_end_s", "steps", "wall_s", "us_per_grain_step"};
  return c;
}

/// timeseries.csv of a collapse, one row every output interval.
inline const std::vector<std::string>& timeSeriesColumns() {
  static const std::vector<std::string> c = {
      "t_s", "tau", "h_m_m", "h_star", "dh_star", "x_front_m", "x_star", "x_front_right_m", "x_front_left_m",
      "Ep_star", "Ek_star", "Eel_star", "Edis_star", "I", "contacts", "max_overlap_over_d", "deposit_grains",
      "escaped_grains", "escaped_mass_fraction", "moving_fraction", "x_cluster_m", "x_star_cluster",
      "x_farthest_m", "x_star_farthest", "x_thickness_m", "x_star_thickness"};
  return c;
}

/// snapshots/grains_*.csv: one row per grain.
inline const std::vector<std::string>& snapshotColumns() {
  static const std::vector<std::string> c = {"t_s", "tau", "id", "shape", "x_m", "y_m", "angle_rad",
                                             "vx_m_s", "vy_m_s", "omega_rad_s", "speed_m_s"};
  return c;
}

}  // namespace gc::schema
