// Reading back a file this tool wrote (a checkpoint, a run's summary), whole and bounded: opened
// without following a link and without blocking (a FIFO under its name is refused, not waited on),
// only a regular file, at most a size the file can have, and not mostly holes (a sparse file of
// gigabytes is refused before it is allocated and read).
#pragma once

#include <string>

namespace gc {

/// Reads `path` into *bytes; "" when it could, else why not, in words that follow "PATH: "
/// ("not a regular file", "larger than any WHAT (N bytes)", ...). `what` names the kind of file.
std::string readWholeFile(const std::string& path, long long max_bytes, const std::string& what, std::string* bytes);

}  // namespace gc
