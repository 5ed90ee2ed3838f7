#include "experiments/liggghts/liggghts_process.hpp"

#include <cstdio>
#include <deque>
#include <fstream>
#include <stdexcept>

#include "output/child_process.hpp"

namespace gc {

std::optional<LiggghtsLoopTime> readLiggghtsLoopTime(const std::string& log_path) {
  std::ifstream in(log_path);
  std::optional<LiggghtsLoopTime> found;
  for (std::string line; std::getline(in, line);) {
    LiggghtsLoopTime t;
    if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %lld steps with %lld atoms", &t.seconds, &t.procs,
                    &t.steps, &t.atoms) == 4 &&
        t.steps > 0 && t.atoms > 0)
      found = t;
  }
  return found;
}

LiggghtsLoopTime runLiggghts(const std::string& program, const std::string& dir, const std::string& deck,
                             const std::string& log) {
  const std::string screen = dir + "/screen.txt";
  const int status = runChildProcess({{program, "-in", deck, "-log", log}, dir, screen, screen});
  const std::optional<LiggghtsLoopTime> t = readLiggghtsLoopTime(dir + "/" + log);
  if (status != 0 || !t) {
    std::ifstream in(screen);
    std::deque<std::string> tail;
    for (std::string line; std::getline(in, line);) {
      tail.push_back(line);
      if (tail.size() > 8) tail.pop_front();
    }
    std::string last;
    for (const std::string& l : tail) last += "\n  " + l;
    throw std::runtime_error(program + " -in " + deck + " failed in " + dir + " (exit status " + std::to_string(status) +
                             "); the end of " + screen + ":" + last);
  }
  return *t;
}

}  // namespace gc
