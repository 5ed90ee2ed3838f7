#include "experiments/column/collapse_summary.hpp"

#include "output/csv_reader.hpp"
#include "output/version.hpp"
#include "scene/table_reader.hpp"

namespace gc {

void writeSummaryColumns(CsvWriter& w, const CollapseSummary& s) {
  w << s.grains << s.shape << s.spheres << s.elongation << s.diameter_m << s.polydispersity << s.release << s.preparation << s.x0_m
    << s.h0_m << s.a << s.mu << s.e << s.g_over_g0 << s.dt_s << static_cast<long long>(s.seed)
    << versionWithRevision()
    << s.solid_fraction << s.psi6
    << s.h_inf_m << s.h_inf_over_h0 << s.h_inf_over_x0 << s.x_inf_m << s.x_star << s.t_rest_s
    << s.tau_rest << (s.at_rest ? 1 : 0) << s.end_reason << s.Ep_star << s.Ek_star << s.Edis_star
    << s.deposit_grains << s.escaped_grains << s.escaped_mass_fraction << s.x_star_cluster << s.x_star_farthest
    << s.x_inf_thickness_m << s.x_star_thickness << s.t_end_s << s.steps << s.wall_s << s.us_per_grain_step;
}

void writeSummaryRow(CsvWriter& w, const CollapseSummary& s) {
  writeSummaryColumns(w, s);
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

}  // namespace gc
