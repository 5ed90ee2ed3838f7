// liggghts_compare without LIGGGHTS (CI has none): the deck it writes holds the scene's numbers,
// the dump reader and the measurement read the LIGGGHTS run kept under data/liggghts/small/ (made
// by the tool from scenarios/scenes/liggghts_small.toml, data/liggghts/README.md), and that run
// agrees with this tool's own run of the same packing.
#include <gtest/gtest.h>

#include <charconv>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/families/registry.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/observers/sample_record.hpp"
#include "experiments/liggghts/code_comparison.hpp"
#include "experiments/liggghts/liggghts_deck.hpp"
#include "experiments/liggghts/liggghts_dump.hpp"
#include "experiments/liggghts/liggghts_probes.hpp"
#include "experiments/liggghts/liggghts_process.hpp"
#include "experiments/liggghts/liggghts_replay.hpp"
#include "output/number_format.hpp"
#include "scene/table_reader.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

const std::string kScene = std::string(GC_SOURCE_DIR) + "/scenarios/scenes/liggghts_small.toml";
const std::string kKept = std::string(GC_SOURCE_DIR) + "/data/liggghts/small";

ColumnScene smallScene() {
  ColumnScene s = loadColumnScene(kScene);
  s.run.progress = false;
  return s;
}

Packing keptPacking(const ColumnScene& s) { return loadPacking(kKept + "/packing.csv", s.column); }

