// The collapse loop does physics and stop criteria; everything else watches it. The loop emits
// events to observers (as MercuryDPM's drivers do): start, a sample every output interval, a
// frame at each snapshot time, a check every few hundred steps, and the end with the summary.
// CSV writers, snapshots and pictures, ParaView frames, progress lines, the numerical guard and
// the in-memory record the tests read are observers (experiments/column/observers/).
//
// An observer is called a few hundred times per run, never per contact: one virtual call per
// event costs nothing against a step.
#pragma once

#include <optional>
#include <string>
#include <type_traits>

#include "engine/world.hpp"
#include "experiments/column/collapse_summary.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// What every observer may read about the run (valid from start() to finish()).
struct CollapseContext {
  const ColumnScene& scene;
  const Packing& packing;
  const World& world;
  std::string dir;    // the run's output folder
  std::string label;  // the run's name in progress lines and titles
  double h0_m, x0_m;
  double t_unit_s;     // sqrt(2 h0 / g): tau = t / t_unit (gravity article Eq. 5)
  double max_time_s;   // max_tau * t_unit
  double tau() const { return world.time_s() / t_unit_s; }
};

/// The bytes of a sample in a checkpoint (a plain struct: its fields as they are in memory).
static_assert(std::is_trivially_copyable_v<std::optional<double>>);

/// One measurement of the collapse (gravity article and PRE definitions, docs/model.md, "Definitions").
struct CollapseSample {
  double t_s = 0, tau = 0;
  double h_m = 0;                             // top of the grains near the axis
  double x_front_m = 0;                       // the deposit's front x_f (deposit.hpp)
  double x_right_m = 0, x_left_m = 0;         // the deposit's edges
  double deposit_top_m = 0;                   // the highest point of the deposit's grains
  double x_cluster_m = 0;                     // the front of the main cluster, rollers included
  double x_farthest_m = 0;                    // the front of all grains
  double x_thickness_m = 0;                   // where the continuous thickness falls below d (surface_profile.hpp)
  double Ep_star = 0, Ek_star = 0, Eel_star = 0;
  std::optional<double> I;                    // Eq. 7 with x_front_m; undefined before the front moves
  int contacts = 0;
  double max_overlap_over_d = 0;
  int deposit_grains = 0, escaped_grains = 0;   // in the deposit, outside it (deposit.hpp)
  double escaped_mass_fraction = 0;
  double moving_fraction = 0;                 // of the deposit's grains faster than the rest speed
  double Edis_star() const { return 1 - Ep_star - Ek_star - Eel_star; }
};

class CollapseObserver {
 public:
  virtual ~CollapseObserver() = default;
  virtual void start(const CollapseContext&) {}
  /// Every output interval (and at t = 0 and at the end).
  virtual void sample(const CollapseContext&, const CollapseSample&) {}
  /// At each snapshot time of [run] snapshot_tau, named "tau_0.60"; "final" at the end.
  virtual void frame(const CollapseContext&, const std::string& /*name*/) {}
  /// Every checkInterval() steps (0: never).
  virtual long long checkInterval() const { return 0; }
  virtual void check(const CollapseContext&) {}
  /// The run is complete: commit the files.
  virtual void finish(const CollapseContext&, const CollapseSummary&) {}

  /// Checkpoints (collapse_checkpoint.hpp): what the observer must remember to go on after a
  /// resume as if the run had not stopped (its files flushed, what it collected so far).
  virtual void save(StateWriter&) {}
  /// In a resumed run, instead of start(): takes back what save() wrote. Called with the world as
  /// released, as start() is (the world's saved state is restored after). An observer with state
  /// of its own overrides both; one without is started afresh.
  virtual void resume(const CollapseContext& c, StateReader&) { start(c); }
};

}  // namespace gc
