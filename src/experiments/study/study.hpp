// A study: many collapses, each in its own folder, from columns prepared once. Locally they run one
// per core (runStudy); on a cluster each is a task of a job array (study_tasks.hpp), and both go
// through the same tasks, so they give the same rows. A run whose summary.csv exists is done and
// skipped, so an interrupted study resumes where it stopped; the summary rows of all runs are
// collected into one CSV.
#pragma once

#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"

namespace gc {

/// One column to prepare (or load, if its packing file exists already).
struct StudyColumn {
  std::string name;          // e.g. "a2.00"
  ColumnScene scene;         // the preparation's physics and [column]
  std::string packing_path;  // where its packing is saved
};

struct StudyRun {
  std::string name;          // e.g. "a2.00_mu0.50_g1.00": the run's folder under runs/
  ColumnScene scene;         // the collapse's physics
  std::string packing_path;  // the column it collapses
};

/// A study's columns and the collapses of them (study_grid.hpp makes the two studies' plans).
struct StudyPlan {
  std::vector<StudyColumn> columns;
  std::vector<StudyRun> runs;
};

struct StudyReport {
  int prepared = 0, columns_reused = 0;
  int ran = 0, skipped = 0, failed = 0;
  int collected = 0;  // rows in summary.csv
  std::vector<std::string> failures;
  std::string summary_csv;
  bool stopped = false;  // asked to stop (SIGTERM, SIGINT): the runs in progress checkpointed
};

/// Prints what a study did (columns prepared and reused, runs done, skipped and failed, each
/// failure) and returns the exit code of a study executable: 0, 1 if a run failed, 4
/// (kExitStopped) if it was asked to stop.
int printStudyReport(const StudyReport& report);

/// Prepares the columns, then runs every run not yet done, `threads` at a time, and writes
/// out_dir/summary.csv with one row per finished run (extra leading column: run).
StudyReport runStudy(const std::vector<StudyColumn>& columns, const std::vector<StudyRun>& runs,
                     const std::string& out_dir, int threads, bool verbose = true);

}  // namespace gc
