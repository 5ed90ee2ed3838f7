// Every file the tools write is created here, as a new file that follows no link: open(2) with
// O_CREAT | O_EXCL | O_NOFOLLOW, so that a symbolic link planted under the name is refused instead of
// followed, and a file already standing there (a user's, or a hard link to one) is never truncated.
// The one file that may be replaced is a leftover that the ledger of its output folder says this
// tool wrote there (an unfinished ".part" of a stopped run, output_folder.hpp).
#pragma once

#include <cstdio>
#include <string>

namespace gc {

/// Creates `path` for writing (mode 0644) and returns its descriptor; records it in the ledger of
/// the output folder that holds it. Throws std::runtime_error naming the path and what stands there.
int createNewFileDescriptor(const std::string& path);

/// The same as a stdio stream opened for writing.
std::FILE* createNewFile(const std::string& path);

/// Reopens `path`, a file of a stopped run that the ledger of its output folder lists, to go on
/// writing it after its first `keep_bytes` bytes (what a checkpoint saw written; later bytes are
/// cut). Follows no link; refuses a file the ledger does not list, a hard-linked one, or one shorter
/// than keep_bytes.
std::FILE* reopenOwnFile(const std::string& path, long long keep_bytes);

/// Renames the finished `part` to `path` (rename(2) replaces a link standing at `path`, never
/// follows it). Refuses when `path` holds a file that the ledger of its output folder does not list.
void renameIntoPlace(const std::string& part, const std::string& path);

/// Creates the folder `path` (mkdir, mode 0755) unless a real folder stands there; refuses a
/// symbolic link or a file of that name. A folder it creates goes into the output folder's ledger.
void makeFolder(const std::string& path);

/// Removes `path` when it is a regular file that the ledger of its output folder lists (reached as
/// createNewFileDescriptor reaches it: no link followed, no PATH_MAX on the whole path); anything
/// else is left alone.
void removeOwnFile(const std::string& path);

}  // namespace gc
