#include "experiments/run_directory.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "output/csv_writer.hpp"

namespace gc {

void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra) {
  std::ifstream in(scene_file);
  std::ostringstream text;
  text << in.rdbuf();
  writeManifestWithText(dir, scene_file, text.str(), seed, dt, extra);
}

void writeManifestWithText(const std::string& dir, const std::string& scene_file, const std::string& scene_text,
                           std::uint64_t seed, const TimeStep& dt, const std::string& extra) {
  std::ostringstream m;
  m << "tool = granular_collapse " << toolVersion() << "\n"
    << "revision = " << gitRevision() << "\n"
    << "scene = " << scene_file << "\n"
    << "seed = " << seed << "\n"
    << dt.describe() << "\n"
    << extra << "\n--- scene file ---\n" << scene_text;
  writeFileAtomically(dir + "/manifest.txt", m.str());
}

}  // namespace gc
