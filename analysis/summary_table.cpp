#include "summary_table.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "csv_columns.hpp"
#include "output/output_schema.hpp"

namespace gc::analysis {

std::vector<RunResult> readSummaries(const std::vector<std::string>& files) {
  namespace fs = std::filesystem;
  std::vector<RunResult> out;
  const std::array<std::string, 12> names = {"a", "h_inf_over_h0", "h_inf_over_x0", "x_star", "mu", "g_over_g0",
                                            "shape", "run", "at_rest", "x_star_cluster", "d_m", "x_star_thickness"};
  // h_inf/h0 and h_inf/x0 derive from each other through a = h0 / x0: one of them is enough.
  const std::array<bool, 12> required = {true, false, false, true, true, true, true, false, false, false, false, false};
  fs::path last_path;
  bool last_exists = false;
  std::string last_final;
  for (const std::string& file : files) {
    const fs::path dir = fs::path(file).parent_path();
    int derived = 0;
    std::string derived_name;
    for (const auto& row : readColumns<12>(file, names, required)) {
      RunResult r;
      r.source = file;
      r.line = row.line;
      auto num = [&](int i) { return toNumber(row.fields[i], file, row.line, names[i]); };
      // A value outside what a collapse can give is a damaged or hand-edited row: refused, naming
      // the file, the line, the column and the range, before any fit takes it.
      auto inRange = [&](int i, double v, double lo, double hi, bool lo_open, const char* what) {
        if (std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi) return v;
        char range[96];
        std::snprintf(range, sizeof range, "%s%g, %g]", lo_open ? "(" : "[", lo, hi);
        throw CsvError(file + ", line " + std::to_string(row.line) + ", column '" + names[i] + "': " + row.fields[i] +
                       " is outside " + range + " (" + what + ")");
      };
      r.a = inRange(0, num(0), 0, 1e4, true, "an aspect ratio");
      if (row.fields[1].empty() && row.fields[2].empty())
        throw CsvError(file + ", line " + std::to_string(row.line) +
                       ": neither h_inf_over_h0 nor h_inf_over_x0 is given (one of them derives the other)");
      if (row.fields[1].empty()) {
        r.h_inf_over_x0 = num(2);
        r.h_inf_over_h0 = r.h_inf_over_x0 / r.a;
        ++derived, derived_name = "h_inf_over_h0 = h_inf_over_x0 / a";
      } else if (row.fields[2].empty()) {
        r.h_inf_over_h0 = num(1);
        r.h_inf_over_x0 = r.h_inf_over_h0 * r.a;
        ++derived, derived_name = "h_inf_over_x0 = h_inf_over_h0 * a";
      } else {
        r.h_inf_over_h0 = num(1);
        r.h_inf_over_x0 = num(2);
      }
      // h_inf stands at most a little above h0 (a grain lifted by the release); x* >= -1 (x_inf >= 0).
      // A run stopped at max_tau may have next to no deposit yet (h_inf = 0, x* < 0: a frictionless
      // column's few grains at rest): such a row is read, and left out of the fits as not at rest.
      inRange(1, r.h_inf_over_h0, 0, 10, false, "h_inf / h0 of a deposit");
      inRange(2, r.h_inf_over_x0, 0, 1e5, false, "h_inf / x0 of a deposit");
      r.x_star = inRange(3, num(3), -1, 1e6, false, "x* = (x_inf - x0) / x0");
      r.x_inf_over_x0 = 1 + r.x_star;
      r.mu = inRange(4, num(4), 0, 100, false, "a friction coefficient");
      r.g_over_g0 = inRange(5, num(5), 0, 1000, true, "gravity over g0");
      r.shape = row.fields[6];
      r.run = row.fields[7];
      r.at_rest = row.fields[8].empty() || num(8) != 0;
      if (!row.fields[9].empty()) r.x_star_cluster = num(9);
      if (!row.fields[10].empty()) r.d_m = num(10);
      if (!row.fields[11].empty()) {
        r.x_star_thickness = num(11);
        r.x_inf_thickness_over_x0 = 1 + r.x_star_thickness;
      }
      // gravity_study: runs/<run>/timeseries.csv beside the summary; collapse: timeseries.csv.
      const fs::path run_dir = r.run.empty() ? dir : dir / schema::kRunsFolder / r.run;
      const fs::path ts = run_dir / schema::kTimeSeriesFile;
      // One look-up per distinct path: a collapse summary's rows share one.
      if (ts != last_path) {
        last_path = ts, last_exists = fs::exists(ts);
        const fs::path fin = run_dir / schema::kSnapshotsFolder / schema::kFinalSnapshotFile;
        last_final = fs::exists(fin) ? fin.string() : "";
      }
      if (last_exists) r.timeseries = ts.string();
      r.final_grains = last_final;
      out.push_back(r);
    }
    if (derived > 0) std::fprintf(stderr, "note: %s: derived %s for %d rows\n", file.c_str(), derived_name.c_str(), derived);
  }
  return out;
}

}  // namespace gc::analysis
