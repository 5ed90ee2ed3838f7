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

/// The folder of one collapse run: created if needed, or an earlier run's folder (it holds
/// manifest.txt), whose outputs are removed so that no old snapshot stands beside the new ones. A
/// folder holding anything else is refused (std::runtime_error naming it). Returns true when the
/// folder was created (the caller removes it again if the run fails before writing anything).
bool prepareRunDirectory(const std::string& dir);

/// Removes `dir` if it is empty (a run that failed before writing anything leaves no folder).
void removeIfEmpty(const std::string& dir);

/// Writes dir/manifest.txt: tool version, scene file (and a copy of its text), seed, time step.
void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra = "");

}  // namespace gc
