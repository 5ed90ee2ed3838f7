#include "scaling_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "output/figures.hpp"

namespace gc::analysis {

void plotScaling(const std::string& png, const std::string& points_csv, const std::string& quantity,
                 const std::string& ylabel, double lambda, double beta) {
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset logscale xy\nset grid\n"
    << "set xlabel 'a = h0 / x0'\nset ylabel '" << ylabel << "'\nset key left top\n"
    << "plot " << gnuplotString(points_csv) << " using (column('a')):(column('" << quantity
    << "')):(column('mu')) with points pt 7 ps 1.2 lc palette title 'runs (colour: mu)'";
  if (lambda > 0) {
    char fit[160];
    std::snprintf(fit, sizeof fit, ", %.6g * x**%.6g with lines lw 2 lc rgb 'black' title 'fit %.3g a^%.3f'",
                  lambda, beta, lambda, beta);
    s << fit;
  }
  s << "\n";
  runGnuplot(png, s.str());
}

void plotTimeSeries(const std::string& png, const std::vector<RunResult>& runs,
                    const std::vector<std::string>& columns, const std::string& ylabel, bool log_y,
                    bool free_fall) {
  std::vector<const RunResult*> with;
  for (const RunResult& r : runs)
    if (!r.timeseries.empty() && with.size() < 8) with.push_back(&r);
  if (with.empty()) return;
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset grid\nset key outside right\n"
    << "set xlabel 'τ = t / √(2 h0 / g)'\nset ylabel '" << ylabel << "'\n";
  if (log_y) s << "set logscale xy\n";
  s << "plot ";
  bool first = true;
  int colour = 1;
  for (const RunResult* r : with) {
    const std::string name = r->run.empty() ? r->source : r->run;
    int dash = 1;
    for (const std::string& c : columns) {
      s << (first ? "" : ", ") << gnuplotString(r->timeseries) << " using (column('tau')):(column('" << c
        << "')) with lines lw 2 lc " << colour << " dt " << dash++ << " title " << gnuplotString(name + " " + c);
      first = false;
    }
    ++colour;
  }
  if (free_fall) s << ", x**2 with lines lw 2 dt 2 lc rgb 'red' title 'free fall τ²'";
  s << "\n";
  runGnuplot(png, s.str());
}

void plotHeightAgainstGravity(const std::string& png, const std::string& points_csv) {
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset logscale x\nset grid\n"
    << "set xlabel 'g / g0'\nset ylabel 'h∞ / h0'\n"
    << "plot " << gnuplotString(points_csv) << " using (column('g_over_g0')):(column('h_inf_over_h0')):(column('a')) "
    << "with points pt 7 ps 1.2 lc palette title 'runs (colour: a)'\n";
  runGnuplot(png, s.str());
}

}  // namespace gc::analysis
