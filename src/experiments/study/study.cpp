#include "experiments/study/study.hpp"
#include "experiments/study/study_tasks.hpp"
#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/stop_request.hpp"
#include "experiments/command_errors.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace gc {

namespace {

// Runs task(i) for i in [0, n) on `threads` threads; each task's exception is caught and reported.
// Once the study is asked to stop (stop_request.hpp) no task starts; the running ones checkpoint.
void parallelFor(int n, int threads, const std::function<void(int)>& task,
                 const std::function<void(int, const std::string&)>& failed) {
  std::atomic<int> next{0};
  auto worker = [&]() {
    for (int i = next++; i < n && !stopRequested(); i = next++) {
      try {
        task(i);
      } catch (const RunStopped&) {
        // Not a failure: a collapse left its checkpoint, a preparation nothing; the same command goes on.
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
  if (!rep.summary_csv.empty()) std::printf("summary: %s\n", rep.summary_csv.c_str());
  if (rep.stopped) {
    std::fprintf(stderr, "stopped by a signal: the runs in progress wrote checkpoints; the same command goes on "
                         "from them\n");
    return kExitStopped;
  }
  return rep.failed > 0 ? 1 : 0;
}

StudyReport runStudy(const std::vector<StudyColumn>& columns, const std::vector<StudyRun>& runs,
                     const std::string& out_dir, int threads, bool verbose) {
  const StudyPlan plan{columns, runs};
  StudyReport report;
  // The study folder stays open (and shared-locked) for the whole run, its ledger recording every
  // file of the study; each task opens it again for itself (runStudyTask).
  const StudyFolder study(out_dir);
  std::mutex lock;
  writeTaskList(plan, out_dir);  // the same plan a cluster runs, task by task
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  // Several tasks at once share the threads: each gets what is left when `threads` tasks run
  // side by side (the engine's results do not depend on its thread count).
  auto threadsPerTask = [&](std::size_t tasks) {
    return std::max(1, threads / std::max(1, std::min(threads, static_cast<int>(tasks))));
  };
  std::vector<std::string> column_failures;

  // 1. Columns: each prepared once, every collapse of it starts from the same packing.
  const int n_columns = static_cast<int>(columns.size());
  parallelFor(
      n_columns, threads,
      [&](int i) {
        const TaskResult t = runStudyTask(plan, out_dir, i, threadsPerTask(columns.size()));
        std::lock_guard<std::mutex> g(lock);
        ++(t.outcome == TaskOutcome::Prepared ? report.prepared : report.columns_reused);
        if (verbose && t.outcome == TaskOutcome::Prepared) std::printf("[%7.1f s] %s\n", elapsed(), t.line.c_str());
      },
      [&](int i, const std::string& what) {
        std::lock_guard<std::mutex> g(lock);
        column_failures.push_back("column " + columns[i].name + ": " + what);
      });

  // 2. Collapses not done yet (one made from other inputs is refused by its task and named by collect).
  const std::vector<StudyTask> tasks = studyTasks(plan);
  std::vector<int> todo;
  for (const StudyTask& t : tasks) {
    if (t.kind != StudyTask::Kind::Collapse) continue;
    if (taskDone(plan, out_dir, t.id))
      ++report.skipped;
    else
      todo.push_back(t.id);
  }
  if (verbose && report.skipped > 0)
    std::printf("%d of %zu runs already done: skipped\n", report.skipped, runs.size());
  std::atomic<int> done{0};
  std::map<int, std::string> run_errors;  // by task id, for the runs whose failure left no failed.txt
  parallelFor(
      static_cast<int>(todo.size()), threads,
      [&](int k) {
        const TaskResult t = runStudyTask(plan, out_dir, todo[k], threadsPerTask(todo.size()));
        const int n = ++done;
        std::lock_guard<std::mutex> g(lock);
        ++report.ran;
        if (verbose) {
          const double left = elapsed() / n * (static_cast<double>(todo.size()) - n);
          std::printf("[%7.1f s] %d/%zu %s; about %.0f s left\n", elapsed(), n, todo.size(), t.line.c_str(), left);
          std::fflush(stdout);
        }
      },
      [&](int k, const std::string& what) {
        std::lock_guard<std::mutex> g(lock);
        run_errors[todo[k]] = what;  // collect prefers the run's failed.txt where there is one
      });

  // 3. One table of every finished run; failed and foreign runs named.
  const StudyReport collected = collectStudy(plan, out_dir, run_errors);
  report.collected = collected.collected;
  report.summary_csv = collected.summary_csv;
  report.failures = column_failures;
  report.failures.insert(report.failures.end(), collected.failures.begin(), collected.failures.end());
  report.failed = static_cast<int>(report.failures.size());
  report.stopped = stopRequested() != 0;
  return report;
}

}  // namespace gc
