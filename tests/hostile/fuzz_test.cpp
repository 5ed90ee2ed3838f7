// A fuzz test of the executables: a few hundred scene files mutated from the shipped ones (wrong
// types, extreme values, truncations, random bytes in values, typo'd keys), each run by the
// executable the scene is for. Every run must exit 0 (it ran), 2 (bad input, the message naming
// the scene file) or 3 (numerical instability): no signal, and a run that failed leaves no result
// file that looks complete. Column scenes are shrunk first (30 grains, max_tau = 1.5) so that most
// valid mutants run in a fraction of a second; a mutant that lost those lines (a truncation) is a
// real run of 1000 grains, stopped at the 3 s bound: it counts as running only when its output
// shows the physics had started (input accepted), never when it is silent.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <regex>
#include <sstream>

#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

std::string shrink(std::string text) {
  text = std::regex_replace(text, std::regex(R"(\ngrains = \d+)"), "\ngrains = 30");
  text = std::regex_replace(text, std::regex(R"(\nmax_tau = [0-9.e+-]+)"), "\nmax_tau = 1.5");
  if (text.find("max_tau") == std::string::npos && text.find("[column]") != std::string::npos)
    text += "\n[run]\nmax_tau = 1.5\n";
  if (text.find("[output]") == std::string::npos && text.find("[column]") != std::string::npos)
    text += "\n[output]\npictures = false\n";
  return text;
}

std::string mutate(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<std::size_t> assignments;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find(" = ") != std::string::npos && lines[i][0] != '#') assignments.push_back(i);
  const std::vector<std::string> values = {"-1", "0", "1e300", "-1e300", "1e-300", "nan", "inf", "\"text\"", "[1, 2]",
                                           "true", "", "1.7", "99999999999", "\"N1/../x\"", "\"circle\"", "[]",
                                           "0.5", "\"gate\""};
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const int kind = static_cast<int>(pick(5));
  if (kind == 0 && !assignments.empty()) {  // a value replaced
    std::string& l = lines[assignments[pick(assignments.size())]];
    l = l.substr(0, l.find(" = ") + 3) + values[pick(values.size())];
  } else if (kind == 1) {  // truncated
    std::string t;
    for (const auto& l : lines) t += l + "\n";
    return t.substr(0, pick(t.size() + 1));
  } else if (kind == 2 && !assignments.empty()) {  // random bytes in a value
    std::string& l = lines[assignments[pick(assignments.size())]];
    std::string junk;
    for (int k = 0; k < 6; ++k) junk += static_cast<char>(1 + pick(254));
    l = l.substr(0, l.find(" = ") + 3) + junk;
  } else if (kind == 3 && !assignments.empty()) {  // a typo'd key
    std::string& l = lines[assignments[pick(assignments.size())]];
    if (l.size() > 3) std::swap(l[1], l[2]);
  } else {  // two values replaced
    for (int k = 0; k < 2 && !assignments.empty(); ++k) {
      std::string& l = lines[assignments[pick(assignments.size())]];
      l = l.substr(0, l.find(" = ") + 3) + values[pick(values.size())];
    }
  }
  std::string t;
  for (const auto& l : lines) t += l + "\n";
  return t;
}

TEST(Fuzz, MutatedScenesRunOrFailCleanly) {
  const std::string dir = test::tempDir();
  std::vector<std::string> scenes;
  for (const auto& e : fs::directory_iterator(std::string(GC_SOURCE_DIR) + "/scenarios/scenes"))
    if (e.path().extension() == ".toml") scenes.push_back(e.path().string());
  std::sort(scenes.begin(), scenes.end());
  ASSERT_GT(scenes.size(), 10u);
  std::mt19937_64 rng(2026);
  int ran = 0, refused = 0, unstable = 0, long_runs = 0;
  double slowest = 0;
  const int kMutants = 200;
  for (int m = 0; m < kMutants; ++m) {
    const std::string& source = scenes[m % scenes.size()];
    const std::string base = shrink(test::readFile(source));
    const std::string file = dir + "/mutant" + std::to_string(m) + ".toml";
    test::writeFile(file, mutate(base, rng));
    const std::string program = base.find("[swe]") != std::string::npos    ? "scenarios/swe"
                                : base.find("[[grain]]") != std::string::npos ? "scenarios/dem"
                                                                              : "scenarios/collapse";
    const std::string out = dir + "/out" + std::to_string(m);
    const auto started = std::chrono::steady_clock::now();
    const test::ProgramResult r = test::runProgram(program, {file, "--out", out}, 3, dir + "/log.txt");
    slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    const std::string what = program + " " + file + " (from " + fs::path(source).filename().string() + "):\n" + r.output;
    if (r.timed_out) {
      const bool started_physics = r.output.find("preparing the column") != std::string::npos ||
                                   r.output.find("prepared") != std::string::npos ||
                                   r.output.find("loaded") != std::string::npos ||
                                   r.output.find("swe: h0") != std::string::npos ||
                                   r.output.find("dt = ") != std::string::npos;
      ASSERT_TRUE(started_physics) << "silent past the time bound: " << what;
      ++long_runs;
      continue;
    }
    ASSERT_EQ(r.signal, 0) << what;
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3) << "exit " << r.exit_code << " " << what;
    if (r.exit_code == 0) {
      ++ran;
      continue;
    }
    r.exit_code == 2 ? ++refused : ++unstable;
    if (r.output.find("--") != 0) {
      EXPECT_NE(r.output.find("mutant" + std::to_string(m) + ".toml"), std::string::npos) << "names the file: " << what;
    }
    for (const char* result : {"summary.csv", "timeseries.csv", "grains.csv", "contacts.csv", "front.csv"})
      EXPECT_FALSE(fs::exists(out + "/" + result)) << result << " looks complete after a failed run: " << what;
  }
  std::printf("%d mutants: %d ran, %d long runs stopped at the bound, %d refused, %d stopped as unstable; slowest "
              "%.1f s\n", kMutants, ran, long_runs, refused, unstable, slowest);
  EXPECT_GT(refused, kMutants / 4) << "the mutations must mostly be caught";
}

