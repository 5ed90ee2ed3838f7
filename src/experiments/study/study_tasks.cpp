#include "experiments/study/study_tasks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/column/preparation.hpp"
#include "experiments/column/scene_fingerprint.hpp"
#include "experiments/run_directory.hpp"
#include "experiments/study/file_lock.hpp"
#include "output/csv_reader.hpp"
#include "output/csv_writer.hpp"
#include "output/number_format.hpp"
#include "output/new_file.hpp"
#include "output/output_folder.hpp"
#include "output/output_schema.hpp"
#include "output/whole_file.hpp"

namespace gc {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFailedFile = "failed.txt";  // in a run folder: why its task failed
constexpr const char* kOriginFile = "origin.txt";  // in a run folder: the inputs it was made from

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

std::string runDir(const std::string& out_dir, const StudyRun& r) {
  return out_dir + "/" + schema::kRunsFolder + "/" + r.name;
}

// The column whose packing a run collapses (-1: none of the plan's, a packing of its own).
int columnOf(const StudyPlan& plan, const StudyRun& r) {
  for (std::size_t c = 0; c < plan.columns.size(); ++c)
    if (plan.columns[c].packing_path == r.packing_path) return static_cast<int>(c);
  return -1;
}

enum class RunState { Done, Foreign, Failed, Missing };

RunState runState(const std::string& dir, const StudyRun& r, std::string* why = nullptr) {
  if (fs::exists(dir + "/" + schema::kSummaryFile)) {
    const std::string mismatch = originMismatch(dir + "/" + kOriginFile, r.scene, FingerprintScope::Collapse);
    if (why) *why = mismatch;
    return mismatch.empty() ? RunState::Done : RunState::Foreign;
  }
  if (fs::exists(dir + "/" + kFailedFile)) {
    if (why) {
      std::ifstream in(dir + "/" + kFailedFile);
      std::getline(in, *why);
    }
    return RunState::Failed;
  }
  return RunState::Missing;
}

bool packingDone(const StudyColumn& c) {
  return fs::exists(c.packing_path) &&
         originMismatch(c.packing_path + ".origin.txt", c.scene, FingerprintScope::Preparation).empty();
}

// Prepares the column unless its packing exists (made from the same inputs: reused; else refused).
TaskResult preparePacking(const StudyColumn& c, int threads) {
  makeFolder(fs::path(c.packing_path).parent_path().string());
  FileLock lock(c.packing_path + ".lock");
  const std::string origin = c.packing_path + ".origin.txt";
  if (fs::exists(c.packing_path)) {
    const std::string why = originMismatch(origin, c.scene, FingerprintScope::Preparation);
    if (!why.empty())
      throw std::runtime_error("the packing " + c.packing_path + " cannot be reused: " + why +
                               "; remove it or give the study another --out");
    return {TaskOutcome::Reused, "column " + c.name + " reused: " + c.packing_path};
  }
  ColumnScene quiet = c.scene;
  quiet.run.progress = false;
  quiet.engine.world.threads = threads;
  PreparationReport prep;
  const Packing p = prepareColumn(quiet, &prep);
  // The origin first: a packing is only ever read beside the origin it was made from.
  writeFileAtomically(origin, originText(c.scene, FingerprintScope::Preparation));
  savePacking(p, c.packing_path);
  char line[256];
  std::snprintf(line, sizeof line, "column %s prepared: a = %.3f, x0 = %.4g m, %.2f s simulated in %.1f s",
                c.name.c_str(), p.aspectRatio(), p.half_width_m, prep.settle_time_s, prep.wall_s);
  return {TaskOutcome::Prepared, line};
}

TaskResult collapseRun(const StudyPlan& plan, const std::string& out_dir, const StudyRun& r, int threads) {
  const std::string dir = runDir(out_dir, r);
  makeFolder(out_dir + "/" + schema::kRunsFolder);
  FileLock lock(dir + ".lock");
  std::string why;
  switch (runState(dir, r, &why)) {
    case RunState::Done:
      return {TaskOutcome::AlreadyDone, "run " + r.name + " already done"};
    case RunState::Foreign:
      throw std::runtime_error("run " + r.name + " in " + dir + " is not this study's: " + why +
                               "; remove it or give the study another --out");
    case RunState::Failed:
    case RunState::Missing:
      break;
  }
  // A run stopped with a checkpoint of this run's inputs goes on from it (collapse_checkpoint.hpp).
  // Any other run that failed or was stopped before its summary starts again from nothing: what
  // the stopped attempt wrote (its folder's ledger lists it) goes, so that no snapshot of it stands
  // beside the new run's; nothing else in the folder is touched.
  const bool resume = !fs::exists(dir + "/" + kFailedFile) && hasCheckpoint(dir) &&
                      originMismatch(dir + "/" + kOriginFile, r.scene, FingerprintScope::Collapse).empty();
  std::optional<OutputFolder> folder;
  // A run that starts from its packing opens its folder fresh (which removes what an earlier
  // attempt wrote, its origin.txt included) and then says again what it is made from: without
  // that line the finished run would not be recognised as this study's.
  auto startFresh = [&] {
    folder.reset();
    folder.emplace(dir, "collapse", FolderUse::Fresh);
    writeFileAtomically(dir + "/" + kOriginFile, originText(r.scene, FingerprintScope::Collapse));
  };
  if (resume)
    folder.emplace(dir, "collapse", FolderUse::Resume);
  else
    startFresh();
  try {
    const int column = columnOf(plan, r);
    if (column >= 0) preparePacking(plan.columns[column], threads);
    ColumnScene scene = r.scene;
    scene.run.progress = false;
    scene.engine.world.threads = threads;
    const Packing packing = loadPacking(r.packing_path, scene.column, scene.engine.allow_initial_overlap);
    CheckpointPolicy checkpoint;
    CollapseSummary s;
    if (resume) {
      checkpoint.resume = true;
      try {
        s = runCollapse(scene, packing, dir, r.name, {}, checkpoint);
      } catch (const StateError& e) {
        // A checkpoint this build cannot read (another version's, or cut short): the run starts
        // again from its packing, as without one.
        std::fprintf(stderr, "run %s: %s; starting it again from its packing\n", r.name.c_str(), e.what());
        startFresh();
        checkpoint.resume = false;
        s = runCollapse(scene, packing, dir, r.name, {}, checkpoint);
      }
    } else {
      s = runCollapse(scene, packing, dir, r.name, {}, checkpoint);
    }
    char line[256];
    std::snprintf(line, sizeof line, "%s: h_inf/h0 = %.4f, x* = %.3f, %s, %.1f s%s", r.name.c_str(), s.h_inf_over_h0,
                  s.x_star, s.at_rest ? "at rest" : "max_tau", s.wall_s,
                  checkpoint.resume ? " (resumed from its checkpoint)" : "");
    return {TaskOutcome::Ran, line};
  } catch (const RunStopped&) {
    throw;  // not a failure: its checkpoint is the next attempt's start
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& ch : what)
      if (ch == '\n') ch = ' ';
    writeFileAtomically(dir + "/" + kFailedFile, what + "\n");
    throw;
  }
}

