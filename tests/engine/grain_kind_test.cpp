// The typed grain kind: names that read back, strict parsing, derived length and area.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/families/registry.hpp"
#include "engine/grain_kind.hpp"
#include "engine/units.hpp"

namespace gc {
namespace {

TEST(GrainKind, NamesReadBackToTheSameKind) {
  for (const GrainKind& k : {circleKind(), gluedKind(3), gluedKind(64), capsuleKind(5),
                             capsuleKind(2.5), capsuleKind(1.504)}) {
    EXPECT_EQ(GrainKind::parse(k.name()), k) << k.name();
  }
  EXPECT_EQ(gluedKind(3).name(), "N3");
  EXPECT_EQ(capsuleKind(5).name(), "capsule5");
  EXPECT_EQ(GrainKind::parse("N1"), circleKind()) << "N1 is the circle (PRE article)";
  EXPECT_EQ(capsuleKind(1), circleKind());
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
  EXPECT_EQ(gluedKind(5).lengthInDiameters(), 5);
  EXPECT_EQ(capsuleKind(3).lengthInDiameters(), 3);
  EXPECT_NEAR(gluedKind(3).planeArea_m2(d), 3 * kPi / 4 * d * d, 1e-20);
  EXPECT_NEAR(capsuleKind(3).planeArea_m2(d), (kPi / 4 + 2) * d * d, 1e-20);
  // The box of a capsule3 column is that of N3, whatever the capsule's other fields.
  EXPECT_EQ(capsuleKind(3).gluedOfSameLength(), gluedKind(3));
  EXPECT_EQ(capsuleKind(2.6).gluedOfSameLength(), gluedKind(3));
  EXPECT_EQ(circleKind().gluedOfSameLength(), circleKind());
  // The shape matches the kind.
  EXPECT_EQ(gluedKind(4).shape(d).parts.size(), 4u);
  ASSERT_EQ(capsuleKind(4).shape(d).parts.size(), 1u);
  EXPECT_NEAR(capsuleKind(4).shape(d).parts[0].half_length_m, 1.5 * d, 1e-15);
}

}  // namespace
}  // namespace gc
