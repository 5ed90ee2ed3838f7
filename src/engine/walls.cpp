#include "engine/walls.hpp"

#include "engine/grain_store.hpp"
#include "engine/shape_geometry.hpp"

#include <algorithm>
#include <utility>

namespace gc {

Wall floorWall(double y_m, std::string name) {
  Wall w;
  w.name = std::move(name);
  w.nx = 0;
  w.ny = 1;
  w.offset_m = y_m;
  return w;
}

Wall verticalWall(double x_m, bool grains_on_positive_side, std::string name) {
  Wall w;
  w.name = std::move(name);
  w.ny = 0;
  w.nx = grains_on_positive_side ? 1.0 : -1.0;
  w.offset_m = w.nx * x_m;
  return w;
}

double wallOverlap(const Wall& w, const GrainStore& g, std::size_t s, int e) {
  const Vec2 p = endPoint(g, s, e);
  return planeOverlap(w, p.x, p.y, contactRadius_m(g, s));
}

int WallSet::add(const Wall& w) {
  walls.push_back(w);
  history.emplace_back();
  overlap_m.emplace_back();
  fn_N.emplace_back();
  ft_N.emplace_back();
  apart_m.emplace_back();
  return static_cast<int>(walls.size()) - 1;
}

int WallSet::find(const std::string& name) const {
  for (std::size_t i = 0; i < walls.size(); ++i)
    if (walls[i].name == name) return static_cast<int>(i);
  return -1;
}

void WallSet::resize(std::size_t slots, std::size_t shapes, int history_size) {
  history_size_ = history_size;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    history[i].resize(slots * history_size, 0.0);
    overlap_m[i].resize(slots, 0.0);
    fn_N[i].resize(slots, 0.0);
    ft_N[i].resize(slots, 0.0);
    apart_m[i].assign(shapes, 0.0);
  }
}

void WallSet::forget(int w) {
  for (double& h : history[w]) h = 0;
  for (double& o : overlap_m[w]) o = 0;
  for (double& a : apart_m[w]) a = 0;
}

void WallSet::forgetSeparations() {
  for (std::vector<double>& a : apart_m) std::fill(a.begin(), a.end(), 0.0);
}

void WallSet::save(StateWriter& w) const {
  w.tag("walls");
  w.put<std::uint64_t>(walls.size());
  for (std::size_t i = 0; i < walls.size(); ++i) {
    w.putString(walls[i].name);
    w.put<char>(walls[i].active);
    w.putVector(history[i]);
    w.putVector(overlap_m[i]);
    w.putVector(fn_N[i]);
    w.putVector(ft_N[i]);
    w.putVector(apart_m[i]);
  }
}

void WallSet::restore(StateReader& r) {
  r.expectTag("walls");
  if (r.get<std::uint64_t>() != walls.size()) r.fail(std::to_string(walls.size()) + " walls");
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (r.getString() != walls[i].name) r.fail("the wall '" + walls[i].name + "'");
    walls[i].active = r.get<char>() != 0;
    history[i] = r.getVector<double>(history[i].size(), "a wall's histories");
    overlap_m[i] = r.getVector<double>(overlap_m[i].size(), "a wall's overlaps");
    fn_N[i] = r.getVector<double>(fn_N[i].size(), "a wall's normal forces");
    ft_N[i] = r.getVector<double>(ft_N[i].size(), "a wall's tangential forces");
    apart_m[i] = r.getVector<double>(apart_m[i].size(), "a wall's separations");
  }
}

}  // namespace gc
