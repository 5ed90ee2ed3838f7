// The published values of data/reference/, to print beside the tool's own fits.
#pragma once

#include <string>
#include <vector>

namespace gc::analysis {

struct PublishedLaw {
  std::string source, quantity, group, note;
  std::string definition;  // the seed's words for the quantity
  std::string subset;      // the runs the source fitted it on ("extra row: ..." for a row of another reading)
  double a_min = 0, a_max = 0;  // 0 where the source gives no bound
  double beta = 0, beta_se = 0;  // beta_se 0 where the source gives none
  double lambda = 0;             // 0 where the source gives none
};

struct PublishedLine {
  std::string source, law, group, note, definition;
  double slope = 0, intercept = 0;
  bool preferred = true;  // of two readings of one print, the one the evidence favours
};

std::vector<PublishedLaw> readPublishedScaling(const std::string& path);
std::vector<PublishedLine> readPublishedLines(const std::string& path);

}  // namespace gc::analysis
