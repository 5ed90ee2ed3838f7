// The output folder of a run: created and checked writable before anything runs, and a manifest
// (scene, seed, dt, version) so that a result can be traced to what produced it.
#pragma once

#include <cstdint>
#include <string>

#include "engine/time_step.hpp"

namespace gc {

/// The version of this tool, as in CMakeLists.txt.
std::string toolVersion();

/// Creates `dir` if needed and checks that a file can be written there; throws
/// std::runtime_error naming the folder otherwise.
void prepareOutputDirectory(const std::string& dir);

/// Writes dir/manifest.txt: tool version, scene file (and a copy of its text), seed, time step.
void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra = "");

}  // namespace gc
