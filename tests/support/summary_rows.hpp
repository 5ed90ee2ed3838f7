// Summary tables compared between runs: the measured times differ from run to run, nothing else may.
#pragma once

#include <sstream>
#include <string>

namespace gc::test {

/// The rows of a summary.csv without their last two fields (wall_s, us_per_grain_step).
inline std::string withoutTimings(const std::string& csv) {
  std::string out, line;
  std::istringstream in(csv);
  while (std::getline(in, line)) {
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

}  // namespace gc::test
