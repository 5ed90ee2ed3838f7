// The kind of a grain, one typed descriptor instead of strings threaded through the code: a
// circle, N_k (k circles glued in a line on one rigid body, the PRE article's elongated grains), a
// capsule of elongation L/d, a regular polygon of k sides, a rectangle of elongation L/d
// (shapes.hpp: regularPolygonGrain, rectangleGrain) or a regular rounded polygon of k sides and
// rounding radius f d (rounded_polygon.hpp). Everything else about a kind derives from it: its name in files
// ("circle", "N3", "capsule5"), its length in diameters, its solid area and its shape.
#pragma once

#include <string>

#include "engine/shapes.hpp"

namespace gc {

enum class GrainFamily { Circle, Glued, Capsule, Polygon, Rectangle, RoundedPolygon };

class GrainKind {
 public:
  static constexpr int kMaxSpheres = 64;
  static constexpr double kMaxElongation = 64;

  GrainKind() = default;  // a circle
  static GrainKind circle() { return GrainKind(); }
  /// N_k; k = 1 is the circle. Throws std::invalid_argument outside [1, kMaxSpheres].
  static GrainKind glued(int spheres);
  /// A capsule of elongation L / d in [1, kMaxElongation]; 1 is the circle.
  static GrainKind capsule(double elongation);
  /// A regular polygon of k = 3 ... 8 sides with the area of the circle of diameter d.
  static GrainKind polygon(int sides);
  /// A rectangle of length e d (e in (1, 64]) with the area of the capsule of elongation e.
  static GrainKind rectangle(double elongation);
  /// A regular rounded polygon of k = 3 ... 8 sides, rounding radius f d (f in (0, 0.5)), with the
  /// area of the circle of diameter d.
  static GrainKind roundedPolygon(int sides, double rounding);
  /// "circle" or "N1" (a circle), "N<k>" (k = 2 ... 64), "capsule<e>" (e in [1, 64], a number as
  /// name() writes it: "capsule5", "capsule2.5"), "polygon<k>" (k = 3 ... 8), "rectangle<e>"
  /// (e in (1, 64]), "rounded<k>r<f>" (k = 3 ... 8, f in (0, 0.5): "rounded4r0.1"). The whole text must match: "N3x", "N 3", "capsule3junk" and "N1/../x" are
  /// refused with std::invalid_argument naming the forms.
  static GrainKind parse(const std::string& name);

  GrainFamily family() const { return family_; }
  /// k of N_k, 1 for a circle or a capsule.
  int spheres() const { return spheres_; }
  /// A polygon or a rectangle: a polygon grain (the area law, polygon_contact.hpp).
  bool isPolygon() const { return family_ == GrainFamily::Polygon || family_ == GrainFamily::Rectangle; }
  /// Sides of a polygon or a rounded polygon (0 for the other kinds).
  int sides() const { return sides_; }
  /// A rounded polygon's rounding radius over d (0 for the other kinds).
  double rounding() const { return rounding_; }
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

  bool operator==(const GrainKind& o) const {
    return family_ == o.family_ && spheres_ == o.spheres_ && length_ == o.length_ && sides_ == o.sides_ &&
           rounding_ == o.rounding_;
  }
  bool operator!=(const GrainKind& o) const { return !(*this == o); }

 private:
  GrainFamily family_ = GrainFamily::Circle;
  int spheres_ = 1;
  double length_ = 1;
  int sides_ = 0;
  double rounding_ = 0;
};

}  // namespace gc
