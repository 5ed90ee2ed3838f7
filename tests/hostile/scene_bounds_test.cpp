// Scene and packing files are bounded before they are read, in size and in nesting, and thread
// counts are bounded on every command line as in the scene key: a mistaken path or a hostile file
// gets a clear refusal (exit 2), never a crash or a machine's worth of memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/table_reader.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;
using test::expectMentions;

using test::runIn;

TEST(SceneBounds, DeeplyNestedTomlIsRefusedBeforeParsing) {
  const std::string dir = test::tempDir();
  const std::string nested =
      test::writeFile(dir + "/nested.toml", "a = " + std::string(20000, '[') + std::string(20000, ']') + "\n");
  try {
    TableReader::open(nested);
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    expectMentions(e.what(), {"nested.toml", "nested 20000 deep", "at most 32"});
  }
  // Brackets inside strings and comments are not nesting.
  const std::string quoted = test::writeFile(
      dir + "/quoted.toml", "# " + std::string(100, '[') + "\n[column]\nshape = \"circle\"\n[output]\n" +
                                "packing_note = \"" + std::string(100, '[') + "\"\n");
  EXPECT_NO_THROW(TableReader::open(quoted));
  for (const char* program : {"scenarios/collapse", "scenarios/dem", "scenarios/swe", "scenarios/gravity_study"}) {
    const auto r = runIn(dir, program, {nested, "--out", dir + "/o"});
    EXPECT_EQ(r.exit_code, 2) << program << r.output;
    expectMentions(r.output, {"nested.toml", "deep"});
  }
}

TEST(SceneBounds, ASpecialOrHugeFileIsNotReadAsAScene) {
  const std::string dir = test::tempDir();
  auto r = runIn(dir, "scenarios/collapse", {"/dev/zero", "--out", dir + "/o"}, 20);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"/dev/zero", "not a regular file"});
  const std::string big = test::writeFile(dir + "/big.toml", "# " + std::string(2 << 20, 'x') + "\n");
  r = runIn(dir, "scenarios/collapse", {big, "--out", dir + "/o"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"big.toml", "bytes", "at most"});
  // A packing file is bounded by the grains the scene asks for.
  const std::string scene = test::writeFile(dir + "/c.toml", "[column]\ngrains = 30\n[output]\npictures = false\n");
  r = runIn(dir, "scenarios/collapse", {scene, "--packing", "/dev/zero", "--out", dir + "/p"}, 20);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"/dev/zero", "not a regular file"});
}

TEST(SceneBounds, ThreadCountsAreBoundedOnTheCommandLine) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/c.toml", "[column]\ngrains = 30\n[output]\npictures = false\n");
  for (const char* threads : {"100000", "1025", "-1"}) {
    const auto r = runIn(dir, "scenarios/collapse", {scene, "--threads", threads, "--out", dir + "/o"}, 20);
    EXPECT_FALSE(r.timed_out) << threads;
    EXPECT_EQ(r.signal, 0) << threads;
    EXPECT_EQ(r.exit_code, 2) << threads << r.output;
    expectMentions(r.output, {"--threads", "1024"});
  }
}

TEST(SceneBounds, ASeedWithASavedPackingIsRefused) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/c.toml", "[column]\ngrains = 30\n[output]\npictures = false\n");
  const std::string packing = test::writeFile(dir + "/p.csv", "id,shape\n");
  const auto r = runIn(dir, "scenarios/collapse", {scene, "--packing", packing, "--seed", "3", "--out", dir + "/o"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"--seed", "no effect", "packing"});
}

}  // namespace
}  // namespace gc
