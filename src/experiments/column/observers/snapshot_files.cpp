#include "experiments/column/observers/snapshot_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "experiments/column/observers/deposit_frame.hpp"
#include "experiments/column/observers/grain_outlines.hpp"
#include "output/csv_writer.hpp"
#include "output/new_file.hpp"
#include "output/figures.hpp"
#include "output/number_format.hpp"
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
  pending_.push_back({name, c.tau(), t, last_.moving_fraction, depositFrame(last_), grainOutlines(c.world), {}});
  if (name == "final" || c.world.steps() == 0)
    for (const ContactRecord& r : c.world.contacts())
      pending_.back().contacts.push_back({r.ax_m, r.ay_m, r.bx_m, r.by_m, r.fn_N});
}

void SnapshotFiles::finish(const CollapseContext& c, const CollapseSummary& s) {
  if (pending_.empty()) return;
  FrameBox box = pending_.front().deposit;
  for (const Pending& p : pending_)
    box = {std::min(box.x_lo_m, p.deposit.x_lo_m), std::max(box.x_hi_m, p.deposit.x_hi_m), 0.0,
           std::max(box.y_hi_m, p.deposit.y_hi_m)};
  char column[200];
  std::snprintf(column, sizeof column, "%s: a = %.2f, N = %d %s, mu = %.2f, g = %.3g g0", c.label.c_str(), s.a, s.grains,
                c.scene.column.grain.name().c_str(), s.mu, s.g_over_g0);
  // One force scale for every frame of the run, so that their chains compare: the mean normal
  // force over the contacts of all of them.
  double sum_N = 0;
  long long forces = 0;
  for (const Pending& p : pending_)
    for (const ContactSegment& k : p.contacts)
      if (k.fn_N > 0) sum_N += k.fn_N, ++forces;
  const double scale_N = forces > 0 ? sum_N / forces : 0;
  for (const Pending& p : pending_) {
    char state[96];
    if (p.name == "final")
      std::snprintf(state, sizeof state, "%s", s.at_rest ? "at rest" : "not at rest (max_tau)");
    else
      std::snprintf(state, sizeof state, "%.0f%% of the deposit moving", 100 * p.moving_fraction);
    GrainPicture pic;
    pic.grains = p.grains;
    pic.frame = one_frame_ ? box : p.deposit;
    pic.margin_m = frameMargin_m(c);
    pic.title = std::string(column) + "  |  tau = " + shortestNumber(std::round(100 * p.tau) / 100) + " (t = " +
                shortestNumber(std::round(1e4 * p.t_s) / 1e4) + " s), " + state;
    pic.max_speed_m_s = speedScale_m_s(c);
    const std::string folder = c.dir + "/" + schema::kSnapshotsFolder + "/";
    plotGrains(folder + "grains_" + p.name + ".png", pic);
    if (!p.contacts.empty()) plotForceChains(folder + "force_chains_" + p.name + ".png", pic, p.contacts, scale_N);
  }
}

void SnapshotFiles::save(StateWriter& w) {
  w.tag("snapshots");
  w.put(last_);
  w.put<std::uint64_t>(pending_.size());
  for (const Pending& p : pending_) {
    w.putString(p.name);
    w.put(p.tau);
    w.put(p.t_s);
    w.put(p.moving_fraction);
    w.put(p.deposit);
    saveOutlines(w, p.grains);
    w.putVector(p.contacts);
  }
}

void SnapshotFiles::resume(const CollapseContext& c, StateReader& r) {
  start(c);
  r.expectTag("snapshots");
  last_ = r.get<CollapseSample>();
  const std::uint64_t n = r.get<std::uint64_t>();
  pending_.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    Pending p;
    p.name = r.getString();
    if (!schema::isFrameName(p.name)) r.fail("a snapshot named as this tool names them (tau_<tau>, step_<n>, final)");
    p.tau = r.get<double>();
    p.t_s = r.get<double>();
    p.moving_fraction = r.get<double>();
    p.deposit = r.get<FrameBox>();
    p.grains = restoreOutlines(r);
    p.contacts = r.getVector<ContactSegment>();
    pending_.push_back(std::move(p));
  }
}

}  // namespace gc
