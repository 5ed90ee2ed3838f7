#include "output/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "output/child_process.hpp"
#include "output/csv_reader.hpp"
#include "output/csv_writer.hpp"
#include "output/new_file.hpp"
#include "output/output_folder.hpp"

namespace gc {

std::string gnuplotString(const std::string& text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\n' || c == '\r') throw std::invalid_argument("a line break in a gnuplot string: " + text);
    s += c;
    if (c == '\'') s += '\'';
  }
  return s + "'";
}

namespace {

// The script's single-quoted strings made to work from `folder`: a path inside it becomes
// relative to it, so that a copied run folder replots as it is; a file outside it is named relative
// to it too ("../runs/NAME/timeseries.csv"). Other strings (titles, formats) are left as they are.
std::string relativeToFolder(const std::string& script, const std::string& folder) {
  namespace fs = std::filesystem;
  std::string out;
  for (std::size_t i = 0; i < script.size();) {
    if (script[i] != '\'') {
      out += script[i++];
      continue;
    }
    std::string value;  // gnuplot: '' inside single quotes is one quote
    std::size_t j = i + 1;
    for (; j < script.size(); ++j) {
      if (script[j] == '\'' && j + 1 < script.size() && script[j + 1] == '\'') {
        value += '\'';
        ++j;
      } else if (script[j] == '\'') {
        break;
      } else {
        value += script[j];
      }
    }
    const std::string prefix = folder + "/";
    std::error_code ec;
    if (value.rfind(prefix, 0) == 0 && value.size() > prefix.size()) {
      value = value.substr(prefix.size());
    } else if (!value.empty() && value.find('\n') == std::string::npos && fs::is_regular_file(value, ec)) {
      // A file elsewhere (a study's time series beside its runs): named from the folder too, so
      // that the study's tree replots wherever it is copied.
      const fs::path relative = fs::relative(fs::absolute(value, ec), fs::absolute(folder, ec), ec);
      if (!ec && !relative.empty()) value = relative.string();
    }
    out += gnuplotString(value);
    i = j + 1;
  }
  return out;
}

// Writes the script (terminal line, output to a .part file, then `script`) beside the output,
// runs gnuplot in the output's folder, and renames the output into place; the script is kept
// pointing at the final name, with paths relative to its folder.
bool drawWithGnuplot(const std::string& out_path, const std::string& terminal, const std::string& script);

// A picture is never a run's result: one that cannot be drawn (gnuplot missing or failing, a path
// too long for the system, a full disk) is a warning, and the run's CSV files, its results, are
// written all the same.
bool runGnuplotTo(const std::string& out_path, const std::string& terminal, const std::string& script) {
  try {
    return drawWithGnuplot(out_path, terminal, script);
  } catch (const std::exception& e) {
    try {
      removeOwnFile(out_path + ".part");
    } catch (const std::exception&) {
      // the folder itself cannot be reached: nothing more to clean
    }
    std::fprintf(stderr, "warning: %s was not drawn: %s\n", out_path.c_str(), e.what());
    return false;
  }
}

bool drawWithGnuplot(const std::string& out_path, const std::string& terminal, const std::string& script) {
  namespace fs = std::filesystem;
  const std::string gp = out_path.substr(0, out_path.size() - 4) + ".gp";
  const std::string folder = fs::path(out_path).parent_path().string();
  const std::string name = fs::path(out_path).filename().string();
  std::ostringstream full;
  full << terminal << "\nset output " << gnuplotString(name + ".part") << "\n"
       << (folder.empty() ? script : relativeToFolder(script, folder));
  writeFileAtomically(gp, full.str());
  // The picture's .part is made here, as a new file that follows no link; gnuplot writes into it.
  std::fclose(createNewFile(out_path + ".part"));
  const int code = runChildProcess({{"gnuplot", "./" + fs::path(gp).filename().string()}, folder, "", gp + ".log"});
  if (code != 0) {
    // No half-drawn picture is left: the .part is this call's own file.
    removeOwnFile(out_path + ".part");
    if (code == 127 || code < 0)
      std::fprintf(stderr, "warning: gnuplot could not be run to draw %s (is gnuplot-nox installed? %s.log)\n",
                   out_path.c_str(), gp.c_str());
    else
      std::fprintf(stderr, "warning: gnuplot did not draw %s from its script (%s.log says why)\n", out_path.c_str(),
                   gp.c_str());
    return false;
  }
  removeOwnFile(gp + ".log");
  renameIntoPlace(out_path + ".part", out_path);
  std::string text = full.str();
  const std::string from = gnuplotString(name + ".part");
  text.replace(text.find(from), from.size(), gnuplotString(name));
  writeFileAtomically(gp, text);
  return true;
}

}  // namespace

