// scaling SUMMARY.csv... --out DIR: the scaling laws of the deposits, from summary CSVs only.
//
// Writes DIR/points.csv (every run), DIR/fits.csv (power laws y = lambda a^beta per quantity and
// group), DIR/regimes.csv (the break between the small-a regime and the power law),
// DIR/linear_laws.csv (beta and lambda against mu), DIR/comparison.csv (our fits beside the
// published values of data/reference/), DIR/timeseries_summary.csv, DIR/flank_angles.csv (the
// deposits' flank angles, for runs that kept their final snapshot) and PNG plots, and prints a
// short report.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include "output/output_folder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <unordered_set>

#include "column_means.hpp"
#include "flank_angle.hpp"
#include "group_fit.hpp"
#include "laws_of_mu.hpp"
#include "output/csv_writer.hpp"
#include "power_law_fit.hpp"
#include "reference.hpp"
#include "regime_fit.hpp"
#include "scaling_plots.hpp"
#include "shared_packings.hpp"
#include "summary_table.hpp"
#include "time_series.hpp"

#ifndef GC_SOURCE_DIR
#define GC_SOURCE_DIR "."
#endif
#ifndef GC_INSTALLED_REFERENCE_DIR
#define GC_INSTALLED_REFERENCE_DIR "."
#endif

