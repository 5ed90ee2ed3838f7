#include "experiments/column/column_scene.hpp"

#include "output/csv_writer.hpp"
#include "output/number_format.hpp"
#include "output/output_schema.hpp"

namespace gc {

namespace {

// The most frames of collapse.gif: more would take longer to draw than the run to compute.
constexpr double kMaxMovieFrames = 1e4;

}  // namespace

ColumnScene loadColumnScene(const std::string& file) {
  TableReader r = TableReader::open(file);
  ColumnScene s = readColumnScene(r);
  r.rejectUnknownKeys();
  return s;
}

ColumnScene parseColumnScene(const std::string& text, const std::string& file) {
  TableReader r = TableReader::parse(text, file);
  ColumnScene s = readColumnScene(r);
  r.rejectUnknownKeys();
  return s;
}

ColumnScene readColumnScene(TableReader& r) {
  const std::string& file = r.file();
  ColumnScene s;
  s.engine = readEngineScene(r);
  if (!s.engine.grains.empty())
    throw SceneError(file + ": [[grain]] is for dem scenes; a column scene pours its grains from [column]");
  if (!s.engine.walls.empty())
    throw SceneError(file + ": [[wall]] is for dem scenes; a column scene makes its floor and walls");

  ColumnSpec& c = s.column;
  TableReader t = r.table("column");
  c.grains = static_cast<int>(t.integer("grains", c.grains, 1, 10000000));
  c.diameter_m = t.number("diameter_m", c.diameter_m, {0, 1, true, false});
  c.polydispersity = t.number("polydispersity", c.polydispersity, {0, 1, false, true});
  c.grain = readGrainKind(t);
  c.half_width_m = t.number("half_width_m", 0, Range::nonNegative());
  c.aspect_ratio = t.number("aspect_ratio", c.aspect_ratio, Range::closed(0.01, 1000));
  c.packing_fraction = t.number("packing_fraction", c.packing_fraction, {0, 0.91, true, false});
  c.release = t.choice("release", "both_walls", {"both_walls", "gate"}) == "gate" ? Release::Gate
                                                                                 : Release::BothWalls;
  c.preparation = t.choice("preparation", "lattice", {"lattice", "random"}) == "random" ? Preparation::Random
                                                                                     : Preparation::Lattice;
  c.pour_height_ratio = t.number("pour_height_ratio", c.pour_height_ratio, Range::closed(1, 100));
  c.packing_file = t.text("packing_file", "");
  c.settle_energy = t.number("settle_energy", c.settle_energy, Range::positive());
  c.settle_max_time_s = t.number("settle_max_time_s", c.settle_max_time_s, Range::positive());
  c.prepare_gravity_g0 = t.number("prepare_gravity_g0", c.prepare_gravity_g0, {0, 1000, true, false});
  c.max_aspect_ratio = t.number("max_aspect_ratio", c.max_aspect_ratio, Range::positive());
  t.rejectUnknownKeys();
  const double grain_length = c.diameter_m * (1 + c.polydispersity) * c.grain.lengthInDiameters();
  if (c.half_width_m > 0 && c.half_width_m < grain_length)
    throw SceneError(t.name("half_width_m") + " = " + shortestNumber(c.half_width_m) +
                     " m is smaller than one grain (" + shortestNumber(grain_length) + " m)");
  // The base 2 x0 must hold fewer grains side by side than the column has: else it would be
  // less than one layer high (and the lattice's cell counts would overflow).
  if (c.half_width_m > 0 && 2 * c.half_width_m > c.grains * grain_length)
    throw SceneError(t.name("half_width_m") + " = " + shortestNumber(c.half_width_m) + " m is wider than the " +
                     std::to_string(c.grains) + " grains of [column] grains side by side (2 x0 at most " +
                     shortestNumber(c.grains * grain_length) + " m): the column cannot hold one layer");

  RunSpec& u = s.run;
  TableReader run = r.table("run");
  u.max_tau = run.number("max_tau", u.max_tau, Range::positive());
  u.output_interval_tau = run.number("output_interval_tau", u.output_interval_tau, Range::positive());
  u.rest_speed = run.number("rest_speed", u.rest_speed, Range::positive());
  u.escape_time_tau = run.number("escape_time_tau", u.escape_time_tau, Range::positive());
  u.settle_time_tau = run.number("settle_time_tau", u.settle_time_tau, Range::nonNegative());
  u.rest_moving_fraction = run.number("rest_moving_fraction", u.rest_moving_fraction, Range::closed(0, 1));
  u.rest_window_tau = run.number("rest_window_tau", u.rest_window_tau, Range::positive());
  u.rest_profile_tolerance_d = run.number("rest_profile_tolerance_d", u.rest_profile_tolerance_d, Range::positive());
  u.rest_top_tolerance_d = run.number("rest_top_tolerance_d", u.rest_top_tolerance_d, Range::positive());
  u.rest_front_tolerance_d = run.number("rest_front_tolerance_d", u.rest_front_tolerance_d, Range::positive());
  u.stop_at_rest = run.flag("stop_at_rest", u.stop_at_rest);
  u.snapshot_tau = run.numbers("snapshot_tau", u.snapshot_tau, Range::nonNegative());
  u.checkpoint_interval_s = run.number("checkpoint_interval_s", u.checkpoint_interval_s, Range::closed(0, 1e9));
  // A checkpoint is an fsync'd file of the whole state: one every few steps (1e-9 s) made a run
  // ten times slower. 0 (on a signal only) or at least a second of wall time.
  if (u.checkpoint_interval_s > 0 && u.checkpoint_interval_s < 1)
    throw SceneError(run.name("checkpoint_interval_s") + " = " + shortestNumber(u.checkpoint_interval_s) +
                     " is outside its range: 0 (a checkpoint only on SIGTERM or SIGINT) or [1, 1e9] s of wall time");
  run.rejectUnknownKeys();
  // Rows of timeseries.csv, bounded before anything runs.
  if (u.max_tau / u.output_interval_tau > kMaxOutputRows)
    throw SceneError(run.name("output_interval_tau") + " = " + shortestNumber(u.output_interval_tau) + " would write " +
                     shortestNumber(u.max_tau / u.output_interval_tau) + " rows of timeseries.csv up to max_tau = " +
                     shortestNumber(u.max_tau) + " (at most " + shortestNumber(kMaxOutputRows) +
                     "): give an interval of at least " + shortestNumber(u.max_tau / kMaxOutputRows));
  // Snapshot files are named by tau to two decimals: two times of one name would be one file.
  for (std::size_t i = 0; i < u.snapshot_tau.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (schema::snapshotName(u.snapshot_tau[i]) == schema::snapshotName(u.snapshot_tau[j]))
        throw SceneError(run.name("snapshot_tau") + " holds " + shortestNumber(u.snapshot_tau[j]) + " and " +
                         shortestNumber(u.snapshot_tau[i]) + ", which name one file (grains_" +
                         schema::snapshotName(u.snapshot_tau[i]) + ".csv): give times at least 0.01 apart");

  TableReader out = r.table("output");
  u.pictures = out.flag("pictures", u.pictures);
  u.picture_frame = out.choice("picture_frame", u.picture_frame, {"run", "deposit"});
  u.progress = out.flag("progress", u.progress);
  u.paraview = out.flag("paraview", u.paraview);
  u.movie = out.flag("movie", u.movie);
  u.movie_interval_tau = out.number("movie_interval_tau", u.movie_interval_tau, Range::positive());
  u.paraview_interval_tau = out.number("paraview_interval_tau", u.paraview_interval_tau, Range::nonNegative());
  out.rejectUnknownKeys();
  if (u.paraview && u.paraview_interval_tau > 0 && u.max_tau / u.paraview_interval_tau > kMaxMovieFrames)
    throw SceneError(out.name("paraview_interval_tau") + " = " + shortestNumber(u.paraview_interval_tau) +
                     " would write " + shortestNumber(u.max_tau / u.paraview_interval_tau) +
                     " ParaView frames up to max_tau (at most " + shortestNumber(kMaxMovieFrames) + ")");
  if (u.movie && u.max_tau / u.movie_interval_tau > kMaxMovieFrames)
    throw SceneError(out.name("movie_interval_tau") + " = " + shortestNumber(u.movie_interval_tau) + " would make " +
                     shortestNumber(u.max_tau / u.movie_interval_tau) + " frames up to max_tau (at most " +
                     shortestNumber(kMaxMovieFrames) + ")");

  if (s.engine.gravity_g0() <= 0)
    throw SceneError(file + ": [simulation] gravity_g0 must be > 0 for a column collapse");
  return s;
}

}  // namespace gc