bool runGnuplot(const std::string& png_path, const std::string& script, int width_px, int height_px) {
  // noenhanced: run names and column names are shown as written (no _ subscripts).
  return runGnuplotTo(png_path, "set terminal pngcairo size " + std::to_string(width_px) + "," +
                                    std::to_string(height_px) + " font 'sans,12' noenhanced",
                      script);
}

bool runGnuplotAnimation(const std::string& gif_path, const std::string& script, int width_px, int height_px,
                         int delay_cs) {
  return runGnuplotTo(gif_path, "set terminal gif animate delay " + std::to_string(delay_cs) + " optimize size " +
                                    std::to_string(width_px) + "," + std::to_string(height_px) +
                                    " font 'sans,11' noenhanced",
                      script);
}

double PolygonSample::centreX_m() const {
  double sum = 0;
  for (double x : x_m) sum += x;
  return x_m.empty() ? 0 : sum / x_m.size();
}

double PolygonSample::centreY_m() const {
  double sum = 0;
  for (double y : y_m) sum += y;
  return y_m.empty() ? 0 : sum / y_m.size();
}

Beyond grainsBeyond(const GrainOutlines& grains, const FrameBox& frame) {
  Beyond b;
  std::vector<int> ids;  // a glued grain or a capsule has several circles: count each grain once
  auto note = [&](double x_m, int grain) {
    if (frame.containsX(x_m)) return;
    ids.push_back(grain);
    b.farthest_m = std::max(b.farthest_m, std::fabs(x_m));
  };
  for (const CircleSample& c : grains.circles) note(c.x_m, c.grain);
  for (const PolygonSample& p : grains.polygons) note(p.centreX_m(), p.grain);
  std::sort(ids.begin(), ids.end());
  b.grains = static_cast<int>(std::unique(ids.begin(), ids.end()) - ids.begin());
  return b;
}

