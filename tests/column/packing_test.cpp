// Every refusal of loadPacking, each on its own: a packing is one column of the scene's grains.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "engine/families/registry.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/column/preparation.hpp"
#include "scene/table_reader.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

// The saved packing of a small column as rows of fields (row 0 the header).
struct PackingText {
  std::vector<std::vector<std::string>> rows;
  std::string text() const {
    std::string s;
    for (const auto& r : rows) {
      for (std::size_t i = 0; i < r.size(); ++i) s += (i ? "," : "") + r[i];
      s += "\n";
    }
    return s;
  }
  std::string& field(std::size_t row, const std::string& column) {
    for (std::size_t i = 0; i < rows[0].size(); ++i)
      if (rows[0][i] == column) return rows[row][i];
    throw std::logic_error(column);
  }
};

class PackingLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir();
    scene_ = test::smallColumnScene(40, 1.0);
    savePacking(prepareColumn(scene_), dir_ + "/packing.csv");
    std::istringstream in(test::readFile(dir_ + "/packing.csv"));
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields;
      std::stringstream ls(line);
      for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
      text_.rows.push_back(fields);
    }
  }
  // The message of loading the edited packing ("" if it loaded).
  std::string refusal(const PackingText& t, const ColumnSpec& spec) {
    const std::string path = test::writeFile(dir_ + "/edited.csv", t.text());
    try {
      loadPacking(path, spec);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }
  std::string refusal(const PackingText& t) { return refusal(t, scene_.column); }
  std::string dir_;
  ColumnScene scene_;
  PackingText text_;
};

TEST_F(PackingLoad, TheSavedPackingLoads) { EXPECT_EQ(refusal(text_), ""); }

TEST_F(PackingLoad, OneRowWithAnotherX0IsRefused) {
  PackingText t = text_;
  t.field(7, "x0_m") = "0.5";
  test::expectMentions(refusal(t), {"edited.csv", "line 8", "x0_m", "first row"});
}

TEST_F(PackingLoad, AnUnknownReleaseIsRefused) {
  PackingText t = text_;
  t.field(3, "release") = "banana";
  test::expectMentions(refusal(t), {"edited.csv", "line 4", "release", "banana", "both_walls"});
}

TEST_F(PackingLoad, SpheresThatDisagreeWithTheKindAreRefused) {
  for (const char* v : {"1.7", "1e20", "3"}) {
    PackingText t = text_;
    t.field(2, "spheres") = v;
    test::expectMentions(refusal(t), {"edited.csv", "line 3", "spheres"});
  }
}

TEST_F(PackingLoad, IdsOutOfOrderAreRefused) {
  PackingText t = text_;
  t.field(5, "id") = "17";
  test::expectMentions(refusal(t), {"edited.csv", "line 6", "id", "order"});
}

TEST_F(PackingLoad, AGrainFarAboveTheColumnIsRefused) {
  PackingText t = text_;
  t.field(9, "y_m") = "1e6";
  test::expectMentions(refusal(t), {"edited.csv", "grain 8", "y = 1e+06"});
}

TEST_F(PackingLoad, AGrainOutsideTheWallsIsRefused) {
  PackingText t = text_;
  t.field(4, "x_m") = "1";
  test::expectMentions(refusal(t), {"edited.csv", "grain 3", "outside the column walls"});
}

TEST_F(PackingLoad, ANameThatIsNoGrainKindIsRefused) {
  PackingText t = text_;
  t.field(2, "shape") = "N1/../x";
  test::expectMentions(refusal(t), {"edited.csv", "line 3", "shape", "N<k>"});
}

TEST_F(PackingLoad, AnotherKindCountOrDiameterThanTheSceneIsRefused) {
  ColumnSpec other = scene_.column;
  other.grain = gluedKind(3);
  test::expectMentions(refusal(text_, other), {"edited.csv", "circle", "N3"});
  other = scene_.column;
  other.grains = 41;
  test::expectMentions(refusal(text_, other), {"edited.csv", "40 grains", "41"});
  other = scene_.column;
  other.diameter_m *= 2;
  test::expectMentions(refusal(text_, other), {"edited.csv", "diameter"});
}

TEST_F(PackingLoad, ATruncatedOrNonNumericFieldIsRefused) {
  PackingText t = text_;
  t.field(6, "x_m") = "0.01abc";
  test::expectMentions(refusal(t), {"edited.csv", "line 7", "x_m", "not a number"});
  PackingText cut = text_;
  cut.rows[10].resize(4);
  EXPECT_NE(refusal(cut), "");
}

}  // namespace
}  // namespace gc
