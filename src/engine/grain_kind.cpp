#include "engine/grain_kind.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/units.hpp"

namespace gc {

namespace {

const char* kForms = "a grain kind is \"circle\", N<k> (k = 1 ... 64, N1 being the circle), capsule<e> "
                     "(e a number in [1, 64], e.g. capsule5 or capsule2.5), polygon<k> (k = 3 ... 8), "
                     "rectangle<e> (e a number in (1, 64]) or rounded<k>r<f> (k = 3 ... 8, f a number in "
                     "(0, 0.5), e.g. rounded4r0.1)";

// The shortest text that reads back to the same double (std::to_chars without a precision).
std::string shortest(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

[[noreturn]] void refuse(const std::string& name) {
  throw std::invalid_argument("\"" + name + "\" is not a grain kind; " + kForms);
}

}  // namespace

GrainKind GrainKind::glued(int k) {
  if (k < 1 || k > kMaxSpheres) throw std::invalid_argument("N" + std::to_string(k) + ": " + kForms);
  GrainKind g;
  if (k == 1) return g;
  g.family_ = GrainFamily::Glued;
  g.spheres_ = k;
  g.length_ = k;
  return g;
}

GrainKind GrainKind::capsule(double e) {
  if (!(e >= 1 && e <= kMaxElongation)) throw std::invalid_argument("capsule" + shortest(e) + ": " + kForms);
  GrainKind g;
  if (e == 1) return g;
  g.family_ = GrainFamily::Capsule;
  g.length_ = e;
  return g;
}

GrainKind GrainKind::polygon(int sides) {
  if (sides < 3 || sides > 8) throw std::invalid_argument("polygon" + std::to_string(sides) + ": " + kForms);
  GrainKind g;
  g.family_ = GrainFamily::Polygon;
  g.sides_ = sides;
  // The circumscribed circle of the polygon of the circle's area (shapes.cpp).
  g.length_ = std::sqrt(2 * kPi / (sides * std::sin(2 * kPi / sides)));
  return g;
}

GrainKind GrainKind::rectangle(double e) {
  if (!(e > 1 && e <= kMaxElongation)) throw std::invalid_argument("rectangle" + shortest(e) + ": " + kForms);
  GrainKind g;
  g.family_ = GrainFamily::Rectangle;
  g.length_ = e;
  return g;
}

GrainKind GrainKind::roundedPolygon(int sides, double f) {
  if (sides < 3 || sides > 8 || !(f > 0 && f < 0.5))
    throw std::invalid_argument("rounded" + std::to_string(sides) + "r" + shortest(f) + ": " + kForms);
  GrainKind g;
  g.family_ = GrainFamily::RoundedPolygon;
  g.sides_ = sides;
  g.rounding_ = f;
  // The bounding circle: the core's circumradius plus the rounding (rounded_polygon.cpp).
  const RoundedPolygon p = regularRoundedPolygon(sides, f, 1.0);
  g.length_ = 2 * (std::hypot(p.core.v[0].x, p.core.v[0].y) + p.radius_m);
  return g;
}

namespace {

// A number as name() writes it: digits and at most one decimal point, nothing else (no sign,
// exponent, space or slash).
bool readNumber(const std::string& number, double* v) {
  int points = 0;
  for (char c : number) {
    if (c == '.') ++points;
    else if (c < '0' || c > '9') return false;
  }
  if (number.empty() || points > 1 || number.front() == '.' || number.back() == '.') return false;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), *v);
  return ec == std::errc() && end == number.data() + number.size();
}

}  // namespace

GrainKind GrainKind::parse(const std::string& name) {
  if (name == "circle") return circle();
  auto digits = [](const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
      if (c < '0' || c > '9') return false;
    return true;
  };
  if (name.size() > 1 && name[0] == 'N' && digits(name.substr(1))) {
    if (name.size() > 4) refuse(name);
    return glued(std::stoi(name.substr(1)));
  }
  auto numberAfter = [&](const std::string& prefix, double* v) {
    if (name.compare(0, prefix.size(), prefix) != 0 || name.size() <= prefix.size()) return false;
    if (!readNumber(name.substr(prefix.size()), v)) refuse(name);
    return true;
  };
  double v = 0;
  if (numberAfter("capsule", &v)) {
    if (!(v >= 1 && v <= kMaxElongation)) refuse(name);
    return capsule(v);
  }
  if (numberAfter("rectangle", &v)) {
    if (!(v > 1 && v <= kMaxElongation)) refuse(name);
    return rectangle(v);
  }
  if (name.compare(0, 7, "rounded") == 0) {
    // rounded<k>r<f>: one digit of sides, "r", a number.
    if (name.size() < 10 || name[7] < '3' || name[7] > '8' || name[8] != 'r' || !readNumber(name.substr(9), &v) ||
        !(v > 0 && v < 0.5))
      refuse(name);
    return roundedPolygon(name[7] - '0', v);
  }
  if (name.compare(0, 7, "polygon") == 0 && name.size() == 8 && digits(name.substr(7))) {
    const int k = name[7] - '0';
    if (k < 3 || k > 8) refuse(name);
    return polygon(k);
  }
  refuse(name);
}

std::string GrainKind::name() const {
  switch (family_) {
    case GrainFamily::Glued: return "N" + std::to_string(spheres_);
    case GrainFamily::Capsule: return "capsule" + shortest(length_);
    case GrainFamily::Polygon: return "polygon" + std::to_string(sides_);
    case GrainFamily::Rectangle: return "rectangle" + shortest(length_);
    case GrainFamily::RoundedPolygon: return "rounded" + std::to_string(sides_) + "r" + shortest(rounding_);
    case GrainFamily::Circle: break;
  }
  return "circle";
}

double GrainKind::boundingInDiameters() const {
  if (family_ != GrainFamily::Rectangle) return length_;
  const double width = (kPi / 4 + length_ - 1) / length_;  // shapes.cpp: rectangleGrain
  return std::hypot(length_, width);
}

GrainKind GrainKind::gluedOfSameLength() const {
  // A regular polygon is as long as its circumscribed circle, a little more than a circle of its area.
  if (family_ == GrainFamily::Polygon || family_ == GrainFamily::RoundedPolygon) return circle();
  return glued(static_cast<int>(std::lround(length_)));
}

double GrainKind::planeArea_m2(double d) const {
  // Two caps and the core; a rectangle has the capsule's area by construction, a polygon the circle's.
  if (family_ == GrainFamily::Capsule || family_ == GrainFamily::Rectangle) return (kPi / 4 + length_ - 1) * d * d;
  if (family_ == GrainFamily::Polygon || family_ == GrainFamily::RoundedPolygon) return kPi / 4 * d * d;
  return spheres_ * kPi / 4 * d * d;
}

GrainShape GrainKind::shape(double d) const {
  switch (family_) {
    case GrainFamily::Glued: return gluedGrain(spheres_, d);
    case GrainFamily::Capsule: return capsuleGrain(length_, d);
    case GrainFamily::Polygon: return regularPolygonGrain(sides_, d);
    case GrainFamily::Rectangle: return rectangleGrain(length_, d);
    case GrainFamily::RoundedPolygon: return roundedPolygonGrain(sides_, rounding_, d);
    case GrainFamily::Circle: break;
  }
  return circleGrain(d);
}

}  // namespace gc
