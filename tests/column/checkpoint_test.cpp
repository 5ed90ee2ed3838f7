// Checkpoints: a collapse stopped at a step and resumed from its checkpoint ends with the files
// of the uninterrupted run, byte for byte (summary.csv's two timing fields aside), for every shape
// family, with freezing, on two threads, and through the command line with a real SIGTERM. A
// checkpoint made from other inputs, cut short or planted as a link is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "engine/families/registry.hpp"
#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "output/output_folder.hpp"
#include "output/output_schema.hpp"
#include "scene/table_reader.hpp"
#include "support/run_program.hpp"
#include "support/summary_rows.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

// Every file of a run folder but the marker, the manifest and the summary (compared apart), by
// its path inside the folder.
std::vector<std::string> resultFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == kMarkerFile || rel == "manifest.txt" || rel == schema::kSummaryFile || rel == "program.log") continue;
    files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

void expectSameResults(const std::string& a, const std::string& b) {
  const std::vector<std::string> files = resultFiles(a);
  EXPECT_EQ(files, resultFiles(b));
  for (const std::string& f : files)
    EXPECT_TRUE(test::readFile(a + "/" + f) == test::readFile(b + "/" + f)) << f << " differs";
  EXPECT_EQ(test::withoutTimings(test::readFile(a + "/" + schema::kSummaryFile)),
            test::withoutTimings(test::readFile(b + "/" + schema::kSummaryFile)));
  EXPECT_FALSE(fs::exists(b + "/" + kCheckpointFile)) << "a completed run keeps no checkpoint";
}

struct Case {
  const char* name;
  GrainKind kind;
  bool freeze = false;
  int threads = 1;
  bool paraview = true;
};

ColumnScene caseScene(const Case& c) {
  ColumnScene s = test::smallColumnScene(50, 1.5);
  s.column.grain = c.kind;
  s.engine.world.freeze.enabled = c.freeze;
  if (c.freeze) s.engine.world.freeze.after_steps = 200;  // grains freeze within the short run
  s.engine.world.threads = c.threads;
  s.run.paraview = c.paraview;
  s.run.paraview_interval_tau = 0.5;  // frames between the snapshots too: their schedule is restored
  s.run.snapshot_tau = {0.0, 0.6, 1.5};
  s.run.max_tau = 6;
  s.run.checkpoint_interval_s = 0;
  return s;
}

// Runs the collapse into `dir` (a fresh run folder) and stops it before `step`: the step it
// stopped at, or -1 when it ran to the end.
long long stopRunAt(const ColumnScene& scene, const Packing& packing, const std::string& dir, long long step) {
  OutputFolder folder(dir, "collapse", FolderUse::Fresh);
  CheckpointPolicy stop;
  stop.stop_before_step = step;
  try {
    runCollapse(scene, packing, dir, "collapse", {}, stop);
  } catch (const RunStopped& e) {
    return e.step();
  }
  return -1;
}

// Goes on with the stopped run in `dir` from its checkpoint.
CollapseSummary resumeRun(const ColumnScene& scene, const Packing& packing, const std::string& dir) {
  OutputFolder folder(dir, "collapse", FolderUse::Resume);
  CheckpointPolicy resume;
  resume.resume = true;
  return runCollapse(scene, packing, dir, "collapse", {}, resume);
}

class StopAndResume : public ::testing::TestWithParam<Case> {};

// Stops the run at a step drawn from a seeded generator (printed on failure), resumes it, and
// compares every file with the uninterrupted run's.
TEST_P(StopAndResume, EndsWithTheUninterruptedRunsFiles) {
  const Case c = GetParam();
  const ColumnScene scene = caseScene(c);
  const Packing packing = prepareColumn(scene);
  const std::string root = test::tempDir();
  const std::string whole = root + "/whole", stopped = root + "/stopped";
  CollapseSummary reference;
  {
    OutputFolder folder(whole, "collapse", FolderUse::Fresh);
    reference = runCollapse(scene, packing, whole);
  }
  std::mt19937_64 rng(std::hash<std::string>{}(c.name));
  const long long stop_step = std::uniform_int_distribution<long long>(1, reference.steps - 1)(rng);
  SCOPED_TRACE("stopped before step " + std::to_string(stop_step) + " of " + std::to_string(reference.steps));
  ASSERT_EQ(stopRunAt(scene, packing, stopped, stop_step), stop_step);
  ASSERT_TRUE(hasCheckpoint(stopped));
  EXPECT_FALSE(fs::exists(stopped + "/" + schema::kSummaryFile));
  EXPECT_TRUE(fs::exists(stopped + "/" + schema::kTimeSeriesFile + std::string(".part")));
  EXPECT_EQ(resumeRun(scene, packing, stopped).steps, reference.steps);
  expectSameResults(whole, stopped);
}

