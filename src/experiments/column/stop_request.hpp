// A request to stop a run soon and resumably: SIGTERM (what Slurm and most schedulers send before
// a time limit's SIGKILL, and `kill`'s default) or SIGINT (Ctrl-C). The handler only sets a flag;
// the collapse loop reads it between two steps, writes a checkpoint and ends the run
// (collapse_checkpoint.hpp). Without installStopHandler() the signals end the process as usual.
#pragma once

namespace gc {

/// Catches SIGTERM and SIGINT from now on. A second signal of either ends the process at once,
/// for a run whose checkpoint takes too long.
void installStopHandler();

/// The signal that asked to stop (SIGTERM or SIGINT), or 0.
int stopRequested();

/// Forgets a request (a test that raised one).
void clearStopRequest();

}  // namespace gc
