#include "engine/grain_kind.hpp"

#include <charconv>
#include <stdexcept>

#include "engine/families/registry.hpp"

namespace gc {

const std::string& grainKindForms() {
  static const std::string forms = [] {
    std::vector<std::string> each;
    forEachKind([&](auto unit) { each.push_back(decltype(unit)::kNameForm); });
    std::string s = "a grain kind is ";
    for (std::size_t i = 0; i < each.size(); ++i)
      s += (i == 0 ? "" : i + 1 == each.size() ? " or " : ", ") + each[i];
    return s;
  }();
  return forms;
}

void refuseGrainKind(const std::string& text) {
  throw std::invalid_argument("\"" + text + "\" is not a grain kind; " + grainKindForms());
}

std::string kindNumber(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);  // without a precision: the shortest
  return std::string(buffer, r.ptr);
}

bool readKindNumber(const std::string& number, double* v) {
  int points = 0;
  for (char c : number) {
    if (c == '.') ++points;
    else if (c < '0' || c > '9') return false;
  }
  if (number.empty() || points > 1 || number.front() == '.' || number.back() == '.') return false;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), *v);
  return ec == std::errc() && end == number.data() + number.size();
}

bool readKindNumberAfter(const std::string& name, const std::string& prefix, double* v) {
  if (name.compare(0, prefix.size(), prefix) != 0 || name.size() <= prefix.size()) return false;
  if (!readKindNumber(name.substr(prefix.size()), v)) refuseGrainKind(name);
  return true;
}

GrainKind GrainKind::parse(const std::string& name) {
  GrainKind kind;
  bool found = false;
  forEachKind([&](auto unit) { found = found || decltype(unit)::parse(name, &kind); });
  if (!found) refuseGrainKind(name);
  return kind;
}

ShapeFamily GrainKind::shapeFamily() const {
  return visitKind(family_, [](auto unit) { return decltype(unit)::kShape; });
}

int GrainKind::spheres() const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::spheres(*this); });
}

bool GrainKind::isPolygon() const {
  return visitFamily(shapeFamily(), [](auto family) { return decltype(family)::kContact == ContactKind::Area; });
}

double GrainKind::boundingInDiameters() const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::boundingInDiameters(*this); });
}

std::string GrainKind::name() const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::name(*this); });
}

GrainKind GrainKind::gluedOfSameLength() const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::gluedOfSameLength(*this); });
}

double GrainKind::planeArea_m2(double d) const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::planeArea_m2(*this, d); });
}

GrainShape GrainKind::shape(double d) const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::shape(*this, d); });
}

double GrainKind::top_m(double d, double x_m, double y_m, double angle_rad) const {
  return visitKind(family_, [&](auto unit) { return decltype(unit)::top_m(*this, d, x_m, y_m, angle_rad); });
}

const std::vector<KindScene>& kindScenes() {
  static const std::vector<KindScene> scenes = [] {
    std::vector<KindScene> all;
    forEachKind([&](auto unit) {
      using U = decltype(unit);
      all.push_back({U::kId, U::kSceneShape, U::parameters()});
    });
    return all;
  }();
  return scenes;
}

GrainKind kindFromParameters(GrainFamily family, const std::vector<double>& values) {
  return visitKind(family, [&](auto unit) { return decltype(unit)::make(values); });
}

}  // namespace gc
