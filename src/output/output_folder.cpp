#include "output/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "output/new_file.hpp"

namespace gc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormatLine = "granular_collapse output folder, format 1";
constexpr const char* kEntry = "file ";
// After an entry, the inode it had when this tool made it: a rerun removes a listed name only while
// the same file stands there, so a user's own file moved in under a tool output's name is kept.
constexpr const char* kInode = "inode ";

struct OpenFolder {
  const OutputFolder* folder;
  fs::path abs_dir;
  int fd;      // the marker and ledger
  int dir_fd;  // the folder itself, held from its opening: every file inside is reached from it
};

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::vector<OpenFolder>& registry() {
  static std::vector<OpenFolder> r;
  return r;
}

fs::path absoluteNormal(const std::string& p) { return fs::absolute(fs::path(p)).lexically_normal(); }

// `path` relative to `dir` when it lies inside it, else empty.
std::string inside(const fs::path& dir, const fs::path& path) {
  const fs::path rel = path.lexically_relative(dir);
  if (rel.empty() || *rel.begin() == "..") return "";
  const std::string s = rel.string();
  return s == "." ? "" : s;
}

// The innermost open folder holding `abs`; nullptr if none. Caller holds the registry mutex.
const OpenFolder* holderOf(const fs::path& abs, std::string* rel) {
  const OpenFolder* best = nullptr;
  std::size_t best_len = 0;
  for (const OpenFolder& f : registry()) {
    const std::string r = inside(f.abs_dir, abs);
    if (r.empty()) continue;
    const std::size_t len = f.abs_dir.string().size();
    if (!best || len > best_len) best = &f, best_len = len, *rel = r;
  }
  return best;
}

