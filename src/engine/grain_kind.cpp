#include "engine/grain_kind.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/units.hpp"

namespace gc {

namespace {

const char* kForms = "a grain kind is \"circle\", N<k> (k = 1 ... 64, N1 being the circle) or capsule<e> "
                     "(e a number in [1, 64], e.g. capsule5 or capsule2.5)";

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
  const std::string prefix = "capsule";
  if (name.compare(0, prefix.size(), prefix) == 0 && name.size() > prefix.size()) {
    const std::string number = name.substr(prefix.size());
    // Digits and at most one decimal point, nothing else (no sign, exponent, space or slash).
    int points = 0;
    for (char c : number) {
      if (c == '.') ++points;
      else if (c < '0' || c > '9') refuse(name);
    }
    if (points > 1 || number.front() == '.' || number.back() == '.') refuse(name);
    double e = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), e);
    if (ec != std::errc() || end != number.data() + number.size()) refuse(name);
    if (!(e >= 1 && e <= kMaxElongation)) refuse(name);
    return capsule(e);
  }
  refuse(name);
}

std::string GrainKind::name() const {
  switch (family_) {
    case GrainFamily::Glued: return "N" + std::to_string(spheres_);
    case GrainFamily::Capsule: return "capsule" + shortest(length_);
    case GrainFamily::Circle: break;
  }
  return "circle";
}

GrainKind GrainKind::gluedOfSameLength() const {
  return glued(static_cast<int>(std::lround(length_)));
}

double GrainKind::planeArea_m2(double d) const {
  if (family_ == GrainFamily::Capsule) return (kPi / 4 + length_ - 1) * d * d;  // two caps and the core
  return spheres_ * kPi / 4 * d * d;
}

GrainShape GrainKind::shape(double d) const {
  switch (family_) {
    case GrainFamily::Glued: return gluedGrain(spheres_, d);
    case GrainFamily::Capsule: return capsuleGrain(length_, d);
    case GrainFamily::Circle: break;
  }
  return circleGrain(d);
}

}  // namespace gc
