#include "study_axes.hpp"

#include <cstdio>
#include <set>

namespace gc::analysis {

StudyAxes studyAxes(const std::vector<RunResult>& runs) {
  std::set<double> a, mu, g;
  std::set<std::string> shapes;
  std::vector<std::string> shape_order;
  for (const RunResult& r : runs) {
    a.insert(r.a);
    mu.insert(r.mu);
    g.insert(r.g_over_g0);
    if (shapes.insert(r.shape).second) shape_order.push_back(r.shape);
  }
  StudyAxes x;
  if (a.size() <= 1 && mu.size() > 1) {
    x.colour_column = "mu", x.colour_label = "μ", x.log_colour = false;
  } else if (a.size() <= 1 && g.size() > 1) {
    x.colour_column = "g_over_g0", x.colour_label = "g / g0", x.log_colour = true;
  }
  if (shape_order.size() > 1) x.shapes = shape_order;
  std::vector<std::string> fixed;
  char b[64];
  if (mu.size() == 1) std::snprintf(b, sizeof b, "μ = %g", *mu.begin()), fixed.push_back(b);
  if (g.size() == 1) std::snprintf(b, sizeof b, "g/g0 = %g", *g.begin()), fixed.push_back(b);
  if (a.size() == 1) std::snprintf(b, sizeof b, "a = %.3g", *a.begin()), fixed.push_back(b);
  if (shapes.size() == 1) fixed.push_back(*shapes.begin() + " grains");
  for (std::size_t i = 0; i < fixed.size(); ++i) x.fixed += (i ? ", " : "") + fixed[i];
  return x;
}

StudyAxes studyAxesAgainstA(const std::vector<RunResult>& runs) {
  StudyAxes x = studyAxes(runs);
  std::set<double> mu, g;
  for (const RunResult& r : runs) mu.insert(r.mu), g.insert(r.g_over_g0);
  if (mu.size() > 1) {
    x.colour_column = "mu", x.colour_label = "μ", x.log_colour = false;
    if (mu.size() <= StudyAxes::kDiscreteColours) x.colour_values.assign(mu.begin(), mu.end());
  } else if (g.size() > 1) {
    x.colour_column = "g_over_g0", x.colour_label = "g / g0", x.log_colour = true;
    if (g.size() <= StudyAxes::kDiscreteColours) x.colour_values.assign(g.begin(), g.end());
  }
  return x;
}

double colourValue(const StudyAxes& axes, const RunResult& r) {
  if (axes.colour_column == "mu") return r.mu;
  if (axes.colour_column == "g_over_g0") return r.g_over_g0;
  return r.a;
}

}  // namespace gc::analysis