std::string readAll(int fd) {
  std::string text;
  char buf[65536];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

void writeAll(int fd, const std::string& text, const std::string& what) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write " + what + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

std::string newRunId() {
  std::random_device rd;
  std::ostringstream s;
  for (int i = 0; i < 4; ++i) {
    char part[5];
    std::snprintf(part, sizeof part, "%04x", rd() & 0xffffu);
    s << part;
  }
  return s.str();
}

// The marker's first three lines: the format, the tool, the run id; the ledger follows them.
std::string markerHeader(const std::string& tool, const std::string& id) {
  return std::string(kFormatLine) + "\ntool " + tool + "\nid " + id + "\n";
}

bool isHex16(const std::string& s) {
  return s.size() == 16 && std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

// A ledger entry that names a place inside the folder: relative, no "..", no empty part.
bool safeEntry(const std::string& rel) {
  if (rel.empty() || rel.front() == '/') return false;
  for (const auto& part : fs::path(rel))
    if (part == ".." || part == "." || part.empty()) return false;
  return true;
}

struct Ledger {
  bool valid = false;
  std::string tool, id;
  std::vector<std::string> entries;
  std::map<std::string, unsigned long long> inode;  // the last inode recorded for an entry
};

Ledger parseLedger(const std::string& text) {
  Ledger l;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kFormatLine) return l;
  if (!std::getline(in, line) || line.rfind("tool ", 0) != 0) return l;
  l.tool = line.substr(5);
  if (!std::getline(in, line) || line.rfind("id ", 0) != 0 || !isHex16(line.substr(3))) return l;
  l.id = line.substr(3);
  while (std::getline(in, line))
    if (line.rfind(kEntry, 0) == 0) {
      l.entries.push_back(line.substr(std::strlen(kEntry)));
    } else if (line.rfind(kInode, 0) == 0) {
      // "inode N REL"
      const std::string rest = line.substr(std::strlen(kInode));
      const std::size_t space = rest.find(' ');
      if (space != std::string::npos) l.inode[rest.substr(space + 1)] = std::strtoull(rest.c_str(), nullptr, 10);
    }
  l.valid = true;
  return l;
}

// Opens the folder holding `rel` below `root_fd`, one component at a time and following no link;
// -1 when a component is missing or is not a real folder, with that component in *failed (when
// given) and errno its open's.
int openParentNoFollow(int root_fd, const std::string& rel, std::string* leaf, std::string* failed = nullptr) {
  std::vector<std::string> parts;
  for (const auto& p : fs::path(rel)) parts.push_back(p.string());
  int fd = ::dup(root_fd);
  for (std::size_t i = 0; fd >= 0 && i + 1 < parts.size(); ++i) {
    const int next = ::openat(fd, parts[i].c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    const int error = errno;
    ::close(fd);
    if (next < 0 && failed) *failed = parts[i];
    errno = error;
    fd = next;
  }
  *leaf = parts.empty() ? "" : parts.back();
  return fd;
}

// The inode of `rel` in the open folder `f`, reached from its descriptor without following a
// link; false when nothing stands there.
bool inodeWithin(const OpenFolder& f, const std::string& rel, unsigned long long* inode) {
  std::string leaf;
  const int parent = openParentNoFollow(f.dir_fd, rel, &leaf);
  if (parent < 0) return false;
  struct stat st;
  const bool found = ::fstatat(parent, leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
  ::close(parent);
  if (found) *inode = static_cast<unsigned long long>(st.st_ino);
  return found;
}

// Removes the ledger's entries below `dir`, deepest first, following no link: a file or link is
// unlinked, a folder removed only if empty; an entry whose inode is recorded is removed only while
// that inode stands there (a file moved in under the name since is someone else's). Returns how many
// were removed.
int removeEntries(const std::string& dir, std::vector<std::string> entries,
                  const std::map<std::string, unsigned long long>& inode) {
  const int root = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (root < 0) return 0;
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  std::stable_sort(entries.begin(), entries.end(), [](const std::string& a, const std::string& b) {
    return std::count(a.begin(), a.end(), '/') > std::count(b.begin(), b.end(), '/');
  });
  int removed = 0;
  for (const std::string& rel : entries) {
    if (!safeEntry(rel) || rel == kMarkerFile) continue;
    std::string leaf;
    const int parent = openParentNoFollow(root, rel, &leaf);
    if (parent < 0) continue;
    struct stat st;
    const auto made = inode.find(rel);
    if (::fstatat(parent, leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 &&
        (made == inode.end() || made->second == static_cast<unsigned long long>(st.st_ino))) {
      const bool folder = S_ISDIR(st.st_mode);
      if (::unlinkat(parent, leaf.c_str(), folder ? AT_REMOVEDIR : 0) == 0) ++removed;
    }
    ::close(parent);
  }
  ::close(root);
  return removed;
}

// The pid holding a flock on the file of `fd`, from /proc/locks ("" if not found).
std::string lockHolder(int fd) {
  struct stat st;
  if (::fstat(fd, &st) != 0) return "";
  std::ifstream in("/proc/locks");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string id, kind, mode, rw, pid, where;
    if (!(f >> id >> kind)) continue;
    if (kind == "->") f >> kind;  // a waiting entry
    if (!(f >> mode >> rw >> pid >> where) || kind != "FLOCK") continue;
    const std::size_t colon = where.rfind(':');
    if (colon != std::string::npos && where.substr(colon + 1) == std::to_string(st.st_ino) &&
        pid != std::to_string(::getpid()))
      return pid;
  }
  return "";
}

bool folderIsEmpty(const std::string& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec);
}

}  // namespace

OutputFolder::OutputFolder(std::string dir, std::string tool, FolderUse use, FolderLock lock)
    : dir_(std::move(dir)), tool_(std::move(tool)) {
  if (dir_.empty()) throw std::runtime_error("the output folder is an empty path");
  if (dir_.find('\n') != std::string::npos || dir_.find('\r') != std::string::npos)
    throw std::runtime_error("the output folder name holds a line break: give another --out");
  struct stat st;
  if (::stat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw std::runtime_error("the output folder " + dir_ + " is a file, not a folder");
  } else {
    const fs::path parent = fs::path(dir_).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
    if (ec) throw std::runtime_error("cannot create the output folder " + dir_ + ": " + ec.message());
    makeFolder(dir_);
    created_ = true;
  }
  const std::string marker = dir_ + "/" + kMarkerFile;
  // The folder as it stands now, held for the run: a folder swapped for a link or another folder
  // under the same name later is not written through (openWithin reaches every file from here).
  dir_fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd_ < 0) throw std::runtime_error("cannot open the output folder " + dir_ + ": " + std::strerror(errno));
  fd_ = ::open(marker.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0 && errno == ENOENT) {
    if (!folderIsEmpty(dir_))
      throw std::runtime_error("the output folder " + dir_ + " holds files that this tool did not write (it has no " +
                               kMarkerFile + "): give a new or empty folder as --out, or move the files away");
    fd_ = ::open(marker.c_str(), O_RDWR | O_APPEND | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno == EEXIST) fd_ = ::open(marker.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  }
  if (fd_ < 0) {
    const int error = errno;
    throw std::runtime_error("cannot open " + marker + ": " +
                             (error == ELOOP ? std::string("it is a symbolic link (refused, not followed)") : std::strerror(error)));
  }
  auto fail = [&](const std::string& why) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(why);
  };
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1)
    fail(marker + " is not a plain file of this tool (a link to another file?): give another --out");

  // Exclusive first: the holder writes the header of a new folder. A shared holder (a study's
  // processes) then steps down to a shared lock, which others can share.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool shared_ok = lock == FolderLock::Shared && ::flock(fd_, LOCK_SH | LOCK_NB) == 0;
    if (!shared_ok) {
      const std::string pid = lockHolder(fd_);
      fail("the output folder " + dir_ + " is in use by another process" + (pid.empty() ? "" : " (pid " + pid + ")") +
           ": wait for it to finish, or give another --out");
    }
  }
  const std::string text = readAll(fd_);
  const bool locked_alone = lock == FolderLock::Exclusive || ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  if (text.empty()) {
    if (!locked_alone) fail("the output folder " + dir_ + " is being set up by another process: try again");
    id_ = newRunId();
    writeAll(fd_, markerHeader(tool_, id_), marker);
  } else {
    const Ledger ledger = parseLedger(text);
    if (!ledger.valid)
      fail(marker + " is not this tool's marker (its first lines do not verify): give a new or empty folder as --out");
    if (ledger.tool != tool_)
      fail("the output folder " + dir_ + " holds the output of " + ledger.tool + ", not of " + tool_ +
           ": give another --out");
    id_ = ledger.id;
    if (use == FolderUse::Fresh) {
      if (!locked_alone) fail("the output folder " + dir_ + " is in use by another process: give another --out");
      removed_ = removeEntries(dir_, ledger.entries, ledger.inode);
      id_ = newRunId();
      if (::ftruncate(fd_, 0) != 0) fail("cannot rewrite " + marker + ": " + std::strerror(errno));
      writeAll(fd_, markerHeader(tool_, id_), marker);
    }
  }
  if (lock == FolderLock::Shared) ::flock(fd_, LOCK_SH);  // converts: other processes of the study may join
  std::lock_guard<std::mutex> g(registryMutex());
  registry().push_back({this, absoluteNormal(dir_), fd_, dir_fd_});
}