namespace {

// A tick spacing of 1, 2 or 5 times a power of ten giving at most `count` intervals over `span`.
double niceStep(double span, double count) {
  const double raw = span / std::max(1.0, count);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace

// Grain pictures are drawn in mm (a column is centimetres across: "12.5" reads better than
// "0.0125"); the data stay in metres and are scaled in the plot clauses.
constexpr double kMm = 1e3;

namespace {
// viridis at tenths of its range (matplotlib's table), between which both gnuplot and
// viridisColour interpolate linearly in RGB.
constexpr unsigned kViridisTenths[11] = {0x440154, 0x482475, 0x414487, 0x355f8d, 0x2a788e, 0x21918c,
                                         0x22a884, 0x44bf70, 0x7ad151, 0xbddf26, 0xfde725};
}  // namespace

std::string viridisPalette() {
  std::string s = "set palette defined (";
  char stop[32];
  for (int k = 0; k <= 10; ++k) {
    std::snprintf(stop, sizeof stop, "%s%.1f '#%06x'", k ? ", " : "", k / 10.0, kViridisTenths[k]);
    s += stop;
  }
  return s + ")\n";
}

std::string viridisColour(std::size_t i, std::size_t n) {
  const double t = n > 1 ? 0.9 * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
  const int k = std::min(9, static_cast<int>(t * 10));
  const double f = t * 10 - k;
  unsigned rgb = 0;
  for (int shift : {16, 8, 0}) {
    const double a = (kViridisTenths[k] >> shift) & 0xff, b = (kViridisTenths[k + 1] >> shift) & 0xff;
    rgb |= static_cast<unsigned>(std::lround(a + f * (b - a))) << shift;
  }
  char out[8];
  std::snprintf(out, sizeof out, "#%06x", rgb);
  return out;
}

std::string grainPlotSetup(const FrameLayout& l, double max_speed) {
  std::ostringstream s;
  // Tick labels at least about 70 px apart, so that they never run into each other on a narrow plot.
  s << "set xtics " << niceStep(kMm * l.box.width_m(), l.plot_width_px / 70.0) << "\nset ytics "
    << niceStep(kMm * l.box.height_m(), l.plot_height_px / 60.0) << "\n";
  const double W = l.canvas_width_px, H = l.canvas_height_px;
  // The plot area in screen fractions: exactly plot_width_px x plot_height_px, so that both axes
  // have the same scale.
  s << "set lmargin at screen " << FrameLayout::kLeft_px / W << "\nset rmargin at screen "
    << (FrameLayout::kLeft_px + l.plot_width_px) / W << "\nset bmargin at screen " << FrameLayout::kBottom_px / H
    << "\nset tmargin at screen " << (FrameLayout::kBottom_px + l.plot_height_px) / H << "\n"
    << "set xrange [" << kMm * l.box.x_lo_m << ":" << kMm * l.box.x_hi_m << "]\nset yrange [" << kMm * l.box.y_lo_m
    << ":" << kMm * l.box.y_hi_m
    << "]\nset xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset xtics out nomirror\nset ytics out nomirror\n"
    << viridisPalette()
    << "set cbrange [0:" << (max_speed > 0 ? max_speed : 1e-3) << "]\nset cblabel 'speed (m/s)'\n"
    << "set colorbox user origin screen " << (FrameLayout::kLeft_px + l.plot_width_px + 25) / W << ", screen "
    << FrameLayout::kBottom_px / H << " size screen " << 18 / W << ", screen " << l.plot_height_px / H << "\n"
    << "set style fill solid 1.0 border rgb '#202020'\n";  // thin outlines: contacts and voids show
  return s.str();
}

std::string grainData(const std::vector<CircleSample>& circles, const FrameBox& box) {
  std::ostringstream s;
  for (const CircleSample& c : circles)
    if (box.containsX(c.x_m)) s << c.x_m << ' ' << c.y_m << ' ' << c.radius_m << ' ' << c.speed_m_s << '\n';
  return s.str();
}

std::string polygonData(const std::vector<PolygonSample>& polygons, const FrameBox& box) {
  std::ostringstream s;
  for (const PolygonSample& p : polygons) {
    if (p.x_m.empty() || !box.containsX(p.centreX_m())) continue;
    for (std::size_t k = 0; k <= p.x_m.size(); ++k) {
      const std::size_t j = k % p.x_m.size();
      s << p.x_m[j] << ' ' << p.y_m[j] << ' ' << p.speed_m_s << '\n';
    }
    s << '\n';
  }
  return s.str();
}

std::string grainPlotClauses(const std::string& circles, const std::string& polygons) {
  std::string s = circles + " using (1e3*$1):(1e3*$2):(1e3*$3):4 with circles lc palette lw 0.5 notitle";
  // gnuplot's filled curves coloured from the palette take no border: the outline is drawn over
  // the fill, as thin as the circles'.
  if (!polygons.empty())
    s += ", " + polygons + " using (1e3*$1):(1e3*$2):3 with filledcurves closed fc palette notitle, " + polygons +
         " using (1e3*$1):(1e3*$2) with lines lc rgb '#202020' lw 0.5 notitle";
  return s;
}

bool plotGrains(const std::string& png_path, const GrainPicture& p) {
  const FrameLayout l = frameLayout(p.frame, p.margin_m);
  std::ostringstream s;
  s << "set title " << gnuplotString(p.title) << "\n" << grainPlotSetup(l, p.max_speed_m_s);
  const Beyond beyond = grainsBeyond(p.grains, l.box);
  if (beyond.grains > 0) {
    char note[128];
    std::snprintf(note, sizeof note, "%d grain%s beyond the frame, farthest at |x| = %.3g mm", beyond.grains,
                  beyond.grains == 1 ? "" : "s", kMm * beyond.farthest_m);
    s << "set label 1 " << gnuplotString(note) << " at graph 0.99, graph 0.96 right front\n";
  }
  const std::string polygons = polygonData(p.grains.polygons, l.box);
  s << "$grains << EOD\n" << grainData(p.grains.circles, l.box) << "EOD\n";
  if (!polygons.empty()) s << "$polygons << EOD\n" << polygons << "EOD\n";
  s << "$beyond << EOD\n";
  // A mark at the frame's edge, at the height of each grain beyond it.
  auto mark = [&](double x_m, double y_m) {
    if (!l.box.containsX(x_m)) s << (x_m < l.box.x_lo_m ? l.box.x_lo_m : l.box.x_hi_m) << ' ' << y_m << '\n';
  };
  for (const CircleSample& c : p.grains.circles) mark(c.x_m, c.y_m);
  for (const PolygonSample& q : p.grains.polygons) mark(q.centreX_m(), q.centreY_m());
  s << "EOD\nplot " << grainPlotClauses("$grains", polygons.empty() ? "" : "$polygons");
  if (beyond.grains > 0) s << ", $beyond using (1e3*$1):(1e3*$2) with points pt 9 ps 0.8 lc rgb '#c00000' notitle";
  s << "\n";
  return runGnuplot(png_path, s.str(), l.canvas_width_px, l.canvas_height_px);
}

bool plotForceChains(const std::string& png_path, const GrainPicture& p, const std::vector<ContactSegment>& contacts,
                     double scale_N) {
  const FrameLayout l = frameLayout(p.frame, p.margin_m);
  double mean_N = 0;
  int n = 0;
  for (const ContactSegment& c : contacts)
    if (c.fn_N > 0) mean_N += c.fn_N, ++n;
  mean_N = scale_N > 0 ? scale_N : n > 0 ? mean_N / n : 1;
  std::ostringstream s;
  char scale[96];
  std::snprintf(scale, sizeof scale, "line width by fn, F = %.3g N", mean_N);
  s << "set title " << gnuplotString(p.title + "  |  " + std::to_string(n) + " contacts (grains and walls), " + scale)
    << "\n"
    << grainPlotSetup(l, p.max_speed_m_s) << "unset colorbox\n";
  s << "$grains << EOD\n" << grainData(p.grains.circles, l.box) << "EOD\n";
  const std::string polygons = polygonData(p.grains.polygons, l.box);
  if (!polygons.empty()) s << "$polygons << EOD\n" << polygons << "EOD\n";
  // Five classes of fn / F, each its own data block and line width.
  const double edges[] = {0, 0.5, 1, 2, 4, 1e300};
  const double widths[] = {0.4, 0.9, 1.8, 3.2, 5.0};
  for (int k = 0; k < 5; ++k) {
    s << "$chains" << k << " << EOD\n";
    for (const ContactSegment& c : contacts) {
      const double r = c.fn_N / mean_N;
      if (c.fn_N > 0 && r >= edges[k] && r < edges[k + 1] && l.box.containsX(c.ax_m))
        s << kMm * c.ax_m << ' ' << kMm * c.ay_m << ' ' << kMm * (c.bx_m - c.ax_m) << ' ' << kMm * (c.by_m - c.ay_m) << '\n';
    }
    s << "EOD\n";
  }
  s << "plot $grains using (1e3*$1):(1e3*$2):(1e3*$3) with circles lc rgb '#c8c8c8' fs solid 0.5 noborder notitle";
  if (!polygons.empty()) s << ", $polygons using (1e3*$1):(1e3*$2) with filledcurves closed fc rgb '#c8c8c8' notitle";
  for (int k = 0; k < 5; ++k) {
    char name[80];
    if (k == 0) std::snprintf(name, sizeof name, "fn < %.2g N", edges[1] * mean_N);
    else if (k == 4) std::snprintf(name, sizeof name, "fn > %.2g N", edges[4] * mean_N);
    else std::snprintf(name, sizeof name, "fn %.2g-%.2g N", edges[k] * mean_N, edges[k + 1] * mean_N);
    s << ", $chains" << k << " using 1:2:3:4 with vectors nohead lw " << widths[k] << " lc rgb '#101010' title "
      << gnuplotString(name);
  }
  s << "\n";
  return runGnuplot(png_path, s.str(), l.canvas_width_px, l.canvas_height_px);
}

// The tau from which h* stays within 0.01 of its final value (NaN when the series cannot be read):
// the h* panel ends a little after it, so that the panel shows the fall and not mostly a flat line.
double heightSettledTau(const std::string& csv) {
  try {
    io::CSVReader<2, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(csv);
    in.read_header(io::ignore_extra_column, "tau", "h_star");
    std::vector<std::pair<double, double>> series;
    double tau = 0, h = 0;
    while (in.read_row(tau, h)) series.emplace_back(tau, h);
    if (series.empty()) return std::nan("");
    const double last = series.back().second;
    double settled = series.back().first;
    for (auto it = series.rbegin(); it != series.rend() && std::fabs(it->second - last) <= 0.01; ++it)
      settled = it->first;
    return settled;
  } catch (const std::exception&) {
    return std::nan("");
  }
}

bool plotHeightAndRunout(const std::string& png_path, const std::string& csv, const std::string& title) {
  // h* is the top at the axis over the highest grain's height h0, so it starts a little below 1 (a
  // grain at the axis is rarely the highest); the label says so. The keys go under the plots, where
  // no curve runs. The h* panel ends where the top has settled (with a margin); the x* panel goes on
  // to the end, where the run-outs still move.
  const std::string data = gnuplotString(csv);
  const double settled = heightSettledTau(csv);
  char h_range[64] = "set xrange [0:*]\n";
  if (std::isfinite(settled)) std::snprintf(h_range, sizeof h_range, "set xrange [0:%.3g]\n", 1.5 * settled + 1);
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\n"
    << "set multiplot layout 1,2 title " << gnuplotString(title) << "\n"
    << "set xlabel 'τ = t / √(2 h0 / g)'\nset grid\nset key outside bottom center horizontal\nset bmargin 7\n"
    << "set ylabel 'h* = h_m / h0 (h_m the top at the axis, h0 the highest grain)'\nset yrange [0:1.05]\n" << h_range
    << "plot " << data << " using (column('tau')):(column('h_star')) with lines lw 2 lc rgb '" << viridisColour(0, 3)
    << "' title 'h*', 1 - x**2 with lines dt 2 lc rgb 'gray' title 'free fall 1 - τ²'\n"
    << "set ylabel 'x* = (x_f - x0) / x0'\nset yrange [*:*]\nset xrange [0:*]\n"
    << "plot " << data << " using (column('tau')):(column('x_star')) with lines lw 2 lc rgb '" << viridisColour(0, 3)
    << "' title 'front of the deposit', " << data << " using (column('tau')):(column('x_star_thickness')) with lines lw 2 lc rgb '"
    << viridisColour(1, 3) << "' title 'thickness below one diameter', " << data
    << " using (column('tau')):(column('x_star_cluster')) with lines lw 1 dt 2 lc rgb 'gray' "
    << "title 'main cluster (trains included)'\n"
    << "unset multiplot\n";
  return runGnuplot(png_path, s.str());
}

}  // namespace gc
