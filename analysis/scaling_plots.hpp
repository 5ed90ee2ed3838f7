// The pictures of `scaling`, drawn by gnuplot from the CSV tables it writes.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "study_axes.hpp"
#include "summary_table.hpp"

namespace gc::analysis {

/// The lines drawn beside the points of a scaling plot, with their values in the key (a lambda of
/// 0: not drawn).
struct ScalingLines {
  double lambda = 0, beta = 0;                      // the fit over all runs
  double published_lambda = 0, published_beta = 0;  // the published law, where it gives lambda
  std::string published_source;
  // A shape study: each shape's own fit, drawn in its colour with its points (the fit over all
  // shapes is then not drawn: it mixes the laws the study sets side by side).
  struct OfShape {
    std::string shape;
    double lambda = 0, beta = 0;
  };
  std::vector<OfShape> of_shape;
  // A study whose colour takes a few values (study_axes.hpp: mu or g): each value's own fit, in
  // its colour (lambda 0: none), beside the fit over all, which is then marked as such.
  std::vector<double> of_colour_lambda, of_colour_beta;
};

/// `quantity` of every run against a, log-log, coloured by what varies (study_axes.hpp), or by
/// shape with each shape's fit when `lines.of_shape` has several; the title says what is fixed.
void plotScaling(const std::string& png, const std::string& points_csv, const std::string& quantity,
                 const std::string& ylabel, const StudyAxes& axes, const ScalingLines& lines);

/// Every run's `columns` against tau from its timeseries.csv, coloured by what varies across the
/// runs (by shape, with a key entry per shape, when the runs have several shapes), one dash per
/// column. A finite `end_tau` (TimeAxisEnd, time_series.hpp) ends the time axis there, with a
/// note saying so.
void plotTimeSeries(const std::string& png, const std::vector<RunResult>& runs,
                    const std::vector<std::string>& columns, const std::string& ylabel, bool log_y,
                    bool free_fall, double end_tau);

/// The gnuplot script plotTimeSeries runs.
std::string timeSeriesScript(const std::vector<RunResult>& runs, const std::vector<std::string>& columns,
                             const std::string& ylabel, bool log_y, bool free_fall,
                             double end_tau = std::numeric_limits<double>::quiet_NaN());

/// The article's law of h_inf/h0 at the study's one mu, lambda(mu) a^beta(mu) (its Eqs. 9-11),
/// independent of g (none for a study of several mu).
struct LawAtMu {
  double lambda = 0, beta = 0;  // lambda 0: none
  std::string source;
};

/// h_inf/h0 against g/g0, one colour per column (runs whose a agree within 3%, named in the key;
/// a colour bar when there are more than 12), the title naming the mu it holds; with `published`
/// (when given) as a dashed line per column in its colour: the gravity article's Fig. 6.
void plotHeightAgainstGravity(const std::string& png, const std::string& points_csv, const std::vector<RunResult>& runs,
                              const LawAtMu& published);

/// A straight line in mu, y = slope mu + intercept, with its name in the key (an empty name: not drawn).
struct LineInMu {
  double slope = 0, intercept = 0;
  std::string name;
};

/// beta of h_inf/h0 = lambda a^beta against mu (laws_at_mu.csv): each mu's over every g in black
/// and, when the runs vary g too (`cells`), each (mu, g) cell's coloured by g, all with error bars;
/// with the line fitted through the former and the gravity article's Eq. 10.
void plotBetaOfMu(const std::string& png, const std::string& laws_at_mu_csv, bool cells, const LineInMu& fit,
                  const LineInMu& published);

}  // namespace gc::analysis