// The one row of a run's summary.csv, or "" with *why saying why the file is not the summary this
// study's run writes: a regular file (opened without following a link or blocking on a FIFO) of
// at most 1 MB, this version's header, exactly one row of as many fields, whose mu and g/g0 are
// the plan's for the run. A damaged or foreign file is then a failed run, named, never a missing
// or misplaced row.
std::string summaryRow(const std::string& path, const StudyRun& r, std::string* why) {
  std::string text;
  const std::string unread = readWholeFile(path, 1 << 20, "run's summary", &text);
  if (!unread.empty()) {
    *why = "cannot be read: " + unread;
    return "";
  }
  std::string header;
  for (const std::string& c : schema::summaryColumns()) header += (header.empty() ? "" : ",") + c;
  std::istringstream in(text);
  std::string first, row, extra;
  std::getline(in, first);
  std::getline(in, row);
  const bool more = static_cast<bool>(std::getline(in, extra));
  const std::vector<std::string> f = csvLineFields(row);
  if (first != header) *why = "does not have this version's columns (another version's run, or a changed file)";
  else if (row.empty() || more) *why = "does not hold exactly one row";
  else if (f.size() != schema::summaryColumns().size()) *why = "has a row of another number of fields";
  if (!why->empty()) return "";
  auto field = [&](const char* name) {
    const auto& c = schema::summaryColumns();
    return f[static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin())];
  };
  auto differs = [](const std::string& text, double want) {
    double v = 0;
    return !parseFiniteNumber(text, &v) || !(std::fabs(v - want) <= 1e-9 * std::max(1.0, std::fabs(want)));
  };
  if (differs(field("mu"), r.scene.engine.world.grain.friction) || differs(field("g_over_g0"), r.scene.engine.gravity_g0()))
    *why = "is of another run (mu " + field("mu") + ", g/g0 " + field("g_over_g0") + ")";
  // The column: the half-width x0 of the run's packing (its packing.csv's first row), to the bit.
  std::ifstream packing(r.packing_path);
  std::string packing_header, packing_row;
  if (why->empty() && std::getline(packing, packing_header) && std::getline(packing, packing_row)) {
    const std::vector<std::string> names = csvLineFields(packing_header), values = csvLineFields(packing_row);
    const auto at = std::find(names.begin(), names.end(), "x0_m");
    if (at != names.end() && static_cast<std::size_t>(at - names.begin()) < values.size() &&
        differs(field("x0_m"), std::strtod(values[static_cast<std::size_t>(at - names.begin())].c_str(), nullptr)))
      *why = "is of another column (x0 = " + field("x0_m") + " m, not its packing's)";
  }
  return why->empty() ? row : "";
}

