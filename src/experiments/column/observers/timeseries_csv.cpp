#include "experiments/column/observers/timeseries_csv.hpp"

#include "output/output_schema.hpp"

namespace gc {

void TimeSeriesCsv::start(const CollapseContext& c) {
  csv_ = std::make_unique<CsvWriter>(c.dir + "/" + schema::kTimeSeriesFile, schema::timeSeriesColumns());
}

void writeSampleColumns(CsvWriter& w, const CollapseSample& s, double h0_m, double x0_m) {
  auto star = [&](double x_m) { return (x_m - x0_m) / x0_m; };
  w << s.t_s << s.tau << s.h_m << s.h_m / h0_m << 1 - s.h_m / h0_m << s.x_front_m << star(s.x_front_m) << s.x_right_m
    << s.x_left_m << s.Ep_star << s.Ek_star << s.Eel_star << s.Edis_star();
  if (s.I) {
    w << *s.I;
  } else {
    w.empty();
  }
  w << s.contacts << s.max_overlap_over_d << s.deposit_grains << s.escaped_grains << s.escaped_mass_fraction
    << s.moving_fraction << s.x_cluster_m << star(s.x_cluster_m) << s.x_farthest_m << star(s.x_farthest_m)
    << s.x_thickness_m << star(s.x_thickness_m);
}

void TimeSeriesCsv::sample(const CollapseContext& c, const CollapseSample& s) {
  writeSampleColumns(*csv_, s, c.h0_m, c.x0_m);
  csv_->endRow();
}

void TimeSeriesCsv::finish(const CollapseContext&, const CollapseSummary&) { csv_->commit(); }

// The rows written so far stay in timeseries.csv.part; a resumed run cuts what came after the
// checkpoint (rows of steps it will compute again) and appends from there.
void TimeSeriesCsv::save(StateWriter& w) {
  w.tag("timeseries.csv");
  w.put<long long>(csv_->bytesWritten());
}

void TimeSeriesCsv::resume(const CollapseContext& c, StateReader& r) {
  r.expectTag("timeseries.csv");
  const long long bytes = r.get<long long>();
  csv_ = std::make_unique<CsvWriter>(c.dir + "/" + schema::kTimeSeriesFile, schema::timeSeriesColumns(), bytes);
}

}  // namespace gc
