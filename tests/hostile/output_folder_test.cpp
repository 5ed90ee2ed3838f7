// Output folders: a folder is this tool's only by its marker, a rerun removes only what its ledger
// lists, a planted link is refused and never followed, and one process holds a run folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "output/csv_writer.hpp"
#include "output/new_file.hpp"
#include "output/output_folder.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;
using test::expectMentions;

const char* const kTinyColumn = test::kTinyColumnScene;

using test::runIn;

TEST(OutputFolder, AFreshRunRemovesOnlyWhatItsLedgerLists) {
  const std::string dir = test::tempDir() + "/out";
  {
    OutputFolder f(dir, "collapse", FolderUse::Fresh);
    EXPECT_TRUE(f.created());
    makeFolder(dir + "/snapshots");
    writeFileAtomically(dir + "/snapshots/a.csv", "x\n");
    writeFileAtomically(dir + "/summary.csv", "y\n");
  }
  // A user's files beside the run's, one of them in the run's own snapshots folder.
  test::writeFile(dir + "/notes.txt", "mine");
  test::writeFile(dir + "/snapshots/holiday.jpg", "mine");
  {
    OutputFolder again(dir, "collapse", FolderUse::Fresh);
    EXPECT_EQ(again.removed(), 2) << "summary.csv and snapshots/a.csv (the folder is not empty: kept)";
  }
  EXPECT_FALSE(fs::exists(dir + "/summary.csv"));
  EXPECT_FALSE(fs::exists(dir + "/snapshots/a.csv"));
  EXPECT_EQ(test::readFile(dir + "/notes.txt"), "mine");
  EXPECT_EQ(test::readFile(dir + "/snapshots/holiday.jpg"), "mine");
}

TEST(OutputFolder, AFolderWithAFileNamedLikeAManifestIsNotTakenForARun) {
  const std::string dir = test::tempDir() + "/holiday";
  fs::create_directories(dir + "/snapshots/holiday");
  test::writeFile(dir + "/manifest.txt", "not a run");
  test::writeFile(dir + "/snapshots/holiday/img1.jpg", "photo");
  try {
    OutputFolder f(dir, "collapse", FolderUse::Fresh);
    FAIL() << "a folder of someone else's files was taken";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {dir.c_str(), "did not write", "--out"});
  }
  EXPECT_EQ(test::readFile(dir + "/snapshots/holiday/img1.jpg"), "photo");
  // A marker that does not verify is refused too.
  const std::string forged = test::tempDir() + "/forged";
  fs::create_directories(forged);
  test::writeFile(forged + "/" + kMarkerFile, "granular_collapse\nfile ../../etc/passwd\n");
  EXPECT_THROW(OutputFolder(forged, "collapse", FolderUse::Fresh), std::runtime_error);
}

TEST(OutputFolder, ALedgerEntryCannotReachOutsideTheFolder) {
  const std::string base = test::tempDir();
  const std::string victim = test::writeFile(base + "/victim.txt", "precious");
  const std::string dir = base + "/out";
  { OutputFolder f(dir, "collapse", FolderUse::Fresh); }
  // Entries edited into the ledger: a path up and out, an absolute path, and a link in the folder
  // pointing out (removing the entry removes the link, not what it points to).
  std::string ledger = test::readFile(dir + "/" + kMarkerFile);
  ledger += "file ../victim.txt\nfile " + victim + "\nfile link/victim.txt\n";
  test::writeFile(dir + "/" + kMarkerFile, ledger);
  fs::create_directory_symlink(base, dir + "/link");
  { OutputFolder again(dir, "collapse", FolderUse::Fresh); }
  EXPECT_EQ(test::readFile(victim), "precious");
}

TEST(OutputFolder, APlantedLinkInARunFolderIsNotFollowed) {
  const std::string base = test::tempDir();
  const std::string victim = test::writeFile(base + "/victim", "precious");
  const std::string scene = test::writeFile(base + "/tiny.toml", kTinyColumn);
  // dem's folder check, the CSV .part files and the snapshot folder of a collapse.
  fs::create_directories(base + "/d");
  {
    OutputFolder f(base + "/d", "collapse", FolderUse::Fresh);
  }
  fs::create_symlink(victim, base + "/d/summary.csv.part");
  fs::create_directory_symlink(base, base + "/d/snapshots");
  const auto r = runIn(base, "scenarios/collapse", {scene, "--out", base + "/d", "--no-pictures"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"symbolic link", "not followed"});
  EXPECT_EQ(test::readFile(victim), "precious");
}