// "0-3,7,9-12" from sorted ids.
std::string arrayList(const std::vector<int>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(ids[i]);
    if (j > i) out += "-" + std::to_string(ids[j]);
    i = j + 1;
  }
  return out;
}

std::string relativeTo(const std::string& path, const std::string& out_dir) {
  return fs::path(path).lexically_normal().lexically_relative(fs::path(out_dir).lexically_normal()).string();
}

}  // namespace

std::vector<StudyTask> studyTasks(const StudyPlan& plan) {
  std::vector<StudyTask> tasks;
  const int columns = static_cast<int>(plan.columns.size());
  for (int c = 0; c < columns; ++c) tasks.push_back({c, StudyTask::Kind::Prepare, c, -1, plan.columns[c].name});
  for (int r = 0; r < static_cast<int>(plan.runs.size()); ++r)
    tasks.push_back({columns + r, StudyTask::Kind::Collapse, r, columnOf(plan, plan.runs[r]), plan.runs[r].name});
  return tasks;
}

std::string taskListCsv(const StudyPlan& plan, const std::string& out_dir) {
  std::ostringstream csv;
  csv << "id,kind,name,depends_on,shape,grains,aspect_ratio,mu,g_over_g0,seed,output,memory_mb\n";
  for (const StudyTask& t : studyTasks(plan)) {
    const bool prepare = t.kind == StudyTask::Kind::Prepare;
    const ColumnScene& s = prepare ? plan.columns[t.index].scene : plan.runs[t.index].scene;
    const std::string output = prepare ? plan.columns[t.index].packing_path : runDir(out_dir, plan.runs[t.index]);
    const double g = prepare ? s.column.prepare_gravity_g0 : s.engine.gravity_g0();
    csv << t.id << "," << (prepare ? "prepare" : "collapse") << "," << t.name << ","
        << (t.depends_on >= 0 ? std::to_string(t.depends_on) : "") << "," << s.column.grain.name() << ","
        << s.column.grains << "," << shortestNumber(s.column.aspect_ratio) << ","
        << shortestNumber(s.engine.world.grain.friction) << "," << shortestNumber(g) << "," << s.engine.seed << ","
        << relativeTo(output, out_dir) << "," << std::ceil(estimatedMemory_bytes(s.column) / 1e6) << "\n";
  }
  return csv.str();
}

TasksToDo writeTaskList(const StudyPlan& plan, const std::string& out_dir) {
  const StudyFolder study(out_dir);
  checkTaskList(plan, out_dir);  // another plan's tasks.csv is refused, never replaced
  writeFileAtomically(out_dir + "/tasks.csv", taskListCsv(plan, out_dir));
  const TasksToDo todo = tasksToDo(plan, out_dir);
  writeFileAtomically(out_dir + "/todo.txt", "prepare=" + todo.prepare + "\ncollapse=" + todo.collapse + "\n");
  return todo;
}

void checkTaskList(const StudyPlan& plan, const std::string& out_dir) {
  const std::string path = out_dir + "/tasks.csv";
  std::ifstream in(path);
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  if (text.str() != taskListCsv(plan, out_dir))
    throw std::runtime_error(path + " was planned from another scene or grid, so its task ids name other runs: "
                             "plan again (--plan) into a new --out, or give the scene it was planned from");
}

