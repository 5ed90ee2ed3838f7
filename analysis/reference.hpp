// The published values of data/reference/, to print beside the tool's own fits.
#pragma once

#include <string>
#include <vector>

namespace gc::analysis {

struct PublishedLaw {
  std::string source, quantity, group, note;
  double a_min = 0, a_max = 0;  // 0 where the source gives no bound
  double beta = 0, beta_se = 0;  // beta_se 0 where the source gives none
  double lambda = 0;             // 0 where the source gives none
};

struct PublishedLine {
  std::string source, law, note;
  double slope = 0, intercept = 0;
};

std::vector<PublishedLaw> readPublishedScaling(const std::string& path);
std::vector<PublishedLine> readPublishedLines(const std::string& path);

}  // namespace gc::analysis
