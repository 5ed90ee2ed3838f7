// Starting another program (gnuplot, LIGGGHTS) with an argument vector, never through a shell, so
// that no file name or title can run commands.
#pragma once

#include <string>
#include <vector>

namespace gc {

struct ChildProcess {
  std::vector<std::string> argv;  // argv[0] is looked up on PATH
  std::string cwd;                // the folder it runs in ("": this one)
  std::string stdout_path;        // "": /dev/null
  std::string stderr_path;        // "": /dev/null
};

/// Runs it and waits; its exit status, or -1 when it could not start or was killed by a signal.
/// SIGTERM, SIGINT or SIGHUP received meanwhile is passed on to the child and, once it has exited,
/// raised again in this program.
int runChildProcess(const ChildProcess& p);

/// The path of `program` on PATH, or "" when it is not there.
std::string findOnPath(const std::string& program);

}  // namespace gc
