#include "experiments/liggghts/code_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "experiments/column/observers/timeseries_csv.hpp"
#include "output/csv_writer.hpp"
#include "output/figures.hpp"
#include "output/output_schema.hpp"

namespace gc {

CurveGap largestCurveGap(const CodeRun& a, const CodeRun& b, double h0_m, double x0_m) {
  CurveGap gap;
  const std::vector<CollapseSample>& s = a.samples;
  if (s.size() < 2) return gap;
  std::size_t k = 0;
  for (const CollapseSample& q : b.samples) {
    if (q.t_s < s.front().t_s || q.t_s > s.back().t_s) continue;
    while (k + 2 < s.size() && s[k + 1].t_s < q.t_s) ++k;
    const double span = s[k + 1].t_s - s[k].t_s;
    const double w = span > 0 ? (q.t_s - s[k].t_s) / span : 0;
    const double h = (1 - w) * s[k].h_m + w * s[k + 1].h_m;
    const double x = (1 - w) * s[k].x_front_m + w * s[k + 1].x_front_m;
    const double dh = std::fabs(q.h_m - h) / h0_m, dx = std::fabs(q.x_front_m - x) / x0_m;
    if (dh > gap.h_star) gap = {dh, q.tau, gap.x_star, gap.tau_x};
    if (dx > gap.x_star) {
      gap.x_star = dx;
      gap.tau_x = q.tau;
    }
  }
  return gap;
}

double heightSettledTime_s(const std::vector<CollapseSample>& samples, double tolerance_m) {
  if (samples.empty()) return 0;
  const double last = samples.back().h_m;
  double t = samples.back().t_s;
  for (auto it = samples.rbegin(); it != samples.rend() && std::fabs(it->h_m - last) <= tolerance_m; ++it) t = it->t_s;
  return t;
}

const CollapseSample& sampleAt(const std::vector<CollapseSample>& samples, double t_s) {
  std::size_t k = 0;
  while (k + 1 < samples.size() && samples[k + 1].t_s <= t_s) ++k;
  return samples[k];
}

void writeComparisonTimeSeries(const std::string& path, const CodeRun& a, const CodeRun& b, double h0_m, double x0_m) {
  std::vector<std::string> columns = {"code"};
  for (const std::string& c : schema::timeSeriesColumns()) columns.push_back(c);
  CsvWriter w(path, columns);
  for (const CodeRun* run : {&a, &b})
    for (const CollapseSample& s : run->samples) {
      w << run->code;
      writeSampleColumns(w, s, h0_m, x0_m);
      w.endRow();
    }
  w.commit();
}

void writeComparisonSummary(const std::string& path, const CodeRun& a, const CodeRun& b, const CurveGap& gap,
                            double settle_tolerance_m, double t_unit_s) {
  std::vector<std::string> columns = {"code"};
  for (const std::string& c : schema::summaryColumns()) columns.push_back(c);
  for (const char* c : {"tau_h_settled", "t_common_s", "h_inf_over_h0_common", "x_star_common"}) columns.push_back(c);
  const double t_common = std::min(a.samples.back().t_s, b.samples.back().t_s);
  for (const char* c : {"max_abs_dh_star", "tau_max_dh", "max_abs_dx_star", "tau_max_dx"}) columns.push_back(c);
  CsvWriter w(path, columns);
  for (const CodeRun* run : {&a, &b}) {
    w << run->code;
    writeSummaryColumns(w, run->summary);
    w << heightSettledTime_s(run->samples, settle_tolerance_m) / t_unit_s;
    const CollapseSample& at = sampleAt(run->samples, t_common);
    const double h0 = run->summary.h0_m, x0 = run->summary.x0_m;
    w << t_common << at.h_m / h0 << (at.x_front_m - x0) / x0;
    w << gap.h_star << gap.tau_h << gap.x_star << gap.tau_x;
    w.endRow();
  }
  w.commit();
}

bool plotComparison(const std::string& png_path, const std::string& csv, const CodeRun& a, const CodeRun& b,
                    const std::string& title) {
  std::ostringstream s;
  auto curve = [&](const CodeRun& r, const char* column, const std::string& colour) {
    std::ostringstream c;
    c << gnuplotString(csv) << " using (strcol('code') eq " << gnuplotString(r.code) << " ? column('tau') : NaN):(column('"
      << column << "')) with lines lw 2 lc rgb '" << colour << "' title " << gnuplotString(r.code);
    return c.str();
  };
  s << "set datafile separator ','\nset datafile columnheaders\n"
    << "set multiplot layout 1,2 title " << gnuplotString(title) << "\n"
    << "set xlabel 'τ = t / √(2 h0 / g)'\nset grid\n"
    << "set ylabel 'h* = h_m / h0'\nset yrange [0:1.05]\n"
    << "plot " << curve(a, "h_star", viridisColour(0, 2)) << ", " << curve(b, "h_star", viridisColour(1, 2)) << "\n"
    << "set ylabel 'x* = (x_f - x0) / x0'\nset yrange [*:*]\n"
    << "plot " << curve(a, "x_star", viridisColour(0, 2)) << ", " << curve(b, "x_star", viridisColour(1, 2)) << "\n"
    << "unset multiplot\n";
  return runGnuplot(png_path, s.str());
}

}  // namespace gc
