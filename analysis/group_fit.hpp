// The power law y = lambda a^beta of one quantity over a group of runs, with the unit its errors
// count as independent:
// - one point per packing where runs share a packing (shared_packings.hpp: a column collapsed at
//   several mu or g), so that a column effect common to its runs is counted once;
// - a study with several packings per column at one mu and g (`averaged`): through the columns'
//   means, each weighted by its packings' scatter (column_means.hpp);
// - otherwise through every run, with the residuals as the error.
// Every interval is Student's t with n - 2 degrees of freedom, n the points fitted.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "power_law_fit.hpp"
#include "summary_table.hpp"

namespace gc::analysis {

struct GroupFit {
  PowerLawFit law;
  int runs = 0;        // the runs behind the fitted points
  std::string errors;  // what the errors count as independent, in words
};

/// The runs of `members` with a_min <= a <= a_max and a value of `field`, fitted as above; nullopt
/// when there is none. Throws FitError (too few points, a value <= 0).
std::optional<GroupFit> fitGroup(const std::vector<const RunResult*>& members, double RunResult::*field,
                                 bool averaged, double a_min, double a_max, const std::string& what);

}  // namespace gc::analysis
