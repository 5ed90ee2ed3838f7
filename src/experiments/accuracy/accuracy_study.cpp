#include "experiments/accuracy/accuracy_study.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/families/registry.hpp"
#include "experiments/accuracy/energy_drift_probe.hpp"
#include "experiments/accuracy/restitution_probe.hpp"
#include "experiments/column/preparation.hpp"
#include "output/csv_writer.hpp"
#include "output/output_schema.hpp"

namespace gc {

namespace {

// A variant of the contact law: the grains' material and law changed, the walls made of the same
// material, and the law reduced to what the materials ask for.
std::function<void(ColumnScene&)> lawChange(std::function<void(ContactModel&, Material&)> f) {
  return [f](ColumnScene& s) {
    f(s.engine.world.contact, s.engine.world.grain);
    s.engine.world.wall = s.engine.world.grain;
    s.engine.world.contact = effectiveContactModel(s.engine.world.contact, s.engine.world.grain, s.engine.world.wall);
  };
}

// A run's folder name: the variant's name with the characters a path or a shell would read
// ('/', ' ', '(', ')', '=') made '_'.
std::string runName(std::string name) {
  for (char& ch : name)
    if (ch == '/' || ch == ' ' || ch == '(' || ch == ')' || ch == '=') ch = '_';
  return name;
}

}  // namespace

AccuracyPlan accuracyPlan(const ColumnScene& base, const std::string& out_dir) {
  AccuracyPlan plan;
  // Columns: the reference packing, 5 other seeds, N3 and capsule3 in the box of N3.
  auto addColumn = [&](const std::string& name, const std::function<void(ColumnScene&)>& change) {
    StudyColumn c{name, base, out_dir + "/" + schema::kPackingsFolder + "/" + name + ".csv"};
    change(c.scene);
    plan.columns.push_back(c);
  };
  addColumn("reference", [](ColumnScene&) {});
  for (int k = 1; k <= 5; ++k) addColumn("seed" + std::to_string(k), [k](ColumnScene& s) { s.engine.seed += 1000 * k; });
  ColumnSpec n3 = base.column;
  n3.grain = gluedKind(3);
  const double x0_n3_m = columnHalfWidth(n3);
  addColumn("N3", [&](ColumnScene& s) { s.column.grain = gluedKind(3), s.column.half_width_m = x0_n3_m; });
  addColumn("capsule3", [&](ColumnScene& s) { s.column.grain = capsuleKind(3), s.column.half_width_m = x0_n3_m; });

  auto none = [](ColumnScene&) {};
  std::vector<AccuracyVariant>& v = plan.variants;
  v.push_back({"dt=tc/200 (reference)", "dt", 200, "reference", none});
  for (double k : {100.0, 50.0, 20.0, 10.0, 5.0})
    v.push_back({"dt=tc/" + std::to_string(static_cast<int>(k)), "dt", k, "reference", none});
  v.push_back({"hooke", "law", 20, "reference", lawChange([](ContactModel& m, Material&) { m.normal = NormalLaw::Hooke; })});
  v.push_back({"no tangential force", "law", 20, "reference",
               lawChange([](ContactModel& m, Material&) { m.tangential = TangentialLaw::None; })});
  v.push_back({"rolling resistance mu_r=0.1", "law", 20, "reference", lawChange([](ContactModel& m, Material& mat) {
                 m.rolling = RollingLaw::ElasticPlastic;
                 mat.rolling_friction = 0.1;
               })});
  v.push_back({"clamped Fn", "law", 20, "reference",
               lawChange([](ContactModel& m, Material&) { m.clamp_normal_force = true; })});
  // Work saving: resting grains frozen (freezing.hpp), woken when touched by a moving grain.
  v.push_back({"freeze resting grains", "saving", 20, "reference", [](ColumnScene& s) { s.engine.world.freeze.enabled = true; }});
  for (int k = 1; k <= 5; ++k) v.push_back({"seed" + std::to_string(k), "seed", 20, "seed" + std::to_string(k), none});
  v.push_back({"N3", "shape", 20, "N3", none});
  v.push_back({"capsule3", "shape", 20, "capsule3", none});

  for (const AccuracyVariant& variant : v) {
    const StudyColumn& c = *std::find_if(plan.columns.begin(), plan.columns.end(),
                                         [&](const StudyColumn& x) { return x.name == variant.column; });
    StudyRun r;
    r.name = runName(variant.name);
    r.scene = c.scene;
    r.scene.engine.steps_per_contact = variant.steps_per_contact;
    variant.change(r.scene);
    r.packing_path = c.packing_path;
    plan.runs.push_back(r);
  }
  return plan;
}

StepProbes measureStepProbes(const std::vector<AccuracyVariant>& variants, const ColumnScene& base) {
  const Material& mat = base.engine.world.grain;
  StepProbes p{std::vector<double>(variants.size(), -1), std::vector<double>(variants.size(), -1)};
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (variants[i].group != "dt") continue;
    const double k = variants[i].steps_per_contact;
    // A head-on collision at 1 m/s (a grain falling about 5 cm), and a box of 30 grains at 0.3 m/s
    // for 1e5 steps.
    p.restitution_error[i] = std::fabs(measuredRestitution(mat, base.engine.world.contact, base.engine.world.mass_model,
                                                           base.column.diameter_m, 1.0, k) / mat.restitution - 1);
    p.box_drift[i] = elasticBoxDrift(mat, base.column.diameter_m, 0.3, k, 100000);
  }
  return p;
}