namespace {

using namespace gc::analysis;

struct Quantity {
  std::string name, label;
  double RunResult::*field;
};

const std::vector<Quantity> kQuantities = {
    {"h_inf_over_h0", "h∞ / h0", &RunResult::h_inf_over_h0},
    {"h_inf_over_x0", "h∞ / x0", &RunResult::h_inf_over_x0},
    {"x_star", "x* = (x∞ - x0) / x0", &RunResult::x_star},
    // The PRE's run-out quantity, r∞/r0 (its Eq. 1): Table I's p_k are its exponents.
    {"x_inf_over_x0", "x∞ / x0 = r∞ / r0", &RunResult::x_inf_over_x0},
    // The run-out by the experiments' definition, where the continuous thickness falls below one d
    // (summaries that have it): x* and x_inf / x0 fitted side by side with the deposit front's.
    {"x_star_thickness", "x* to where the thickness falls below d", &RunResult::x_star_thickness},
    {"x_inf_thickness_over_x0", "x∞ / x0 to where the thickness falls below d", &RunResult::x_inf_thickness_over_x0},
    // The run-out of the main contact cluster, trains touching the deposit included: fitted when the
    // summaries have it, to show what the rollers would do to the law.
    {"x_star_cluster", "x* of the main cluster", &RunResult::x_star_cluster},
};

std::string groupName(const char* key, double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%s=%.2f", key, v);
  return b;
}

// A run whose deposit can be measured: it kept its final snapshot and its summary gives the grain
// diameter (the profile's bin width).
bool hasDeposit(const RunResult& r) { return !r.final_grains.empty() && r.d_m > 0; }

// Each such run's deposit flank angle (flank_angle.hpp), from its final snapshot.
void addFlankAngles(std::vector<RunResult>* runs) {
  for (RunResult& r : *runs)
    if (hasDeposit(r)) {
      const FlankAngles f = flankAngles(readGrainCentres(r.final_grains), r.d_m);
      r.flank_deg = f.mean_deg();
      r.flank_left_deg = f.left_deg;
      r.flank_right_deg = f.right_deg;
    }
}

// flank_angles.csv (one row per run with an angle) and, per column, the mean over its packings.
void writeFlankAngles(const std::vector<RunResult>& runs, const std::string& out_dir) {
  std::vector<const RunResult*> with;
  for (const RunResult& r : runs)
    if (hasDeposit(r)) with.push_back(&r);
  if (with.empty()) return;
  gc::CsvWriter w(out_dir + "/flank_angles.csv",
                  {"run", "shape", "a", "mu", "g_over_g0", "flank_left_deg", "flank_right_deg", "flank_deg"});
  for (const RunResult* r : with) {
    w << r->run << r->shape << r->a << r->mu << r->g_over_g0;
    for (double v : {r->flank_left_deg, r->flank_right_deg, r->flank_deg})
      if (std::isfinite(v)) w << v; else w.empty();
    w.endRow();
  }
  w.commit();
  std::printf("\nflank angles of the deposits (flank_angles.csv; the mean of both sides, over a column's packings):\n");
  for (const ColumnMean& m : columnMeans(with, &RunResult::flank_deg))
    std::printf("  %-24s %-12s a = %5.2f   %5.1f +- %.1f deg (%d run%s)\n", m.column.c_str(), m.shape.c_str(), m.a,
                m.y, m.se, m.n, m.n == 1 ? "" : "s");
}

// A group of runs fitted together; mu and g are set for a group that holds one of each.
struct Group {
  std::vector<const RunResult*> members;
  double mu = std::nan(""), g_over_g0 = std::nan("");
};

// Group name -> runs in it: all, each mu, each g, each shape, and, when both mu and g vary, each
// (mu, g) cell of the grid ("mu=0.70 g=0.10"), whose power laws give beta(mu) at each g.
std::map<std::string, Group> groups(const std::vector<RunResult>& runs) {
  std::set<double> mus, gs;
  for (const RunResult& r : runs) mus.insert(r.mu), gs.insert(r.g_over_g0);
  const bool cells = mus.size() > 1 && gs.size() > 1;
  std::map<std::string, Group> g;
  for (const RunResult& r : runs) {
    g["all"].members.push_back(&r);
    Group& m = g[groupName("mu", r.mu)];
    m.members.push_back(&r), m.mu = r.mu;
    g[groupName("g", r.g_over_g0)].members.push_back(&r);
    g["shape=" + r.shape].members.push_back(&r);
    if (cells) {
      Group& c = g[groupName("mu", r.mu) + " " + groupName("g", r.g_over_g0)];
      c.members.push_back(&r), c.mu = r.mu, c.g_over_g0 = r.g_over_g0;
    }
  }
  return g;
}


using LineMap = std::map<std::pair<std::string, std::string>, LineFit>;     // (law, "all" or "1") -> line

// The runs to fit, read and checked before the first file is written: the runs at rest (or every
// run, with --include-not-at-rest), those left out, and the published values.
struct Inputs {
  std::vector<RunResult> runs, not_at_rest;
  std::vector<PublishedLaw> published;
  std::vector<PublishedLine> published_lines;
};

Inputs readInputs(const std::vector<std::string>& files, const std::string& reference_dir, bool include_not_at_rest) {
  Inputs in;
  in.runs = readSummaries(files);
  // A run stopped at max_tau before its deposit came to rest has no final deposit: its numbers
  // are of a flow still going, and are left out of every fit unless asked for.
  if (!include_not_at_rest) {
    const auto moving = std::stable_partition(in.runs.begin(), in.runs.end(), [](const RunResult& r) { return r.at_rest; });
    in.not_at_rest.assign(moving, in.runs.end());
    in.runs.erase(moving, in.runs.end());
  }
  addFlankAngles(&in.runs);
  in.published = readPublishedScaling(reference_dir + "/published_scaling.csv");
  in.published_lines = readPublishedLines(reference_dir + "/published_linear_laws.csv");
  std::printf("%zu runs from %zu summary file(s)\n", in.runs.size() + in.not_at_rest.size(), files.size());
  if (!in.not_at_rest.empty()) {
    std::printf("left out of the fits: %zu run%s not at rest (stopped at max_tau; --include-not-at-rest keeps them):",
                in.not_at_rest.size(), in.not_at_rest.size() == 1 ? "" : "s");
    for (const RunResult& r : in.not_at_rest)
      std::printf(" %s", r.run.empty() ? (r.source + ", line " + std::to_string(r.line)).c_str() : r.run.c_str());
    std::printf("\n");
  }
  // The same run listed twice (a summary given twice, or a study summary and its runs' own)
  // counts twice in every fit and shrinks the standard errors.
  std::unordered_set<std::string> seen;
  int duplicated = 0;
  for (const RunResult& r : in.runs) {
    // The run's name, grain kind and the raw bits of its numbers.
    std::string key = r.run + '|' + r.shape + '|';
    for (double v : {r.a, r.mu, r.g_over_g0, r.h_inf_over_h0, r.x_star})
      key.append(reinterpret_cast<const char*>(&v), sizeof v);
    if (!seen.insert(key).second) ++duplicated;
  }
  if (duplicated > 0)
    std::fprintf(stderr, "warning: %d rows repeat another row exactly (the same run listed twice?); they weigh "
                         "twice in the fits and shrink the standard errors\n", duplicated);
  return in;
}

// points.csv: every run fitted, with every quantity that is fitted and drawn against a (an empty
// field where the summary has no such column), so that each plot has its points.
void writePoints(const std::vector<RunResult>& runs, const std::string& out_dir) {
  std::vector<std::string> header = {"run", "shape", "a", "mu", "g_over_g0", "at_rest"};
  for (const Quantity& q : kQuantities) header.push_back(q.name);
  gc::CsvWriter points(out_dir + "/points.csv", header);
  for (const RunResult& r : runs) {
    points << r.run << r.shape << r.a << r.mu << r.g_over_g0 << (r.at_rest ? 1 : 0);
    for (const Quantity& q : kQuantities) {
      if (std::isnan(r.*q.field)) points.empty(); else points << r.*q.field;
    }
    points.endRow();
  }
  points.commit();
}

// column_means.csv: each quantity's mean and scatter over the packings of each column.
void writeColumnMeans(const std::vector<RunResult>& runs, const std::string& out_dir) {
  std::printf("several packings per column: power laws through the columns' means, weighted by the scatter "
              "between packings (column_means.csv)\n");
  gc::CsvWriter cm(out_dir + "/column_means.csv", {"quantity", "source", "column", "shape", "mu", "g_over_g0",
                                                   "packings", "a", "mean", "sd", "se"});
  std::vector<const RunResult*> every;
  for (const RunResult& r : runs) every.push_back(&r);
  for (const Quantity& q : kQuantities)
    for (const ColumnMean& m : columnMeans(every, q.field)) {
      cm << q.name << m.source << m.column << m.shape << m.mu << m.g_over_g0 << m.n << m.a << m.y << m.sd << m.se;
      cm.endRow();
    }
  cm.commit();
}

// The power law of one quantity over a group's runs (group_fit.hpp).
std::optional<GroupFit> fitQuantity(const std::vector<const RunResult*>& members, const Quantity& q, bool averaged,
                                    double a_min, double a_max, const std::string& what) {
  return fitGroup(members, q.field, averaged, a_min, a_max, what);
}

using FitMap = std::map<std::pair<std::string, std::string>, GroupFit>;  // (quantity, group) -> law

// fits.csv: the power law of every quantity in every group (fitQuantity).
FitMap fitPowerLaws(const std::map<std::string, Group>& by_group, bool averaged, double a_min, double a_max,
                    const std::string& out_dir) {
  gc::CsvWriter fits(out_dir + "/fits.csv", {"quantity", "group", "n", "runs", "a_min", "a_max", "beta", "beta_se",
                                             "beta_lo95", "beta_hi95", "lambda", "lambda_se", "lambda_lo95",
                                             "lambda_hi95", "errors"});
  FitMap fitted;
  std::printf("\npower laws y = lambda a^beta (95%% intervals), a in [%g, %g]:\n", a_min, a_max);
  for (const Quantity& q : kQuantities)
    for (const auto& [group, grouped] : by_group) {
      try {
        const auto fit = fitQuantity(grouped.members, q, averaged, a_min, a_max, q.name + " [" + group + "]");
        if (!fit) continue;  // a column none of the summaries has
        const PowerLawFit& f = fit->law;
        fitted[{q.name, group}] = *fit;
        fits << q.name << group << f.n << fit->runs << f.a_min << f.a_max << f.beta << f.beta_se << f.beta_lo
             << f.beta_hi << f.lambda << f.lambda_se << f.lambda_lo << f.lambda_hi << fit->errors;
        fits.endRow();
        std::printf("  %-23s %-14s n=%3d  beta = %+.3f +- %.3f [%+.3f, %+.3f]  lambda = %.3f [%.3f, %.3f]\n",
                    q.name.c_str(), group.c_str(), f.n, f.beta, f.beta_se, f.beta_lo, f.beta_hi, f.lambda,
                    f.lambda_lo, f.lambda_hi);
      } catch (const FitError& e) {
        if (group == "all") std::printf("  %s\n", e.what());
      }
    }
  fits.commit();
  return fitted;
}

// regimes.csv: h_inf/h0 and x* over all runs, each as two regimes or one power law (regime_fit.hpp).
void fitRegimes(const std::vector<RunResult>& runs, const std::string& out_dir) {
  gc::CsvWriter regimes(out_dir + "/regimes.csv", {"quantity", "group", "break_a", "break_a_se", "n_lower",
                                                   "n_upper", "lower_coefficient", "beta", "beta_se", "lambda",
                                                   "single_law_beta", "single_law_beta_se", "delta_aicc", "break", "points"});
  std::printf("\ntwo regimes (all runs):\n");
  for (const auto& [name, kind] : std::vector<std::pair<std::string, LowerRegime>>{
           {"h_inf_over_h0", LowerRegime::Unity}, {"x_star", LowerRegime::Linear}}) {
    const Quantity& q = *std::find_if(kQuantities.begin(), kQuantities.end(), [&](const Quantity& x) { return x.name == name; });
    // Runs that share a packing enter as one point per packing, as in the power laws: a column
    // effect shared over mu and g would otherwise "break" a single power law in a third of the
    // studies shaped like the thesis's (tests/analysis/shared_packings_test.cpp).
    std::vector<const RunResult*> every;
    for (const RunResult& r : runs) every.push_back(&r);
    const PackingPoints p = pointsPerPacking(every, q.field);
    std::vector<double> a, y;
    if (p.shared) {
      a = p.a, y = p.y;
    } else {
      for (const RunResult& r : runs) a.push_back(r.a), y.push_back(r.*q.field);
    }
    try {
      const RegimeFit f = fitTwoRegimes(a, y, kind, name);
      regimes << name << "all" << f.break_a << f.break_a_se << f.n_lower << f.n_upper << f.lower_coefficient
              << f.beta << f.beta_se << f.lambda << f.single_beta << f.single_beta_se << f.delta_aicc
              << (f.break_supported ? "yes" : "no") << (p.shared ? "packing means" : "runs");
      regimes.endRow();
      if (f.break_supported)
        std::printf("  %-23s break at a = %.2f +- %.2f (%d below, %d above); above: beta = %+.3f +- %.3f "
                    "(AICc %.1f below one power law)\n",
                    name.c_str(), f.break_a, f.break_a_se, f.n_lower, f.n_upper, f.beta, f.beta_se, f.delta_aicc);
      else
        std::printf("  %-23s no break: one power law (exponent %+.3f +- %.3f) does as well (AICc of two regimes "
                    "lower by %.1f, not more than %.0f)\n",
                    name.c_str(), f.single_beta, f.single_beta_se, f.delta_aicc, gc::analysis::kBreakDeltaAicc);
    } catch (const FitError& e) {
      std::printf("  %s\n", e.what());
    }
  }
  regimes.commit();
}

// beta(mu) and lambda(mu), over every g and at g0, and at each g of a grid.
struct LinesOfMu {
  std::vector<PowerLawAtMu> at_mu;  // the power law of h_inf/h0 at each mu (and each (mu, g) cell)
  std::vector<LawsOfMu> laws;
  LineMap lines;
  bool cells = false;      // the study is a grid of (mu, g) cells
  bool all_at_g0 = false;  // every run is at g0: its every-g lines are its g0 lines
};

// beta(mu) and log10 lambda(mu) from the per-mu fits of h_inf/h0 (gravity article Eqs. 10-11),
// and at each g from the fits of the grid's (mu, g) cells: laws_at_mu.csv, linear_laws.csv and
// laws_of_mu_per_g.csv.
LinesOfMu fitLinesOfMu(const std::vector<RunResult>& runs, const std::map<std::string, Group>& by_group,
                       const FitMap& fitted, const std::string& out_dir) {
  LinesOfMu m;
  for (const auto& [name, grouped] : by_group) {
    const auto it = fitted.find({"h_inf_over_h0", name});
    if (std::isnan(grouped.mu) || it == fitted.end()) continue;
    const PowerLawFit& f = it->second.law;
    m.at_mu.push_back({grouped.mu, grouped.g_over_g0, it->second.runs, f.beta, f.beta_se, f.lambda});
  }
  m.laws = lawsOfMu(m.at_mu);
  m.cells = std::any_of(m.at_mu.begin(), m.at_mu.end(), [](const PowerLawAtMu& l) { return !std::isnan(l.g_over_g0); });
  if (!m.laws.empty()) {
    // The points the lines go through: the power law of each mu over every g ("all") and of each cell.
    gc::CsvWriter w(out_dir + "/laws_at_mu.csv", {"mu", "g_over_g0", "runs", "beta", "beta_se", "lambda", "log10_lambda"});
    for (const PowerLawAtMu& l : m.at_mu) {
      w << l.mu;
      if (std::isnan(l.g_over_g0)) w << "all"; else w << l.g_over_g0;
      w << l.runs << l.beta << l.beta_se << l.lambda << std::log10(l.lambda);
      w.endRow();
    }
    w.commit();
  }
  // The lines over every g (the per-mu laws of all the runs), and at g0 alone: the subset the
  // gravity article fits them on (its section 4.1, "Reference case: g = g0"). A study whose runs
  // are all at g0 has no cells, and its every-g lines are the g0 lines.
  m.all_at_g0 = std::all_of(runs.begin(), runs.end(), [](const RunResult& r) { return r.g_over_g0 == 1.0; });
  const LawsOfMu* every_g = nullptr;
  const LawsOfMu* at_g0 = nullptr;
  for (const LawsOfMu& l : m.laws) {
    if (std::isnan(l.g_over_g0)) every_g = &l;
    if (l.g_over_g0 == 1.0) at_g0 = &l;
  }
  if (!at_g0 && m.all_at_g0) at_g0 = every_g;
  gc::CsvWriter lines(out_dir + "/linear_laws.csv", {"law", "g_over_g0", "n", "slope", "slope_se", "intercept", "intercept_se"});
  auto addLines = [&](const LawsOfMu& l, const std::string& g) {
    // ln lambda is log10 lambda times ln 10: the same fit in the other logarithm.
    LineFit ln = l.log10_lambda;
    for (double* v : {&ln.slope, &ln.slope_se, &ln.intercept, &ln.intercept_se}) *v *= std::log(10.0);
    for (const auto& [law, f] : {std::pair{"beta_of_mu", l.beta}, std::pair{"log10_lambda_of_mu", l.log10_lambda},
                                 std::pair{"ln_lambda_of_mu", ln}}) {
      m.lines[{law, g}] = f;
      lines << law << g << f.n << f.slope << f.slope_se << f.intercept << f.intercept_se;
      lines.endRow();
    }
  };
  if (every_g) addLines(*every_g, m.all_at_g0 ? "1" : "all");
  if (at_g0 && at_g0 != every_g) addLines(*at_g0, "1");
  if (!every_g) {
    const auto mus = std::count_if(m.at_mu.begin(), m.at_mu.end(), [](const PowerLawAtMu& l) { return std::isnan(l.g_over_g0); });
    std::printf("\nbeta(mu), lambda(mu): %td values of mu; need 3 or more\n", mus);
  }
  lines.commit();
  if (std::any_of(m.laws.begin(), m.laws.end(), [](const LawsOfMu& l) { return !std::isnan(l.g_over_g0); })) {
    gc::CsvWriter per_g(out_dir + "/laws_of_mu_per_g.csv", {"g_over_g0", "runs", "law", "n", "slope", "slope_se",
                                                           "intercept", "intercept_se"});
    std::printf("\nbeta(mu) and log10 lambda(mu) at each g (laws_of_mu_per_g.csv), through the (mu, g) cells' power laws:\n");
    for (const LawsOfMu& l : m.laws) {
      if (std::isnan(l.g_over_g0)) continue;
      for (const auto& [law, f] : {std::pair{"beta_of_mu", l.beta}, std::pair{"log10_lambda_of_mu", l.log10_lambda}}) {
        per_g << l.g_over_g0 << l.runs << law << f.n << f.slope << f.slope_se << f.intercept << f.intercept_se;
        per_g.endRow();
      }
      std::printf("  g/g0 = %-5g %3d runs, %2d mu: beta = %+.3f (+- %.3f) mu %+.3f (+- %.3f); log10 lambda = %+.3f (+- %.3f) mu %+.3f (+- %.3f)\n",
                  l.g_over_g0, l.runs, l.mus, l.beta.slope, l.beta.slope_se, l.beta.intercept, l.beta.intercept_se,
                  l.log10_lambda.slope, l.log10_lambda.slope_se, l.log10_lambda.intercept, l.log10_lambda.intercept_se);
    }
    per_g.commit();
  }
  return m;
}

// A published range of a is read to the precision it is printed: Table 4.1's nominal a = 1.5
// column is a = 1.465 at 5000 lattice grains and 1.501 at 2000, so a column within 2.5% of a bound
// is inside it.
constexpr double kPrintedRangeTolerance = 0.025;

// The verdict of one comparison: Student's t with the degrees of freedom of our fit (the
// published fits' are not printed); where the source prints no error the difference is measured
// against ours alone, and a large one is a tension, not a disagreement.
struct Verdict {
  double sigma = 0, t = 0, p = 1;
  std::string words;
};

Verdict verdictOf(double diff, double our_se, double published_se, int dof) {
  Verdict v;
  v.sigma = std::sqrt(our_se * our_se + published_se * published_se);
  v.t = v.sigma > 0 ? diff / v.sigma : 0.0;
  v.p = dof > 0 && v.sigma > 0 ? twoSidedP(v.t, dof) : 1.0;
  const bool apart = v.p < 0.05;
  if (published_se > 0)
    v.words = apart ? "disagrees at p = 0.05" : "consistent at p = 0.05";
  else
    v.words = apart ? "tension at p = 0.05 (no published error)" : "within our error (no published error)";
  return v;
}

// comparison.csv: our fits beside the published values of data/reference/, each power law refitted
// on the source's own range of a and subset (its group), with the degrees of freedom, the p-value
// and the verdict.
void writeComparison(const Inputs& in, const std::map<std::string, Group>& by_group, bool averaged, double a_min,
                     double a_max, const LinesOfMu& m, const FitMap& fitted, const std::string& out_dir) {
  gc::CsvWriter cmp(out_dir + "/comparison.csv", {"quantity", "group", "source", "a_min", "a_max", "n", "runs", "dof",
                                                  "published_beta", "published_beta_se", "our_beta", "our_beta_se",
                                                  "difference", "difference_in_sigma", "p_value", "verdict",
                                                  "published_lambda", "our_lambda", "our_lambda_se", "note"});
  std::printf("\nbeside the published values (each on its own range of a; difference in units of the combined "
              "standard error, Student's t):\n");
  const std::map<std::string, Quantity> quantity_of = [] {
    std::map<std::string, Quantity> m;
    for (const Quantity& q : kQuantities) m.emplace(q.name, q);
    return m;
  }();
  for (const PublishedLaw& p : in.published) {
    const auto group = by_group.find(p.group);
    const auto quantity = quantity_of.find(p.quantity);
    if (group == by_group.end() || quantity == quantity_of.end()) continue;
    const double lo = std::max(a_min, p.a_min > 0 ? p.a_min * (1 - kPrintedRangeTolerance) : 0.0);
    const double hi = std::min(a_max, p.a_max > 0 ? p.a_max * (1 + kPrintedRangeTolerance) : 1e300);
    std::optional<GroupFit> fit;
    try {
      fit = fitQuantity(group->second.members, quantity->second, averaged, lo, hi, p.quantity + " [" + p.group + "]");
    } catch (const FitError& e) {
      std::printf("  %-23s %-13s %s: not compared (%s)\n", p.quantity.c_str(), p.group.c_str(), p.source.c_str(),
                  e.what());
      continue;
    }
    if (!fit) continue;
    const PowerLawFit& f = fit->law;
    const double diff = f.beta - p.beta;
    const Verdict v = verdictOf(diff, f.beta_se, p.beta_se, f.n - 2);
    char range[96];
    if (p.a_max > 0)
      std::snprintf(range, sizeof range, "the source's range a in [%g, %g]", p.a_min, p.a_max);
    else
      std::snprintf(range, sizeof range, "the source's range a >= %g", p.a_min);
    cmp << p.quantity << p.group << p.source << f.a_min << f.a_max << f.n << fit->runs << f.n - 2 << p.beta
        << p.beta_se << f.beta << f.beta_se << diff << v.t << v.p << v.words;
    // The prefactor beside the source's where it prints one (thesis Table 2.2's 2.2 and 1.9).
    if (p.lambda > 0) cmp << p.lambda; else cmp.empty();
    cmp << f.lambda << f.lambda_se << (p.subset + "; " + range + "; errors: " + fit->errors + "; " + p.note);
    cmp.endRow();
    std::printf("  %-23s %-13s a %5.2f-%5.2f n=%2d ours %+.3f +- %.3f   %-40s %+.3f%s   diff %+.3f = %+.1f sigma, "
                "p = %.2g: %s\n",
                p.quantity.c_str(), p.group.c_str(), f.a_min, f.a_max, f.n, f.beta, f.beta_se, p.source.c_str(),
                p.beta, p.beta_se > 0 ? (" +- " + std::to_string(p.beta_se).substr(0, 4)).c_str() : "        ", diff,
                v.t, v.p, v.words.c_str());
  }
  // The published lines on the seed's subset (g0), with the every-g lines as extra rows; and the
  // prefactor lambda itself at the study's smallest and largest mu, from the power law of that mu
  // at g0, beside each reading of the printed lambda(mu). A line through k values of mu has k - 2
  // degrees of freedom.
  for (const PublishedLine& p : in.published_lines) {
    const std::string reading = p.preferred ? "" : "the other reading; ";
    for (const std::string g : {"1", "all"}) {
      auto it = m.lines.find({p.law, g});
      if (it == m.lines.end()) continue;
      const LineFit& l = it->second;
      const std::string subset = g == "1" ? "g=1.00" : "all";
      const std::string note = reading + (g == "1" ? "slope at g0, the seed's subset" : "extra row: slope over every g") +
                               "; through " + std::to_string(l.n) + " per-mu power laws";
      const Verdict v = verdictOf(l.slope - p.slope, l.slope_se, 0.0, l.n - 2);
      std::printf("  %-20s %-7s ours %.3f (+- %.3f) mu %+.3f (+- %.3f)   %s: %.2f mu %+.2f%s; p = %.2g: %s\n",
                  p.law.c_str(), subset.c_str(), l.slope, l.slope_se, l.intercept, l.intercept_se, p.source.c_str(),
                  p.slope, p.intercept, p.preferred ? "" : " (the other reading)", v.p, v.words.c_str());
      cmp << p.law << subset << p.source;
      cmp.empty();
      cmp.empty();
      cmp << l.n << 0 << l.n - 2 << p.slope << 0.0 << l.slope << l.slope_se << l.slope - p.slope << v.t << v.p
          << v.words;
      cmp.empty();
      cmp.empty();
      cmp.empty();
      cmp << note;
      cmp.endRow();
    }
    if (p.law == "beta_of_mu") continue;
    const bool ln = p.law == "ln_lambda_of_mu";
    std::set<double> mus;
    for (const RunResult& r : in.runs)
      if (r.g_over_g0 == 1.0) mus.insert(r.mu);
    if (mus.empty()) continue;
    for (const double mu : {*mus.begin(), *mus.rbegin()}) {
      const std::string cell = groupName("mu", mu) + (m.all_at_g0 ? "" : " " + groupName("g", 1.0));
      const auto it = fitted.find({"h_inf_over_h0", cell});
      if (it == fitted.end()) continue;
      const double published_lambda = ln ? std::exp(p.slope * mu + p.intercept) : std::pow(10.0, p.slope * mu + p.intercept);
      const PowerLawFit& f = it->second.law;
      const double diff = f.lambda - published_lambda;
      const Verdict v = verdictOf(diff, f.lambda_se, 0.0, f.n - 2);
      std::printf("  lambda at mu = %.2f, g0: ours %.3f +- %.3f, %s reading %.3f: %+.1f sigma, p = %.2g: %s\n", mu,
                  f.lambda, f.lambda_se, ln ? "ln" : "log10", published_lambda, v.t, v.p, v.words.c_str());
      cmp << "lambda" << cell << p.source + " (" + (ln ? "ln" : "log10") + " reading of lambda(mu))" << f.a_min
          << f.a_max << f.n << it->second.runs << f.n - 2 << published_lambda << 0.0 << f.lambda << f.lambda_se << diff << v.t
          << v.p << v.words;
      cmp.empty();
      cmp.empty();
      cmp.empty();
      cmp << reading + "the prefactor of h_inf/h0 = lambda a^beta at one mu, g0";
      cmp.endRow();
    }
  }
  cmp.commit();
}

// timeseries_summary.csv: the free-fall phase, the final inertial number, its plateau
// (1 < tau < 3) and the kinetic energy's peak (PRE Figs. 3-4) of every run that has a time
// series. Returns the tau where the time-series plots end: where the slowest run's Ek* is at 1%
// of its peak (each series is read once, here).
double writeTimeSeriesSummary(const std::vector<RunResult>& runs, double tolerance, const std::string& out_dir) {
  gc::CsvWriter tss(out_dir + "/timeseries_summary.csv", {"run", "a", "mu", "g_over_g0", "tau_free_fall",
                                                          "free_fall_tolerance", "I_final", "I_median_tau1_3",
                                                          "Ek_star_max", "tau_Ek_star_max"});
  int with_series = 0;
  TimeAxisEnd time_axis_end(0.01);
  for (const RunResult& r : runs) {
    if (r.timeseries.empty()) continue;
    const TimeSeries t = readTimeSeries(r.timeseries);
    time_axis_end.add(t);
    ++with_series;
    tss << (r.run.empty() ? r.source : r.run) << r.a << r.mu << r.g_over_g0 << freeFallUntil(t, tolerance)
        << tolerance;
    // NaN (undefined, or no such column in an older run) is written as an empty field.
    const KineticPeak peak = kineticPeak(t);
    for (double v : {finalInertialNumber(t), inertialNumberBetween(t, 1.0, 3.0), peak.Ek_star, peak.tau}) {
      if (std::isfinite(v)) tss << v; else tss.empty();
    }
    tss.endRow();
  }
  tss.commit();
  std::printf("\n%d runs with time series: free fall and final I in %s/timeseries_summary.csv\n", with_series,
              out_dir.c_str());
  return time_axis_end.tau();
}

// The PNG plots: each quantity against a with its fit (and the published law), h_inf/h0 against
// g, beta(mu), and the time series up to `end_tau`.
void drawPlots(const Inputs& in, const FitMap& fitted, const LinesOfMu& m, double end_tau, const std::string& out_dir) {
  if (in.runs.empty()) {
    std::fprintf(stderr, "no pictures: no run to draw\n");
    return;
  }
  const StudyAxes axes = studyAxesAgainstA(in.runs);
  std::string skipped;
  for (const Quantity& q : kQuantities) {
    const auto it = fitted.find({q.name, "all"});
    if (it == fitted.end()) {  // no power law: fewer than 3 points, or a quantity no summary has
      skipped += (skipped.empty() ? "" : ", ") + q.name;
      continue;
    }
    ScalingLines lines;
    lines.lambda = it->second.law.lambda;
    lines.beta = it->second.law.beta;
    for (double v : axes.colour_values) {
      const auto of = fitted.find({q.name, groupName(axes.colour_column == "mu" ? "mu" : "g", v)});
      lines.of_colour_lambda.push_back(of == fitted.end() ? 0.0 : of->second.law.lambda);
      lines.of_colour_beta.push_back(of == fitted.end() ? 0.0 : of->second.law.beta);
    }
    for (const std::string& shape : axes.shapes) {
      const auto of = fitted.find({q.name, "shape=" + shape});
      lines.of_shape.push_back({shape, of == fitted.end() ? 0.0 : of->second.law.lambda,
                                of == fitted.end() ? 0.0 : of->second.law.beta});
    }
    for (const PublishedLaw& p : in.published)
      if (p.quantity == q.name && p.group == "all" && p.lambda > 0) {
        lines.published_lambda = p.lambda;
        lines.published_beta = p.beta;
        lines.published_source = p.source;
        break;
      }
    plotScaling(out_dir + "/" + q.name + ".png", out_dir + "/points.csv", q.name, q.label, axes, lines);
  }
  if (!skipped.empty())
    std::fprintf(stderr, "not drawn against a (no power law through fewer than 3 points, or no such column): %s\n",
                 skipped.c_str());
  {
    // The article's law at the study's mu (Eqs. 9-11, lambda read as ln: published_linear_laws.csv),
    // drawn when the study holds one mu.
    LawAtMu law;
    const PublishedLine *beta = nullptr, *ln_lambda = nullptr;
    for (const PublishedLine& p : in.published_lines) {
      if (p.law == "beta_of_mu") beta = &p;
      if (p.law == "ln_lambda_of_mu" && p.preferred) ln_lambda = &p;
    }
    const double mu = in.runs.front().mu;
    const bool one_mu = std::all_of(in.runs.begin(), in.runs.end(),
                                    [&](const RunResult& r) { return std::fabs(r.mu - mu) <= 1e-9 * mu; });
    if (beta && ln_lambda && one_mu)
      law = {std::exp(ln_lambda->slope * mu + ln_lambda->intercept), beta->slope * mu + beta->intercept,
             "article Eqs. 9-11"};
    plotHeightAgainstGravity(out_dir + "/height_vs_gravity.png", out_dir + "/points.csv", in.runs, law);
  }
  if (!m.laws.empty()) {
    LineInMu fit, published;
    if (const auto it = m.lines.find({"beta_of_mu", m.all_at_g0 ? "1" : "all"}); it != m.lines.end())
      fit = {it->second.slope, it->second.intercept, m.cells ? "fit over every g" : "fit"};
    for (const PublishedLine& p : in.published_lines)
      if (p.law == "beta_of_mu") published = {p.slope, p.intercept, p.source};
    plotBetaOfMu(out_dir + "/beta_of_mu.png", out_dir + "/laws_at_mu.csv", m.cells, fit, published);
  }
  plotTimeSeries(out_dir + "/energy.png", in.runs, {"Ep_star", "Ek_star", "Edis_star"},
                 "Ep*, Ek*, Edis* (of the initial total)", false, false, end_tau);
  plotTimeSeries(out_dir + "/inertial_number.png", in.runs, {"I"}, "I (gravity article Eq. 7)", true, false, end_tau);
  plotTimeSeries(out_dir + "/dh_star.png", in.runs, {"dh_star"}, "dh* = 1 - h*", true, true, end_tau);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Scaling laws of granular column collapses, from the summary CSVs of collapse runs."};
  std::vector<std::string> files;
  // The published values of the source tree this was built from, or of the installed copy.
  std::string out_dir, reference_dir = std::string(GC_SOURCE_DIR) + "/data/reference";
  if (!std::filesystem::is_directory(reference_dir)) reference_dir = GC_INSTALLED_REFERENCE_DIR;
  double a_min = 0, a_max = 1e300, tolerance = 0.05;
  bool no_pictures = false, include_not_at_rest = false;
  app.add_option("summaries", files, "summary.csv files (collapse, gravity_study, shape_study)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder")->required();
  app.add_option("--a-min", a_min, "fit only runs with a >= this");
  app.add_option("--a-max", a_max, "fit only runs with a <= this");
  app.add_option("--reference", reference_dir, "folder of the published values")->check(CLI::ExistingDirectory);
  app.add_option("--free-fall-tolerance", tolerance, "|dh* - tau^2| allowed in the free-fall phase");
  app.add_flag("--no-pictures", no_pictures, "CSV tables only");
  app.add_flag("--include-not-at-rest", include_not_at_rest,
               "fit runs that stopped at max_tau before their deposit came to rest too (left out by default)");
  GC_PARSE(app, argc, argv);

  try {
    if (!(a_min < a_max)) {
      std::fprintf(stderr, "error: --a-min %g must be below --a-max %g\n", a_min, a_max);
      return 2;
    }
    // Everything is read and checked before the first file is written.
    const Inputs in = readInputs(files, reference_dir, include_not_at_rest);
    gc::OutputFolder folder(out_dir, "scaling", gc::FolderUse::Fresh);
    writePoints(in.runs, out_dir);
    const bool averaged = hasSeveralPackings(in.runs);
    if (averaged) writeColumnMeans(in.runs, out_dir);
    const auto by_group = groups(in.runs);
    const FitMap fitted = fitPowerLaws(by_group, averaged, a_min, a_max, out_dir);
    fitRegimes(in.runs, out_dir);
    const LinesOfMu lines_of_mu = fitLinesOfMu(in.runs, by_group, fitted, out_dir);
    writeComparison(in, by_group, averaged, a_min, a_max, lines_of_mu, fitted, out_dir);
    const double end_tau = writeTimeSeriesSummary(in.runs, tolerance, out_dir);
    writeFlankAngles(in.runs, out_dir);
    if (!no_pictures) drawPlots(in, fitted, lines_of_mu, end_tau, out_dir);
    std::printf("tables and plots in %s/\n", out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