INSTANTIATE_TEST_SUITE_P(Shapes, StopAndResume,
                         ::testing::Values(Case{"circles", circleKind()},
                                           Case{"glued_N3", gluedKind(3)},
                                           Case{"capsules", capsuleKind(3)},
                                           Case{"squares", polygonKind(4)},
                                           Case{"circles_frozen", circleKind(), true},
                                           Case{"capsules_two_threads", capsuleKind(3), false, 2}),
                         [](const auto& info) { return std::string(info.param.name); });

// The checkpoint of one run stopped early, for the refusals below.
std::string stoppedRun(const ColumnScene& scene, const Packing& packing) {
  const std::string dir = test::tempDir() + "/run";
  EXPECT_EQ(stopRunAt(scene, packing, dir, 500), 500);
  return dir;
}

TEST(Checkpoint, MadeFromOtherInputsIsRefused) {
  const ColumnScene scene = caseScene({"circles", circleKind()});
  const Packing packing = prepareColumn(scene);
  const std::string dir = stoppedRun(scene, packing);
  ColumnScene other = scene;
  other.engine.world.grain.restitution = 0.6;  // one input changed
  try {
    resumeRun(other, packing, dir);
    FAIL() << "resumed with another restitution";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("other inputs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("restitution"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, CutShortOrPlantedAsALinkIsRefused) {
  const ColumnScene scene = caseScene({"circles", circleKind()});
  const Packing packing = prepareColumn(scene);
  const std::string dir = stoppedRun(scene, packing);
  const std::string path = dir + "/" + kCheckpointFile;
  {
    // Cut in the middle: a message that says where it ends, no crash, no result.
    fs::resize_file(path, fs::file_size(path) / 2);
    try {
      resumeRun(scene, packing, dir);
      FAIL() << "resumed from half a checkpoint";
    } catch (const StateError& e) {
      EXPECT_NE(std::string(e.what()).find("not a checkpoint this build can resume"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir + "/" + schema::kSummaryFile));
  }
  {
    // A link planted in its place is not followed.
    fs::remove(path);
    const std::string victim = test::writeFile(fs::path(dir).parent_path().string() + "/victim", "not a checkpoint");
    fs::create_symlink(victim, path);
    EXPECT_THROW(resumeRun(scene, packing, dir), SceneError);
    EXPECT_EQ(test::readFile(victim), "not a checkpoint");
  }
}

// `collapse SCENE --out STOPPED` sent SIGTERM a random 50-400 ms after its collapse begins; returns
// what it printed, with its exit status in *status.
std::string stopWithSigterm(const std::string& scene, const std::string& stopped, std::uint32_t seed, int* status) {
  const std::string log = stopped + ".log";
  std::vector<std::string> words = {std::string(GC_BINARY_DIR) + "/scenarios/collapse", scene, "--out", stopped};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return "fork failed";
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    dup2(fileno(stdout), 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (test::readFile(log).find("column:") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::mt19937 rng(seed);
  std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(50, 400)(rng)));
  kill(pid, SIGTERM);
  waitpid(pid, status, 0);
  return test::readFile(log);
}

void overwrite(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

constexpr const char* kStoppableColumn = R"(
[simulation]
seed = 2
[column]
grains = 120
aspect_ratio = 2.0
[run]
max_tau = 10
stop_at_rest = false
snapshot_tau = [0.0, 0.6]
[output]
pictures = false
progress = false
paraview = true
)";

// kStoppableColumn run whole into dir/whole, and again into dir/stopped, stopped by SIGTERM
// (stopWithSigterm's seed); returns what the stopped run printed, its status in *status.
std::string wholeAndStopped(const std::string& dir, std::uint32_t seed, int* status) {
  const std::string scene = test::writeFile(dir + "/column.toml", kStoppableColumn);
  const auto whole = test::runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/whole"}, 300);
  if (whole.exit_code != 0) return "the whole run failed: " + whole.output;
  // The collapse takes a few tenths of a second: a delay drawn past its end finds it finished, and
  // the next seed draws another.
  std::string out;
  for (std::uint32_t s = seed; s < seed + 40; ++s) {
    std::filesystem::remove_all(dir + "/stopped");
    out = stopWithSigterm(scene, dir + "/stopped", s, status);
    if (WIFEXITED(*status) && WEXITSTATUS(*status) == 4) break;
  }
  return out;
}

// The command line as a scheduler meets it: SIGTERM in the middle of a run, exit 4 with a
// checkpoint and the command to go on, then `collapse --resume DIR` to the uninterrupted files.
TEST(Checkpoint, SigtermThenResumeOnTheCommandLine) {
  const std::string dir = test::tempDir();
  const std::string stopped = dir + "/stopped";
  int status = 0;
  const std::string out = wholeAndStopped(dir, 7, &status);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  ASSERT_EQ(WEXITSTATUS(status), 4) << out;
  EXPECT_NE(out.find("stopped by SIGTERM at step"), std::string::npos) << out;
  EXPECT_NE(out.find("resume with: collapse --resume " + stopped), std::string::npos) << out;
  EXPECT_NE(test::readFile(stopped + "/manifest.txt").find("status = stopped at step"), std::string::npos);

  const auto resumed = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 300);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameResults(dir + "/whole", stopped);
  // Nothing left to resume: a second --resume says so.
  const auto again = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 60);
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("cannot read the checkpoint"), std::string::npos) << again.output;
}