// A folder of a run swapped for a link while the run goes on (snapshots/ moved away and a link to
// another folder put in its place) is not written through: every file is reached from the run
// folder's own descriptor, one folder at a time, no link followed; and the run folder itself
// renamed away and replaced keeps its files going where the run began.
TEST(OutputFolder, AFolderSwappedForALinkMidRunIsNotWrittenThrough) {
  const std::string base = test::tempDir();
  const std::string dir = base + "/run";
  fs::create_directories(base + "/victim");
  OutputFolder f(dir, "collapse", FolderUse::Fresh);
  makeFolder(dir + "/snapshots");
  std::fclose(createNewFile(dir + "/snapshots/grains_tau_0.00.csv"));
  fs::rename(dir + "/snapshots", dir + "/snapshots_moved");
  fs::create_directory_symlink(base + "/victim", dir + "/snapshots");
  try {
    std::fclose(createNewFile(dir + "/snapshots/grains_final.csv"));
    FAIL() << "wrote through a link planted in place of snapshots/";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {"snapshots", "symbolic link", "not followed"});
  }
  EXPECT_THROW(makeFolder(dir + "/snapshots/deeper"), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(base + "/victim"));
  // The run folder renamed and another made under its name: the run's files follow the folder it
  // holds, not the name.
  fs::rename(dir, base + "/run_moved");
  fs::create_directories(dir);
  std::fclose(createNewFile(dir + "/summary.csv"));
  EXPECT_TRUE(fs::exists(base + "/run_moved/summary.csv"));
  EXPECT_FALSE(fs::exists(dir + "/summary.csv"));
}

// A user's own file moved in under a tool output's name (the earlier run's summary.csv replaced)
// is not the file the ledger lists: a rerun keeps it and refuses to write over it, where it once
// deleted it with the earlier run's files.
TEST(OutputFolder, AUsersFileMovedInUnderAnOutputNameIsKept) {
  const std::string base = test::tempDir();
  const std::string scene = test::writeFile(base + "/tiny.toml", kTinyColumn);
  const std::string dir = base + "/run";
  ASSERT_EQ(runIn(base, "scenarios/collapse", {scene, "--out", dir}).exit_code, 0);
  test::writeFile(base + "/mine.csv", "my own notes\n");
  fs::rename(base + "/mine.csv", dir + "/summary.csv");
  const auto again = runIn(base, "scenarios/collapse", {scene, "--out", dir});
  EXPECT_EQ(again.exit_code, 2) << again.output;
  expectMentions(again.output, {"summary.csv", "this tool did not write"});
  EXPECT_EQ(test::readFile(dir + "/summary.csv"), "my own notes\n");
  // Its own files the rerun did remove and write again.
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv"));
}

TEST(OutputFolder, ASecondProcessIsRefusedWithTheHoldersPid) {
  const std::string base = test::tempDir();
  const std::string dir = base + "/busy";
  const std::string scene = test::writeFile(base + "/tiny.toml", kTinyColumn);
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t holder = fork();
  if (holder == 0) {
    OutputFolder f(dir, "collapse", FolderUse::Fresh);
    const char ok = 1;
    (void)!write(ready[1], &ok, 1);
    pause();  // holds the folder until killed
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(ready[0], &ok, 1), 1);
  const auto r = runIn(base, "scenarios/collapse", {scene, "--out", dir, "--no-pictures"});
  kill(holder, SIGKILL);
  waitpid(holder, nullptr, 0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string pid = "pid " + std::to_string(holder);
  expectMentions(r.output, {dir.c_str(), "in use", pid.c_str()});
  EXPECT_FALSE(fs::exists(dir + "/summary.csv"));
  // Once the holder is gone the folder is free again.
  EXPECT_EQ(runIn(base, "scenarios/collapse", {scene, "--out", dir, "--no-pictures"}).exit_code, 0);
}

TEST(OutputFolder, AnotherToolsFolderIsRefused) {
  const std::string dir = test::tempDir() + "/study";
  { OutputFolder f(dir, "study", FolderUse::Resume, FolderLock::Shared); }
  try {
    OutputFolder f(dir, "scaling", FolderUse::Fresh);
    FAIL() << "scaling took a study's folder";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {"study", "scaling", "--out"});
  }
  // Processes of one study share it.
  OutputFolder a(dir, "study", FolderUse::Resume, FolderLock::Shared);
  OutputFolder b(dir, "study", FolderUse::Resume, FolderLock::Shared);
  EXPECT_EQ(a.runId(), b.runId());
}

TEST(OutputFolder, ALeftoverPartOfThisToolIsReplacedAUsersFileIsNot) {
  const std::string dir = test::tempDir() + "/out";
  OutputFolder f(dir, "swe", FolderUse::Fresh);
  // A stopped run's unfinished file: the ledger lists it, so a new one may replace it.
  std::fclose(createNewFile(dir + "/profiles.csv.part"));
  CsvWriter w(dir + "/profiles.csv", {"a"});
  w.commit();
  // A file the ledger does not list is never overwritten.
  test::writeFile(dir + "/front.csv.part", "mine");
  EXPECT_THROW(CsvWriter(dir + "/front.csv", {"a"}), std::runtime_error);
  test::writeFile(dir + "/summary.csv", "mine");
  {
    CsvWriter s(dir + "/summary.csv", {"a"});
    EXPECT_THROW(s.commit(), std::runtime_error);
  }
  EXPECT_EQ(test::readFile(dir + "/summary.csv"), "mine");
}

}  // namespace
}  // namespace gc
