#include "output/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <mutex>
#include <sstream>

#include "output/new_file.hpp"
#include "output/output_folder.hpp"

extern char** environ;

namespace gc {

namespace {

// While children run, SIGTERM, SIGINT and SIGHUP sent to this program are passed on to them (a
// LIGGGHTS left running after its parent was stopped holds a core for hours, and its half-written
// dump would later pass for a finished run), then raised again here once they have exited, so that
// the handler this program had before (a collapse's checkpoint, or the default) acts on it.
constexpr int kForwarded[] = {SIGTERM, SIGINT, SIGHUP};
volatile std::sig_atomic_t g_signal = 0;
extern "C" void recordSignal(int sig) { g_signal = sig; }

class ForwardSignals {
 public:
  ForwardSignals() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (users_++ > 0) return;
    g_signal = 0;
    struct sigaction a {};
    a.sa_handler = recordSignal;
    sigemptyset(&a.sa_mask);
    for (std::size_t i = 0; i < std::size(kForwarded); ++i) sigaction(kForwarded[i], &a, &before_[i]);
  }
  ~ForwardSignals() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (--users_ > 0) return;
    for (std::size_t i = 0; i < std::size(kForwarded); ++i) sigaction(kForwarded[i], &before_[i], nullptr);
    if (g_signal != 0) std::raise(g_signal);
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;

 private:
  static std::mutex mutex_;
  static int users_;
  static struct sigaction before_[std::size(kForwarded)];
};
std::mutex ForwardSignals::mutex_;
int ForwardSignals::users_ = 0;
struct sigaction ForwardSignals::before_[std::size(kForwarded)];

// Waits for `pid`, passing a recorded signal on to it once; polled, since a signal interrupts the
// wait of one thread only, every 1 ms at first and then at doubling intervals up to 20 ms, so that
// a short child (a gnuplot picture) is not waited for much longer than it runs.
int waitForwarding(pid_t pid) {
  std::sig_atomic_t passed = 0;
  long pause_ns = 1000 * 1000;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0) return -1;
    const std::sig_atomic_t sig = g_signal;
    if (sig != 0 && sig != passed) {
      ::kill(pid, sig);
      passed = sig;
    }
    const timespec pause{0, pause_ns};
    nanosleep(&pause, nullptr);
    pause_ns = std::min(2 * pause_ns, 20L * 1000 * 1000);
  }
}

}  // namespace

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
  // The folder it runs in, reached as the files of an output folder are (new_file.hpp): from the
  // folder's descriptor, no link followed, so that a folder swapped for a link is not where a
  // picture lands.
  int cwd_fd = -1;
  if (!p.cwd.empty()) {
    const PathWithin at = openWithin(p.cwd + "/.child");
    cwd_fd = at.dir >= 0 ? ::dup(at.dir) : ::open(p.cwd.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (cwd_fd >= 0) posix_spawn_file_actions_addfchdir_np(&actions, cwd_fd);
    else posix_spawn_file_actions_addchdir_np(&actions, p.cwd.c_str());
  }
  std::vector<std::string> args = p.argv;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const ForwardSignals forward;  // before the child starts: a signal then reaches it
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (cwd_fd >= 0) ::close(cwd_fd);
  ::close(out_fd);
  ::close(err_fd);
  if (started != 0) return -1;
  const int status = waitForwarding(pid);
  return status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
