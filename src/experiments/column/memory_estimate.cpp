#include "experiments/column/memory_estimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "scene/table_reader.hpp"

namespace gc {

double estimatedMemory_bytes(const ColumnSpec& c) {
  return 100e6 + 2048.0 * c.grains * c.grain.spheres();
}

double availableMemory_bytes() {
  double available = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") available = kb * 1024;
    std::string unit;
    std::getline(meminfo, unit);
  }
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double as = static_cast<double>(limit.rlim_cur);
    available = available > 0 ? std::min(available, as) : as;
  }
  return available;
}

void refuseColumnsBeyondMemory(const ColumnSpec& c, const std::string& file) {
  const double need = estimatedMemory_bytes(c), have = availableMemory_bytes();
  if (have <= 0 || need <= have) return;
  std::ostringstream s;
  s << file << ": [column] grains = " << c.grains << " needs about " << need / 1e6 << " MB (2 kB per grain shape and "
    << "100 MB for the program), and " << have / 1e6 << " MB are available (memory or ulimit -v): pour fewer grains";
  throw SceneError(s.str());
}

}  // namespace gc
