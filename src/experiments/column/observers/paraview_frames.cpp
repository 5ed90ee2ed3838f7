#include "experiments/column/observers/paraview_frames.hpp"

#include <cmath>
#include <filesystem>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"
#include "experiments/column/observers/shape_boundary.hpp"
#include "output/new_file.hpp"
#include "output/output_schema.hpp"

namespace gc {

namespace {

// A shape's kind: its family's code and name, a circle of a glued grain told apart.
struct ShapeKind {
  int code;
  const char* name;
};

ShapeKind shapeKind(const GrainStore& g, std::size_t s) {
  const ShapeKind k = visitFamily(g.shape_family[s], [](auto f) {
    return ShapeKind{decltype(f)::kParaviewKind, decltype(f)::kParaviewName};
  });
  if (k.code == CircleFamily::kParaviewKind && g.shape_count[g.shape_body[s]] > 1) return {kGluedCircleKind, "glued_circle"};
  return k;
}

}  // namespace

VtpData grainPoints(const World& world) {
  const GrainStore& g = world.grains();
  VtpData d;
  VtpArray radius{"radius_m", 1, {}}, half{"half_length_m", 1, {}}, axis{"axis_rad", 1, {}},
      grain{"grain", 1, {}, true}, kind{"kind", 1, {}, true}, velocity{"velocity_m_s", 2, {}},
      omega{"omega_rad_s", 1, {}}, speed{"speed_m_s", 1, {}}, force{"force_N", 2, {}}, torque{"torque_N_m", 1, {}};
  for (std::size_t s = 0; s < g.shapeCount(); ++s) {
    const int b = g.shape_body[s];
    d.x_m.push_back(g.shape_x_m[s]);
    d.y_m.push_back(g.shape_y_m[s]);
    radius.values.push_back(g.shape_radius_m[s]);
    half.values.push_back(g.shape_half_length_m[s]);
    // The axis direction in (-pi, pi]: a grain that has turned many times reads as its direction.
    axis.values.push_back(std::remainder(g.angle_rad[b] + g.shape_axis_rad[s], 2 * kPi));
    grain.values.push_back(b);
    kind.values.push_back(shapeKind(g, s).code);
    velocity.values.push_back(g.vx_m_s[b]);
    velocity.values.push_back(g.vy_m_s[b]);
    omega.values.push_back(g.omega_rad_s[b]);
    speed.values.push_back(std::hypot(g.vx_m_s[b], g.vy_m_s[b]));
    // The grain's total force and torque of the last force pass, gravity included (LIGGGHTS's
    // f and tq of dump custom): equal on every shape of a glued grain.
    force.values.push_back(g.fx_N[b]);
    force.values.push_back(g.fy_N[b]);
    torque.values.push_back(g.torque_N_m[b]);
  }
  d.point_data = {radius, half, axis, grain, kind, velocity, omega, speed, force, torque};
  return d;
}

VtpData grainBoundaries(const World& world) {
  const GrainStore& g = world.grains();
  VtpData d;
  VtpArray grain{"grain", 1, {}, true}, kind{"kind", 1, {}, true}, velocity{"velocity_m_s", 2, {}},
      speed{"speed_m_s", 1, {}}, omega{"omega_rad_s", 1, {}};
  VtpStrings kind_name{"kind_name", {}};
  std::vector<double> x, y;
  for (std::size_t s = 0; s < g.shapeCount(); ++s) {
    const int b = g.shape_body[s];
    shapeBoundary(g, s, &x, &y);
    d.x_m.insert(d.x_m.end(), x.begin(), x.end());
    d.y_m.insert(d.y_m.end(), y.begin(), y.end());
    d.polygon_sizes.push_back(static_cast<int>(x.size()));
    const ShapeKind k = shapeKind(g, s);
    grain.values.push_back(b);
    kind.values.push_back(k.code);
    kind_name.values.push_back(k.name);
    velocity.values.push_back(g.vx_m_s[b]);
    velocity.values.push_back(g.vy_m_s[b]);
    speed.values.push_back(std::hypot(g.vx_m_s[b], g.vy_m_s[b]));
    omega.values.push_back(g.omega_rad_s[b]);
  }
  d.polygon_data = {grain, kind, velocity, speed, omega};
  d.polygon_names = {kind_name};
  return d;
}

VtpData contactLines(const World& world) {
  VtpData d;
  // Per contact (LIGGGHTS's dump local of pair/gran/local): both grains' ids (grain_j -1 for a
  // wall), the forces, the overlap, the unit normal from i to j (or into the wall), the point it
  // acts at, the forces i exerts on j (or on the wall) as vectors, fn n and -ft t with t = (-n_y,
  // n_x) (ContactRecord), and the branch vector from i's shape to j's: what a force-chain picture
  // draws (docs/outputs.md, "ParaView").
  VtpArray fn{"fn_N", 1, {}}, ft{"ft_N", 1, {}}, overlap{"overlap_m", 1, {}}, normal{"normal", 2, {}};
  VtpArray gi{"grain_i", 1, {}, true}, gj{"grain_j", 1, {}, true}, force{"normal_force_N", 2, {}},
      tangential{"tangential_force_N", 2, {}}, point{"contact_point_m", 2, {}}, branch{"branch_m", 2, {}};
  for (const ContactRecord& r : world.contacts(ContactDetail::WithFrames)) {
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
    normal.values.insert(normal.values.end(), {r.nx, r.ny});
    gi.values.push_back(r.grain_i);
    gj.values.push_back(r.grain_j);
    force.values.insert(force.values.end(), {r.fn_N * r.nx, r.fn_N * r.ny});
    tangential.values.insert(tangential.values.end(), {r.ft_N * r.ny, -r.ft_N * r.nx});
    point.values.insert(point.values.end(), {r.px_m, r.py_m});
    branch.values.insert(branch.values.end(), {r.bx_m - r.ax_m, r.by_m - r.ay_m});
  }
  d.line_data = {fn, ft, overlap, normal, gi, gj, force, tangential, point, branch};
  return d;
}

void ParaViewFrames::start(const CollapseContext& c) {
  makeFolder(c.dir + "/" + schema::kParaViewFolder);  // refuses a planted link
}

void ParaViewFrames::sample(const CollapseContext& c, const CollapseSample& s) {
  if (interval_tau_ <= 0 || s.tau + 1e-9 < next_tau_) return;
  write(c, "step_" + std::to_string(c.world.steps()), /*interval=*/true);
  while (next_tau_ <= s.tau + 1e-9) next_tau_ += interval_tau_;  // frames on a fixed grid of tau
}

void ParaViewFrames::frame(const CollapseContext& c, const std::string& name) { write(c, name, /*interval=*/false); }

void ParaViewFrames::write(const CollapseContext& c, const std::string& name, bool interval) {
  const std::string dir = c.dir + "/" + schema::kParaViewFolder + "/";
  // One frame per time in the collection, so that ParaView reads one block per part at every time:
  // an interval frame is not written where a frame of this time stands; a named frame (a snapshot,
  // the final one) takes the place of the frame written at its time before it, whose files are
  // removed when they were an interval frame's (this run wrote them; a snapshot's stay).
  const bool framed = entries_.size() >= static_cast<std::size_t>(kParts) && entries_.back().time_s == c.world.time_s();
  if (framed && interval) return;
  if (framed) {
    const bool earlier_interval = entries_.back().file.find("_step_") != std::string::npos;
    for (int part = 0; part < kParts; ++part) {
      if (earlier_interval) removeOwnFile(dir + entries_.back().file);
      entries_.pop_back();
    }
  }
  writeVtp(dir + kPartPrefix[0] + name + ".vtp", grainPoints(c.world));
  writeVtp(dir + kPartPrefix[1] + name + ".vtp", contactLines(c.world));
  writeVtp(dir + kPartPrefix[2] + name + ".vtp", grainBoundaries(c.world));
  for (int part = 0; part < kParts; ++part) entries_.push_back({c.world.time_s(), part, kPartPrefix[part] + name + ".vtp"});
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
    const bool known = e.part >= 0 && e.part < kParts;
    const std::string prefix = known ? kPartPrefix[e.part] : "";
    const bool ours = known && e.file.rfind(prefix, 0) == 0 && e.file.size() > prefix.size() + 4 &&
                      e.file.compare(e.file.size() - 4, 4, ".vtp") == 0 &&
                      schema::isFrameName(e.file.substr(prefix.size(), e.file.size() - prefix.size() - 4));
    if (!ours) r.fail("ParaView frames named as this tool names them (grains_, contacts_, outlines_<frame>.vtp)");
    entries_.push_back(e);
  }
}

}  // namespace gc
