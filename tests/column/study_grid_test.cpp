// The study grids: unique names, refused duplicates, and N_k and capsules in the same box.
#include <gtest/gtest.h>

#include "experiments/column/preparation.hpp"
#include "experiments/study/study_grid.hpp"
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

// The measurement: with the box taken from a string field, capsule3 columns got N1's x0
// and stood 3x taller than N3 columns of the same target a.
TEST(StudyGrid, NkAndCapsulesOfOneTargetShareTheirBoxAndStandAlike) {
  const ColumnScene base = test::smallColumnScene(200, 2.0);
  const StudyPlan plan = shapeStudyPlan(base, {GrainKind::glued(3), GrainKind::capsule(3)}, {2.0}, "out");
  ASSERT_EQ(plan.columns.size(), 2u);
  EXPECT_EQ(plan.columns[0].scene.column.half_width_m, plan.columns[1].scene.column.half_width_m);
  const double a_n3 = prepareColumn(plan.columns[0].scene).aspectRatio();
  const double a_capsule = prepareColumn(plan.columns[1].scene).aspectRatio();
  EXPECT_NEAR(a_capsule / a_n3, 1.0, 0.25) << "N3 a = " << a_n3 << ", capsule3 a = " << a_capsule;
}

}  // namespace
}  // namespace gc