// A checkpoint with bytes changed at random offsets (one bit, one byte, or a run of bytes) is
// refused with exit 2 naming the file, or resumes to the uninterrupted run's files: never a
// signal, never another result. After every refusal the folder still resumes from its own
// checkpoint, to the uninterrupted run's files.
TEST(Checkpoint, RandomlyChangedBytesAreRefusedNeverACrashOrAnotherResult) {
  const std::string dir = test::tempDir();
  const std::string stopped = dir + "/stopped";
  int status = 0;
  const std::string out = wholeAndStopped(dir, 11, &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << out;
  const std::string path = stopped + "/" + kCheckpointFile;
  const std::string pristine = test::readFile(path);
  ASSERT_GT(pristine.size(), 1000u);
  std::mt19937_64 rng(45);
  int refused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::string bytes = pristine;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng);
    switch (trial % 3) {
      case 0: bytes[at] = static_cast<char>(bytes[at] ^ (1 << (trial % 8))); break;  // one bit
      case 1: bytes[at] = static_cast<char>(bytes[at] + 1 + trial); break;            // one byte
      default:                                                                       // a run of bytes
        for (std::size_t k = at; k < std::min(bytes.size(), at + 16); ++k) bytes[k] = static_cast<char>(0xff);
    }
    if (bytes == pristine) continue;
    overwrite(path, bytes);  // in place, as a damaged disk would leave it (the ledger still lists it)
    const auto r = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 120);
    ASSERT_EQ(r.signal, 0) << "trial " << trial << " (offset " << at << "): " << r.output;
    ASSERT_FALSE(r.timed_out) << "trial " << trial;
    if (r.exit_code == 0) {
      expectSameResults(dir + "/whole", stopped);
      FAIL() << "trial " << trial << " resumed from a changed checkpoint (offset " << at << ")";
    }
    EXPECT_EQ(r.exit_code, 2) << "trial " << trial << ": " << r.output;
    EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(stopped + "/" + schema::kSummaryFile)) << "trial " << trial;
    ++refused;
  }
  EXPECT_GT(refused, 30);
  overwrite(path, pristine);
  const auto resumed = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 300);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameResults(dir + "/whole", stopped);
}

// A run stopped while its last files were written (a full disk while summary.csv.part was
// written, after timeseries.csv had been renamed into place) goes on from its checkpoint to the
// uninterrupted run's files: the finished time series goes back to being the .part it resumes.
TEST(Checkpoint, ARunStoppedDuringItsLastWritesResumesToTheWholeRunsFiles) {
  const std::string dir = test::tempDir();
  const std::string stopped = dir + "/stopped";
  int status = 0;
  const std::string out = wholeAndStopped(dir, 13, &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << out;
  // What the run's last writes had done before the disk filled: the time series renamed into
  // place, as the tool records it in the folder's ledger.
  fs::rename(stopped + "/timeseries.csv.part", stopped + "/timeseries.csv");
  std::ofstream(stopped + "/.granular_collapse", std::ios::app) << "file timeseries.csv\n";
  const auto resumed = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 300);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameResults(dir + "/whole", stopped);
}

// A sparse file of 60 GB under the checkpoint's name is refused at once, not allocated and read.
TEST(Checkpoint, ASparseFileOfGigabytesIsRefusedWithoutReadingIt) {
  const std::string dir = test::tempDir();
  const std::string stopped = dir + "/stopped";
  int status = 0;
  const std::string out = wholeAndStopped(dir, 17, &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << out;
  const std::string path = stopped + "/" + kCheckpointFile;
  std::error_code ec;
  fs::resize_file(path, 60LL << 30, ec);
  if (ec) GTEST_SKIP() << "this file system takes no 60 GB sparse file: " << ec.message();
  const auto r = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 120);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sparse file"), std::string::npos) << r.output;  // refused before reading
}

