// The rounded rectangle: a grain of the capsule's length and width with flat sides and round
// corners, a rectangular core of (e - 2f) d by (1 - 2f) d swept by a disk of radius f d (f in
// (0, 1/2); f -> 1/2 is the capsule of elongation e). A kind of its own whose parts are rounded
// polygons (rounded_polygon_family.hpp): it touches, meets walls, is drawn and weighs as they do, so
// this unit declares only what makes it a kind: its scene keys, name, size, area and shape.
#pragma once

#include <string>
#include <vector>

#include "engine/families/capsule_family.hpp"
#include "engine/families/rounded_polygon_family.hpp"

namespace gc {

/// The rounded rectangle of length e d, width d and rounding radius f d, along the body x axis, and
/// its kind (e in (1, 64], f in (0, 0.5); std::invalid_argument outside).
GrainShape roundedRectangleGrain(double elongation, double rounding, double diameter_m);
GrainKind roundedRectangleKind(double elongation, double rounding);

/// Its rounding r/d, defaulting to 0.25: at the rounded polygon's 0.1 a rectangle's corners (of
/// the same radius on a grain 2.5 times as heavy) sink more than half their radius into another
/// grain on the impacts of the pour (columns of 300 grains at a = 2, seeds 1-3, stopped on the
/// guard while settling; docs/numerical_stability.md), where 0.25 settles.
inline constexpr KindParameter kRectangleRoundingKey{"rounding", false, 0.25, 0, 0.5, true, true};

struct RoundedRectangleKind : CornerKindDefaults<RoundedRectangleKind> {
  static constexpr GrainFamily kId = GrainFamily::RoundedRectangle;
  static constexpr ShapeFamily kShape = ShapeFamily::RoundedPolygon;
  static constexpr const char* kSceneShape = "rounded_rectangle";
  static constexpr const char* kNameForm = "roundrect<e>r<f> (e a number in (1, 64], f in (0, 0.5), e.g. roundrect3r0.1)";
  /// elongation: L / d; rounding: the rounding radius over d.
  static std::vector<KindParameter> parameters() {
    return {kOpenElongationKey, kRectangleRoundingKey};
  }
  static GrainKind make(const std::vector<double>& v) { return roundedRectangleKind(v[0], v[1]); }
  static bool parse(const std::string& name, GrainKind* kind);
  static double rounding(const GrainKind& k) { return k.parameter(1); }
  static std::string name(const GrainKind& k) {
    return "roundrect" + kindNumber(k.lengthInDiameters()) + "r" + kindNumber(rounding(k));
  }
  /// The diagonal of the core plus twice the rounding.
  static double boundingInDiameters(const GrainKind& k);
  static GrainKind gluedOfSameLength(const GrainKind& k) { return gluedOfLength(k); }
  /// Core, the four faces swept by r and the four quarter disks: Lc Wc + 2 r (Lc + Wc) + pi r^2.
  static double planeArea_m2(const GrainKind& k, double d);
  static GrainShape shape(const GrainKind& k, double d) { return roundedRectangleGrain(k.lengthInDiameters(), rounding(k), d); }
};

}  // namespace gc
