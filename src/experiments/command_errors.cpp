#include "experiments/command_errors.hpp"

#include <cstdio>
#include <exception>
#include <new>

#include "engine/guard.hpp"

namespace gc {

int runReportingErrors(const std::string& out_dir, const std::function<void()>& body) {
  return runReportingExitCode(out_dir, std::function<int()>([&] {
                              body();
                              return static_cast<int>(kExitOk);
                            }));
}

int runReportingExitCode(const std::string& out_dir, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InstabilityError& e) {
    std::fprintf(stderr, "error: %s\nThe outputs in %s are left as .part files: incomplete.\n", e.what(),
                 out_dir.c_str());
    return kExitUnstable;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory (the scene needs more memory than this machine gives it; "
                         "fewer grains: scenarios/scenes/README.md gives the memory a grain takes)\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace gc
