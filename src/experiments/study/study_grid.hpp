// The grids of the two studies as lists of columns to prepare and runs to collapse: the gravity
// article's (aspect ratio x mu x g/g0, thesis Table 4.1) and the PRE article's (grain kind x aspect
// ratio). The executables only read the grid from the scene and hand the plan to runStudy().
//
// Names are unique for distinct values (the shortest text that reads back to the value: "a1.5"
// and "a1.504"), and a value listed twice is refused, so no two runs share a folder.
#pragma once

#include <string>
#include <vector>

#include "engine/grain_kind.hpp"
#include "experiments/study/study.hpp"

namespace gc {

/// prefix + the shortest text of v that reads back to v ("mu" and 0.5: "mu0.5").
std::string gridLabel(const std::string& prefix, double v);

/// Throws SceneError naming `key` (e.g. "file: [study] friction") when a value is listed twice
/// or the list is empty.
void refuseDuplicates(const std::vector<double>& values, const std::string& key);

/// Each column prepared once at the scene's physics, collapsed at every mu (grain and walls, as
/// in the thesis) and g/g0, from the same packing. With packings > 1, each column is prepared that
/// many times from the seeds seed, seed + 1, ... (names: output_schema.hpp, packingToken).
StudyPlan gravityStudyPlan(const ColumnScene& base, const std::vector<double>& aspect_ratios,
                           const std::vector<double>& friction, const std::vector<double>& gravity_g0,
                           const std::string& out_dir, int packings = 1);

/// One column and one collapse per grain kind and aspect ratio. N_k grains and capsules of one
/// elongation are poured into the same box: the same N and the x0 that N_k grains need for the
/// target a (GrainKind::gluedOfSameLength), so that they compare directly.
StudyPlan shapeStudyPlan(const ColumnScene& base, const std::vector<GrainKind>& kinds,
                         const std::vector<double>& aspect_ratios, const std::string& out_dir, int packings = 1);

}  // namespace gc
