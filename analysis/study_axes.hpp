// What varies across the runs of a study and what is held fixed: the study plots colour their
// curves and points by the parameter that varies (a colour bar, not a legend entry per run) and
// say in their title what is fixed.
#pragma once

#include <string>
#include <vector>

#include "summary_table.hpp"

namespace gc::analysis {

struct StudyAxes {
  std::string colour_column = "a";  // the points.csv column to colour by: a, mu or g_over_g0
  std::string colour_label = "a";   // its name on the colour bar
  bool log_colour = true;           // a and g span decades: a log colour scale
  std::string fixed;                // "mu = 0.5, g/g0 = 1" for those with a single value
  // The grain shapes, in the order the runs list them, when there are several: the time-series
  // plots then colour each run by its shape (a circle, an N3 and a capsule column of one target a
  // stand at different a, so a colour by a would not tell them apart).
  std::vector<std::string> shapes;
  // The values the colour takes, when they are few (at most kDiscreteColours): the plots then give
  // each its own colour and key entry instead of a continuous colour bar.
  std::vector<double> colour_values;
  static constexpr std::size_t kDiscreteColours = 10;
};

/// Colours by mu when mu varies and a does not, by g when only g varies, else by a; lists what
/// has one value across the runs, and the shapes when there are several.
StudyAxes studyAxes(const std::vector<RunResult>& runs);

/// For plots against a (the scaling laws): a is the x axis, so the colour says what else varies,
/// mu first, then g; by a only when nothing else varies.
StudyAxes studyAxesAgainstA(const std::vector<RunResult>& runs);

/// The value of `axes.colour_column` for a run.
double colourValue(const StudyAxes& axes, const RunResult& r);

}  // namespace gc::analysis
