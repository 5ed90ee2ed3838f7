// The tool's version (CMakeLists.txt's project version) and the git revision it was built from
// (`git describe --always --dirty --tags` at configure time; "unknown" outside a git checkout):
// printed by every executable's --version and written into manifest.txt and summary.csv, so that
// a result names the code that made it.
#pragma once

#include <string>

namespace gc {

/// "0.2.0".
std::string toolVersion();

/// "v0.2.0-3-gabc1234" or "unknown".
std::string gitRevision();

/// "0.2.0 (git v0.2.0-3-gabc1234)": summary.csv's tool_version.
std::string versionWithRevision();

/// "granular_collapse 0.2.0 (git v0.2.0-3-gabc1234)": what --version prints.
std::string versionText();

}  // namespace gc
