#include "experiments/column/stop_request.hpp"

#include <signal.h>

#include <csignal>

namespace gc {

namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void onStopSignal(int signal) {
  if (requested != 0) {
    // The second request: the default action (the process ends).
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  requested = signal;
}

}  // namespace

void installStopHandler() {
  struct sigaction action = {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int stopRequested() { return requested; }

void clearStopRequest() { requested = 0; }

}  // namespace gc
