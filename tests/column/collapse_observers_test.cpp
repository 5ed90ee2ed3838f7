// The collapse loop's observers: the in-memory record matches the CSV written beside it, and the
// ParaView frames read back as a time series of the grains and contacts of the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/units.hpp"

#include <filesystem>
#include <regex>
#include <sstream>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/observers/sample_record.hpp"
#include "experiments/column/preparation.hpp"
#include "output/csv_reader.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"
#include "support/vtp_reader.hpp"

namespace gc {
namespace {

// The values of attribute `name` of every element `tag` in an XML text.
std::vector<std::string> attributes(const std::string& xml, const std::string& tag, const std::string& name) {
  std::vector<std::string> out;
  const std::regex element("<" + tag + "\\b[^>]*\\b" + name + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// The numbers of the array named `name` (raw appended binary, read back by the test's own reader).
std::vector<double> dataArray(const std::string& vtp, const std::string& name) {
  return test::readVtpArray(vtp, name).values;
}

ColumnScene smallRun() {
  ColumnScene s = test::smallColumnScene(60, 1.0);
  s.run.max_tau = 3;
  s.run.snapshot_tau = {0, 1};
  s.run.paraview = true;
  return s;
}

TEST(CollapseObservers, TheRecordInMemoryIsWhatTheCsvHolds) {
  const std::string dir = test::tempDir();
  const ColumnScene s = smallRun();
  SampleRecord record;
  const CollapseSummary sum = runCollapse(s, prepareColumn(s), dir, "test", {&record});
  io::CSVReader<3> in(dir + "/timeseries.csv");
  in.read_header(io::ignore_extra_column, "tau", "h_star", "contacts");
  double tau, h_star;
  int contacts;
  std::size_t i = 0;
  for (; in.read_row(tau, h_star, contacts); ++i) {
    ASSERT_LT(i, record.samples.size());
    EXPECT_NEAR(record.samples[i].tau, tau, 1e-12 * std::max(1.0, tau));
    EXPECT_NEAR(record.samples[i].h_m / sum.h0_m, h_star, 1e-12);
    EXPECT_EQ(record.samples[i].contacts, contacts);
  }
  EXPECT_EQ(i, record.samples.size());
  EXPECT_EQ(record.frames, (std::vector<std::string>{"tau_0.00", "tau_1.00", "final"}));
  // The summary the observers were handed is the one summary.csv holds, and it ends where the
  // last sample is: at steps * dt.
  io::CSVReader<3> row(dir + "/summary.csv");
  row.read_header(io::ignore_extra_column, "steps", "t_end_s", "h_inf_over_h0");
  long long steps = 0;
  double t_end = 0, h_inf_over_h0 = 0;
  ASSERT_TRUE(row.read_row(steps, t_end, h_inf_over_h0));
  EXPECT_EQ(record.summary.steps, steps);
  EXPECT_DOUBLE_EQ(record.summary.h_inf_over_h0, h_inf_over_h0);
  EXPECT_NEAR(record.samples.back().t_s, static_cast<double>(steps) * sum.dt_s, 1e-9 * t_end);
  EXPECT_NEAR(t_end, record.samples.back().t_s, 1e-12 * t_end);
}

// With paraview_interval_tau the time series gains a frame at the first sample past each multiple
// of it, besides the snapshot times: in time order, one per interval.
TEST(CollapseObservers, ParaViewFramesAtAnIntervalMakeAnEvenTimeSeries) {
  const std::string dir = test::tempDir();
  ColumnScene s = smallRun();
  s.run.paraview_interval_tau = 0.5;
  const CollapseSummary sum = runCollapse(s, prepareColumn(s), dir, "test");
  const std::string pvd = test::readFile(dir + "/paraview/collapse.pvd");
  const auto files = attributes(pvd, "DataSet", "file");
  const auto times = attributes(pvd, "DataSet", "timestep");
  const double t_unit_s = std::sqrt(2 * sum.h0_m / (sum.g_over_g0 * kG0_m_s2));  // tau = t / t_unit
  const auto parts = attributes(pvd, "DataSet", "part");
  std::vector<double> frame_tau;
  std::set<std::pair<std::string, std::string>> listed;
  for (std::size_t k = 0; k < files.size(); ++k) {
    EXPECT_TRUE(listed.insert({times[k], parts[k]}).second) << "one entry per time and part: " << files[k];
    EXPECT_TRUE(std::filesystem::exists(dir + "/paraview/" + files[k])) << files[k];
    if (files[k].rfind("grains_", 0) == 0) frame_tau.push_back(std::stod(times[k]) / t_unit_s);
  }
  // A frame at the first sample past each of tau = 0, 0.5, ..., up to the end of the run (stop at
  // rest or max_tau 3): an interval frame, or the snapshot frame that fell on that sample.
  const double end_tau = sum.t_end_s / t_unit_s;
  const int intervals = static_cast<int>(std::floor(end_tau / 0.5 + 1e-9)) + 1;
  for (int i = 0; i < intervals; ++i) {
    const bool found = std::any_of(frame_tau.begin(), frame_tau.end(),
                                   [&](double t) { return t >= 0.5 * i - 1e-9 && t < 0.5 * i + 0.05; });
    EXPECT_TRUE(found) << "no frame at the first sample past tau = " << 0.5 * i << "\n" << pvd;
  }
  EXPECT_LE(frame_tau.size(), static_cast<std::size_t>(intervals) + s.run.snapshot_tau.size() + 1) << pvd;
}

TEST(CollapseObservers, ParaViewFramesReadBackAsATimeSeries) {
  const std::string dir = test::tempDir();
  const ColumnScene s = smallRun();
  SampleRecord record;
  runCollapse(s, prepareColumn(s), dir, "test", {&record});
  const std::string pv = dir + "/paraview/";
  const std::string pvd = test::readFile(pv + "collapse.pvd");
  const auto files = attributes(pvd, "DataSet", "file");
  const auto times = attributes(pvd, "DataSet", "timestep");
  const auto parts = attributes(pvd, "DataSet", "part");
  ASSERT_EQ(files.size(), 3 * record.frames.size()) << "grains, contacts and outlines for every frame";
  for (std::size_t k = 0; k < files.size(); ++k) {
    ASSERT_TRUE(std::filesystem::exists(pv + files[k])) << files[k];
    EXPECT_EQ(parts[k], std::to_string(k % 3));
    if (k >= 3) {
      EXPECT_GT(std::stod(times[k]), std::stod(times[k - 3])) << "one frame per time, times increase";
    }
  }
  // The final grains: one point per shape, with the arrays the header promises.
  const std::string grains = test::readFile(pv + "grains_final.vtp");
  ASSERT_EQ(attributes(grains, "Piece", "NumberOfPoints"), std::vector<std::string>{"60"});
  const std::vector<double> radius = dataArray(grains, "radius_m");
  ASSERT_EQ(radius.size(), 60u);
  for (double r : radius) EXPECT_DOUBLE_EQ(r, 0.5 * s.column.diameter_m);
  EXPECT_EQ(dataArray(grains, "velocity_m_s").size(), 3 * 60u) << "vectors in 3 components";
  EXPECT_EQ(dataArray(grains, "Points").size(), 3 * 60u);
  for (const char* a : {"omega_rad_s", "speed_m_s", "kind", "grain", "axis_rad", "half_length_m"})
    EXPECT_EQ(dataArray(grains, a).size(), 60u) << a;
  // The final contacts: as many lines as the last sample counted grain contacts, plus the floor's.
  const std::string contacts = test::readFile(pv + "contacts_final.vtp");
  const int lines = std::stoi(attributes(contacts, "Piece", "NumberOfLines").at(0));
  EXPECT_GE(lines, record.samples.back().contacts);
  const std::vector<double> fn = dataArray(contacts, "fn_N");
  EXPECT_EQ(fn.size(), static_cast<std::size_t>(lines));
  double total = 0;
  for (double f : fn) total += f;
  EXPECT_GT(total, 0.0) << "a deposit at rest presses on its contacts";
  // Ids are integers, angles wrapped, and each contact names its grains and carries its vectors.
  auto typeOf = [](const std::string& text, const std::string& name) { return test::readVtpArray(text, name).type; };
  EXPECT_EQ(typeOf(grains, "grain"), "Int32");
  EXPECT_EQ(typeOf(grains, "kind"), "Int32");
  EXPECT_EQ(typeOf(grains, "radius_m"), "Float64");
  for (double a : dataArray(grains, "axis_rad")) {
    EXPECT_LE(a, kPi);
    EXPECT_GE(a, -kPi);
  }
  EXPECT_EQ(typeOf(contacts, "grain_i"), "Int32");
  const std::vector<double> gi = dataArray(contacts, "grain_i"), gj = dataArray(contacts, "grain_j");
  const std::vector<double> force = dataArray(contacts, "normal_force_N"), branch = dataArray(contacts, "branch_m");
  const std::vector<double> normal = dataArray(contacts, "normal");
  ASSERT_EQ(gi.size(), static_cast<std::size_t>(lines));
  ASSERT_EQ(force.size(), 3u * lines);
  int walls = 0;
  for (int k = 0; k < lines; ++k) {
    EXPECT_GE(gi[k], 0);
    EXPECT_LT(gi[k], 60);
    EXPECT_GE(gj[k], -1);
    EXPECT_NE(gi[k], gj[k]);
    walls += gj[k] < 0;
    // The force vector is fn along the normal; the branch vector points along the normal too.
    EXPECT_NEAR(force[3 * k], fn[k] * normal[3 * k], 1e-12 * std::fabs(fn[k]) + 1e-300);
    EXPECT_NEAR(force[3 * k + 1], fn[k] * normal[3 * k + 1], 1e-12 * std::fabs(fn[k]) + 1e-300);
    const double len = std::hypot(branch[3 * k], branch[3 * k + 1]);
    if (len > 0) {
      EXPECT_NEAR(branch[3 * k] / len, normal[3 * k], 1e-9);
    }
  }
  EXPECT_GT(walls, 0) << "the floor carries the deposit";
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

TEST(CollapseObservers, TheMovieHasAFrameEveryInterval) {
  const std::string dir = test::tempDir();
  ColumnScene s = test::smallColumnScene(60, 1.0);
  s.run.max_tau = 2;
  s.run.snapshot_tau = {};
  s.run.pictures = true;
  s.run.movie = true;
  s.run.movie_interval_tau = 0.25;
  runCollapse(s, prepareColumn(s), dir, "movie");
  // A frame at the first sample at or after tau = 0, 0.25, ... 2 (the last one if the run has a
  // sample at tau 2), each a data block of one file, and a title for each.
  const std::string data = test::readFile(dir + "/collapse_movie.dat");
  std::size_t frames = 0;
  for (std::size_t at = data.find("\n\n\n"); at != std::string::npos; at = data.find("\n\n\n", at + 3)) ++frames;
  EXPECT_GE(frames, 8u);
  EXPECT_LE(frames, 9u);
  const std::string gp = test::readFile(dir + "/collapse.gp");
  EXPECT_NE(gp.find("array L[" + std::to_string(frames) + "]"), std::string::npos);
  EXPECT_NE(gp.find("gif animate"), std::string::npos);
  if (std::filesystem::exists(dir + "/collapse.gif")) {  // drawn where gnuplot is installed (CI)
    EXPECT_GT(std::filesystem::file_size(dir + "/collapse.gif"), 1000u);
  }
}

// Every snapshot picture of a run is drawn on one frame: the same ranges in every script, so the
// same canvas, and the title says the column and its state; the force chains share that frame.
TEST(CollapseObservers, ARunsSnapshotPicturesShareOneFrame) {
  const std::string dir = test::tempDir();
  ColumnScene s = test::smallColumnScene(60, 1.5);
  s.run.max_tau = 4;
  s.run.snapshot_tau = {0.0, 0.6, 1.5};
  s.run.pictures = true;
  runCollapse(s, prepareColumn(s), dir, "frame");
  const std::regex ranges("set xrange \\[[^\\]]*\\]\nset yrange \\[[^\\]]*\\]");
  std::string first;
  for (const char* name : {"grains_tau_0.00", "grains_tau_0.60", "grains_tau_1.50", "grains_final",
                           "force_chains_tau_0.00", "force_chains_final"}) {
    const std::string gp = test::readFile(dir + "/snapshots/" + name + ".gp");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(gp, m, ranges)) << name << ":\n" << gp;
    if (first.empty()) first = m.str();
    EXPECT_EQ(m.str(), first) << name << " is framed apart from the run's other pictures";
    EXPECT_NE(gp.find("a = "), std::string::npos) << name;
    EXPECT_NE(gp.find("mu = 0.50"), std::string::npos) << name;
  }
  EXPECT_NE(test::readFile(dir + "/snapshots/grains_tau_0.60.gp").find("of the deposit moving"), std::string::npos);
  const std::string final_gp = test::readFile(dir + "/snapshots/grains_final.gp");
  EXPECT_TRUE(final_gp.find("at rest") != std::string::npos || final_gp.find("not at rest") != std::string::npos);
  EXPECT_NE(final_gp.find("x (mm)"), std::string::npos) << "drawn in mm";
  // picture_frame = "deposit": the final picture is framed on the deposit alone, lower than the column.
  s.run.picture_frame = "deposit";
  const std::string own = test::tempDir() + "_deposit";
  std::filesystem::create_directories(own);
  runCollapse(s, prepareColumn(s), own, "frame");
  std::smatch whole, deposit;
  const std::string final_own = test::readFile(own + "/snapshots/grains_final.gp");
  ASSERT_TRUE(std::regex_search(final_gp, whole, ranges));
  ASSERT_TRUE(std::regex_search(final_own, deposit, ranges));
  EXPECT_NE(whole.str(), deposit.str()) << "framed on its own deposit";
}

}  // namespace
}  // namespace gc
