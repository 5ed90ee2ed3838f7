// Progress of a long run on the terminal: simulated time, fraction done, time left.
#pragma once

#include <chrono>
#include <string>

namespace gc {

class Progress {
 public:
  /// `label` starts each line; a line is printed at most every `interval_s` of wall time.
  explicit Progress(std::string label, double interval_s = 5.0, bool enabled = true);
  /// Reports that `done_s` of `total_s` simulated seconds are done.
  void update(double done_s, double total_s, const std::string& extra = "");
  /// Prints `text` after the label, at most every interval_s (a run that estimates its own end).
  void report(const std::string& text);
  double elapsed_s() const;

 private:
  std::string label_;
  double interval_s_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gc
