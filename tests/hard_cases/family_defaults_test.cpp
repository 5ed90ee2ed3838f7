// Every family of grains is stable at its defaults in a column: 300 grains at a = 2, two seeds,
// prepared and collapsed to tau 1.5 with nothing but the shape named (a rounded rectangle at its
// earlier default rounding of 0.1 stopped on the guard while settling, for every seed tried).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

using FamilyAndSeed = std::tuple<std::string, int>;

class FamilyDefaults : public ::testing::TestWithParam<FamilyAndSeed> {};

TEST_P(FamilyDefaults, ThreeHundredGrainsSettleAndCollapseToTauOneAndAHalf) {
  const auto& [shape, seed] = GetParam();
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(
      dir + "/column.toml", "[simulation]\nseed = " + std::to_string(seed) + "\n[column]\ngrains = 300\nshape = \"" +
                                shape + "\"\naspect_ratio = 2\n[run]\nmax_tau = 1.5\n[output]\npictures = false\n"
                                        "progress = false\n");
  const auto r = test::runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/run"}, 590);
  EXPECT_EQ(r.exit_code, 0) << shape << ", seed " << seed << ": " << r.output;
  EXPECT_EQ(r.output.find("numerical instability"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(EveryFamily, FamilyDefaults,
                         ::testing::Combine(::testing::Values("circle", "glued", "capsule", "polygon", "rectangle",
                                                              "rounded_polygon", "rounded_rectangle"),
                                            ::testing::Values(1, 2)),
                         [](const ::testing::TestParamInfo<FamilyAndSeed>& info) {
                           return std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param));
                         });

}  // namespace
}  // namespace gc
