// Pictures of a run, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal). Each picture's
// script is kept next to its PNG (<name>.gp) so that a user can restyle it; a missing gnuplot
// is a warning, not an error: the CSV files are the results.
#pragma once

#include <string>
#include <vector>

namespace gc {

struct CircleSample {
  double x_m, y_m, radius_m, speed_m_s;
};

/// Grains coloured by speed (the thesis's Fig. 4.3). Returns false (after a warning) on failure.
bool plotGrains(const std::string& png_path, const std::vector<CircleSample>& circles,
                const std::string& title, double max_speed_m_s);

/// h*(tau) and x*(tau) from a timeseries.csv, side by side.
bool plotHeightAndRunout(const std::string& png_path, const std::string& timeseries_csv,
                         const std::string& title);

/// `text` as a gnuplot single-quoted string: a quote is doubled, so that no path, title or run name
/// can end the string and inject commands (gnuplot's system() runs a shell). Throws
/// std::invalid_argument for line breaks, which a gnuplot string cannot hold.
std::string gnuplotString(const std::string& text);

/// Runs `script` with gnuplot, writing to png_path via a .part file. gnuplot is started with an
/// argument vector (posix_spawnp), never through a shell. Returns false (after a warning) on failure.
bool runGnuplot(const std::string& png_path, const std::string& script);

}  // namespace gc
