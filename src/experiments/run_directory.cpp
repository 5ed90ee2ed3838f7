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

bool prepareRunDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  if (existed && !fs::is_directory(dir, ec)) throw std::runtime_error("the output folder " + dir + " is a file");
  if (existed && !fs::is_empty(dir, ec)) {
    if (!fs::exists(fs::path(dir) / "manifest.txt"))
      throw std::runtime_error("the output folder " + dir +
                               " is not empty and holds no earlier run (no manifest.txt): give a new or empty folder");
    // An earlier run of this tool: remove what a run writes, keep anything else.
    int removed = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      const bool owned = name == "summary.csv" || name == "timeseries.csv" || name == "packing.csv" ||
                         name == "manifest.txt" || name == "snapshots" || name == "paraview" ||
                         name.rfind("height_runout.", 0) == 0 || e.path().extension() == ".part";
      if (owned) removed += static_cast<int>(fs::remove_all(e.path(), ec));
    }
    std::fprintf(stderr, "note: %s held an earlier run; its %d output files were removed\n", dir.c_str(), removed);
  }
  prepareOutputDirectory(dir);
  return !existed;
}

void removeIfEmpty(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec) && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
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
