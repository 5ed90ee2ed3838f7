// A small column scene built in code (thesis material, Earth's gravity, no output).
#pragma once

#include "experiments/column/column_scene.hpp"
#include "engine/units.hpp"

namespace gc::test {

inline ColumnScene smallColumnScene(int grains, double aspect_ratio) {
  ColumnScene s;
  s.column.grains = grains;
  s.column.aspect_ratio = aspect_ratio;
  s.run.progress = false;
  s.run.pictures = false;
  s.engine.file = "(test)";
  s.engine.world.gravity_m_s2 = kG0_m_s2;
  return s;
}

}  // namespace gc::test