// The bytes of a checkpoint body after its checksum was made to match again (as a hand could).
void resealed(std::string* bytes) {
  std::uint64_t h = 1469598103934665603ULL;  // the checksum the tool writes (collapse_checkpoint.cpp)
  for (std::size_t i = 0; i + 8 < bytes->size(); ++i) {
    h ^= static_cast<unsigned char>((*bytes)[i]);
    h *= 1099511628211ULL;
  }
  std::memcpy(bytes->data() + bytes->size() - 8, &h, 8);
}

// Where a tag's string ends in a checkpoint (state_stream.hpp: a u64 length, then the text).
std::size_t afterTag(const std::string& bytes, const std::string& tag) {
  std::string framed(8, '\0');
  const std::uint64_t n = tag.size();
  std::memcpy(framed.data(), &n, 8);
  framed += tag;
  const std::size_t at = bytes.find(framed);
  return at == std::string::npos ? at : at + framed.size();
}

// What a resealed checkpoint restores is checked against the world: pair kinds that do not match
// their shapes' families (once a crash, or a run with other physics) and a step count that is not
// the clock's (once a run that ended at once) are refused, naming the field.
TEST(Checkpoint, ResealedButInconsistentStateIsRefusedNamingTheField) {
  const std::string dir = test::tempDir();
  const std::string stopped = dir + "/stopped";
  int status = 0;
  const std::string out = wholeAndStopped(dir, 23, &status);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << out;
  const std::string path = stopped + "/" + kCheckpointFile;
  const std::string pristine = test::readFile(path);
  {
    std::string bytes = pristine;
    std::size_t at = afterTag(bytes, "pairs");
    ASSERT_NE(at, std::string::npos);
    at += sizeof(int);  // the history size
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + at, 8);
    ASSERT_GT(n, 0u) << "a stopped column with no contact pairs";
    at += 8 + 4 * n;  // shape_a
    at += 8 + 4 * n;  // shape_b
    at += 8;          // the kinds' count
    for (std::uint64_t k = 0; k < n; ++k) bytes[at + k] = 1;  // every circle pair called a capsule pair
    resealed(&bytes);
    overwrite(path, bytes);
    const auto r = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 120);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("pair kinds that match their two shapes' families"), std::string::npos) << r.output;
  }
  {
    std::string bytes = pristine;
    std::size_t at = afterTag(bytes, "world");
    ASSERT_NE(at, std::string::npos);
    std::uint64_t name = 0;
    std::memcpy(&name, bytes.data() + at, 8);
    at += 8 + name + 8 + 8 + 8 + 8;  // the contact law's name, grains, shapes, dt, time
    const long long steps = 1LL << 62;
    std::memcpy(bytes.data() + at, &steps, sizeof steps);
    resealed(&bytes);
    overwrite(path, bytes);
    const auto r = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 120);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("a time equal to its steps times the time step"), std::string::npos) << r.output;
  }
  overwrite(path, pristine);
  const auto resumed = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 300);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expectSameResults(dir + "/whole", stopped);
}

// A checkpoint whose checksum was made to match again (as a hand could) but whose frame names
// reach outside the run folder is refused, naming the field; nothing is written outside.
TEST(Checkpoint, FrameNamesThatLeaveTheRunFolderAreRefused) {
  const std::string dir = test::tempDir();
  std::string text = kStoppableColumn;
  text.replace(text.find("pictures = false"), 16, "pictures = true");
  const std::string scene = test::writeFile(dir + "/column.toml", text);
  const std::string stopped = dir + "/runs/stopped";
  fs::create_directories(dir + "/runs");
  int status = 0;
  std::string out;
  // Stopped early enough that the 0.6 snapshot is still ahead (some machines are fast).
  for (std::uint32_t seed = 1; seed < 40; ++seed) {
    fs::remove_all(stopped);
    out = stopWithSigterm(scene, stopped, seed, &status);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 4) break;
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << out;
  const std::string path = stopped + "/" + kCheckpointFile;
  const std::string pristine = test::readFile(path);
  const std::pair<std::string, std::string> edits[] = {
      {"tau_0.00", "../ESCAP"},                        // a pending snapshot's name
      {"grains_tau_0.00.vtp", "../../../../ESC.vtp"}};  // a ParaView frame's file
  for (const auto& [name, escape] : edits) {
    std::string bytes = pristine;
    const std::size_t at = bytes.find(name);
    ASSERT_NE(at, std::string::npos) << name;
    bytes.replace(at, name.size(), escape);
    resealed(&bytes);
    overwrite(path, bytes);
    const auto r = test::runIn(dir, "scenarios/collapse", {"--resume", stopped}, 120);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find("named as this tool names them"), std::string::npos) << r.output;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find("ESC"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace gc
