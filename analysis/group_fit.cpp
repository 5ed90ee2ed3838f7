#include "group_fit.hpp"

#include <cmath>

#include "column_means.hpp"
#include "shared_packings.hpp"

namespace gc::analysis {

std::optional<GroupFit> fitGroup(const std::vector<const RunResult*>& members, double RunResult::*field,
                                 bool averaged, double a_min, double a_max, const std::string& what) {
  std::vector<const RunResult*> in_range;
  for (const RunResult* r : members)
    if (r->a >= a_min && r->a <= a_max && !std::isnan(r->*field)) in_range.push_back(r);
  if (in_range.empty()) return std::nullopt;
  std::vector<double> a, y, se;
  GroupFit fit;
  const PackingPoints per_packing = pointsPerPacking(in_range, field);
  fit.runs = per_packing.runs;
  if (per_packing.shared) {
    a = per_packing.a, y = per_packing.y;
    fit.errors = "packing means (" + std::to_string(per_packing.runs) + " runs on " + std::to_string(a.size()) +
                 " packings)";
  } else if (averaged) {
    bool scatter = true;
    for (const ColumnMean& m : columnMeans(in_range, field)) {
      a.push_back(m.a), y.push_back(m.y), se.push_back(m.se);
      // A scatter at round-off (packings that gave the same numbers) is no error bar: it would
      // weigh its column 1e30 times the others.
      scatter = scatter && m.n > 1 && m.se > 1e-9 * std::fabs(m.y);
    }
    fit.errors = scatter ? "scatter between packings" : "residuals of the column means";
    if (!scatter) se.clear();
  } else {
    for (const RunResult* r : in_range) a.push_back(r->a), y.push_back(r->*field);
    fit.errors = "residuals of the runs";
  }
  fit.law = se.empty() ? fitPowerLaw(a, y, what, a_min, a_max) : fitPowerLawWeighted(a, y, se, what, a_min, a_max);
  return fit;
}

}  // namespace gc::analysis
