// The manifest of a run (scene, seed, dt, version) so that a result can be traced to what produced
// it. The folder itself is an OutputFolder (output/output_folder.hpp), opened before anything runs.
#pragma once

#include <cstdint>
#include <string>

#include "engine/time_step.hpp"

namespace gc {

/// The version of this tool, as in CMakeLists.txt.
std::string toolVersion();

/// Writes dir/manifest.txt: tool version, scene file (and a copy of its text), seed, time step.
void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra = "");

}  // namespace gc
