// A study run as separate tasks, the way a Slurm array runs it (no Slurm needed): --plan, every
// --task in a shuffled order, one task twice and one killed half-way, then --collect. Its rows must
// be the local (threaded) mode's, every column but the measured times. tests/slurm/ does the same
// through a real Slurm.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <functional>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/summary_rows.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

// 100-grain columns of a = 1 and 2 at 0.1 and 1 g0, run to tau = 30 (0.5 ... 2 s each here), so
// that a task can be killed while its collapse runs.
constexpr const char* kScene =
    "[column]\ngrains = 100\n[run]\nsnapshot_tau = [0.0, 1.0]\nmax_tau = 30\nstop_at_rest = false\n"
    "[output]\npictures = false\nprogress = false\n"
    "[study]\naspect_ratios = [1.0, 2.0]\nfriction = [0.5]\ngravity_g0 = [0.1, 1.0]\n";

TEST(StudyTasks, TasksInAnyOrderKilledOrRepeatedGiveTheLocalStudysRows) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/study.toml", kScene);
  auto study = [&](const std::string& out, std::vector<std::string> args, double seconds = 120, int stop = SIGKILL) {
    args.insert(args.begin(), {scene, "--out", out});
    return test::runProgram("scenarios/gravity_study", args, seconds, dir + "/log.txt", stop);
  };

  const auto local = study(dir + "/local", {"--threads", "2"});
  ASSERT_EQ(local.exit_code, 0) << local.output;

  const std::string tasks = dir + "/tasks";
  const auto plan = study(tasks, {"--plan"});
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  std::istringstream list(test::readFile(tasks + "/tasks.csv"));
  std::string row;
  std::getline(list, row);
  EXPECT_EQ(row, "id,kind,name,depends_on,shape,grains,aspect_ratio,mu,g_over_g0,seed,output,memory_mb");
  std::vector<int> ids;
  while (std::getline(list, row)) ids.push_back(std::stoi(row));
  ASSERT_EQ(ids.size(), 6u) << "2 preparations and 4 collapses";
  EXPECT_EQ(test::readFile(tasks + "/todo.txt"), "prepare=0-1\ncollapse=2-5\n");

  // Kill task 4 (a = 2 at 0.1 g0, the longest) a quarter second in: it must leave no result.
  std::mt19937 shuffle(20261215);
  std::shuffle(ids.begin(), ids.end(), shuffle);
  // Task 5 (a = 2 at g0) is sent SIGTERM, as a scheduler's time limit does, after the others: it
  // must checkpoint and exit 4, and its next run go on from the checkpoint.
  const int killed = 4, stopped = 5;
  const std::string killed_dir = tasks + "/runs/a2_mu0.5_g0.1";
  for (int id : ids) {
    if (id == stopped) continue;
    if (id == killed) {
      const auto k = study(tasks, {"--task", std::to_string(id)}, 0.25);
      ASSERT_TRUE(k.timed_out) << "task " << id << " finished within 0.25 s: make its run longer\n" << k.output;
    } else {
      const auto t = study(tasks, {"--task", std::to_string(id)});
      ASSERT_EQ(t.exit_code, 0) << "task " << id << ": " << t.output;
    }
  }
  EXPECT_FALSE(fs::exists(killed_dir + "/summary.csv")) << "a killed task left a finished-looking run";
  const std::string stopped_dir = tasks + "/runs/a2_mu0.5_g1";
  const auto term = study(tasks, {"--task", std::to_string(stopped)}, 0.3, SIGTERM);
  ASSERT_TRUE(term.timed_out) << "task " << stopped << " finished within 0.3 s: make its run longer\n" << term.output;
  ASSERT_EQ(term.exit_code, 4) << term.output;
  test::expectMentions(term.output, {"stopped by SIGTERM", "checkpoint"});
  EXPECT_TRUE(fs::exists(stopped_dir + "/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(stopped_dir + "/summary.csv"));
  const auto resumed = study(tasks, {"--task", std::to_string(stopped)});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  test::expectMentions(resumed.output, {"resumed from its checkpoint"});
  EXPECT_FALSE(fs::exists(stopped_dir + "/checkpoint.bin")) << "a completed run keeps no checkpoint";
  const auto again = study(tasks, {"--task", "3"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  test::expectMentions(again.output, {"already done"});

  // --collect names the missing task and fails; after it runs, the rows are the local study's.
  const auto incomplete = study(tasks, {"--collect"});
  EXPECT_EQ(incomplete.exit_code, 1) << incomplete.output;
  test::expectMentions(incomplete.output, {"task 4", "a2_mu0.5_g0.1", "3 of 4 runs"});
  EXPECT_EQ(test::readFile(tasks + "/todo.txt"), "prepare=0-1\ncollapse=2-5\n") << "todo.txt is --plan's";
  const auto replan = study(tasks, {"--plan"});
  ASSERT_EQ(replan.exit_code, 0) << replan.output;
  EXPECT_EQ(test::readFile(tasks + "/todo.txt"), "prepare=\ncollapse=4\n") << "a new plan asks only for what is missing";
  const auto rerun = study(tasks, {"--task", "4"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const auto complete = study(tasks, {"--collect"});
  ASSERT_EQ(complete.exit_code, 0) << complete.output;
  EXPECT_EQ(test::withoutTimings(test::readFile(tasks + "/summary.csv")), test::withoutTimings(test::readFile(dir + "/local/summary.csv")));
  EXPECT_EQ(test::readFile(tasks + "/tasks.csv"), test::readFile(dir + "/local/tasks.csv")) << "one plan for both modes";

  // A task id outside the plan, and a scene changed since --plan, are refused.
  const auto outside = study(tasks, {"--task", "6"});
  EXPECT_EQ(outside.exit_code, 2);
  test::expectMentions(outside.output, {"task 6", "0 ... 5"});
  std::string changed_scene = kScene;
  changed_scene.replace(changed_scene.find("[0.1, 1.0]"), 10, "[0.2, 1.0]");
  test::writeFile(scene, changed_scene);
  const auto changed = study(tasks, {"--task", "2"});
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  test::expectMentions(changed.output, {"tasks.csv", "another scene"});
}

// A run stopped by SIGTERM whose checkpoint this build cannot read (damaged, or another version's)
// starts again from its packing, and is then this study's run: --collect takes it, and a rerun
// finds it done.
TEST(StudyTasks, AStoppedRunWithADamagedCheckpointStartsAgainAsThisStudysRun) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/study.toml", kScene);
  auto study = [&](std::vector<std::string> args, double seconds = 120, int stop = SIGKILL) {
    args.insert(args.begin(), {scene, "--out", dir + "/tasks"});
    return test::runProgram("scenarios/gravity_study", args, seconds, dir + "/log.txt", stop);
  };
  ASSERT_EQ(study({"--plan"}).exit_code, 0);
  for (const char* id : {"0", "1", "2", "3", "4"}) ASSERT_EQ(study({"--task", id}).exit_code, 0) << id;
  const std::string run = dir + "/tasks/runs/a2_mu0.5_g1";
  const auto term = study({"--task", "5"}, 0.3, SIGTERM);
  ASSERT_EQ(term.exit_code, 4) << term.output;
  ASSERT_TRUE(fs::exists(run + "/checkpoint.bin"));
  // Damage the checkpoint's body, as a rebuilt tool's or a cut-short file would read.
  std::string bytes = test::readFile(run + "/checkpoint.bin");
  for (std::size_t i = 64; i < bytes.size(); i += 97) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  test::writeFile(run + "/checkpoint.bin", bytes);
  const auto restarted = study({"--task", "5"});
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  test::expectMentions(restarted.output, {"starting it again from its packing"});
  EXPECT_TRUE(fs::exists(run + "/origin.txt"));
  const auto again = study({"--task", "5"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  test::expectMentions(again.output, {"already done"});
  const auto collected = study({"--collect"});
  EXPECT_EQ(collected.exit_code, 0) << collected.output;
  test::expectMentions(collected.output, {"4 of 4 runs"});
}

// --collect takes a run only when its summary.csv is the one that run wrote: a regular file with
// this version's header and exactly one row of that run's mu, g and column. Each damage below is a
// failed run named in the report (exit 1), never a row missing, doubled, misplaced or a hang.
TEST(StudyTasks, CollectNamesDamagedSummariesAsFailedRuns) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/study.toml", kScene);
  auto study = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {scene, "--out", dir + "/tasks"});
    return test::runProgram("scenarios/gravity_study", args, 120, dir + "/log.txt");
  };
  ASSERT_EQ(study({"--threads", "2"}).exit_code, 0);
  const std::string victim = dir + "/tasks/runs/a1_mu0.5_g1/summary.csv";
  const std::string other_g = dir + "/tasks/runs/a1_mu0.5_g0.1/summary.csv";
  const std::string other_a = dir + "/tasks/runs/a2_mu0.5_g1/summary.csv";
  const std::string good = test::readFile(victim);
  const std::string header = good.substr(0, good.find('\n') + 1), row = good.substr(header.size());
  struct Damage {
    const char* what;
    std::function<void()> make;
    const char* said;
  };
  const std::vector<Damage> damages = {
      {"a directory", [&] { fs::remove(victim); fs::create_directory(victim); }, "not a regular file"},
      {"an empty file", [&] { test::writeFile(victim, ""); }, "columns"},
      {"a FIFO", [&] { fs::remove(victim); ASSERT_EQ(mkfifo(victim.c_str(), 0600), 0); }, "not a regular file"},
      {"a row appended", [&] { test::writeFile(victim, good + row); }, "exactly one row"},
      {"another g's summary", [&] { fs::copy_file(other_g, victim, fs::copy_options::overwrite_existing); }, "another run"},
      {"another column's summary", [&] { fs::copy_file(other_a, victim, fs::copy_options::overwrite_existing); },
       "another column"},
      {"its columns reordered",
       [&] {
         std::string h = header;
         h.replace(h.find("mu,e"), 4, "e,mu");
         test::writeFile(victim, h + row);
       },
       "columns"}};
  for (const Damage& d : damages) {
    d.make();
    const auto collected = study({"--collect"});
    EXPECT_EQ(collected.exit_code, 1) << d.what << ": " << collected.output;
    test::expectMentions(collected.output, {"a1_mu0.5_g1", d.said, "3 of 4 runs"});
    std::string table = test::readFile(dir + "/tasks/summary.csv");
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << d.what << ": the header and three rows";
    fs::remove_all(victim);
    test::writeFile(victim, good);
  }
  EXPECT_EQ(study({"--collect"}).exit_code, 0);
}

}  // namespace
}  // namespace gc
