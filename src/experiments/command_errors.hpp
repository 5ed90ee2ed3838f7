// How the scenario executables end: the exit code and message for each kind of failure.
#pragma once

#include <functional>
#include <string>

namespace gc {

/// Exit codes of the executables.
enum ExitCode { kExitOk = 0, kExitBadInput = 2, kExitUnstable = 3, kExitStopped = 4 };

/// Runs `body`; prints an instability (naming step, time, grain, cause, and that the outputs in
/// out_dir are incomplete) or any other error to stderr, and returns the exit code.
int runReportingErrors(const std::string& out_dir, const std::function<void()>& body);
/// The same for a body that returns its own exit code (kExitStopped for a run that stopped with a
/// checkpoint).
int runReportingExitCode(const std::string& out_dir, const std::function<int()>& body);

}  // namespace gc