bool taskDone(const StudyPlan& plan, const std::string& out_dir, int id) {
  const int columns = static_cast<int>(plan.columns.size());
  if (id < columns) return packingDone(plan.columns[id]);
  const StudyRun& r = plan.runs.at(id - columns);
  return runState(runDir(out_dir, r), r) == RunState::Done;
}

TasksToDo tasksToDo(const StudyPlan& plan, const std::string& out_dir) {
  std::vector<int> prepare, collapse;
  for (const StudyTask& t : studyTasks(plan))
    if (!taskDone(plan, out_dir, t.id)) (t.kind == StudyTask::Kind::Prepare ? prepare : collapse).push_back(t.id);
  return {arrayList(prepare), arrayList(collapse), static_cast<int>(prepare.size()),
          static_cast<int>(collapse.size())};
}

TaskResult runStudyTask(const StudyPlan& plan, const std::string& out_dir, int id, int threads) {
  const int columns = static_cast<int>(plan.columns.size());
  const int tasks = columns + static_cast<int>(plan.runs.size());
  if (id < 0 || id >= tasks)
    throw std::out_of_range("task " + std::to_string(id) + " is not in the plan: its ids are 0 ... " +
                            std::to_string(tasks - 1) + " (tasks.csv lists them)");
  try {
    const StudyFolder study(out_dir);
    if (id < columns) return preparePacking(plan.columns[id], threads);
    return collapseRun(plan, out_dir, plan.runs[id - columns], threads);
  } catch (const RunStopped&) {
    throw;
  } catch (const std::exception& e) {
    const std::string name = id < columns ? "column " + plan.columns[id].name : "run " + plan.runs[id - columns].name;
    throw std::runtime_error("task " + std::to_string(id) + " (" + name + "): " + e.what());
  }
}

StudyReport collectStudy(const StudyPlan& plan, const std::string& out_dir, const std::map<int, std::string>& errors) {
  const StudyFolder study(out_dir);
  StudyReport report;
  bool foreign = false;
  const int columns = static_cast<int>(plan.columns.size());
  // Each run's summary is this version's header and one row: the header once, with a "run" column
  // in front.
  std::string rows;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const StudyRun& r = plan.runs[i];
    const std::string dir = runDir(out_dir, r);
    const std::string task = "task " + std::to_string(columns + static_cast<int>(i)) + " (run " + r.name + ")";
    std::string why;
    switch (runState(dir, r, &why)) {
      case RunState::Done: {
        std::string bad;
        const std::string row = summaryRow(dir + "/" + schema::kSummaryFile, r, &bad);
        if (row.empty()) {
          report.failures.push_back(task + ": its " + dir + "/" + schema::kSummaryFile + " " + bad +
                                    "; remove the run folder and run the task again");
          break;
        }
        rows += r.name + "," + row + "\n";
        ++report.collected;
        break;
      }
      case RunState::Foreign:
        foreign = true;
        report.failures.push_back(task + " in " + dir + " is not this study's: " + why +
                                  "; remove it or give the study another --out");
        break;
      case RunState::Failed:
        report.failures.push_back(task + " failed: " + why);
        break;
      case RunState::Missing: {
        const auto error = errors.find(columns + static_cast<int>(i));
        report.failures.push_back(error != errors.end() ? error->second
                                                        : task + " has no result: not run yet, or stopped before it finished");
        break;
      }
    }
  }
  std::string table = schema::kRunColumn;
  for (const std::string& c : schema::summaryColumns()) table += "," + c;
  table += "\n" + rows;
  report.failed = static_cast<int>(report.failures.size());
  report.summary_csv = out_dir + "/" + schema::kSummaryFile;
  if (foreign) {
    // Runs of other inputs in the folder: this scene is not the folder's, so its table would
    // replace the study's own with the wrong rows. The summary that stands is left as it is.
    report.failures.push_back("summary.csv not written: the folder holds runs of other inputs (above), so this "
                              "scene is not the one it was made from; " + report.summary_csv + " is left as it was");
    report.failed = static_cast<int>(report.failures.size());
    report.summary_csv.clear();
    return report;
  }
  writeFileAtomically(report.summary_csv, table);
  return report;
}

}  // namespace gc
