#include "scaling_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "output/figures.hpp"

namespace gc::analysis {

namespace {

std::string colourScale(const StudyAxes& axes) {
  std::ostringstream s;
  s << viridisPalette() << "set cblabel '" << axes.colour_label << "'\n";
  if (axes.log_colour)
    s << "set logscale cb\nset cbtics ('0.1' 0.1, '0.2' 0.2, '0.5' 0.5, '1' 1, '2' 2, '5' 5, '10' 10, '20' 20, "
         "'50' 50)\n";
  return s.str();
}

std::string fixedTitle(const StudyAxes& axes, const std::string& what) {
  return gnuplotString(axes.fixed.empty() ? what : what + "   (" + axes.fixed + ")");
}

// A quantity's symbol for a key, not its CSV column's name.
std::string symbol(const std::string& column) {
  static const std::pair<const char*, const char*> kSymbols[] = {
      {"Ep_star", "E_p*"}, {"Ek_star", "E_k*"}, {"Eel_star", "E_el*"}, {"Edis_star", "E_dis*"},
      {"h_star", "h*"},    {"dh_star", "Δh*"},  {"x_star", "x*"},      {"I", "I"}};
  for (const auto& [c, sym] : kSymbols)
    if (column == c) return sym;
  return column;
}

// Tics at 1, 1.5, 2, 3, 5 and 7 of every decade from 1e-3 to 1e3, for log axes whose range is the
// data's (it may hold no whole decade).
std::string logTics() {
  std::string s;
  char tic[32];
  for (double decade = 1e-3; decade < 2e3; decade *= 10)
    for (double m : {1.0, 1.5, 2.0, 3.0, 5.0, 7.0}) {
      std::snprintf(tic, sizeof tic, "%s%g", s.empty() ? "" : ", ", m * decade);
      s += tic;
    }
  return s;
}

// Keys beside the data, not over it.
constexpr const char* kKeyOutside = "set key outside right top box\n";

}  // namespace

void plotScaling(const std::string& png, const std::string& points_csv, const std::string& quantity,
                 const std::string& ylabel, const StudyAxes& axes, const ScalingLines& lines) {
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset logscale xy\nset grid\n"
    << "set title " << fixedTitle(axes, ylabel + " against a") << "\n"
    << "set xlabel 'a = h0 / x0'\nset ylabel '" << ylabel << "'\n" << kKeyOutside
    // A margin round the points (8% of the plot each side), so that none sits on the frame; the
    // range then may hold no whole decade, so the axes are labelled within decades too.
    << "set autoscale fix\nset offsets graph 0.08, graph 0.08, graph 0.08, graph 0.08\n"
    << "set xtics (" << logTics() << ")\nset ytics (" << logTics() << ")\n";
  if (lines.of_shape.size() > 1) {
    // A shape study: one colour, one key entry and one fit per shape.
    const std::size_t n = lines.of_shape.size();
    s << "unset colorbox\nplot ";
    for (std::size_t i = 0; i < n; ++i) {
      const ScalingLines::OfShape& l = lines.of_shape[i];
      const std::string colour = viridisColour(i, n);
      s << (i ? ", " : "") << gnuplotString(points_csv) << " using (column('a')):(strcol('shape') eq "
        << gnuplotString(l.shape) << " ? column('" << quantity << "') : NaN) with points pt 7 ps 1.3 lc rgb '"
        << colour << "' title " << gnuplotString(l.shape);
      if (l.lambda > 0) {
        char fit[200];
        std::snprintf(fit, sizeof fit, ", %.6g * x**%.6g with lines lw 2 lc rgb '%s' title ", l.lambda, l.beta,
                      colour.c_str());
        char key[120];
        std::snprintf(key, sizeof key, "%s fit: %.3g a^%+.3f", l.shape.c_str(), l.lambda, l.beta);
        s << fit << gnuplotString(key);
      }
    }
    s << "\n";
    runGnuplot(png, s.str());
    return;
  }
  if (axes.colour_values.empty()) {
    s << colourScale(axes) << "plot " << gnuplotString(points_csv) << " using (column('a')):(column('" << quantity
      << "')):(column('" << axes.colour_column << "')) with points pt 7 ps 1.3 lc palette title 'runs (colour: "
      << axes.colour_label << ")'";
  } else {
    // A few values: one colour and one key entry each (viridis samples), no colour bar.
    const std::size_t n = axes.colour_values.size();
    s << "unset colorbox\nplot ";
    for (std::size_t i = 0; i < n; ++i) {
      const double v = axes.colour_values[i];
      char clause[320];
      std::snprintf(clause, sizeof clause,
                    " using (column('a')):(abs(column('%s') - %.10g) <= 1e-9 * abs(%.10g) ? column('%s') : NaN) "
                    "with points pt 7 ps 1.3 lc rgb '%s' title '%s = %g'",
                    axes.colour_column.c_str(), v, v, quantity.c_str(), viridisColour(i, n).c_str(), axes.colour_label.c_str(), v);
      s << (i ? ", " : "") << gnuplotString(points_csv) << clause;
    }
    // Each value's own fit in its colour, one key entry for them all.
    bool any = false;
    for (std::size_t i = 0; i < n && i < lines.of_colour_lambda.size(); ++i) {
      if (!(lines.of_colour_lambda[i] > 0)) continue;
      char fit[200];
      std::snprintf(fit, sizeof fit, ", %.6g * x**%.6g with lines lw 1.2 lc rgb '%s' notitle", lines.of_colour_lambda[i],
                    lines.of_colour_beta[i], viridisColour(i, n).c_str());
      s << fit;
      any = true;
    }
    if (any) s << ", NaN with lines lw 1.2 lc rgb 'gray50' title " << gnuplotString("fit at each " + axes.colour_label);
  }
  char line[200];
  if (lines.lambda > 0) {
    const bool several = !lines.of_colour_lambda.empty();
    std::snprintf(line, sizeof line, ", %.6g * x**%.6g with lines lw 2.5 lc rgb 'black' title '%s: %.3g a^%+.3f'",
                  lines.lambda, lines.beta, several ? "fit over all" : "fit", lines.lambda, lines.beta);
    s << line;
  }
  if (lines.published_lambda > 0) {
    std::snprintf(line, sizeof line, ", %.6g * x**%.6g with lines lw 2 dt 2 lc rgb '#804000' title ",
                  lines.published_lambda, lines.published_beta);
    char key[160];
    std::snprintf(key, sizeof key, "%s: %.3g a^%+.3f", lines.published_source.c_str(), lines.published_lambda,
                  lines.published_beta);
    s << line << gnuplotString(key);
  }
  s << "\n";
  runGnuplot(png, s.str());
}

std::string timeSeriesScript(const std::vector<RunResult>& runs, const std::vector<std::string>& columns,
                             const std::string& ylabel, bool log_y, bool free_fall, double end_tau) {
  std::vector<const RunResult*> with;
  for (const RunResult& r : runs)
    if (!r.timeseries.empty()) with.push_back(&r);
  if (with.empty()) return "";
  const StudyAxes axes = studyAxes(runs);
  // Several shapes: one colour per shape (named in the key), else the palette of what varies.
  auto shapeColour = [&](const std::string& shape) {
    const auto it = std::find(axes.shapes.begin(), axes.shapes.end(), shape);
    return viridisColour(static_cast<std::size_t>(it - axes.shapes.begin()), axes.shapes.size());
  };
  const bool by_shape = !axes.shapes.empty();
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset grid\n" << kKeyOutside
    << "set title " << fixedTitle(axes, ylabel + ", " + std::to_string(with.size()) + (with.size() == 1 ? " run" : " runs")) << "\n"
    << (by_shape ? "unset colorbox\n" : colourScale(axes)) << "set xlabel 'τ = t / √(2 h0 / g)'\nset ylabel '" << ylabel
    << "'\n";
  if (log_y) s << "set logscale xy\nset format x '%g'\nset format y '%g'\n";
  if (free_fall) s << "set yrange [*:2]\n";  // dh* ends below 1; the free fall tau^2 goes on
  if (std::isfinite(end_tau)) {
    char note[200];
    std::snprintf(note, sizeof note, "time axis cut at τ = %.3g, where E_k* of the slowest run has fallen to 1%% of its peak",
                  end_tau);
    s << "set xrange [" << (log_y ? "*" : "0") << ":" << end_tau << "]\nset label 1 " << gnuplotString(note)
      << " at screen 0.01, screen 0.02 font ',9'\n";
  }
  if (columns.size() == 1 && !free_fall && !by_shape) s << "unset key\n";  // the colour bar says which run
  // The colour range is set from the runs so that the colour bar shows even for one run.
  double lo = 1e300, hi = -1e300;
  for (const RunResult* r : with) lo = std::min(lo, colourValue(axes, *r)), hi = std::max(hi, colourValue(axes, *r));
  // One value (one run, or runs that share it): a range around it, which a log colour scale needs.
  if (!by_shape && hi <= lo) {
    lo = axes.log_colour ? lo / 1.5 : lo - 0.5 * std::max(1.0, std::fabs(lo));
    hi = axes.log_colour ? hi * 1.5 : hi + 0.5 * std::max(1.0, std::fabs(hi));
  }
  if (hi > lo && !by_shape) s << "set cbrange [" << lo << ":" << hi << "]\n";
  s << "plot ";
  bool first = true;
  for (const RunResult* r : with) {
    int dash = 1;
    for (const std::string& c : columns) {
      s << (first ? "" : ", ") << gnuplotString(r->timeseries) << " using (column('tau')):(column('" << c
        << "')) with lines lw 1.5 dt " << dash++;
      if (by_shape) s << " lc rgb '" << shapeColour(r->shape) << "' notitle";
      else s << " lc palette cb " << colourValue(axes, *r) << " notitle";
      first = false;
    }
  }
  // One key entry per quantity (its dash), and per shape when they differ; none per run.
  if (columns.size() > 1) {
    int dash = 1;
    for (const std::string& c : columns)
      s << ", NaN with lines lw 2 dt " << dash++ << " lc rgb 'black' title " << gnuplotString(symbol(c));
  }
  for (const std::string& shape : axes.shapes)
    s << ", NaN with lines lw 3 lc rgb '" << shapeColour(shape) << "' title " << gnuplotString(shape);
  if (free_fall) s << ", x**2 with lines lw 2 dt 2 lc rgb 'red' title 'free fall τ²'";
  s << "\n";
  return s.str();
}

void plotTimeSeries(const std::string& png, const std::vector<RunResult>& runs,
                    const std::vector<std::string>& columns, const std::string& ylabel, bool log_y,
                    bool free_fall, double end_tau) {
  const std::string script = timeSeriesScript(runs, columns, ylabel, log_y, free_fall, end_tau);
  if (!script.empty()) runGnuplot(png, script);
}

void plotHeightAgainstGravity(const std::string& png, const std::string& points_csv, const std::vector<RunResult>& runs,
                              const LawAtMu& published) {
  if (runs.empty()) return;
  // The columns: runs whose a lie within 3% of the smallest a of their group (one packing
  // collapsed at several g keeps its a; packings of one target a scatter by about 1%).
  std::vector<double> as;
  for (const RunResult& r : runs) as.push_back(r.a);
  std::sort(as.begin(), as.end());
  std::vector<std::pair<double, double>> columns;  // [lo, hi] of each column's a
  for (double a : as)
    if (columns.empty() || a > 1.03 * columns.back().first) columns.push_back({a, a});
    else columns.back().second = a;
  double mu_lo = runs.front().mu, mu_hi = mu_lo;
  for (const RunResult& r : runs) mu_lo = std::min(mu_lo, r.mu), mu_hi = std::max(mu_hi, r.mu);
  char held[120];
  if (mu_hi - mu_lo <= 1e-9 * mu_hi) std::snprintf(held, sizeof held, "μ = %g", mu_lo);
  else std::snprintf(held, sizeof held, "every μ from %g to %g", mu_lo, mu_hi);
  std::ostringstream s, plot;
  s << "set datafile separator ','\nset datafile columnheaders\nset logscale x\nset grid\n"
    << "set title " << gnuplotString(std::string("h∞ / h0 against g, one colour per column (") + held +
                                     "; the gravity article, Fig. 6)")
    << "\nset xlabel 'g / g0'\nset ylabel 'h∞ / h0'\n" << kKeyOutside
    // A margin round the points, so that none sits on the frame.
    << "set autoscale fix\nset offsets graph 0.06, graph 0.06, graph 0.08, graph 0.08\n"
    << "set xtics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100)\n";
  const bool law = published.lambda > 0;
  if (columns.size() > 12) {
    s << "set cblabel 'a = h0 / x0'\n" << viridisPalette();
    plot << gnuplotString(points_csv)
         << " using (column('g_over_g0')):(column('h_inf_over_h0')):(column('a')) with points pt 7 ps 1.2 lc palette "
            "notitle";
  } else {
    s << "unset colorbox\n";
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto [lo, hi] = columns[i];
      const double a = 0.5 * (lo + hi);
      const std::string colour = viridisColour(i, columns.size());
      char clause[400];
      std::snprintf(clause, sizeof clause,
                    " using (column('a') >= %.10g && column('a') <= %.10g ? column('g_over_g0') : NaN):"
                    "(column('h_inf_over_h0')) with points pt 7 ps 1.3 lc rgb '%s' title 'a = %.3g'",
                    lo * (1 - 1e-9), hi * (1 + 1e-9), colour.c_str(), a);  // bounds that printing cannot round past
      plot << (i ? ", " : "") << gnuplotString(points_csv) << clause;
      if (law) {
        // The article's law at the column's a: a horizontal line across the plot.
        char line[240];
        std::snprintf(line, sizeof line, ", %.10g with lines lw 1.5 dt 2 lc rgb '%s' notitle",
                      published.lambda * std::pow(a, published.beta), colour.c_str());
        plot << line;
      }
    }
  }
  if (law) {
    char key[200];
    std::snprintf(key, sizeof key, "%s (every g): %.3g a^%+.3f", published.source.c_str(), published.lambda,
                  published.beta);
    plot << ", NaN with lines lw 1.5 dt 2 lc rgb 'black' title " << gnuplotString(key);
  }
  s << "plot " << plot.str() << "\n";
  runGnuplot(png, s.str());
}

