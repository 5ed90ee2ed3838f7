#include "experiments/column/observers/paraview_frames.hpp"

#include <cmath>
#include <filesystem>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "output/new_file.hpp"
#include "output/output_schema.hpp"

namespace gc {

VtpData grainPoints(const World& world) {
  const GrainStore& g = world.grains();
  VtpData d;
  VtpArray radius{"radius_m", 1, {}}, half{"half_length_m", 1, {}}, axis{"axis_rad", 1, {}},
      grain{"grain", 1, {}, true}, kind{"kind", 1, {}, true}, velocity{"velocity_m_s", 2, {}},
      omega{"omega_rad_s", 1, {}}, speed{"speed_m_s", 1, {}};
  for (std::size_t s = 0; s < g.shapeCount(); ++s) {
    const int b = g.shape_body[s];
    d.x_m.push_back(g.shape_x_m[s]);
    d.y_m.push_back(g.shape_y_m[s]);
    radius.values.push_back(g.shape_radius_m[s]);
    half.values.push_back(g.shape_half_length_m[s]);
    // The axis direction in (-pi, pi]: a grain that has turned many times reads as its direction.
    axis.values.push_back(std::remainder(g.angle_rad[b] + g.shape_axis_rad[s], 2 * kPi));
    grain.values.push_back(b);
    // The family's code, and 1 for a circle of a glued grain.
    const int code = visitFamily(g.shape_family[s], [](auto f) { return decltype(f)::kParaviewKind; });
    kind.values.push_back(code == 0 && g.shape_count[b] > 1 ? 1 : code);
    velocity.values.push_back(g.vx_m_s[b]);
    velocity.values.push_back(g.vy_m_s[b]);
    omega.values.push_back(g.omega_rad_s[b]);
    speed.values.push_back(std::hypot(g.vx_m_s[b], g.vy_m_s[b]));
  }
  d.point_data = {radius, half, axis, grain, kind, velocity, omega, speed};
  return d;
}

VtpData contactLines(const World& world) {
  VtpData d;
  // Per contact: both grains' ids (grain_j -1 for a wall), the forces, the unit normal from i to j
  // (or the wall), the normal force vector fn n and the branch vector from i's shape to j's: what a
  // force-chain picture draws (docs/outputs.md, "ParaView").
  VtpArray fn{"fn_N", 1, {}}, ft{"ft_N", 1, {}}, overlap{"overlap_m", 1, {}}, normal{"normal", 2, {}};
  VtpArray gi{"grain_i", 1, {}, true}, gj{"grain_j", 1, {}, true}, force{"normal_force_N", 2, {}}, branch{"branch_m", 2, {}};
  for (const ContactRecord& r : world.contacts()) {
    const int first = static_cast<int>(d.x_m.size());
    d.x_m.push_back(r.ax_m);
    d.y_m.push_back(r.ay_m);
    d.x_m.push_back(r.bx_m);
    d.y_m.push_back(r.by_m);
    d.line_from.push_back(first);
    d.line_to.push_back(first + 1);
    fn.values.push_back(r.fn_N);
    ft.values.push_back(r.ft_N);
    overlap.values.push_back(r.overlap_m);
    const double len = std::hypot(r.bx_m - r.ax_m, r.by_m - r.ay_m);
    const double nx = len > 0 ? (r.bx_m - r.ax_m) / len : 0.0, ny = len > 0 ? (r.by_m - r.ay_m) / len : 0.0;
    normal.values.push_back(nx);
    normal.values.push_back(ny);
    gi.values.push_back(r.grain_i);
    gj.values.push_back(r.grain_j);
    force.values.push_back(r.fn_N * nx);
    force.values.push_back(r.fn_N * ny);
    branch.values.push_back(r.bx_m - r.ax_m);
    branch.values.push_back(r.by_m - r.ay_m);
  }
  d.line_data = {fn, ft, overlap, normal, gi, gj, force, branch};
  return d;
}

void ParaViewFrames::start(const CollapseContext& c) {
  makeFolder(c.dir + "/" + schema::kParaViewFolder);  // refuses a planted link
}

void ParaViewFrames::sample(const CollapseContext& c, const CollapseSample& s) {
  if (interval_tau_ <= 0 || s.tau + 1e-9 < next_tau_) return;
  write(c, "step_" + std::to_string(c.world.steps()));
  while (next_tau_ <= s.tau + 1e-9) next_tau_ += interval_tau_;  // frames on a fixed grid of tau
}

void ParaViewFrames::frame(const CollapseContext& c, const std::string& name) { write(c, name); }

void ParaViewFrames::write(const CollapseContext& c, const std::string& name) {
  const std::string dir = c.dir + "/" + schema::kParaViewFolder + "/";
  writeVtp(dir + "grains_" + name + ".vtp", grainPoints(c.world));
  writeVtp(dir + "contacts_" + name + ".vtp", contactLines(c.world));
  entries_.push_back({c.world.time_s(), 0, "grains_" + name + ".vtp"});
  entries_.push_back({c.world.time_s(), 1, "contacts_" + name + ".vtp"});
}

void ParaViewFrames::finish(const CollapseContext& c, const CollapseSummary&) {
  writePvd(c.dir + "/" + schema::kParaViewFolder + "/" + schema::kParaViewCollection, entries_);
}

void ParaViewFrames::save(StateWriter& w) {
  w.tag("paraview");
  w.put(next_tau_);
  w.put<std::uint64_t>(entries_.size());
  for (const PvdEntry& e : entries_) {
    w.put(e.time_s);
    w.put(e.part);
    w.putString(e.file);
  }
}

void ParaViewFrames::resume(const CollapseContext& c, StateReader& r) {
  start(c);
  r.expectTag("paraview");
  next_tau_ = r.get<double>();
  const std::uint64_t n = r.get<std::uint64_t>();
  entries_.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    PvdEntry e;
    e.time_s = r.get<double>();
    e.part = r.get<int>();
    e.file = r.getString();
    const std::string prefix = e.part == 0 ? "grains_" : "contacts_";
    const bool ours = (e.part == 0 || e.part == 1) && e.file.rfind(prefix, 0) == 0 && e.file.size() > prefix.size() + 4 &&
                      e.file.compare(e.file.size() - 4, 4, ".vtp") == 0 &&
                      schema::isFrameName(e.file.substr(prefix.size(), e.file.size() - prefix.size() - 4));
    if (!ours) r.fail("ParaView frames named as this tool names them (grains_<frame>.vtp, contacts_<frame>.vtp)");
    entries_.push_back(e);
  }
}

}  // namespace gc
