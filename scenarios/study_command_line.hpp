// The command line shared by the study executables: SCENE --out DIR [--threads N] [--quick].
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <string>
#include <thread>

namespace gc {

struct StudyCommandLine {
  std::string scene_file, out_dir;
  int threads = 0;  // after parsing: collapses at once, one per core unless given
  bool quick = false;

  /// Adds the options to `app` (`quick_help` empty: no --quick flag).
  void addTo(CLI::App& app, const std::string& scene_help, const std::string& quick_help) {
    app.add_option("scene", scene_file, scene_help)
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--out", out_dir, "study folder (created if needed; finished runs are kept)")->required();
    app.add_option("--threads", threads, "collapses at once, 1 ... 64 (default: one per core)")->check(CLI::Range(1, 64));
    if (!quick_help.empty()) app.add_flag("--quick", quick, quick_help);
  }

  /// One collapse per core unless --threads was given.
  int resolvedThreads() const {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
};

}  // namespace gc
