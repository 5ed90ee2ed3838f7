// An exclusive lock on a file (flock), held for the lifetime of the object: how study tasks that run
// as separate processes (a Slurm array, GNU parallel, the local threads) agree that one of them
// prepares a column, or runs a collapse, while the others wait and then find it done. flock locks
// belong to the open file, so threads of one process exclude each other too; on NFS, Linux maps
// flock to fcntl locks, which the server honours.
#pragma once

#include <string>

namespace gc {

class FileLock {
 public:
  /// Creates `path` if needed and waits until the lock is ours; throws std::runtime_error naming
  /// the file if it cannot be opened.
  explicit FileLock(const std::string& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace gc
