#include "experiments/shallow_water/swe_scene.hpp"

#include "scene/table_reader.hpp"
#include "engine/units.hpp"

namespace gc::swe {

SweScene loadSweScene(const std::string& file) {
  TableReader root = TableReader::open(file);
  TableReader t = root.table("swe");
  SweScene s;
  s.h0_m = t.number("h0_m", s.h0_m, Range::positive());
  s.x0_m = t.number("x0_m", s.x0_m, Range::positive());
  s.physics.mu = t.number("mu", 0.5, Range::nonNegative());
  s.physics.K = t.number("K", 1.0, Range::positive());
  s.physics.g_m_s2 = t.number("gravity_g0", 1.0, {0, 1000, true, false}) * kG0_m_s2;
  s.physics.slope_rad = t.number("slope_deg", 0.0, {0, 90, false, true}) * kPi / 180;
  s.cells_per_x0 = t.number("cells_per_x0", s.cells_per_x0, Range::closed(2, 1e5));
  s.domain_length_m = t.number("domain_length_m", 0, Range::nonNegative());
  s.max_time_s = t.number("max_time_s", s.max_time_s, Range::positive());
  s.output_interval_s = t.number("output_interval_s", s.output_interval_s, Range::positive());
  s.front_threshold = t.number("front_threshold", s.front_threshold, {0, 1, true, true});
  s.aspect_ratios = t.numbers("aspect_ratios", {}, Range::positive());
  t.rejectUnknownKeys();
  root.rejectUnknownKeys();
  if (s.cells_per_x0 < 10)
    throw SceneError(t.name("cells_per_x0") + " = " + std::to_string(s.cells_per_x0) +
                     " is too coarse to resolve the column: the allowed range is [10, inf) cells across x0");
  if (s.physics.mu == 0 && s.physics.slope_rad == 0)
    throw SceneError(t.name("mu") + " = 0 on a flat bed: the flow would never stop; the allowed range is (0, inf)");
  return s;
}

}  // namespace gc::swe
