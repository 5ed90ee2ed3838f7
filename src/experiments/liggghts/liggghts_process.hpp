// Running LIGGGHTS on a deck liggghts_compare wrote, and reading its cost from its log.
#pragma once

#include <optional>
#include <string>

namespace gc {

/// LIGGGHTS's "Loop time of T on P procs for S steps with N atoms" line.
struct LiggghtsLoopTime {
  double seconds = 0;
  int procs = 0;
  long long steps = 0;
  long long atoms = 0;
  double usPerGrainStep() const { return 1e6 * seconds / (static_cast<double>(steps) * static_cast<double>(atoms)); }
};

/// The last loop-time line of a LIGGGHTS log (the collapse's run), if there is one.
std::optional<LiggghtsLoopTime> readLiggghtsLoopTime(const std::string& log_path);

/// Runs `program -in DECK -log LOG` in `dir` (screen output to dir/screen.txt); throws
/// std::runtime_error with the log's last lines when it fails.
LiggghtsLoopTime runLiggghts(const std::string& program, const std::string& dir, const std::string& deck,
                             const std::string& log);

}  // namespace gc
