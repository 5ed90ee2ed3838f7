// timeseries.csv: one row per sample (columns: schema::timeSeriesColumns()).
#pragma once

#include <memory>

#include "experiments/column/collapse_observer.hpp"
#include "output/csv_writer.hpp"

namespace gc {

/// The columns of schema::timeSeriesColumns() of one sample of a column of height h0 and half
/// width x0, appended to the writer's current row (the row is the caller's to end).
void writeSampleColumns(CsvWriter& w, const CollapseSample& s, double h0_m, double x0_m);

class TimeSeriesCsv : public CollapseObserver {
 public:
  void start(const CollapseContext& c) override;
  void sample(const CollapseContext& c, const CollapseSample& s) override;
  void finish(const CollapseContext& c, const CollapseSummary& s) override;
  void save(StateWriter& w) override;
  void resume(const CollapseContext& c, StateReader& r) override;

 private:
  std::unique_ptr<CsvWriter> csv_;
};

}  // namespace gc
