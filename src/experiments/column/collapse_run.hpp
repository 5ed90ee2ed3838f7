// One collapse: release a packed column, measure it at every output interval, stop when the main
// deposit is at rest (or at max_tau). The loop does the physics and the stop test; the files it
// leaves (timeseries.csv, summary.csv, snapshots, pictures, ParaView frames) and its progress
// lines are written by observers (collapse_observer.hpp).
#pragma once

#include <string>
#include <vector>

#include "experiments/column/collapse_checkpoint.hpp"
#include "experiments/column/collapse_observer.hpp"
#include "experiments/column/collapse_summary.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"

namespace gc {

/// Runs the collapse of `packing` with the physics of `scene`, writing into out_dir (which must
/// exist) the outputs the scene's [output] asks for; `extra` observers watch too. `label` names
/// the run in progress lines. It writes checkpoints as `checkpoint` says (collapse_checkpoint.hpp)
/// and, asked to stop (stop_request.hpp), writes one and throws RunStopped; with
/// checkpoint.resume it goes on from out_dir's checkpoint to the result the uninterrupted run gives.
CollapseSummary runCollapse(const ColumnScene& scene, const Packing& packing, const std::string& out_dir,
                            const std::string& label = "collapse", const std::vector<CollapseObserver*>& extra = {},
                            const CheckpointPolicy& checkpoint = {});

}  // namespace gc
