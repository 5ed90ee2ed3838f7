// What a result was made from, as text and as a short fingerprint: every input of a column scene
// that changes a packing or a collapse (materials, contact law, time step, seed, the column, the
// run's stop and measurement settings) and the tool version, each value in its shortest exact
// form. A study records it beside every packing and run, and a resumed study reuses only what
// was made from the same inputs.
#pragma once

#include <string>

#include "experiments/column/column_scene.hpp"

namespace gc {

enum class FingerprintScope {
  Preparation,  // the packing: engine and [column]
  Collapse,     // the run: engine, [column] and [run]
};

/// One "key = value" line per input.
std::string sceneDescription(const ColumnScene& scene, FingerprintScope scope);

/// 16 hex digits (FNV-1a 64 of the description).
std::string sceneFingerprint(const ColumnScene& scene, FingerprintScope scope);

}  // namespace gc