double exactNumber(const std::string& text) {
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(LiggghtsDeck, HoldsTheScenesMaterialsWallsTimeStepAndGrains) {
  const ColumnScene scene = smallScene();
  const Packing p = keptPacking(scene);
  const std::string deck = liggghtsCollapseDeck(scene, p, {7.18e-6, 0.138, 100}, "grains.data");
  // Thesis material (Y = 4 MPa, nu = 0.5, e = 0.5, mu = 0.5) for grains and floor; the confining
  // planes frictionless and undamped.
  EXPECT_TRUE(has(deck, "youngsModulus peratomtype 4e+06 4e+06 4e+06\n")) << deck;
  EXPECT_TRUE(has(deck, "poissonsRatio peratomtype 0.5 0.5 0.5\n"));
  EXPECT_TRUE(has(deck, "coefficientRestitution peratomtypepair 3 0.5 0.5 1 0.5 0.5 1 1 1 1\n"));
  EXPECT_TRUE(has(deck, "coefficientFriction peratomtypepair 3 0.5 0.5 0 0.5 0.5 0 0 0 0\n"));
  EXPECT_TRUE(has(deck, "pair_style     gran model hertz tangential history\n"));
  EXPECT_TRUE(has(deck, "timestep       7.18e-06 "));
  EXPECT_TRUE(has(deck, "fix gravi  all gravity 9.81 vector 0.0 0.0 -1.0\n"));
  EXPECT_TRUE(has(deck, "primitive type 2 zplane 0.0\n"));
  EXPECT_TRUE(has(deck, "primitive type 3 yplane -0.00045\n"));
  EXPECT_TRUE(has(deck, "primitive type 3 yplane 0.00045\n"));
  EXPECT_FALSE(has(deck, "xplane")) << "both side walls are removed at t = 0";
  EXPECT_TRUE(has(deck, "dump           frames all custom 100 collapse.dump id x z vx vz omegay radius\n"));
  EXPECT_TRUE(has(deck, "run            19220\n")) << "0.138 s / 7.18e-6 s";
  Packing gate = p;
  gate.release = Release::Gate;
  EXPECT_TRUE(has(liggghtsCollapseDeck(scene, gate, {7.18e-6, 0.138, 100}, "grains.data"), "type 2 xplane 0.0"));

  // The data file: every grain, its diameter, the material's density, x and y as z, exactly.
  std::istringstream data(liggghtsDataFile(scene, p));
  std::string line;
  bool atoms = false;
  std::size_t n = 0;
  while (std::getline(data, line)) {
    if (line == "Atoms") {
      atoms = true;
      continue;
    }
    if (!atoms || line.empty()) continue;
    std::istringstream row(line);
    std::string id, type, d, rho, x, y, z;
    row >> id >> type >> d >> rho >> x >> y >> z;
    ASSERT_LT(n, p.grains.size());
    EXPECT_EQ(id, std::to_string(n + 1));
    EXPECT_EQ(type, "1");
    EXPECT_EQ(exactNumber(d), p.grains[n].diameter_m);
    EXPECT_EQ(exactNumber(rho), 2500.0);
    EXPECT_EQ(exactNumber(x), p.grains[n].x_m);
    EXPECT_EQ(exactNumber(y), 0.0);
    EXPECT_EQ(exactNumber(z), p.grains[n].y_m);
    ++n;
  }
  EXPECT_EQ(n, p.grains.size());
}

TEST(LiggghtsDeck, RefusesWhatLiggghtsWouldRunDifferentlyNamingTheKey) {
  auto message = [](const ColumnScene& s) {
    try {
      checkLiggghtsCanRun(s);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ColumnScene s = test::smallColumnScene(100, 2);
  s.engine.file = "column.toml";
  EXPECT_EQ(message(s), "");
  ColumnScene capsule = s;
  capsule.column.grain = capsuleKind(3);
  test::expectMentions(message(capsule), {"column.toml", "[column] grain", "capsule3"});
  ColumnScene disk = s;
  disk.engine.world.mass_model = MassModel::Disk;
  test::expectMentions(message(disk), {"column.toml", "[simulation] mass_model"});
  ColumnScene rolling = s;
  rolling.engine.world.contact.rolling = RollingLaw::ElasticPlastic;
  test::expectMentions(message(rolling), {"column.toml", "[contact] rolling"});
  ColumnScene clamped = s;
  clamped.engine.world.contact.clamp_normal_force = true;
  test::expectMentions(message(clamped), {"column.toml", "[contact] clamp_normal_force"});
}

TEST(LiggghtsDump, ReadsTheKeptRunFrameByFrameInThisToolsPlane) {
  const ColumnScene scene = smallScene();
  const Packing p = keptPacking(scene);
  const std::vector<LiggghtsFrame> frames = readLiggghtsDump(kKept + "/collapse.dump");
  ASSERT_GE(frames.size(), 20u);
  EXPECT_EQ(frames.front().step, 0);
  for (std::size_t k = 1; k < frames.size(); ++k) EXPECT_GT(frames[k].step, frames[k - 1].step);
  for (const LiggghtsFrame& f : frames) ASSERT_EQ(f.size(), p.grains.size());
  // The first frame is the packing (written with 10 digits) at rest.
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    EXPECT_NEAR(frames[0].x_m[i], p.grains[i].x_m, 1e-12);
    EXPECT_NEAR(frames[0].y_m[i], p.grains[i].y_m, 1e-12);
    EXPECT_EQ(frames[0].vx_m_s[i], 0.0);
    EXPECT_EQ(frames[0].radius_m[i], 0.5 * p.grains[i].diameter_m);
  }
  // A later frame: grains fall (vz < 0 somewhere), and omega is -omegay of the file.
  const LiggghtsFrame& f = frames[5];
  double lowest_vy = 0;
  for (double v : f.vy_m_s) lowest_vy = std::min(lowest_vy, v);
  EXPECT_LT(lowest_vy, -0.05);
  std::ifstream in(kKept + "/collapse.dump");
  std::string line;
  int atoms_header = 0;
  while (std::getline(in, line) && atoms_header < 6) atoms_header += line.rfind("ITEM: ATOMS", 0) == 0;
  std::istringstream row(line);  // the first grain of frame 5
  long long id = 0;
  double x, z, vx, vz, omegay;
  row >> id >> x >> z >> vx >> vz >> omegay;
  EXPECT_EQ(f.omega_rad_s[id - 1], -omegay);
  EXPECT_EQ(f.vy_m_s[id - 1], vz);
}

TEST(LiggghtsDump, NamesTheFileAndTheLineOfABrokenFrame) {
  const std::string dir = test::tempDir();
  std::ifstream in(kKept + "/collapse.dump");
  std::string line, head, bad;
  for (int k = 0; k < 150 && std::getline(in, line); ++k) {
    head += line + "\n";
    bad += (k == 20 ? "12 0.001 zero 0 0 0 0.00045" : line) + "\n";
  }
  auto message = [](const std::string& path) {
    try {
      readLiggghtsDump(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string truncated = test::writeFile(dir + "/truncated.dump", head);
  test::expectMentions(message(truncated), {"truncated.dump", "line 150", "truncated"});
  const std::string broken = test::writeFile(dir + "/broken.dump", bad);
  test::expectMentions(message(broken), {"broken.dump", "line 21", "column z", "'zero'"});
  test::expectMentions(message(dir + "/none.dump"), {"none.dump", "cannot open"});
}

TEST(LiggghtsReplay, TheKeptRunMeasuredByThisToolsCodeAgreesWithThisToolsRun) {
  const ColumnScene scene = smallScene();
  const Packing p = keptPacking(scene);
  const std::string dir = test::tempDir();
  SampleRecord ours;
  const CollapseSummary s = runCollapse(scene, p, dir, "test", {&ours});
  // The kept deck ran at this tool's default dt for this column: if the default changes, the kept
  // run must be made again (data/liggghts/README.md).
  const std::string deck = test::readFile(kKept + "/in.collapse");
  EXPECT_TRUE(has(deck, "timestep       " + shortestNumber(s.dt_s) + " ")) << "dt = " << s.dt_s;

  const LiggghtsMeasurement m = measureLiggghtsFrames(scene, p, s.time_step, readLiggghtsDump(kKept + "/collapse.dump"));
  ASSERT_GE(m.samples.size(), 20u);
  // The same state at t = 0, measured the same way.
  EXPECT_NEAR(m.samples[0].h_m, ours.samples[0].h_m, 1e-12);  // the dump holds 10 digits
  EXPECT_NEAR(m.samples[0].Ep_star, ours.samples[0].Ep_star, 1e-9);
  EXPECT_EQ(m.samples[0].deposit_grains, 100);
  // The same physics: over tau = 0 ... 3, measured 0.043 for h* and 0.014 for Ep* (the two codes'
  // summation orders part the grains' paths, as two thread counts do not here); bounds twice that.
  const CurveGap gap = largestCurveGap({"this_tool", ours.samples, s}, {"liggghts", m.samples, m.summary}, p.height_m(),
                                       p.half_width_m);
  EXPECT_LT(gap.h_star, 0.09);
  double dEp = 0;
  for (const CollapseSample& q : m.samples)
    for (std::size_t k = 0; k + 1 < ours.samples.size(); ++k)
      if (ours.samples[k].t_s <= q.t_s && q.t_s < ours.samples[k + 1].t_s) {
        const double w = (q.t_s - ours.samples[k].t_s) / (ours.samples[k + 1].t_s - ours.samples[k].t_s);
        dEp = std::max(dEp, std::fabs(q.Ep_star - ((1 - w) * ours.samples[k].Ep_star + w * ours.samples[k + 1].Ep_star)));
      }
  EXPECT_LT(dEp, 0.03);
  EXPECT_GT(m.samples.back().tau, 2.9);
  EXPECT_LT(m.samples.back().Ep_star, 0.6) << "the column fell";

  const std::optional<LiggghtsLoopTime> t = readLiggghtsLoopTime(kKept + "/log.collapse");
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->atoms, 100);
  EXPECT_EQ(t->procs, 1);
  // The last frame is the last multiple of the dump interval within the run.
  const long long every = readLiggghtsDump(kKept + "/collapse.dump")[1].step;
  EXPECT_GE(t->steps, m.summary.steps);
  EXPECT_LT(t->steps - m.summary.steps, every);
}

// The first `frames` frames of the kept dump, as an interrupted LIGGGHTS leaves its dump.
std::string keptDumpCutAfter(int frames) {
  std::istringstream in(test::readFile(kKept + "/collapse.dump"));
  std::string out, line;
  int seen = 0;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIMESTEP" && ++seen > frames) break;
    out += line + "\n";
  }
  return out;
}

TEST(LiggghtsDump, AnInterruptedRunIsToldFromAFinishedOneByItsLastFrame) {
  // The kept deck runs 19255 steps with a frame every 642: its last frame is at 18618.
  const std::string deck = test::readFile(kKept + "/in.collapse");
  ASSERT_TRUE(has(deck, "run            19255\n"));
  ASSERT_TRUE(has(deck, "custom 642 collapse.dump"));
  const LiggghtsRunSpec spec{1e-6, 19255 * 1e-6, 642};
  EXPECT_EQ(spec.steps(), 19255);
  const std::vector<LiggghtsFrame> kept = readLiggghtsDump(kKept + "/collapse.dump");
  EXPECT_EQ(kept.back().step, 18618);
  EXPECT_TRUE(spec.finishedAt(kept.back().step));
  // One frame fewer (LIGGGHTS stopped by a signal between two frames) is not finished.
  const std::string cut = test::writeFile(test::tempDir() + "/collapse.dump", keptDumpCutAfter(29));
  EXPECT_EQ(readLiggghtsDump(cut).back().step, 17976);
  EXPECT_FALSE(spec.finishedAt(readLiggghtsDump(cut).back().step));
}

TEST(LiggghtsCompare, AnInterruptedLiggghtsRunInTheFolderIsNotMeasuredAsIfItHadFinished) {
  // A LIGGGHTS stopped by SIGTERM logs "Loop time ... for <every planned step>" beside a dump that
  // ends early; such a run of the same deck must be run again, not measured.
  const std::string dir = test::tempDir();
  const std::vector<std::string> args = {kScene, "--out", dir + "/cmp", "--packing", kKept + "/packing.csv",
                                         "--liggghts", "no-such-liggghts", "--quiet"};
  const test::ProgramResult first = test::runProgram("scenarios/liggghts_compare", args, 120, dir + "/log1.txt");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string deck = test::readFile(dir + "/cmp/liggghts/in.collapse");
  const std::size_t at = deck.find("\nrun ");
  ASSERT_NE(at, std::string::npos);
  const long long steps = std::stoll(deck.substr(at + 5));
  test::writeFile(dir + "/cmp/liggghts/collapse.dump", keptDumpCutAfter(1));  // the frame at step 0 only
  test::writeFile(dir + "/cmp/liggghts/log.collapse", "Loop time of 1.5 on 1 procs for " + std::to_string(steps) +
                                                         " steps with 100 atoms\n");
  const test::ProgramResult again = test::runProgram("scenarios/liggghts_compare", args, 120, dir + "/log2.txt");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(has(again.output, "measuring the LIGGGHTS run already")) << again.output;
  test::expectMentions(again.output, {"is not installed"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/cmp/comparison_summary.csv"));
}

TEST(LiggghtsCompare, StoppedBySigtermItStopsTheLiggghtsItStarted) {
  // A stand-in for LIGGGHTS that records its pid in the folder it runs in and sleeps a minute.
  const std::string dir = test::tempDir();
  const std::string fake = test::writeFile(dir + "/fake_liggghts", "#!/bin/sh\necho $$ > fake.pid\nexec sleep 60\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  const test::ProgramResult r = test::runProgram(
      "scenarios/liggghts_compare", {kScene, "--out", dir + "/cmp", "--packing", kKept + "/packing.csv", "--liggghts", fake, "--quiet"},
      10, dir + "/log.txt", SIGTERM);
  const std::string pid_text = test::readFile(dir + "/cmp/liggghts/fake.pid");
  ASSERT_FALSE(pid_text.empty()) << "the stand-in had not started within 10 s: " << r.output;
  const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
  // It was stopped with its parent (not left running for its minute).
  bool running = ::kill(pid, 0) == 0;
  if (running) ::kill(pid, SIGKILL);
  EXPECT_FALSE(running) << "the LIGGGHTS stand-in " << pid << " outlived liggghts_compare";
}

TEST(LiggghtsCompare, WithoutLiggghtsWritesTheDeckAndSaysHowToRunIt) {
  const std::string dir = test::tempDir();
  const test::ProgramResult r = test::runProgram(
      "scenarios/liggghts_compare",
      {kScene, "--out", dir + "/cmp", "--liggghts", "no-such-liggghts", "--quiet"}, 120, dir + "/log.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  test::expectMentions(r.output, {"is not installed", "apt-get install liggghts", "liggghts -in in.collapse"});
  EXPECT_TRUE(std::filesystem::exists(dir + "/cmp/liggghts/in.collapse"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/cmp/liggghts/grains.data"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/cmp/this_tool/summary.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/cmp/comparison_summary.csv"));
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// The probes at the default dt (t_c / 20) against theory: restitution within 1.5% (the README's
// 1.4% at t_c / 20), rolling time and speed within 1%. LIGGGHTS gave the same numbers to six
// digits (README, "Cross-check against LIGGGHTS").
TEST(LiggghtsProbes, ThisToolsSideMatchesTheoryAndTheDecksSetTheSameStart) {
  const ColumnScene scene = smallScene();
  const std::vector<LiggghtsProbe> probes = liggghtsProbes(scene);
  ASSERT_EQ(probes.size(), 3u);
  for (const LiggghtsProbe& p : probes) {
    const ProbeMeasure here = runProbeHere(scene, p), theory = probeTheory(scene, p);
    if (p.rolling) {
      EXPECT_NEAR(here.t_roll_s / theory.t_roll_s, 1.0, 0.01) << p.name;
      EXPECT_NEAR(here.v_roll_m_s / theory.v_roll_m_s, 1.0, 0.01) << p.name;
      EXPECT_TRUE(has(p.deck, "fix gravi  all gravity 9.81")) << p.deck;
      EXPECT_TRUE(has(p.deck, "set            atom 1 vx 0.2 vy 0 vz 0\n"));
      EXPECT_TRUE(has(p.data, " 0 0.00045\n")) << "touching the floor at zero overlap: " << p.data;
    } else {
      EXPECT_NEAR(here.restitution / theory.restitution, 1.0, 0.015) << p.name;
      EXPECT_FALSE(has(p.deck, "gravity")) << p.name;
      const std::string half = shortestNumber(0.5 * p.v_m_s);
      EXPECT_TRUE(has(p.deck, "set            atom 1 vx " + half + " vy 0 vz 0\n")) << p.deck;
      EXPECT_TRUE(has(p.deck, "set            atom 2 vx -" + half + " vy 0 vz 0\n"));
    }
    EXPECT_TRUE(has(p.deck, "timestep       " + shortestNumber(p.dt_s) + " "));
    EXPECT_TRUE(has(p.deck, "dump           frames all custom 1 collapse.dump"));
  }
}

TEST(LiggghtsProbes, FramesAreMeasuredAsThisToolMeasuresItself) {
  const ColumnScene scene = smallScene();
  const std::vector<LiggghtsProbe> probes = liggghtsProbes(scene);
  // A collision: the rebound ratio of the last frame.
  LiggghtsFrame f;
  f.step = 70;
  f.x_m = {0, 0.001};
  f.y_m = {0.0009, 0.0009};
  f.vx_m_s = {-0.0246, 0.0246};
  f.vy_m_s = f.omega_rad_s = {0, 0};
  f.radius_m = {0.00045, 0.00045};
  EXPECT_NEAR(measureProbeFrames(probes[1], {f}).restitution, 0.0492, 1e-12);
  // Sliding: the first frame whose contact point stops slipping (vx + omega r < 1e-3 v0).
  std::vector<LiggghtsFrame> slide;
  for (int k = 0; k < 5; ++k) {
    LiggghtsFrame g;
    g.step = k;
    g.x_m = {0};
    g.y_m = {0.00045};
    g.vx_m_s = {0.2 - 0.01 * k};
    g.vy_m_s = {0};
    g.omega_rad_s = {k < 3 ? 0.0 : -g.vx_m_s[0] / 0.00045};
    g.radius_m = {0.00045};
    slide.push_back(g);
  }
  const ProbeMeasure m = measureProbeFrames(probes[2], slide);
  EXPECT_DOUBLE_EQ(m.t_roll_s, 3 * probes[2].dt_s);
  EXPECT_DOUBLE_EQ(m.v_roll_m_s, 0.17);
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

TEST(CodeComparison, HeightSettlesWhereItLastEntersTheToleranceAndGapsInterpolate) {
  std::vector<CollapseSample> a;
  const double h[] = {5, 4, 3, 3.01, 2.99, 3};
  for (int k = 0; k < 6; ++k) {
    CollapseSample s;
    s.t_s = k;
    s.tau = k;
    s.h_m = h[k];
    s.x_front_m = k;
    a.push_back(s);
  }
  EXPECT_EQ(heightSettledTime_s(a, 0.02), 2.0);
  EXPECT_EQ(heightSettledTime_s(a, 0.005), 5.0);
  // b sampled between a's samples: a is interpolated linearly.
  std::vector<CollapseSample> b;
  CollapseSample q;
  q.t_s = q.tau = 0.5;
  q.h_m = 4.5 + 0.2;  // a gives 4.5
  q.x_front_m = 0.5 - 0.1;
  b.push_back(q);
  const CurveGap gap = largestCurveGap({"a", a, {}}, {"b", b, {}}, 10.0, 2.0);
  EXPECT_NEAR(gap.h_star, 0.02, 1e-12);
  EXPECT_NEAR(gap.x_star, 0.05, 1e-12);
  EXPECT_EQ(gap.tau_h, 0.5);
  // The state at a common time: the last sample at or before it.
  EXPECT_EQ(sampleAt(a, 2.5).h_m, 3.0);
  EXPECT_EQ(sampleAt(a, 3.0).h_m, 3.01);
  EXPECT_EQ(sampleAt(a, -1).h_m, 5.0);
  EXPECT_EQ(sampleAt(a, 99).h_m, 3.0);
}

}  // namespace
}  // namespace gc