// The hostile classes beyond a scene's text, drawn at random: a scene path that is a special file
// (a FIFO, a directory, /dev/zero through a link), TOML nested far beyond a scene's 2 levels, an
// output name planted as a symbolic link to a user's file, and dem scenes of two random shape
// families placed touching or apart. Every run exits 0, 2 or 3 on no signal, the user's file is
// never written, and a refused scene file is named.
TEST(Fuzz, HostileFilesAndMixedShapesRunOrFailCleanly) {
  const std::string dir = test::tempDir();
  const std::string victim = test::writeFile(dir + "/victim.txt", "the user's file\n");
  const std::string column = test::writeFile(dir + "/column.toml", test::kTinyColumnScene);
  const std::vector<std::string> shapes = {"shape = \"circle\"", "shape = \"glued\"\nspheres = 3",
                                           "shape = \"capsule\"\nelongation = 3", "shape = \"polygon\"\nsides = 5",
                                           "shape = \"rectangle\"\nelongation = 2"};
  std::mt19937_64 rng(34);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  int counts[4] = {0, 0, 0, 0};
  const int kCases = 40;
  for (int m = 0; m < kCases; ++m) {
    const int kind = static_cast<int>(pick(4));
    ++counts[kind];
    const std::string out = dir + "/out" + std::to_string(m);
    std::string program = "scenarios/collapse", scene;
    if (kind == 0) {  // a special file as the scene
      scene = dir + "/special" + std::to_string(m) + ".toml";
      const int which = static_cast<int>(pick(3));
      if (which == 0) {
        ASSERT_EQ(mkfifo(scene.c_str(), 0644), 0);
      }
      if (which == 1) fs::create_directory(scene);
      if (which == 2) fs::create_symlink("/dev/zero", scene);
    } else if (kind == 1) {  // nested far too deep, in a value or as tables
      const std::size_t depth = 40 + pick(20000);
      const std::string value = pick(2) ? std::string(depth, '[') + std::string(depth, ']')
                                        : std::string(depth, '{') + std::string(depth, '}');
      scene = test::writeFile(dir + "/nested" + std::to_string(m) + ".toml",
                              std::string(test::kTinyColumnScene) + "[extra]\na = " + value + "\n");
    } else if (kind == 2) {  // an output name planted as a link to the user's file, in a run folder of ours
      scene = column;
      ASSERT_EQ(test::runProgram(program, {scene, "--out", out, "--no-pictures"}, 60, dir + "/log.txt").exit_code, 0);
      fs::remove_all(out + "/snapshots");
      const char* names[] = {"summary.csv.part", "timeseries.csv.part", "packing.csv.part", "manifest.txt.part",
                             "checkpoint.bin.part", "snapshots"};
      fs::create_symlink(victim, out + "/" + names[pick(6)]);
    } else {  // dem: two grains of random shape families, touching or apart
      program = "scenarios/dem";
      const double gap_m = pick(2) ? -1e-5 : 1e-3;  // overlapping a little, or apart
      std::ostringstream t;
      t << "[simulation]\nduration_s = 0.02\noutput_interval_s = 0.01\n[[wall]]\nkind = \"floor\"\n"
        << "[[grain]]\n" << shapes[pick(shapes.size())] << "\ny_m = 0.003\nx_m = 0.0\n"
        << "[[grain]]\n" << shapes[pick(shapes.size())] << "\ny_m = 0.003\nx_m = " << 0.0009 * 3 + gap_m << "\n"
        << "angle_rad = " << 0.3 * static_cast<double>(pick(10)) << "\n";
      scene = test::writeFile(dir + "/dem" + std::to_string(m) + ".toml", t.str());
    }
    const test::ProgramResult r = test::runProgram(program, {scene, "--out", out}, 60, dir + "/log.txt");
    const std::string what = "case " + std::to_string(m) + " (class " + std::to_string(kind) + "): " + program + " " +
                             scene + "\n" + r.output;
    ASSERT_FALSE(r.timed_out) << what;
    ASSERT_EQ(r.signal, 0) << what;
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3) << "exit " << r.exit_code << " " << what;
    if (kind == 0 || kind == 1) {
      EXPECT_EQ(r.exit_code, 2) << what;
      EXPECT_NE(r.output.find(scene), std::string::npos) << "names the file: " << what;
    }
    ASSERT_EQ(test::readFile(victim), "the user's file\n") << "the user's file was written: " << what;
  }
  std::printf("%d cases: %d special files, %d nested, %d planted links, %d dem shape pairs\n", kCases, counts[0],
              counts[1], counts[2], counts[3]);
}

}  // namespace
}  // namespace gc
