// The typed grain kind: names that read back, strict parsing, derived length and area.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/grain_kind.hpp"
#include "engine/units.hpp"

namespace gc {
namespace {

TEST(GrainKind, NamesReadBackToTheSameKind) {
  for (const GrainKind& k : {GrainKind::circle(), GrainKind::glued(3), GrainKind::glued(64), GrainKind::capsule(5),
                             GrainKind::capsule(2.5), GrainKind::capsule(1.504)}) {
    EXPECT_EQ(GrainKind::parse(k.name()), k) << k.name();
  }
  EXPECT_EQ(GrainKind::glued(3).name(), "N3");
  EXPECT_EQ(GrainKind::capsule(5).name(), "capsule5");
  EXPECT_EQ(GrainKind::parse("N1"), GrainKind::circle()) << "N1 is the circle (PRE article)";
  EXPECT_EQ(GrainKind::capsule(1), GrainKind::circle());
}

TEST(GrainKind, ParsingIsStrict) {
  // Names become folder names in the studies: nothing but the documented forms passes.
  for (const char* bad : {"N1x", "N 3", " N3", "N3 ", "capsule3junk", "N1/../../../esc", "capsule-2", "capsule+2",
                          "capsule1e1", "capsule.5", "capsule5.", "capsule2..5", "N0", "N65", "N0003x", "capsule0.5",
                          "capsule65", "capsule", "N", "glued", "", "circle2", "n3"}) {
    EXPECT_THROW(GrainKind::parse(bad), std::invalid_argument) << "'" << bad << "'";
  }
  try {
    GrainKind::parse("N1x");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("N<k>"), std::string::npos) << "the message names the allowed forms";
  }
}

TEST(GrainKind, LengthAreaAndBoxDeriveFromTheKind) {
  const double d = 1e-3;
  EXPECT_EQ(GrainKind::glued(5).lengthInDiameters(), 5);
  EXPECT_EQ(GrainKind::capsule(3).lengthInDiameters(), 3);
  EXPECT_NEAR(GrainKind::glued(3).planeArea_m2(d), 3 * kPi / 4 * d * d, 1e-20);
  EXPECT_NEAR(GrainKind::capsule(3).planeArea_m2(d), (kPi / 4 + 2) * d * d, 1e-20);
  // The box of a capsule3 column is that of N3, whatever the capsule's other fields.
  EXPECT_EQ(GrainKind::capsule(3).gluedOfSameLength(), GrainKind::glued(3));
  EXPECT_EQ(GrainKind::capsule(2.6).gluedOfSameLength(), GrainKind::glued(3));
  EXPECT_EQ(GrainKind::circle().gluedOfSameLength(), GrainKind::circle());
  // The shape matches the kind.
  EXPECT_EQ(GrainKind::glued(4).shape(d).circles.size(), 4u);
  ASSERT_EQ(GrainKind::capsule(4).shape(d).capsules.size(), 1u);
  EXPECT_NEAR(GrainKind::capsule(4).shape(d).capsules[0].half_length_m, 1.5 * d, 1e-15);
}

}  // namespace
}  // namespace gc
