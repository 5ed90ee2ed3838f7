// A study as a plan of independent tasks, so that a scheduler (a Slurm job array, GNU parallel, or
// runStudy's threads) can run them in any order, on any machine that sees the study folder:
//
//   ids 0 ... C-1       prepare column i (its packing, packings/<name>.csv)
//   ids C ... C+R-1     collapse run i (runs/<name>/), depending on its column's preparation
//
// A task that finds its output done returns at once; a collapse whose packing is missing prepares
// it first. Whoever prepares a column or runs a collapse holds a lock on it (<packing>.lock,
// runs/<name>.lock), so two processes never write the same files and the second finds the work
// done. A task stopped half-way (killed, time limit, preemption) leaves only files that do not look
// complete (".part" files, no summary.csv), and the next attempt starts that run again from nothing.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiments/study/study.hpp"
#include "output/output_folder.hpp"

namespace gc {

/// The study folder (output_folder.hpp), shared by every process of the study: its tasks
/// coordinate through FileLock. runStudy, each task and collect open it for as long as they run.
class StudyFolder {
 public:
  explicit StudyFolder(const std::string& dir) : folder_(dir, "study", FolderUse::Resume, FolderLock::Shared) {}

 private:
  OutputFolder folder_;
};

struct StudyTask {
  enum class Kind { Prepare, Collapse };
  int id = 0;
  Kind kind = Kind::Prepare;
  int index = 0;        // into plan.columns (Prepare) or plan.runs (Collapse)
  int depends_on = -1;  // a collapse: the id of its column's preparation (-1: a packing of its own)
  std::string name;
};

/// The plan's tasks, preparations first (their ids are the array indices of the Slurm files).
std::vector<StudyTask> studyTasks(const StudyPlan& plan);

/// The text of tasks.csv: one row per task (id, kind, name, depends_on, shape, grains, aspect_ratio,
/// mu, g_over_g0, seed, output, memory_mb), paths relative to the study folder; memory_mb is the
/// estimate the engine refuses columns by (memory_estimate.hpp), the --mem a task needs.
std::string taskListCsv(const StudyPlan& plan, const std::string& out_dir);

/// Throws std::runtime_error when out_dir/tasks.csv exists and is another plan's (the scene or
/// the grid changed since --plan, so task ids would name other runs).
void checkTaskList(const StudyPlan& plan, const std::string& out_dir);

/// The tasks not done yet, as Slurm --array lists ("0-9", "12,15-79"; "" for none).
struct TasksToDo {
  std::string prepare, collapse;
  int prepare_count = 0, collapse_count = 0;
};
TasksToDo tasksToDo(const StudyPlan& plan, const std::string& out_dir);

/// Writes out_dir/tasks.csv (the plan) and out_dir/todo.txt (what it is still to do, returned).
TasksToDo writeTaskList(const StudyPlan& plan, const std::string& out_dir);

/// True when task `id`'s output exists, made from this plan's inputs.
bool taskDone(const StudyPlan& plan, const std::string& out_dir, int id);

enum class TaskOutcome { Prepared, Reused, Ran, AlreadyDone };

struct TaskResult {
  TaskOutcome outcome = TaskOutcome::AlreadyDone;
  std::string line;  // what was done, for a log: "column a2 prepared: a = 2.013, ..."
};

/// Runs task `id` with `threads` engine threads. Throws std::out_of_range for an id outside the
/// plan and std::runtime_error (naming the task) when it fails; a failed collapse leaves
/// runs/<name>/failed.txt saying why, for collectStudy().
TaskResult runStudyTask(const StudyPlan& plan, const std::string& out_dir, int id, int threads);

/// Writes out_dir/summary.csv from the finished runs (a "run" column in front of each run's
/// summary row, in plan order) and lists in `failures` every run that is missing, failed or made
/// from other inputs, with its task id. `errors` (task id -> message) are failures the caller saw
/// thrown by runStudyTask that left no failed.txt behind (the run folder could not be made, say):
/// a missing run is reported with its message.
StudyReport collectStudy(const StudyPlan& plan, const std::string& out_dir,
                         const std::map<int, std::string>& errors = {});

}  // namespace gc
