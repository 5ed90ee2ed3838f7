// The registry of families: every family's unit (circle_family.hpp and the others) entered once,
// in two lists, so that a question about one shape or one grain kind is answered by its family's
// unit:
//   visitFamily(g.shape_family[s], [&](auto family) { return decltype(family)::wallDepth_m(w, g, s); });
//   visitKind(kind.family(), [&](auto unit) { return decltype(unit)::name(kind); });
// forEachKind walks the kinds in their list's order (the order of the scene's `shape` values and
// of the forms in messages). A new family is its unit, its names in family_names.hpp and its
// entries here.
#pragma once

#include <type_traits>

#include "engine/families/capsule_family.hpp"
#include "engine/families/circle_family.hpp"
#include "engine/families/family_names.hpp"
#include "engine/families/polygon_family.hpp"
#include "engine/families/rounded_polygon_family.hpp"
#include "engine/families/rounded_rectangle_family.hpp"

namespace gc {

template <class... Units>
struct UnitList {};

/// The families of shapes (kId a ShapeFamily) and of grain kinds (kId a GrainFamily).
using ShapeUnits = UnitList<CircleFamily, CapsuleFamily, PolygonFamily, RoundedPolygonFamily>;
using KindUnits = UnitList<CircleKind, GluedKind, CapsuleKind, PolygonKind, RectangleKind, RoundedPolygonKind,
                           RoundedRectangleKind>;

/// Whether the units' ids are 0 ... n-1, each once, for n = `families` names: then every id has its
/// unit, and visitUnit below may take the last unit without asking its id.
template <class... Units>
constexpr bool everyIdHasOneUnit(int families, UnitList<Units...>) {
  const int ids[] = {static_cast<int>(Units::kId)...};
  if (static_cast<int>(sizeof...(Units)) != families) return false;
  for (int id = 0; id < families; ++id) {
    int found = 0;
    for (int u : ids) found += u == id;
    if (found != 1) return false;
  }
  return true;
}
static_assert(everyIdHasOneUnit(kShapeFamilies, ShapeUnits{}), "a ShapeFamily without its unit in ShapeUnits (or twice)");
static_assert(everyIdHasOneUnit(kGrainFamilies, KindUnits{}), "a GrainFamily without its unit in KindUnits (or twice)");

/// fn(Unit{}) for the unit of `id` in the list (the last unit is not asked: every id is one of the
/// list's, which the static_asserts above hold).
template <class Id, class F, class First, class... Rest>
decltype(auto) visitUnit(Id id, F&& fn, UnitList<First, Rest...>) {
  if constexpr (sizeof...(Rest) == 0) {
    return fn(First{});
  } else {
    using Result = decltype(fn(First{}));
    if (id != First::kId) {
      UnitList<Rest...> rest;
      if constexpr (std::is_void_v<Result>) {
        visitUnit(id, fn, rest);
        return;
      } else {
        return static_cast<Result>(visitUnit(id, fn, rest));
      }
    }
    return fn(First{});
  }
}

template <class F>
decltype(auto) visitFamily(ShapeFamily family, F&& fn) {
  return visitUnit(family, fn, ShapeUnits{});
}

template <class F>
decltype(auto) visitKind(GrainFamily family, F&& fn) {
  return visitUnit(family, fn, KindUnits{});
}

template <class F, class... Units>
void forEachUnit(F&& fn, UnitList<Units...>) {
  (fn(Units{}), ...);
}

template <class F>
void forEachKind(F&& fn) {
  forEachUnit(fn, KindUnits{});
}

}  // namespace gc
