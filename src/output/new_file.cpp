#include "output/new_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "output/output_folder.hpp"

namespace gc {

namespace {

int openNew(const PathWithin& at) {
  return ::openat(at.dir, at.name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
}

[[noreturn]] void refuseForeignFile(const std::string& path) {
  throw std::runtime_error("cannot write " + path + ": a file this tool did not write stands there (not "
                           "overwritten): move it away or give another --out");
}

}  // namespace

int createNewFileDescriptor(const std::string& path) {
  const PathWithin at = openWithin(path);
  int fd = openNew(at);
  if (fd < 0 && errno == EEXIST) {
    struct stat st;
    if (::fstatat(at.dir, at.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
      if (S_ISLNK(st.st_mode))
        throw std::runtime_error("cannot write " + path + ": a symbolic link stands there (refused, not followed)");
      // A leftover of this tool (a stopped run's unfinished file) may go; nothing else does.
      if (S_ISREG(st.st_mode) && st.st_nlink == 1 && ledgerLists(path) && ::unlinkat(at.dir, at.name.c_str(), 0) == 0)
        fd = openNew(at);
    }
    if (fd < 0 && errno == EEXIST) refuseForeignFile(path);
  }
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  recordCreated(path);
  return fd;
}

std::FILE* createNewFile(const std::string& path) {
  const int fd = createNewFileDescriptor(path);
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    ::close(fd);
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
  return f;
}

std::FILE* reopenOwnFile(const std::string& path, long long keep_bytes) {
  // A run stopped during its last writes (a full disk while summary.csv.part was written) may have
  // renamed this .part into place already. The checkpoint is older than that rename, and the
  // finished file begins with the bytes it saw, so the file goes back to being the .part the run
  // resumes: this tool's own (its ledger lists it, one link, a regular file), never a user's.
  const std::string suffix = ".part";
  const PathWithin at = openWithin(path);
  struct stat placed;
  if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0 &&
      ::fstatat(at.dir, at.name.c_str(), &placed, AT_SYMLINK_NOFOLLOW) != 0 && errno == ENOENT) {
    const std::string final_path = path.substr(0, path.size() - suffix.size());
    const std::string final_name = at.name.substr(0, at.name.size() - suffix.size());
    if (::fstatat(at.dir, final_name.c_str(), &placed, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(placed.st_mode) &&
        placed.st_nlink == 1 && ledgerLists(final_path)) {
      if (::renameat(at.dir, final_name.c_str(), at.dir, at.name.c_str()) != 0)
        throw std::runtime_error("cannot go on writing " + path + ": " + std::strerror(errno));
      recordCreated(path);
    }
  }
  const int fd = ::openat(at.dir, at.name.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot go on writing " + path + ": " + std::strerror(errno));
  struct stat st;
  std::string why;
  if (::fstat(fd, &st) != 0) why = std::strerror(errno);
  else if (!S_ISREG(st.st_mode) || st.st_nlink != 1 || !ledgerLists(path)) why = "this tool did not write it there";
  else if (st.st_size < keep_bytes) why = "it is shorter than the checkpoint saw it (" + std::to_string(st.st_size) +
                                          " bytes, not " + std::to_string(keep_bytes) + ")";
  else if (::ftruncate(fd, keep_bytes) != 0 || ::lseek(fd, 0, SEEK_END) < 0) why = std::strerror(errno);
  std::FILE* f = why.empty() ? ::fdopen(fd, "a") : nullptr;
  if (!f) {
    if (why.empty()) why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot go on writing " + path + ": " + why);
  }
  return f;
}

void renameIntoPlace(const std::string& part, const std::string& path) {
  const PathWithin from = openWithin(part), to = openWithin(path);
  struct stat st;
  if (::fstatat(to.dir, to.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !ledgerLists(path) && holdsOutputFolder(path))
    refuseForeignFile(path);
  if (::renameat(from.dir, from.name.c_str(), to.dir, to.name.c_str()) != 0)
    throw std::runtime_error("cannot rename " + part + " to " + path + ": " + std::strerror(errno));
  recordCreated(path);
}

void makeFolder(const std::string& path) {
  const PathWithin at = openWithin(path);
  if (::mkdirat(at.dir, at.name.c_str(), 0755) == 0) {
    recordCreated(path);
    return;
  }
  const int error = errno;
  struct stat st;
  if (error == EEXIST && ::fstatat(at.dir, at.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
    if (S_ISDIR(st.st_mode)) return;
    if (S_ISLNK(st.st_mode))
      throw std::runtime_error("cannot use the folder " + path + ": a symbolic link stands there (refused, not followed)");
    throw std::runtime_error("cannot create the folder " + path + ": a file stands there");
  }
  throw std::runtime_error("cannot create the folder " + path + ": " + std::strerror(error));
}

void removeOwnFile(const std::string& path) {
  const PathWithin at = openWithin(path);
  struct stat st;
  if (::fstatat(at.dir, at.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode) && ledgerLists(path))
    ::unlinkat(at.dir, at.name.c_str(), 0);
}

}  // namespace gc
