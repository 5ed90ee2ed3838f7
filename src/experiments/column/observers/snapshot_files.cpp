#include "experiments/column/observers/snapshot_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "output/csv_writer.hpp"
#include "output/figures.hpp"
#include "output/output_schema.hpp"

namespace gc {

void SnapshotFiles::start(const CollapseContext& c) {
  std::filesystem::create_directories(c.dir + "/" + schema::kSnapshotsFolder);
}

void SnapshotFiles::frame(const CollapseContext& c, const std::string& name) {
  const GrainStore& gs = c.world.grains();
  const std::string base = c.dir + "/" + schema::kSnapshotsFolder + "/grains_" + name;
  CsvWriter w(base + ".csv", schema::snapshotColumns());
  std::vector<CircleSample> circles;
  const double t = c.world.time_s();
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
    const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
    w << t << c.tau() << static_cast<long long>(i) << c.packing.grains[i].kind.name() << gs.x_m[i] << gs.y_m[i]
      << gs.angle_rad[i] << gs.vx_m_s[i] << gs.vy_m_s[i] << gs.omega_rad_s[i] << v;
    w.endRow();
    for (int s = gs.first_shape[i]; s < gs.first_shape[i] + gs.shape_count[i]; ++s) {
      // A capsule is drawn as overlapping circles along its core, a quarter radius apart.
      const double r = gs.shape_radius_m[s], h = gs.shape_half_length_m[s];
      const int steps = h > 0 ? static_cast<int>(std::ceil(8 * h / r)) : 0;
      for (int k = 0; k <= steps; ++k) {
        const double f = steps > 0 ? 2.0 * k / steps - 1 : 0.0;
        circles.push_back({gs.shape_x_m[s] + f * gs.shape_hx_m[s], gs.shape_y_m[s] + f * gs.shape_hy_m[s], r, v});
      }
    }
  }
  w.commit();
  if (!pictures_) return;
  char title[160];
  std::snprintf(title, sizeof title, "%s  tau = %.2f  (t = %.4f s)", c.label.c_str(), c.tau(), t);
  // One colour scale for every picture of a run (half the free-fall speed of the column top), so
  // that they compare; faster grains saturate at red.
  const double g = c.scene.engine.world.gravity_m_s2;
  plotGrains(base + ".png", circles, title, 0.5 * std::sqrt(2 * g * c.h0_m));
}

}  // namespace gc
