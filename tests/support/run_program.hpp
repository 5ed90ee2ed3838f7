// Runs one of the built executables with an argument vector (no shell), its stdout and stderr in
// a file, killed after a time bound: what the hostile-input tests need to see exit codes and
// messages as a user would.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/temp_files.hpp"

extern char** environ;

namespace gc::test {

struct ProgramResult {
  int exit_code = -1;  // -1 when killed by a signal or by the time bound
  int signal = 0;
  bool timed_out = false;
  std::string output;  // stdout and stderr
};

/// build/<relative> (e.g. "scenarios/collapse") with `args`, at most `seconds`; then sent
/// `stop_signal` (SIGKILL, or SIGTERM to see how it stops: it gets 60 s more before SIGKILL).
inline ProgramResult runProgram(const std::string& relative, const std::vector<std::string>& args, double seconds,
                                const std::string& log_path, int stop_signal = SIGKILL) {
  std::vector<std::string> words = {std::string(GC_BINARY_DIR) + "/" + relative};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  ProgramResult r;
  const int started = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) {
    r.output = "could not start " + words[0];
    return r;
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) {
      kill(pid, stop_signal);
      // A stop other than SIGKILL gets 60 s to end the process; then, or for SIGKILL, it is reaped.
      bool reaped = false;
      const auto sent = std::chrono::steady_clock::now();
      while (stop_signal != SIGKILL && !(reaped = waitpid(pid, &status, WNOHANG) == pid)) {
        if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(60)) {
          kill(pid, SIGKILL);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (!reaped) waitpid(pid, &status, 0);
      r.timed_out = true;
      if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!r.timed_out && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (!r.timed_out && WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.output = readFile(log_path);
  return r;
}

/// The same with its output in dir/program.log: how the hostile-input tests run a tool.
inline ProgramResult runIn(const std::string& dir, const std::string& relative, const std::vector<std::string>& args,
                           double seconds = 60) {
  return runProgram(relative, args, seconds, dir + "/program.log");
}

/// A column scene of 40 grains at a = 1 that collapses in a fraction of a second (max_tau 2, one
/// snapshot, no progress lines).
inline constexpr const char* kTinyColumnScene = R"(
[column]
grains = 40
aspect_ratio = 1.0
[run]
max_tau = 2
snapshot_tau = [0.0]
[output]
progress = false
)";

}  // namespace gc::test