OutputFolder::~OutputFolder() {
  {
    std::lock_guard<std::mutex> g(registryMutex());
    auto& r = registry();
    r.erase(std::remove_if(r.begin(), r.end(), [&](const OpenFolder& f) { return f.folder == this; }), r.end());
  }
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

void OutputFolder::discard() {
  std::string text;
  {
    std::lock_guard<std::mutex> g(registryMutex());
    text = readAll(fd_);
  }
  const Ledger ledger = parseLedger(text);
  removeEntries(dir_, ledger.entries, ledger.inode);
  if (::ftruncate(fd_, 0) == 0)
    writeAll(fd_, markerHeader(tool_, id_), dir_ + "/" + kMarkerFile);
  if (!created_) return;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec))
    if (e.path().filename() != kMarkerFile) return;
  ::unlink((dir_ + "/" + kMarkerFile).c_str());
  ::rmdir(dir_.c_str());
}

void recordCreated(const std::string& path) {
  const fs::path abs = absoluteNormal(path);
  std::lock_guard<std::mutex> g(registryMutex());
  std::string rel;
  const OpenFolder* f = holderOf(abs, &rel);
  if (!f || rel == kMarkerFile) return;
  std::string lines = std::string(kEntry) + rel + "\n";
  unsigned long long inode = 0;  // as it was made
  if (inodeWithin(*f, rel, &inode)) lines += std::string(kInode) + std::to_string(inode) + " " + rel + "\n";
  writeAll(f->fd, lines, f->abs_dir.string() + "/" + kMarkerFile);
}

PathWithin::~PathWithin() {
  if (dir >= 0) ::close(dir);
}

PathWithin openWithin(const std::string& path) {
  const fs::path abs = absoluteNormal(path);
  PathWithin p;
  std::string rel;
  int from = -1;
  {
    std::lock_guard<std::mutex> g(registryMutex());
    const OpenFolder* f = holderOf(abs, &rel);
    if (!f) {
      p.name = path;
      return p;  // inside no output folder: the path as it is
    }
    from = ::dup(f->dir_fd);
  }
  if (from < 0) throw std::runtime_error("cannot reach " + path + ": " + std::strerror(errno));
  std::string failed;
  p.dir = openParentNoFollow(from, rel, &p.name, &failed);
  const int error = errno;
  ::close(from);
  if (p.dir < 0)
    throw std::runtime_error("cannot write " + path + ": its folder " + failed +
                             (error == ELOOP || error == ENOTDIR ? " is a symbolic link or not a folder (refused, not followed)"
                                                                 : std::string(": ") + std::strerror(error)));
  return p;
}

bool holdsOutputFolder(const std::string& path) {
  const fs::path abs = absoluteNormal(path);
  std::lock_guard<std::mutex> g(registryMutex());
  std::string rel;
  return holderOf(abs, &rel) != nullptr;
}

bool ledgerLists(const std::string& path) {
  const fs::path abs = absoluteNormal(path);
  std::lock_guard<std::mutex> g(registryMutex());
  std::string rel;
  const OpenFolder* f = holderOf(abs, &rel);
  if (!f) return false;
  const Ledger l = parseLedger(readAll(f->fd));
  if (std::find(l.entries.begin(), l.entries.end(), rel) == l.entries.end()) return false;
  // Listed, and still the file this tool made there (not another moved in under its name).
  const auto made = l.inode.find(rel);
  if (made == l.inode.end()) return true;  // a ledger of a version that recorded no inodes
  unsigned long long inode = 0;
  return inodeWithin(*f, rel, &inode) && inode == made->second;
}

}  // namespace gc
