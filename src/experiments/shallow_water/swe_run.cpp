#include "experiments/shallow_water/swe_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "experiments/dimensionless_time.hpp"
#include "output/csv_writer.hpp"

namespace gc::swe {

RunResult runColumn(const Parameters& p, double h0, double x0, const RunOptions& o, const std::string& dir,
                    bool write) {
  // Long enough for the run-out: the friction dam break travels at most 2 K h0 / mu.
  Grid grid;
  grid.length_m = o.length_m > 0 ? o.length_m : 3 * x0 + 4 * p.K * h0 / std::max(p.mu, 0.05);
  // Counted as a double first: a very thin column (a = 1e12) has more cells than an int holds.
  const double cells = std::ceil(grid.length_m / x0 * o.cells_per_x0);
  if (!(cells <= kMaxProfileRows)) {
    std::ostringstream s;
    s << "the column of h0 = " << h0 << " m, x0 = " << x0 << " m (a = " << h0 / x0 << ") needs " << cells
      << " cells of x0 / " << o.cells_per_x0 << " over its " << grid.length_m
      << " m domain, above the 1e7 allowed: lower [swe] cells_per_x0 or the aspect ratio";
    throw std::invalid_argument(s.str());
  }
  grid.cells = static_cast<int>(cells);
  grid.dry_depth_m = 1e-9 * h0;
  const double outputs = std::ceil(o.max_time_s / o.interval_s) + 1;
  // Also without writing: the output times are the loop's stops, and 1e-300 s would never advance.
  if (!(outputs * grid.cells <= kMaxProfileRows)) {
    std::ostringstream s;
    s << "[swe] output_interval_s = " << o.interval_s << " s over max_time_s = " << o.max_time_s << " s on "
      << grid.cells << " cells would write " << outputs * grid.cells
      << " rows to profiles.csv, above the 1e7 allowed: raise output_interval_s or lower cells_per_x0";
    throw std::invalid_argument(s.str());
  }
  const Solver solver(p, grid);
  State s = solver.column(h0, x0);
  const double volume0 = solver.volume(s);
  const double t_unit = tauUnit_s(h0, p.g_m_s2);
  auto top = [&]() {
    double m = 0;
    for (double h : s.h_m) m = std::max(m, h);
    return m;
  };
  std::unique_ptr<CsvWriter> profiles, front;
  if (write) {
    profiles = std::make_unique<CsvWriter>(dir + "/profiles.csv",
                                               std::vector<std::string>{"t_s", "tau", "x_m", "h_m", "u_m_s"});
    front = std::make_unique<CsvWriter>(
        dir + "/front.csv",
        std::vector<std::string>{"t_s", "tau", "x_front_m", "x_star", "h_top_m", "h_star", "max_speed_m_s"});
  }
  auto record = [&]() {
    if (!write) return;
    for (int i = 0; i < solver.cells(); ++i) {
      *profiles << s.t_s << s.t_s / t_unit << solver.x(i) << s.h_m[i]
                << (s.h_m[i] > grid.dry_depth_m ? s.q_m2_s[i] / s.h_m[i] : 0.0);
      profiles->endRow();
    }
    const double xf = solver.front(s, o.front_threshold * h0);
    *front << s.t_s << s.t_s / t_unit << xf << (xf - x0) / x0 << top() << top() / h0 << solver.maxSpeed(s);
    front->endRow();
  };
  record();
  RunResult r;
  double next = o.interval_s;
  while (s.t_s < o.max_time_s) {
    solver.step(s, std::min(next, o.max_time_s));
    if (s.t_s >= next - 1e-15) {
      record();
      next += o.interval_s;
      if (solver.maxSpeed(s) == 0) {
        r.stopped = true;
        break;
      }
    }
  }
  r.h0 = h0;
  r.x0 = x0;
  r.x_inf = solver.front(s, o.front_threshold * h0);
  r.h_inf = top();
  r.t_stop = s.t_s;
  r.volume_error = solver.volume(s) / volume0 - 1;
  r.cells = grid.cells;
  // Mass leaves only through the open end: a flow that loses any has left the domain, whatever
  // the front says (on a slope steeper than the friction all of it leaves).
  if (std::fabs(r.volume_error) > 1e-9)
    throw std::runtime_error("the flow left the domain (" + std::to_string(grid.length_m) + " m): its volume changed by " +
                             std::to_string(100 * r.volume_error) +
                             "%; on a slope steeper than the friction angle nothing stops, otherwise set [swe] "
                             "domain_length_m larger");
  if (r.x_inf > grid.length_m - 2 * solver.dx())
    throw std::runtime_error("the flow reached the end of the domain (" + std::to_string(grid.length_m) +
                             " m); set [swe] domain_length_m larger");
  if (write) {
    profiles->commit();
    front->commit();
  }
  std::printf("  a = %7.3f: %s at t = %.4f s, x* = %.4f, h_inf/h0 = %.4f, volume error %.1e (%d cells)\n", h0 / x0,
              r.stopped ? "at rest" : "NOT at rest (max_time_s)", r.t_stop, (r.x_inf - x0) / x0, r.h_inf / h0,
              r.volume_error, r.cells);
  return r;
}


}  // namespace gc::swe
