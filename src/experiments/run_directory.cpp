#include "experiments/run_directory.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "output/csv_writer.hpp"

#ifndef GC_VERSION
#define GC_VERSION "unknown"
#endif

namespace gc {

std::string toolVersion() { return GC_VERSION; }

void prepareOutputDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir + ": " + ec.message());
  const std::string probe = dir + "/.write_test";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw std::runtime_error("the output folder " + dir + " cannot be written");
  std::fclose(f);
  std::filesystem::remove(probe, ec);
}

void writeManifest(const std::string& dir, const std::string& scene_file, std::uint64_t seed,
                   const TimeStep& dt, const std::string& extra) {
  std::ostringstream m;
  m << "tool = granular_collapse " << toolVersion() << "\n"
    << "scene = " << scene_file << "\n"
    << "seed = " << seed << "\n"
    << dt.describe() << "\n"
    << extra << "\n--- scene file ---\n";
  std::ifstream in(scene_file);
  m << in.rdbuf();
  writeFileAtomically(dir + "/manifest.txt", m.str());
}

}  // namespace gc
