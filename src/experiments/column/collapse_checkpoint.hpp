// Checkpoints of a collapse: the run's whole state between two steps, in DIR/checkpoint.bin, so
// that a run stopped by a time limit, a preemption or Ctrl-C goes on from where it stopped and
// ends with the files the uninterrupted run would have written, byte for byte (summary.csv's
// wall_s and us_per_grain_step aside, which measure the machine).
//
// The file holds, in order: what it was made from (the tool build, every input of the run as
// scene_fingerprint.hpp describes them, a hash of the released packing), the loop's place (step,
// last sample, next snapshot, wall time so far), the measurement's memory of earlier samples
// (deposit tracker, rest test), each observer's state (rows written so far, frames collected) and
// the world's (World::saveState). It is written as checkpoint.bin.part and renamed, so a stop
// while writing leaves the previous checkpoint whole; the run removes it when it completes.
// A resumed run builds its world from scene and packing as the first run did, checks the
// header against them and restores the rest (collapse_run.cpp).
#pragma once

#include <stdexcept>
#include <string>

#include "engine/state_stream.hpp"
#include "engine/time_step.hpp"
#include "engine/world.hpp"
#include "experiments/column/column_scene.hpp"

namespace gc {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// How runCollapse checkpoints.
struct CheckpointPolicy {
  /// Wall time between checkpoints; 0: only when asked to stop (stop_request.hpp); < 0: the
  /// scene's [run] checkpoint_interval_s.
  double interval_s = -1;
  /// Go on from DIR/checkpoint.bin instead of starting at the release.
  bool resume = false;
  /// What the command needs to resume the run by itself (collapse --resume: the scene's text and
  /// the options), kept in the checkpoint as it is and read back by checkpointNote().
  std::string note;
  /// For tests: write a checkpoint and stop before this step (-1: never).
  long long stop_before_step = -1;
};

/// The run stopped after writing its checkpoint (asked to by a signal, or by stop_before_step).
class RunStopped : public std::runtime_error {
 public:
  RunStopped(const std::string& what, long long step, TimeStep time_step = {})
      : std::runtime_error(what), step_(step), time_step_(time_step) {}
  long long step() const { return step_; }
  /// The step the stopped run was taking (unchosen for a preparation), for its manifest.
  const TimeStep& time_step() const { return time_step_; }

 private:
  long long step_;
  TimeStep time_step_;
};

/// True when `dir` holds a checkpoint.
bool hasCheckpoint(const std::string& dir);

/// The part of a checkpoint that says what it was made from: the tool build, the run's inputs,
/// the released world's grains, the command's note.
void writeCheckpointHeader(StateWriter& w, const ColumnScene& scene, const World& released, const std::string& note);
/// Reads that part and refuses a checkpoint made by another build or from other inputs
/// (SceneError naming what differs).
void checkCheckpointHeader(StateReader& r, const ColumnScene& scene, const World& released);

/// Writes dir/checkpoint.bin atomically (a new .part file, then renamed over the previous one).
void writeCheckpoint(const std::string& dir, const StateWriter& w);
/// Reads dir/checkpoint.bin (refused when it is a link or not a file this tool wrote there).
StateReader readCheckpoint(const std::string& dir);
/// The note of dir/checkpoint.bin (CheckpointPolicy::note), without checking the rest.
std::string checkpointNote(const std::string& dir);
/// Removes dir/checkpoint.bin when its folder's ledger lists it (a completed run's).
void removeCheckpoint(const std::string& dir);

}  // namespace gc
