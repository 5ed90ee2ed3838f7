#include "output/version.hpp"

#ifndef GC_VERSION
#define GC_VERSION "unknown"
#endif
#include "gc_git_revision.hpp"  // written at every build (src/git_revision.cmake)

namespace gc {

std::string toolVersion() { return GC_VERSION; }

std::string gitRevision() {
  const std::string r = GC_GIT_REVISION;
  return r.empty() ? "unknown" : r;
}

std::string versionWithRevision() { return toolVersion() + " (git " + gitRevision() + ")"; }

std::string versionText() { return "granular_collapse " + versionWithRevision(); }

}  // namespace gc
