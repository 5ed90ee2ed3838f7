// The manifest of a run (scene, seed, dt, version) so that a result can be traced to what produced
// it. The folder itself is an OutputFolder (output/output_folder.hpp), opened before anything runs.
#pragma once

#include <cstdint>
#include <string>

#include "engine/time_step.hpp"
#include "output/version.hpp"

namespace gc {


/// Writes dir/manifest.txt: tool version and git revision, scene file (and a copy of its text), seed, time step.
void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra = "");
/// The same with the scene's text given (a resumed run's, kept in its checkpoint).
void writeManifestWithText(const std::string& dir, const std::string& scene_file, const std::string& scene_text,
                           std::uint64_t seed, const TimeStep& dt, const std::string& extra);

}  // namespace gc
