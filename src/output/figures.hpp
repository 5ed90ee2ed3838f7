// Pictures of a run, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal). Each picture's
// script is kept next to its PNG (<name>.gp) so that a user can restyle it; a missing gnuplot
// is a warning, not an error: the CSV files are the results.
#pragma once

#include <string>
#include <vector>

#include "output/grain_frame.hpp"

namespace gc {

struct CircleSample {
  double x_m, y_m, radius_m, speed_m_s;
  int grain = 0;  // the grain it belongs to (a glued grain or a capsule is drawn as several)
};

/// A polygon grain's outline in the world frame, its vertices in order.
struct PolygonSample {
  std::vector<double> x_m, y_m;
  double speed_m_s = 0;
  int grain = 0;
  double centreX_m() const;  // the mean of its vertices: where it counts as being
  double centreY_m() const;
};

/// What a picture draws of a world's grains.
struct GrainOutlines {
  std::vector<CircleSample> circles;
  std::vector<PolygonSample> polygons;
};

/// A picture of grains: those inside `frame` drawn to scale and coloured by speed (the thesis's
/// Fig. 4.3) on a fixed scale, those beyond it counted and marked at the frame's edge.
struct GrainPicture {
  GrainOutlines grains;
  FrameBox frame;              // what must be seen (grain_frame.hpp adds the margin and the aspect)
  double margin_m = 0;
  std::string title;
  double max_speed_m_s = 1e-3;  // the top of the colour scale
};

/// Returns false (after a warning) on failure.
bool plotGrains(const std::string& png_path, const GrainPicture& picture);

/// One contact as a force-chain picture draws it: the segment from one grain's shape to the other's
/// (or to the wall) and its normal force.
struct ContactSegment {
  double ax_m, ay_m, bx_m, by_m, fn_N;
};

/// The force chains of a picture's grains (drawn pale, without colour): each contact a line whose
/// width grows with its normal force, in five classes of fn / F (below 0.5, 0.5-1, 1-2, 2-4 and
/// above 4), the strong chains standing out as in photoelastic experiments. F is `scale_N`, one
/// force for every frame of a run so that they compare (the key gives the classes in N); 0 takes
/// this frame's mean.
bool plotForceChains(const std::string& png_path, const GrainPicture& picture,
                     const std::vector<ContactSegment>& contacts, double scale_N = 0);

/// The grains with a circle (or a polygon's centre) beyond the frame's x range: how many, and the
/// farthest |x| of those circles and centres (0 when none).
struct Beyond {
  int grains = 0;
  double farthest_m = 0;
};
Beyond grainsBeyond(const GrainOutlines& grains, const FrameBox& frame);

/// The one palette of every picture the tool draws (grains by speed, study plots by what varies):
/// viridis, perceptually uniform and readable in grey and by colour-blind readers. As gnuplot's
/// "set palette defined (...)" line.
std::string viridisPalette();

/// The colour ("#rrggbb") of the i-th of n discrete values, sampled from viridisPalette between its
/// dark end and 0.9 of the way (its palest tenth would hardly show on white).
std::string viridisColour(std::size_t i, std::size_t n);

/// The gnuplot settings of a grain picture on `layout` (ranges, margins for equal scales, palette,
/// colour bar). Shared by pictures and movie frames.
std::string grainPlotSetup(const FrameLayout& layout, double max_speed_m_s);

/// The rows "x y r speed" of the circles whose centres lie within the box's x range.
std::string grainData(const std::vector<CircleSample>& circles, const FrameBox& box);

/// The closed outlines (rows "x y speed", the first vertex repeated, one blank line after each) of
/// the polygons whose centres lie within the box's x range.
std::string polygonData(const std::vector<PolygonSample>& polygons, const FrameBox& box);

/// The gnuplot plot clauses drawing `circles_source` (rows of grainData) and `polygons_source`
/// (rows of polygonData; "" when there are none) on grainPlotSetup's palette.
std::string grainPlotClauses(const std::string& circles_source, const std::string& polygons_source);

/// h*(tau) and x*(tau) from a timeseries.csv, side by side.
bool plotHeightAndRunout(const std::string& png_path, const std::string& timeseries_csv,
                         const std::string& title);

/// `text` as a gnuplot single-quoted string: a quote is doubled, so that no path, title or run name
/// can end the string and inject commands (gnuplot's system() runs a shell). Throws
/// std::invalid_argument for line breaks, which a gnuplot string cannot hold.
std::string gnuplotString(const std::string& text);

/// Runs `script` with gnuplot, writing to png_path via a .part file on a canvas of the given size.
/// gnuplot is started with an argument vector (posix_spawnp), never through a shell. Returns false
/// (after a warning) on failure.
bool runGnuplot(const std::string& png_path, const std::string& script, int width_px = 1400, int height_px = 700);

/// The same for an animated GIF of `script`'s plots, `delay_cs` hundredths of a second apart.
bool runGnuplotAnimation(const std::string& gif_path, const std::string& script, int width_px, int height_px,
                         int delay_cs);

}  // namespace gc
