#include "experiments/column/observers/snapshot_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "experiments/column/observers/deposit_frame.hpp"
#include "experiments/column/observers/grain_outlines.hpp"
#include "output/csv_writer.hpp"
#include "output/new_file.hpp"
#include "output/figures.hpp"
#include "output/output_schema.hpp"

namespace gc {

void SnapshotFiles::start(const CollapseContext& c) {
  makeFolder(c.dir + "/" + schema::kSnapshotsFolder);  // refuses a planted link
}

void SnapshotFiles::frame(const CollapseContext& c, const std::string& name) {
  const GrainStore& gs = c.world.grains();
  const std::string base = c.dir + "/" + schema::kSnapshotsFolder + "/grains_" + name;
  CsvWriter w(base + ".csv", schema::snapshotColumns());
  const double t = c.world.time_s();
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
    const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
    w << t << c.tau() << static_cast<long long>(i) << c.packing.grains[i].kind.name() << gs.x_m[i] << gs.y_m[i]
      << gs.angle_rad[i] << gs.vx_m_s[i] << gs.vy_m_s[i] << gs.omega_rad_s[i] << v;
    w.endRow();
  }
  w.commit();
  if (!pictures_) return;
  char title[160];
  std::snprintf(title, sizeof title, "%s  tau = %.2f  (t = %.4f s)", c.label.c_str(), c.tau(), t);
  GrainPicture p;
  p.grains = grainOutlines(c.world);
  p.frame = depositFrame(last_);
  p.margin_m = frameMargin_m(c);
  p.title = title;
  p.max_speed_m_s = speedScale_m_s(c);
  plotGrains(base + ".png", p);
}

}  // namespace gc
