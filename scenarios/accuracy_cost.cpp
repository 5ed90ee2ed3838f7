// accuracy_cost SCENE --out DIR: what accuracy costs in time. One reference column (the scene's,
// thesis parameters; 2000 circles at a about 2 in scenes/accuracy_reference.toml) collapses with
// a very fine step (t_c/200, the reference) and with every variant: dt = t_c/5 ... t_c/100, Hooke
// instead of Hertz, no tangential force, rolling resistance, the clamped normal force; N3 grains
// against capsules of elongation 3 in the same box; resting grains frozen (the work-saving option);
// and the same column from 5 other seeds, whose
// scatter is the error budget that matters. For each: wall time, steps, h_inf/h0, x*, final Ep*,
// their errors against the reference, and for each dt the restitution error of a binary collision
// and the energy drift of an elastic box. Writes DIR/accuracy_cost.csv and DIR/pareto.png.
#include "output/command_line.hpp"
#include "study_command_line.hpp"
#include "output/output_schema.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiments/accuracy/accuracy_study.hpp"
#include "experiments/study/study.hpp"
#include "output/figures.hpp"
#include "scene/table_reader.hpp"

namespace {

// The table on the terminal: each variant's step, cost, results and errors.
void printTable(const gc::AccuracyTable& t) {
  std::printf("\n%-28s %8s %9s %8s %9s %8s %9s %9s %9s\n", "variant", "dt (us)", "wall (s)", "h/h0", "err", "x*",
              "err", "e err", "drift");
  for (const gc::AccuracyRow& r : t.rows) {
    const gc::CollapseSummary& s = *r.summary;
    const double e_err = r.restitution_error, drift = r.box_drift;
    std::printf("%-28s %8.3f %9.1f %8.4f %9.4f %8.3f %9.3f %9s %9s\n", r.variant->name.c_str(), s.dt_s * 1e6, s.wall_s,
                s.h_inf_over_h0, r.comparable ? r.err_h_inf_over_h0 : NAN, s.x_star, r.comparable ? r.err_x_star : NAN,
                e_err >= 0 ? (std::to_string(e_err).substr(0, 7)).c_str() : "",
                drift >= 0 ? (std::to_string(drift).substr(0, 7)).c_str() : "");
  }
  std::printf("\nseed scatter (sd over 6 packings at dt = tc/20): h_inf/h0 %.4f, x* %.3f\n", t.seed_sd_h_inf_over_h0,
              t.seed_sd_x_star);
  std::printf("cheapest dt with |h_inf/h0 error| < sd/4, restitution error < 2%% and energy drift < 0.1%%: tc/%g\n",
              t.chosen_steps_per_contact);
}

// pareto.png: each variant's error of h_inf/h0 against its wall time, with the seed scatter.
void drawPareto(const std::string& out_dir, double seed_sd) {
  std::ostringstream gp;
  gp << "set datafile separator ','\nset datafile columnheaders\nset logscale xy\nset grid\n"
     << "set xlabel 'wall time (s)'\nset ylabel '|h∞/h0 - reference|'\nset key outside right\n"
     << "plot " << gc::gnuplotString(out_dir + "/accuracy_cost.csv") << " using (column('wall_s')):(column('err_h_inf_over_h0') > 0 ? "
     << "column('err_h_inf_over_h0') : 1/0):(stringcolumn('variant')) with labels point pt 7 offset 1,0.5 "
     << "left notitle, " << seed_sd << " with lines dt 2 lw 2 title 'seed scatter (sd)'\n";
  gc::runGnuplot(out_dir + "/pareto.png", gp.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Error against wall time of the collapse for time steps, contact laws and shapes."};
  gc::StudyCommandLine cmd;
  // Its runs are compared with each other at the end, so it has no --plan/--task/--collect.
  cmd.addTo(app, "the reference column's collapse scene", "", false);
  GC_PARSE(app, argc, argv);
  const std::string& out_dir = cmd.out_dir;
  const int threads = cmd.resolvedThreads();
  try {
    gc::ColumnScene base = gc::loadColumnScene(cmd.scene_file);
    base.run.pictures = false;
    base.run.snapshot_tau.clear();
    const gc::AccuracyPlan plan = gc::accuracyPlan(base, out_dir);
    std::printf("%zu runs of %d grains, %d at a time\n", plan.runs.size(), base.column.grains, threads);
    const gc::StudyReport rep = gc::runStudy(plan.columns, plan.runs, out_dir, threads);
    if (rep.failed > 0) {
      for (const auto& f : rep.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
      return 1;
    }
    std::vector<gc::CollapseSummary> results;
    for (const gc::StudyRun& r : plan.runs)
      results.push_back(gc::readSummary(out_dir + "/" + gc::schema::kRunsFolder + "/" + r.name + "/" + gc::schema::kSummaryFile));
    // The probes of each time step, measured once: the table and the choice of step both use them.
    const gc::AccuracyTable table =
        gc::tabulateAccuracy(plan.variants, results, gc::measureStepProbes(plan.variants, base));
    gc::writeAccuracyCsv(table, out_dir + "/accuracy_cost.csv");
    printTable(table);
    drawPareto(out_dir, table.seed_sd_h_inf_over_h0);
    std::printf("wrote %s/accuracy_cost.csv and pareto.png\n", out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
