// The memory a column needs, estimated before anything is allocated: Box2D's tree allocator does
// not survive a failed allocation (it crashes), so a column too large for the machine is refused
// with its estimate instead. Measured here: 6.1 MB of peak resident memory for 1000 grains and
// 8.6 MB for 4000 (`/usr/bin/time -f %M collapse`), about 0.85 kB per grain; the estimate takes
// 2 kB per circle or capsule (the pair list and the broadphase tree double when they grow) and
// 100 MB for the program itself (its libraries count against an address-space limit).
#pragma once

#include <string>

#include "experiments/column/column_scene.hpp"

namespace gc {

/// Bytes a collapse of `c` may use at its peak.
double estimatedMemory_bytes(const ColumnSpec& c);

/// The smaller of the address-space limit (ulimit -v) and the memory available (MemAvailable of
/// /proc/meminfo plus what this process holds); 0 when neither can be read.
double availableMemory_bytes();

/// Throws SceneError naming the file, [column] grains, the estimate and what is available.
void refuseColumnsBeyondMemory(const ColumnSpec& c, const std::string& file);

}  // namespace gc