AccuracyTable tabulateAccuracy(const std::vector<AccuracyVariant>& variants,
                               const std::vector<CollapseSummary>& results, const StepProbes& probes) {
  if (results.size() != variants.size() || probes.restitution_error.size() != variants.size() ||
      probes.box_drift.size() != variants.size())
    throw std::invalid_argument("tabulateAccuracy: " + std::to_string(variants.size()) + " variants, " +
                                std::to_string(results.size()) + " summaries and " +
                                std::to_string(probes.restitution_error.size()) + " probes");
  AccuracyTable t;
  const CollapseSummary& ref = results[0];
  // The seed scatter: the reference packing at the default step and the 5 other seeds.
  auto scatter = [&](double CollapseSummary::*field) {
    std::vector<double> v;
    for (std::size_t i = 0; i < variants.size(); ++i)
      if (variants[i].group == "seed" || variants[i].name == "dt=tc/20") v.push_back(results[i].*field);
    if (v.size() < 2) throw std::invalid_argument("tabulateAccuracy: the seed scatter needs at least 2 runs");
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean /= v.size();
    for (double x : v) var += (x - mean) * (x - mean);
    return std::sqrt(var / (v.size() - 1));
  };
  t.seed_sd_h_inf_over_h0 = scatter(&CollapseSummary::h_inf_over_h0);
  t.seed_sd_x_star = scatter(&CollapseSummary::x_star);
  for (std::size_t i = 0; i < variants.size(); ++i) {
    AccuracyRow row;
    row.variant = &variants[i];
    row.summary = &results[i];
    row.comparable = variants[i].column == "reference";
    if (row.comparable) {
      row.err_h_inf_over_h0 = std::fabs(results[i].h_inf_over_h0 - ref.h_inf_over_h0);
      row.err_x_star = std::fabs(results[i].x_star - ref.x_star);
      row.err_Ep_star = std::fabs(results[i].Ep_star - ref.Ep_star);
    }
    row.probed = variants[i].group == "dt";
    row.restitution_error = probes.restitution_error[i];
    row.box_drift = probes.box_drift[i];
    t.rows.push_back(row);
  }
  // A collapse is chaotic: any change of dt gives another realisation of the same flow, and the
  // front x* of one realisation moves by about as much between two fine steps as between two
  // packings. The chosen step is therefore the cheapest whose h_inf/h0 stays well inside the seed
  // scatter (a quarter of its sd) and whose binary restitution (error < 2%) and elastic-box energy
  // (drift < 0.1%) are still right.
  for (const AccuracyRow& r : t.rows) {
    if (!r.probed) continue;
    if (r.err_h_inf_over_h0 < 0.25 * t.seed_sd_h_inf_over_h0 && r.restitution_error < 0.02 && r.box_drift < 1e-3)
      t.chosen_steps_per_contact = std::min(t.chosen_steps_per_contact, r.variant->steps_per_contact);
  }
  return t;
}

void writeAccuracyCsv(const AccuracyTable& t, const std::string& path) {
  CsvWriter csv(path, {"variant", "group", "steps_per_contact", "dt_s", "steps", "wall_s", "us_per_grain_step", "a",
                       "h_inf_over_h0", "x_star", "Ep_star_final", "err_h_inf_over_h0", "err_x_star", "err_Ep_star",
                       "restitution_error", "box_energy_drift", "seed_sd_h_inf_over_h0", "seed_sd_x_star"});
  for (const AccuracyRow& r : t.rows) {
    const AccuracyVariant& v = *r.variant;
    const CollapseSummary& s = *r.summary;
    csv << v.name << v.group << v.steps_per_contact << s.dt_s << s.steps << s.wall_s << s.us_per_grain_step << s.a
        << s.h_inf_over_h0 << s.x_star << s.Ep_star;
    if (r.comparable) {
      csv << r.err_h_inf_over_h0 << r.err_x_star << r.err_Ep_star;
    } else {
      csv.empty().empty().empty();  // another packing: the seed scatter is its comparison
    }
    if (r.probed) {
      csv << r.restitution_error << r.box_drift;
    } else {
      csv.empty().empty();
    }
    csv << t.seed_sd_h_inf_over_h0 << t.seed_sd_x_star;
    csv.endRow();
  }
  csv.commit();
}

}  // namespace gc
