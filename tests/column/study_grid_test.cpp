// The study grids: unique names, refused duplicates, and N_k and capsules in the same box.
#include <gtest/gtest.h>

#include "support/temp_files.hpp"

#include "engine/families/registry.hpp"
#include "output/number_format.hpp"

#include "experiments/column/collapse_run.hpp"

#include "experiments/column/preparation.hpp"
#include "experiments/study/study_grid.hpp"
#include "output/output_schema.hpp"
#include "scene/table_reader.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

TEST(StudyGrid, NamesAreUniqueForDistinctValuesAndDuplicatesAreRefused) {
  EXPECT_EQ(gridLabel("a", 1.5), "a1.5");
  EXPECT_NE(gridLabel("a", 1.5), gridLabel("a", 1.504)) << "values that agree to two decimals";
  EXPECT_EQ(gridLabel("g", 0.1), "g0.1");
  EXPECT_THROW(refuseDuplicates({3.0, 3.0}, "scene.toml: [study] aspect_ratios"), SceneError);
  EXPECT_THROW(refuseDuplicates({}, "scene.toml: [study] aspect_ratios"), SceneError);
  EXPECT_NO_THROW(refuseDuplicates({0.5, 0.501}, "scene.toml: [study] friction"));
  const StudyPlan plan = gravityStudyPlan(test::smallColumnScene(100, 2), {1.5, 1.504}, {0.5, 0.501}, {1}, "out");
  ASSERT_EQ(plan.runs.size(), 4u);
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    for (std::size_t j = i + 1; j < plan.runs.size(); ++j) EXPECT_NE(plan.runs[i].name, plan.runs[j].name);
  EXPECT_NE(plan.columns[0].packing_path, plan.columns[1].packing_path);
}

// The measurement that found it: with the box taken from a string field, capsule3 columns got N1's x0
// and stood 3x taller than N3 columns of the same target a.
TEST(StudyGrid, NkAndCapsulesOfOneTargetShareTheirBoxAndStandAlike) {
  const ColumnScene base = test::smallColumnScene(200, 2.0);
  const StudyPlan plan = shapeStudyPlan(base, {gluedKind(3), capsuleKind(3)}, {2.0}, "out");
  ASSERT_EQ(plan.columns.size(), 2u);
  EXPECT_EQ(plan.columns[0].scene.column.half_width_m, plan.columns[1].scene.column.half_width_m);
  const double a_n3 = prepareColumn(plan.columns[0].scene).aspectRatio();
  const double a_capsule = prepareColumn(plan.columns[1].scene).aspectRatio();
  EXPECT_NEAR(a_capsule / a_n3, 1.0, 0.25) << "N3 a = " << a_n3 << ", capsule3 a = " << a_capsule;
}

// [study] packings = K: K packings of each column from consecutive seeds, named so that analysis/
// finds the column of each run again (output_schema.hpp columnOfRun); one packing keeps the names.
TEST(StudyGrid, SeveralPackingsPerColumnHaveTheirOwnSeedsAndNamesTheColumnsMeanFindsAgain) {
  ColumnScene base = test::smallColumnScene(100, 2);
  base.engine.seed = 7;
  const StudyPlan one = gravityStudyPlan(base, {2, 4}, {0.5}, {1}, "out");
  ASSERT_EQ(one.columns.size(), 2u);
  EXPECT_EQ(one.columns[0].name, "a2");
  EXPECT_EQ(one.runs[0].name, "a2_mu0.5_g1");
  const StudyPlan three = gravityStudyPlan(base, {2, 4}, {0.5, 0.9}, {1}, "out", 3);
  ASSERT_EQ(three.columns.size(), 6u);
  ASSERT_EQ(three.runs.size(), 12u);
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(three.columns[p].name, "a2_p" + std::to_string(p + 1));
    EXPECT_EQ(three.columns[p].scene.engine.seed, 7u + p);
    EXPECT_EQ(three.columns[p].scene.column.aspect_ratio, 2);
  }
  EXPECT_EQ(three.runs[0].name, "a2_p1_mu0.5_g1");
  EXPECT_EQ(three.runs[0].scene.engine.seed, 7u);
  EXPECT_EQ(three.runs[3].name, "a2_p2_mu0.9_g1");
  EXPECT_EQ(three.runs[3].packing_path, three.columns[1].packing_path);
  for (const StudyRun& r : three.runs)
    EXPECT_EQ(schema::columnOfRun(r.name), r.name.substr(0, 2) + r.name.substr(5)) << r.name;
  EXPECT_EQ(schema::columnOfRun("a2_mu0.5_g1"), "a2_mu0.5_g1");
  EXPECT_EQ(schema::columnOfRun("N3_a1.5_p12"), "N3_a1.5");
  EXPECT_EQ(schema::columnOfRun("a2_px_p3_g1"), "a2_px_g1") << "only _p followed by digits is a packing";
  const StudyPlan shapes = shapeStudyPlan(base, {gluedKind(3)}, {2.0}, "out", 2);
  ASSERT_EQ(shapes.runs.size(), 2u);
  EXPECT_EQ(shapes.runs[1].name, "N3_a2_p2");
  EXPECT_EQ(shapes.columns[1].scene.engine.seed, 8u);
}

TEST(StudyGrid, EachRunsGravityIsItsLabel) {
  // Gravity is stored once, in the world's SI value: a run labelled 0.1 g0 runs at 0.1 g0 and
  // reports 0.1 (a plan that set only a label ran at the base's g).
  const StudyPlan plan = gravityStudyPlan(test::smallColumnScene(100, 2), {2}, {0.5}, {0.1, 1, 10}, "out");
  ASSERT_EQ(plan.runs.size(), 3u);
  const double expected[] = {0.1, 1, 10};
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const StudyRun& r = plan.runs[k];
    EXPECT_DOUBLE_EQ(r.scene.engine.world.gravity_m_s2, expected[k] * kG0_m_s2) << r.name;
    EXPECT_EQ(r.scene.engine.gravity_g0(), expected[k]) << r.name << ": reported exactly as the study gives it";
    EXPECT_NE(r.name.find("_g" + shortestNumber(expected[k])), std::string::npos) << r.name;
  }
}

}  // namespace
}  // namespace gc