void plotBetaOfMu(const std::string& png, const std::string& laws_at_mu_csv, bool cells, const LineInMu& fit,
                  const LineInMu& published) {
  StudyAxes axes;
  axes.colour_label = "g / g0";
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\nset grid\n" << kKeyOutside
    << (cells ? colourScale(axes) : "") << "set xlabel 'μ'\nset ylabel 'β of h∞ / h0 = λ a^β (bars: ± 1 standard error)'\n"
    << "set title " << gnuplotString(cells ? "β(μ): each (μ, g) cell, and each μ over every g" : "β(μ)") << "\n"
    << "set offsets 0.03, 0.03, 0, 0\nplot ";
  // Column 2 is a cell's g, or "all" for a mu's power law over every g; the cells are drawn a
  // little apart in mu so that their error bars do not hide each other.
  if (cells)
    s << gnuplotString(laws_at_mu_csv)
      << " using (stringcolumn(2) eq 'all' ? NaN : $1 + 0.004 * log10($2)):4:5:2 with yerrorbars pt 7 ps 1 lc palette "
         "title 'one g (colour)', ";
  s << gnuplotString(laws_at_mu_csv) << " using (stringcolumn(2) eq 'all' ? $1 : NaN):4:5 with yerrorbars pt 5 ps 1.5 "
    << "lc rgb 'black' title '" << (cells ? "every g" : "each μ") << "'";
  char line[240];
  for (const auto& [l, style] : {std::pair{&fit, "lw 2 lc rgb 'black'"}, std::pair{&published, "lw 2 dt 2 lc rgb '#804000'"}})
    if (!l->name.empty()) {
      std::snprintf(line, sizeof line, ", %.6g * x + %.6g with lines %s title ", l->slope, l->intercept, style);
      char key[160];
      std::snprintf(key, sizeof key, "%s: %.3f μ %+.3f", l->name.c_str(), l->slope, l->intercept);
      s << line << gnuplotString(key);
    }
  s << "\n";
  runGnuplot(png, s.str());
}

}  // namespace gc::analysis
