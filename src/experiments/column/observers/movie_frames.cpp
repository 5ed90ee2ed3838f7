#include "experiments/column/observers/movie_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiments/column/observers/deposit_frame.hpp"
#include "experiments/column/observers/grain_outlines.hpp"
#include "output/csv_writer.hpp"

namespace gc {

void MovieFrames::sample(const CollapseContext& c, const CollapseSample& s) {
  const FrameBox b = depositFrame(s);
  box_ = {std::min(box_.x_lo_m, b.x_lo_m), std::max(box_.x_hi_m, b.x_hi_m), 0.0, std::max(box_.y_hi_m, b.y_hi_m)};
  if (s.tau + 1e-9 < next_tau_) return;
  frames_.push_back({s.tau, grainOutlines(c.world)});
  while (next_tau_ <= s.tau + 1e-9) next_tau_ += interval_tau_;  // frames on a fixed grid of tau
}

void MovieFrames::finish(const CollapseContext& c, const CollapseSummary&) {
  if (frames_.empty()) return;
  const FrameLayout l = frameLayout(box_, frameMargin_m(c));
  std::fprintf(stderr, "writing the movie: %zu frames ...\n", frames_.size());
  const std::string data = c.dir + "/collapse_movie.dat";
  const std::string polygon_data = c.dir + "/collapse_movie_polygons.dat";
  const bool polygons = !frames_.front().grains.polygons.empty();
  std::ostringstream d, dp, titles;
  titles << "array L[" << frames_.size() << "] = [";
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    // gnuplot's index i: blocks two blank lines apart (a polygon's outline ends with one more)
    d << grainData(frames_[i].grains.circles, l.box) << "\n\n";
    if (polygons) dp << polygonData(frames_[i].grains.polygons, l.box) << "\n";
    const Beyond beyond = grainsBeyond(frames_[i].grains, l.box);
    char t[200];
    std::snprintf(t, sizeof t, "%s  tau = %.2f%s", c.label.c_str(), frames_[i].tau,
                  beyond.grains > 0 ? ("  (" + std::to_string(beyond.grains) + " grains beyond the frame)").c_str() : "");
    titles << (i ? ", " : "") << gnuplotString(t);
  }
  titles << "]\n";
  writeFileAtomically(data, d.str());
  if (polygons) writeFileAtomically(polygon_data, dp.str());
  std::ostringstream s;
  s << grainPlotSetup(l, speedScale_m_s(c)) << titles.str() << "do for [i=1:" << frames_.size()
    << "] {\n  set title L[i]\n  plot "
    << grainPlotClauses(gnuplotString(data) + " index (i - 1)",
                        polygons ? gnuplotString(polygon_data) + " index (i - 1)" : "")
    << "\n}\n";
  // A tenth of a second per frame: about ten frames per tau at the default interval.
  if (runGnuplotAnimation(c.dir + "/collapse.gif", s.str(), l.canvas_width_px, l.canvas_height_px, 10))
    std::fprintf(stderr, "movie: %s/collapse.gif\n", c.dir.c_str());
}

// The frames collected so far go into the checkpoint (the GIF is drawn from them at the end).
void MovieFrames::save(StateWriter& w) {
  w.tag("movie");
  w.put(next_tau_);
  w.put(box_);
  w.put<std::uint64_t>(frames_.size());
  for (const Frame& f : frames_) {
    w.put(f.tau);
    saveOutlines(w, f.grains);
  }
}

void MovieFrames::resume(const CollapseContext&, StateReader& r) {
  r.expectTag("movie");
  next_tau_ = r.get<double>();
  box_ = r.get<FrameBox>();
  const std::uint64_t n = r.get<std::uint64_t>();
  frames_.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    Frame f;
    f.tau = r.get<double>();
    f.grains = restoreOutlines(r);
    frames_.push_back(std::move(f));
  }
}

}  // namespace gc
