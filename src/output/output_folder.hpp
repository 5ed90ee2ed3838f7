// An output folder this tool owns. A folder is taken for this tool's only by a marker file it
// wrote itself (kMarkerFile: a format line and a random run id it can verify), never by the name of
// a file in it; the marker is also the folder's ledger, one line per file or folder created there
// (new_file.hpp records them as they are created, so a run killed at any point leaves a ledger that
// lists all it wrote). A fresh run removes only what the ledger lists, and nothing else: a user's
// file in the folder is kept and never overwritten. A folder that holds files but no marker is
// refused, with what to do.
//
// The folder is locked for as long as the object lives (flock on the marker): a collapse, dem or
// swe run holds it alone, and a second process into the same --out is refused at once with the
// holder's pid; the processes of one study (a Slurm array, --task runners) share their study
// folder and each holds its own run folder alone.
#pragma once

#include <fcntl.h>

#include <string>

namespace gc {

/// The marker and ledger in every output folder.
inline constexpr const char* kMarkerFile = ".granular_collapse";

enum class FolderUse {
  Fresh,   // a new run: what an earlier run listed in the ledger is removed first
  Resume,  // a study going on: everything is kept
};

enum class FolderLock { Exclusive, Shared };

class OutputFolder {
 public:
  /// Creates `dir` (and its parents) or takes over one this tool wrote (its marker names `tool`).
  /// Throws std::runtime_error naming the folder when it holds files without a marker, holds
  /// another tool's output, or is in use by another process.
  OutputFolder(std::string dir, std::string tool, FolderUse use, FolderLock lock = FolderLock::Exclusive);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  /// True when this object created the folder.
  bool created() const { return created_; }
  /// How many entries of an earlier run's ledger a fresh run removed.
  int removed() const { return removed_; }
  /// The run id in the marker (16 hex digits).
  const std::string& runId() const { return id_; }

  /// Removes what this run wrote (every ledger entry) and, if this object created the folder and
  /// nothing else is in it, the folder itself: a run that failed before its first result.
  void discard();

 private:
  std::string dir_, tool_, id_;
  int fd_ = -1;
  int dir_fd_ = -1;
  bool created_ = false;
  int removed_ = 0;
};

/// A file inside an open output folder, reached from the folder's descriptor (held since the folder
/// was opened) one folder at a time without following a link: `dir` is the descriptor of the folder
/// that holds it and `name` its last component, for the *at(2) calls. A path inside no open output
/// folder is left as it is (dir = AT_FDCWD). Throws std::runtime_error naming the path when one of
/// its folders is a link, not a folder, or missing.
struct PathWithin {
  int dir = AT_FDCWD;
  std::string name;
  PathWithin() = default;
  PathWithin(const PathWithin&) = delete;
  PathWithin& operator=(const PathWithin&) = delete;
  PathWithin(PathWithin&& o) noexcept : dir(o.dir), name(std::move(o.name)) { o.dir = AT_FDCWD; }
  ~PathWithin();
};
PathWithin openWithin(const std::string& path);

/// Records `path`, just created, in the ledger of the innermost open OutputFolder that holds it
/// (none: not recorded). Called by new_file.cpp.
void recordCreated(const std::string& path);

/// True when an open OutputFolder holds `path`.
bool holdsOutputFolder(const std::string& path);

/// True when `path` is listed in the ledger of an open OutputFolder that holds it.
bool ledgerLists(const std::string& path);

}  // namespace gc
