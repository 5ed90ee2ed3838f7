#include "experiments/column/observers/summary_files.hpp"

#include <cstdio>

#include "output/csv_writer.hpp"
#include "output/figures.hpp"
#include "output/output_schema.hpp"

namespace gc {

void SummaryFiles::finish(const CollapseContext& c, const CollapseSummary& s) {
  CsvWriter sum(c.dir + "/" + schema::kSummaryFile, schema::summaryColumns());
  writeSummaryRow(sum, s);
  sum.commit();
  if (!pictures_) return;
  char title[128];
  std::snprintf(title, sizeof title, "%s: a = %.2f, mu = %.2f, g = %.2f g0", c.label.c_str(), s.a, s.mu, s.g_over_g0);
  plotHeightAndRunout(c.dir + "/height_runout.png", c.dir + "/" + schema::kTimeSeriesFile, title);
}

}  // namespace gc
