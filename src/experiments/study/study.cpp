#include "experiments/study/study.hpp"
#include "output/output_schema.hpp"


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <thread>

#include "output/csv_writer.hpp"
#include "experiments/run_directory.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/scene_fingerprint.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/column/preparation.hpp"

namespace gc {

namespace {

namespace fs = std::filesystem;

// Beside every packing (<packing>.origin.txt) and in every run folder (origin.txt): the
// fingerprint of the inputs it was made from, then their description.
std::string originText(const ColumnScene& scene, FingerprintScope scope) {
  return "fingerprint = " + sceneFingerprint(scene, scope) + "\n" + sceneDescription(scene, scope);
}

// "" when `path` holds the origin of `scene`, else why not.
std::string originMismatch(const std::string& path, const ColumnScene& scene, FingerprintScope scope) {
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return "it has no " + fs::path(path).filename().string() + " saying what it was made from";
  if (first != "fingerprint = " + sceneFingerprint(scene, scope))
    return "it was made from other inputs (" + path + " lists them)";
  return "";
}

// Runs task(i) for i in [0, n) on `threads` threads; each task's exception is caught and reported.
void parallelFor(int n, int threads, const std::function<void(int)>& task,
                 const std::function<void(int, const std::string&)>& failed) {
  std::atomic<int> next{0};
  auto worker = [&]() {
    for (int i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (const std::exception& e) {
        failed(i, e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, n)); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}


}  // namespace

int printStudyReport(const StudyReport& rep) {
  std::printf("columns: %d prepared, %d reused; runs: %d ran, %d skipped (already done), %d failed\n",
              rep.prepared, rep.columns_reused, rep.ran, rep.skipped, rep.failed);
  for (const auto& f : rep.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  std::printf("summary: %s\n", rep.summary_csv.c_str());
  return rep.failed > 0 ? 1 : 0;
}

StudyReport runStudy(const std::vector<StudyColumn>& columns, const std::vector<StudyRun>& runs,
                     const std::string& out_dir, int threads, bool verbose) {
  StudyReport report;
  std::mutex lock;
  prepareOutputDirectory(out_dir);
  fs::create_directories(out_dir + "/runs");
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  // Several tasks at once share the threads: each gets what is left when `threads` tasks run
  // side by side (the engine's results do not depend on its thread count).
  auto threadsPerTask = [&](std::size_t tasks) {
    return std::max(1, threads / std::max(1, std::min(threads, static_cast<int>(tasks))));
  };

  // 1. Columns: each prepared once, every collapse of it starts from the same packing.
  parallelFor(
      static_cast<int>(columns.size()), threads,
      [&](int i) {
        const StudyColumn& c = columns[i];
        const std::string origin = c.packing_path + ".origin.txt";
        if (fs::exists(c.packing_path)) {
          const std::string why = originMismatch(origin, c.scene, FingerprintScope::Preparation);
          if (!why.empty())
            throw std::runtime_error("the packing " + c.packing_path + " cannot be reused: " + why +
                                     "; remove it or give the study another --out");
          std::lock_guard<std::mutex> g(lock);
          ++report.columns_reused;
          return;
        }
        ColumnScene quiet = c.scene;
        quiet.run.progress = false;
        quiet.engine.world.threads = threadsPerTask(columns.size());
        PreparationReport prep;
        const Packing p = prepareColumn(quiet, &prep);
        fs::create_directories(fs::path(c.packing_path).parent_path());
        writeFileAtomically(origin, originText(c.scene, FingerprintScope::Preparation));
        savePacking(p, c.packing_path);
        std::lock_guard<std::mutex> g(lock);
        ++report.prepared;
        if (verbose)
          std::printf("[%7.1f s] column %s prepared: a = %.3f, x0 = %.4g m, %.2f s simulated in %.1f s\n",
                      elapsed(), c.name.c_str(), p.aspectRatio(), p.half_width_m, prep.settle_time_s,
                      prep.wall_s);
      },
      [&](int i, const std::string& what) {
        std::lock_guard<std::mutex> g(lock);
        report.failures.push_back("column " + columns[i].name + ": " + what);
      });

  // 2. Collapses.
  std::vector<int> todo;
  auto runDir = [&](const StudyRun& r) { return out_dir + "/" + schema::kRunsFolder + "/" + r.name; };
  std::vector<char> foreign(runs.size(), 0);  // finished runs made from other inputs: not collected
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const std::string dir = runDir(runs[i]);
    if (!fs::exists(dir + "/" + schema::kSummaryFile)) {
      todo.push_back(i);
      continue;
    }
    // Done, but only counted as this study's result when made from the same inputs.
    const std::string why = originMismatch(dir + "/origin.txt", runs[i].scene, FingerprintScope::Collapse);
    if (why.empty()) {
      ++report.skipped;
    } else {
      foreign[i] = 1;
      report.failures.push_back("run " + runs[i].name + " in " + dir + " is not this study's: " + why +
                                "; remove it or give the study another --out");
    }
  }
  if (verbose && report.skipped > 0)
    std::printf("%d of %zu runs already done: skipped\n", report.skipped, runs.size());
  std::atomic<int> done{0};
  parallelFor(
      static_cast<int>(todo.size()), threads,
      [&](int k) {
        const StudyRun& r = runs[todo[k]];
        ColumnScene scene = r.scene;
        scene.run.progress = false;
        scene.engine.world.threads = threadsPerTask(todo.size());
        const Packing packing = loadPacking(r.packing_path, scene.column);
        const std::string dir = runDir(r);
        prepareOutputDirectory(dir);
        writeFileAtomically(dir + "/origin.txt", originText(r.scene, FingerprintScope::Collapse));
        const CollapseSummary s = runCollapse(scene, packing, dir, r.name);
        const int n = ++done;
        std::lock_guard<std::mutex> g(lock);
        ++report.ran;
        if (verbose) {
          const double left = elapsed() / n * (static_cast<double>(todo.size()) - n);
          std::printf("[%7.1f s] %d/%zu %s: h_inf/h0 = %.4f, x* = %.3f, %s, %.1f s; about %.0f s left\n",
                      elapsed(), n, todo.size(), r.name.c_str(), s.h_inf_over_h0, s.x_star,
                      s.at_rest ? "at rest" : "max_tau", s.wall_s, left);
          std::fflush(stdout);
        }
      },
      [&](int k, const std::string& what) {
        std::lock_guard<std::mutex> g(lock);
        report.failures.push_back("run " + runs[todo[k]].name + ": " + what);
      });
  report.failed = static_cast<int>(report.failures.size());

  // 3. One table of every finished run.
  // Each run's summary is a header and one row: the header once, with a "run" column in front.
  std::string table;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (foreign[i]) continue;
    const StudyRun& r = runs[i];
    std::ifstream in(runDir(r) + "/" + schema::kSummaryFile);
    std::string line;
    for (bool header = true; std::getline(in, line); header = false) {
      if (header && table.empty()) table = "run," + line + "\n";
      if (!header) table += r.name + "," + line + "\n";
    }
  }
  if (table.empty()) {
    // No run finished: the header alone, so that the file says what it would hold.
    table = schema::kRunColumn;
    for (const std::string& c : schema::summaryColumns()) table += "," + c;
    table += "\n";
  }
  report.summary_csv = out_dir + "/" + schema::kSummaryFile;
  writeFileAtomically(report.summary_csv, table);
  return report;
}

}  // namespace gc
