// Measuring a LIGGGHTS run with this tool's own measurement code (collapse_meter.hpp): each frame
// of its dump becomes a World in the frame's state (positions, velocities, spins; contacts found
// by the broadphase, forces of the current overlaps), which the CollapseMeter and the rest test
// read as they read this tool's own world every output interval. h*(tau), x*(tau), the deposit,
// the energies and I(t) of the two codes then come from one definition.
//
// What the frames cannot give: LIGGGHTS's tangential springs (each frame's world starts without
// contact history, so its elastic energy is the normal springs' alone) and the grains' orientation
// (circles: it does not matter).
#pragma once

#include <vector>

#include "engine/time_step.hpp"
#include "experiments/column/collapse_observer.hpp"
#include "experiments/column/collapse_summary.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/liggghts/liggghts_dump.hpp"

namespace gc {

struct LiggghtsMeasurement {
  std::vector<CollapseSample> samples;  // one per frame
  CollapseSummary summary;              // as this tool's summary.csv (cost fields left 0)
};

/// Measures `frames` (from the release at step 0, LIGGGHTS's time step dt) of the collapse of
/// `packing` with the scene's definitions. Throws std::runtime_error when a frame does not hold the
/// packing's grains (count or radii) or the first frame is not the packing at rest.
LiggghtsMeasurement measureLiggghtsFrames(const ColumnScene& scene, const Packing& packing, const TimeStep& dt,
                                          const std::vector<LiggghtsFrame>& frames);

}  // namespace gc
