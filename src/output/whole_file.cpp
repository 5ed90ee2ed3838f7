#include "output/whole_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gc {

std::string readWholeFile(const std::string& path, long long max_bytes, const std::string& what, std::string* bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::strerror(errno);
  struct stat st;
  std::string why;
  if (::fstat(fd, &st) != 0) why = std::strerror(errno);
  else if (!S_ISREG(st.st_mode)) why = "not a regular file";
  else if (st.st_size > max_bytes) why = "larger than any " + what + " (" + std::to_string(st.st_size) + " bytes)";
  // Written whole, a file is not mostly holes.
  else if (st.st_size > (1 << 20) && static_cast<long long>(st.st_blocks) * 512 < st.st_size / 2)
    why = "a sparse file (" + std::to_string(st.st_size) + " bytes, " + std::to_string(st.st_blocks * 512LL) +
          " on the disk): not a " + what + " this tool wrote";
  if (why.empty()) {
    bytes->resize(static_cast<std::size_t>(st.st_size));
    std::size_t done = 0;
    while (done < bytes->size()) {
      const ssize_t n = ::read(fd, bytes->data() + done, bytes->size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        why = n < 0 ? std::strerror(errno) : "shorter than its size";
        break;
      }
      done += static_cast<std::size_t>(n);
    }
  }
  ::close(fd);
  return why;
}

}  // namespace gc
