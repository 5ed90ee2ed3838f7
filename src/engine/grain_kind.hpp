// The kind of a grain, one typed descriptor instead of strings threaded through the code: its
// family (family_names.hpp: a circle, N_k, a capsule, a regular polygon, a rectangle, a rounded
// polygon) and that family's parameters (the k of N_k, an elongation, sides and rounding).
// Everything else about a kind is its family's unit's answer (families/, found through
// registry.hpp's visitKind): its name in files ("circle", "N3", "capsule5"), its scene keys, its
// length in diameters, its solid area, its shape and its top in a packing. The kinds themselves
// are made by their units' factories (gluedKind, capsuleKind, ...) or by parse().
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/families/family_names.hpp"
#include "engine/shapes.hpp"
#include "engine/units.hpp"

namespace gc {

/// One parameter of a family of kinds, as its unit declares it: the scene key of `[column]` and
/// `[[grain]]` that sets it, whether it is a whole number, its default and its allowed range.
struct KindParameter {
  const char* key;
  bool whole;
  double default_value;
  double lo, hi;
  bool lo_open, hi_open;
};

class GrainKind {
 public:
  static constexpr int kMaxParameters = 2;
  using Parameters = std::array<double, kMaxParameters>;

  GrainKind() = default;  // a circle
  /// The kind of `family` with its unit's `parameters` (in the order the unit declares them) and its
  /// length in diameters, both already checked by the unit: what the units' factories return.
  GrainKind(GrainFamily family, Parameters parameters, double length_in_diameters)
      : family_(family), parameters_(parameters), length_(length_in_diameters) {}

  /// Any kind's name as name() writes it, e.g. "circle", "N3", "capsule2.5", "polygon5",
  /// "rectangle3", "rounded4r0.1" (the forms: grainKindForms()). The whole text must match: "N3x",
  /// "N 3", "capsule3junk" and "N1/../x" are refused with std::invalid_argument naming the forms.
  static GrainKind parse(const std::string& name);

  GrainFamily family() const { return family_; }
  /// Parameter i of the kind, in its unit's order (0 when the family has fewer).
  double parameter(int i) const { return parameters_[i]; }
  /// The family of shapes its parts are.
  ShapeFamily shapeFamily() const;
  /// Spheres in the quasi-2D sphere model: k of N_k, 1 for every other kind.
  int spheres() const;
  /// A sharp polygon (a polygon or a rectangle): a grain of the area law (polygon_contact.hpp).
  bool isPolygon() const;
  /// Length in diameters: 1 (circle), k (N_k), L / d (capsule, rectangle), the circumscribed
  /// circle's diameter over d (regular polygon, rounded polygon).
  double lengthInDiameters() const { return length_; }
  /// The diameter of the grain's bounding circle over d: its length, but for a rectangle its
  /// diagonal (what preparation needs to place grains at any orientation without overlap).
  double boundingInDiameters() const;
  /// The name in files and run names; parse(name()) gives the kind back.
  std::string name() const;
  /// The N_k grain of the same length (a circle for length 1): the box of the PRE article's
  /// comparison, in which capsules and N_k of one elongation are poured.
  GrainKind gluedOfSameLength() const;
  /// Solid area in the plane of a grain of diameter d.
  double planeArea_m2(double diameter_m) const;
  /// The rigid body's shape for diameter d, along the body x axis.
  GrainShape shape(double diameter_m) const;
  /// The height of the grain's highest point when it lies at (x, y) turned by angle (a packing's
  /// height is the highest of its grains').
  double top_m(double diameter_m, double x_m, double y_m, double angle_rad) const;

  bool operator==(const GrainKind& o) const {
    return family_ == o.family_ && parameters_ == o.parameters_ && length_ == o.length_;
  }
  bool operator!=(const GrainKind& o) const { return !(*this == o); }

 private:
  GrainFamily family_ = GrainFamily::Circle;
  Parameters parameters_{};
  double length_ = 1;
};

/// The circle, the default kind.
inline GrainKind circleKind() { return GrainKind(); }

/// What most kinds answer alike: a kind's unit derives from this and declares only what differs
/// (the interface in full: CircleKind, circle_family.hpp).
struct KindDefaults {
  /// One sphere in the quasi-2D sphere model.
  static int spheres(const GrainKind&) { return 1; }
  /// The bounding circle's diameter is the length.
  static double boundingInDiameters(const GrainKind& k) { return k.lengthInDiameters(); }
  /// The circle (a kind of about one diameter).
  static GrainKind gluedOfSameLength(const GrainKind&) { return circleKind(); }
  /// The circle's area, as the polygons and rounded polygons are sized.
  static double planeArea_m2(const GrainKind&, double d) { return kPi / 4 * d * d; }
  /// The top of a grain of length L = lengthInDiameters d lying at (x, y) turned by angle: the
  /// highest of its end caps (a circle, N_k, a capsule).
  static double top_m(const GrainKind& k, double d, double, double y_m, double angle_rad) {
    const double reach = 0.5 * (k.lengthInDiameters() - 1) * d * std::fabs(std::sin(angle_rad));
    return y_m + reach + 0.5 * d;
  }
};

/// The forms of every kind's name, for messages: "a grain kind is "circle", N<k> (...), ...".
const std::string& grainKindForms();
/// Refuses `text` as a grain kind: std::invalid_argument naming it and the forms.
[[noreturn]] void refuseGrainKind(const std::string& text);

/// A number as a kind's name writes it: the shortest text that reads back to the same double.
std::string kindNumber(double v);
/// Reads a number of a kind's name: digits and at most one decimal point, nothing else (no sign,
/// exponent, space or slash). False when `text` is not such a number.
bool readKindNumber(const std::string& text, double* v);
/// The form "<prefix><number>" (capsule5, rectangle2.5): false when `name` is not `prefix` and more;
/// refuses `name` when what follows is not a number.
bool readKindNumberAfter(const std::string& name, const std::string& prefix, double* v);
/// The kind make() returns for `name`, a name of a family's form: when its numbers are outside the
/// family's ranges (the factory's checks), `name` is refused as a grain kind.
template <class Make>
GrainKind kindOfName(const std::string& name, Make&& make) {
  try {
    return make();
  } catch (const std::invalid_argument&) {
    refuseGrainKind(name);
  }
}

/// The scene's `shape` values of every family of kinds and their parameters, in the registry's
/// order: what the scene reader offers and checks.
struct KindScene {
  GrainFamily family;
  const char* shape;
  std::vector<KindParameter> parameters;
};
const std::vector<KindScene>& kindScenes();
/// The kind of `family` from its parameters' values (in kindScenes()'s order), checked by its unit.
GrainKind kindFromParameters(GrainFamily family, const std::vector<double>& values);

}  // namespace gc
