// The command line shared by the study executables:
//   SCENE --out DIR [--threads N] [--quick]   run the whole study here, N collapses at once
//   SCENE --out DIR --plan                    write DIR/tasks.csv (and DIR/todo.txt) and stop
//   SCENE --out DIR --task ID [--threads N]   run one task of the plan (a Slurm array element)
//   SCENE --out DIR --collect                 write DIR/summary.csv from the finished runs
// The plan is made from the scene each time, so every call must give the same SCENE (and --quick);
// --task and --collect refuse a DIR whose tasks.csv another scene planned.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/stop_request.hpp"
#include "experiments/command_errors.hpp"
#include "experiments/study/study.hpp"
#include "experiments/study/study_tasks.hpp"

namespace gc {

struct StudyCommandLine {
  std::string scene_file, out_dir;
  int threads = 0;  // after parsing: collapses at once (a whole study) or engine threads (--task)
  bool quick = false;
  bool plan = false, collect = false;
  int task = -1;

  /// Adds the options to `app` (`quick_help` empty: no --quick flag; `tasks` false: no --plan,
  /// --task, --collect, for a tool that runs its study whole).
  void addTo(CLI::App& app, const std::string& scene_help, const std::string& quick_help, bool tasks = true) {
    app.add_option("scene", scene_file, scene_help)
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--out", out_dir, "study folder (created if needed; finished runs are kept)")->required();
    app.add_option("--threads", threads,
                   "collapses at once, 1 ... 64 (default: one per core); with --task, the threads of its "
                   "collapse (default: SLURM_CPUS_PER_TASK, else 1)")
        ->check(CLI::Range(1, 64));
    if (!quick_help.empty()) app.add_flag("--quick", quick, quick_help);
    if (!tasks) return;
    auto* p = app.add_flag("--plan", plan, "write DIR/tasks.csv (one row per preparation and collapse) and DIR/todo.txt, then stop");
    auto* t = app.add_option("--task", task, "run task ID of DIR/tasks.csv only (0 ... tasks - 1)")->check(gc::kDecimalDigits);
    auto* c = app.add_flag("--collect", collect, "write DIR/summary.csv from the finished runs, naming missing and failed tasks");
    p->excludes(t)->excludes(c);
    t->excludes(c);
  }

  /// A whole study: one collapse per core unless --threads was given.
  int resolvedThreads() const {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  /// One task: --threads, else the cores Slurm gave the task, else 1.
  int taskThreads() const {
    if (threads > 0) return threads;
    const char* slurm = std::getenv("SLURM_CPUS_PER_TASK");
    const int n = slurm ? std::atoi(slurm) : 0;
    return n > 0 ? std::min(n, 64) : 1;
  }

  /// Runs what the command line asks of `study` and returns the exit code: 0; 1 when a task or run
  /// failed, or --collect found runs missing; exceptions (bad input: 2) are the caller's.
  int run(const StudyPlan& study) const {
    // SIGTERM (a scheduler's time limit, scenarios/slurm/) and Ctrl-C from now on: the runs in
    // progress write checkpoints, and the same command goes on from them.
    installStopHandler();
    if (plan) {
      const TasksToDo todo = writeTaskList(study, out_dir);
      std::printf("%s/tasks.csv: %zu preparations (tasks 0-%zu) and %zu collapses; to do: %d preparations [%s], "
                  "%d collapses [%s] (%s/todo.txt)\n",
                  out_dir.c_str(), study.columns.size(), study.columns.size() - 1, study.runs.size(),
                  todo.prepare_count, todo.prepare.c_str(), todo.collapse_count, todo.collapse.c_str(), out_dir.c_str());
      return 0;
    }
    if (task >= 0) {
      checkTaskList(study, out_dir);
      try {
        const TaskResult r = runStudyTask(study, out_dir, task, taskThreads());
        std::printf("task %d: %s\n", task, r.line.c_str());
        return 0;
      } catch (const RunStopped& e) {
        std::fprintf(stderr, "task %d: %s; the same command goes on from it\n", task, e.what());
        return kExitStopped;
      } catch (const std::out_of_range& e) {
        throw std::invalid_argument(e.what());
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "failed: %s\n", e.what());
        return 1;
      }
    }
    if (collect) {
      checkTaskList(study, out_dir);
      const StudyReport r = collectStudy(study, out_dir);
      for (const auto& f : r.failures) std::fprintf(stderr, "missing: %s\n", f.c_str());
      if (!r.summary_csv.empty())
        std::printf("%d of %zu runs collected into %s\n", r.collected, study.runs.size(), r.summary_csv.c_str());
      return r.failures.empty() ? 0 : 1;
    }
    return printStudyReport(runStudy(study.columns, study.runs, out_dir, resolvedThreads()));
  }
};

}  // namespace gc
