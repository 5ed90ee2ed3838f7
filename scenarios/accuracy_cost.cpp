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
#include <functional>
#include <sstream>

#include "experiments/accuracy/energy_drift_probe.hpp"
#include "experiments/accuracy/restitution_probe.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "experiments/study/study.hpp"
#include "output/csv_writer.hpp"
#include "output/figures.hpp"
#include "scene/table_reader.hpp"

namespace {

struct Variant {
  std::string name, group;
  double steps_per_contact;
  std::string column;  // which packing
  std::function<void(gc::ColumnScene&)> change;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Error against wall time of the collapse for time steps, contact laws and shapes."};
  gc::StudyCommandLine cmd;
  // Its runs are compared with each other at the end, so it has no --plan/--task/--collect.
  cmd.addTo(app, "the reference column's collapse scene", "", false);
  GC_PARSE(app, argc, argv);
  const std::string& scene_file = cmd.scene_file;
  const std::string& out_dir = cmd.out_dir;
  const int threads = cmd.resolvedThreads();
  try {
    gc::ColumnScene base = gc::loadColumnScene(scene_file);
    base.run.pictures = false;
    base.run.snapshot_tau.clear();

    // Columns: the reference packing, 5 other seeds, N3 and capsule3 in the box of N3.
    std::vector<gc::StudyColumn> columns;
    auto addColumn = [&](const std::string& name, const std::function<void(gc::ColumnScene&)>& change) {
      gc::StudyColumn c{name, base, out_dir + "/" + gc::schema::kPackingsFolder + "/" + name + ".csv"};
      change(c.scene);
      columns.push_back(c);
    };
    addColumn("reference", [](gc::ColumnScene&) {});
    for (int k = 1; k <= 5; ++k)
      addColumn("seed" + std::to_string(k), [k](gc::ColumnScene& s) { s.engine.seed += 1000 * k; });
    gc::ColumnSpec n3 = base.column;
    n3.grain = gc::GrainKind::glued(3);
    const double x0_n3 = gc::columnHalfWidth(n3);
    addColumn("N3", [&](gc::ColumnScene& s) { s.column.grain = gc::GrainKind::glued(3), s.column.half_width_m = x0_n3; });
    addColumn("capsule3", [&](gc::ColumnScene& s) {
      s.column.grain = gc::GrainKind::capsule(3), s.column.half_width_m = x0_n3;
    });

    auto none = [](gc::ColumnScene&) {};
    std::vector<Variant> variants = {{"dt=tc/200 (reference)", "dt", 200, "reference", none}};
    for (double k : {100.0, 50.0, 20.0, 10.0, 5.0})
      variants.push_back({"dt=tc/" + std::to_string(static_cast<int>(k)), "dt", k, "reference", none});
    auto law = [](std::function<void(gc::ContactModel&, gc::Material&)> f) {
      return [f](gc::ColumnScene& s) {
        f(s.engine.world.contact, s.engine.world.grain);
        s.engine.world.wall = s.engine.world.grain;
        s.engine.world.contact = gc::effectiveContactModel(s.engine.world.contact, s.engine.world.grain, s.engine.world.wall);
      };
    };
    variants.push_back({"hooke", "law", 20, "reference", law([](gc::ContactModel& m, gc::Material&) { m.normal = gc::NormalLaw::Hooke; })});
    variants.push_back({"no tangential force", "law", 20, "reference", law([](gc::ContactModel& m, gc::Material&) { m.tangential = gc::TangentialLaw::None; })});
    variants.push_back({"rolling resistance mu_r=0.1", "law", 20, "reference", law([](gc::ContactModel& m, gc::Material& mat) {
                          m.rolling = gc::RollingLaw::ElasticPlastic;
                          mat.rolling_friction = 0.1;
                        })});
    variants.push_back({"clamped Fn", "law", 20, "reference", law([](gc::ContactModel& m, gc::Material&) { m.clamp_normal_force = true; })});
    // Work saving: resting grains frozen (freezing.hpp), woken when touched by a moving grain.
    variants.push_back({"freeze resting grains", "saving", 20, "reference",
                        [](gc::ColumnScene& s) { s.engine.world.freeze.enabled = true; }});
    for (int k = 1; k <= 5; ++k) variants.push_back({"seed" + std::to_string(k), "seed", 20, "seed" + std::to_string(k), none});
    variants.push_back({"N3", "shape", 20, "N3", none});
    variants.push_back({"capsule3", "shape", 20, "capsule3", none});

    std::vector<gc::StudyRun> runs;
    for (const Variant& v : variants) {
      const gc::StudyColumn& c = *std::find_if(columns.begin(), columns.end(), [&](const gc::StudyColumn& x) { return x.name == v.column; });
      gc::StudyRun r;
      r.name = v.name;
      for (char& ch : r.name)
        if (ch == '/' || ch == ' ' || ch == '(' || ch == ')' || ch == '=') ch = '_';
      r.scene = c.scene;
      r.scene.engine.steps_per_contact = v.steps_per_contact;
      v.change(r.scene);
      r.packing_path = c.packing_path;
      runs.push_back(r);
    }
    std::printf("%zu runs of %d grains, %d at a time\n", runs.size(), base.column.grains, threads);
    const gc::StudyReport rep = gc::runStudy(columns, runs, out_dir, threads);
    if (rep.failed > 0) {
      for (const auto& f : rep.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
      return 1;
    }

    std::vector<gc::CollapseSummary> results;
    for (const gc::StudyRun& r : runs) results.push_back(gc::readSummary(out_dir + "/" + gc::schema::kRunsFolder + "/" + r.name + "/" + gc::schema::kSummaryFile));
    const gc::CollapseSummary& ref = results[0];
    // The seed scatter: standard deviation over the reference and the 5 other seeds at the default dt.
    auto scatter = [&](double gc::CollapseSummary::*field) {
      std::vector<double> v;
      for (std::size_t i = 0; i < variants.size(); ++i)
        if (variants[i].group == "seed" || variants[i].name == "dt=tc/20") v.push_back(results[i].*field);
      double mean = 0, var = 0;
      for (double x : v) mean += x;
      mean /= v.size();
      for (double x : v) var += (x - mean) * (x - mean);
      return std::sqrt(var / (v.size() - 1));
    };
    const double sd_h = scatter(&gc::CollapseSummary::h_inf_over_h0), sd_x = scatter(&gc::CollapseSummary::x_star);

    gc::CsvWriter csv(out_dir + "/accuracy_cost.csv",
                      {"variant", "group", "steps_per_contact", "dt_s", "steps", "wall_s", "us_per_grain_step", "a",
                       "h_inf_over_h0", "x_star", "Ep_star_final", "err_h_inf_over_h0", "err_x_star", "err_Ep_star",
                       "restitution_error", "box_energy_drift", "seed_sd_h_inf_over_h0", "seed_sd_x_star"});
    std::printf("\n%-28s %8s %9s %8s %9s %8s %9s %9s %9s\n", "variant", "dt (us)", "wall (s)", "h/h0", "err", "x*",
                "err", "e err", "drift");
    const gc::Material& mat = base.engine.world.grain;
    // The probes of each time step, measured once: the table and the choice below both use them.
    std::vector<double> restitution_error(variants.size(), -1), box_drift(variants.size(), -1);
    for (std::size_t i = 0; i < variants.size(); ++i) {
      if (variants[i].group != "dt") continue;
      const double k = variants[i].steps_per_contact;
      restitution_error[i] = std::fabs(gc::measuredRestitution(mat, base.engine.world.contact, base.engine.world.mass_model,
                                                               base.column.diameter_m, 1.0, k) / mat.restitution - 1);
      box_drift[i] = gc::elasticBoxDrift(mat, base.column.diameter_m, 0.3, k, 100000);
    }
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const Variant& v = variants[i];
      const gc::CollapseSummary& s = results[i];
      const bool comparable = v.column == "reference";
      csv << v.name << v.group << v.steps_per_contact << s.dt_s << s.steps << s.wall_s << s.us_per_grain_step << s.a
          << s.h_inf_over_h0 << s.x_star << s.Ep_star;
      if (comparable) {
        csv << std::fabs(s.h_inf_over_h0 - ref.h_inf_over_h0) << std::fabs(s.x_star - ref.x_star)
            << std::fabs(s.Ep_star - ref.Ep_star);
      } else {
        csv.empty().empty().empty();  // another packing: the seed scatter is its comparison
      }
      const double e_err = restitution_error[i], drift = box_drift[i];
      if (v.group == "dt") {
        csv << e_err << drift;
      } else {
        csv.empty().empty();
      }
      csv << sd_h << sd_x;
      csv.endRow();
      std::printf("%-28s %8.3f %9.1f %8.4f %9.4f %8.3f %9.3f %9s %9s\n", v.name.c_str(), s.dt_s * 1e6, s.wall_s,
                  s.h_inf_over_h0, comparable ? std::fabs(s.h_inf_over_h0 - ref.h_inf_over_h0) : NAN, s.x_star,
                  comparable ? std::fabs(s.x_star - ref.x_star) : NAN,
                  e_err >= 0 ? (std::to_string(e_err).substr(0, 7)).c_str() : "",
                  drift >= 0 ? (std::to_string(drift).substr(0, 7)).c_str() : "");
    }
    csv.commit();
    std::printf("\nseed scatter (sd over 6 packings at dt = tc/20): h_inf/h0 %.4f, x* %.3f\n", sd_h, sd_x);
    // A collapse is chaotic: any change of dt gives another realisation of the same flow, and the
    // front x* of one realisation moves by about as much between two fine steps as between two
    // packings (the measured scatter is printed). The chosen step is therefore the cheapest whose
    // h_inf/h0 stays well inside the seed scatter (a quarter of its sd) and whose binary
    // restitution (error < 2%) and elastic-box energy (drift < 0.1%) are still right.
    double chosen = 200;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      if (variants[i].group != "dt") continue;
      if (std::fabs(results[i].h_inf_over_h0 - ref.h_inf_over_h0) < 0.25 * sd_h && restitution_error[i] < 0.02 &&
          box_drift[i] < 1e-3)
        chosen = std::min(chosen, variants[i].steps_per_contact);
    }
    std::printf("cheapest dt with |h_inf/h0 error| < sd/4, restitution error < 2%% and energy drift < 0.1%%: tc/%g\n",
                chosen);

    std::ostringstream gp;
    gp << "set datafile separator ','\nset datafile columnheaders\nset logscale xy\nset grid\n"
       << "set xlabel 'wall time (s)'\nset ylabel '|h∞/h0 - reference|'\nset key outside right\n"
       << "plot " << gc::gnuplotString(out_dir + "/accuracy_cost.csv") << " using (column('wall_s')):(column('err_h_inf_over_h0') > 0 ? "
       << "column('err_h_inf_over_h0') : 1/0):(stringcolumn('variant')) with labels point pt 7 offset 1,0.5 "
       << "left notitle, " << sd_h << " with lines dt 2 lw 2 title 'seed scatter (sd)'\n";
    gc::runGnuplot(out_dir + "/pareto.png", gp.str());
    std::printf("wrote %s/accuracy_cost.csv and pareto.png\n", out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
