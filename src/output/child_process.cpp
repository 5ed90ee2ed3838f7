#include "output/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "output/new_file.hpp"

extern char** environ;

namespace gc {

int runChildProcess(const ChildProcess& p) {
  if (p.argv.empty()) return -1;
  // The output files are created here, as new files that follow no link (new_file.hpp), and
  // handed to the child as its stdout and stderr; their paths are the caller's.
  auto outputFd = [](const std::string& path) {
    return path.empty() ? ::open("/dev/null", O_WRONLY | O_CLOEXEC) : createNewFileDescriptor(path);
  };
  const int out_fd = outputFd(p.stdout_path);
  int err_fd = -1;
  try {
    err_fd = p.stderr_path == p.stdout_path && !p.stdout_path.empty() ? ::dup(out_fd) : outputFd(p.stderr_path);
  } catch (...) {
    ::close(out_fd);
    throw;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  if (!p.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, p.cwd.c_str());
  std::vector<std::string> args = p.argv;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_fd);
  ::close(err_fd);
  if (started != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path || program.empty() || program.find('/') != std::string::npos)
    return !program.empty() && access(program.c_str(), X_OK) == 0 ? program : "";
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

}  // namespace gc
