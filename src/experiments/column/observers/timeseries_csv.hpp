// timeseries.csv: one row per sample (columns: schema::timeSeriesColumns()).
#pragma once

#include <memory>

#include "experiments/column/collapse_observer.hpp"
#include "output/csv_writer.hpp"

namespace gc {

class TimeSeriesCsv : public CollapseObserver {
 public:
  void start(const CollapseContext& c) override;
  void sample(const CollapseContext& c, const CollapseSample& s) override;
  void finish(const CollapseContext& c, const CollapseSummary& s) override;

 private:
  std::unique_ptr<CsvWriter> csv_;
};

}  // namespace gc
