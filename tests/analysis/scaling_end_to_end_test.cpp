// scaling on small summaries whose laws are known exactly: it finds them, takes a row without a
// run name for a column of its own, leaves runs not at rest out of the fits unless asked, fits
// the PRE's r_inf / r0 = 1 + x*, and says "no break" for one power law.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "csv_columns.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

using test::expectMentions;

// 24 columns of h_inf/h0 = 0.7 a^-0.8 and x* = 1.5 a^0.7 (no run column, as collapse summaries
// concatenated by hand), and one run stopped at max_tau with other numbers.
std::string knownSummary() {
  std::ostringstream s;
  s.precision(17);
  s << "a,h_inf_over_h0,h_inf_over_x0,x_star,mu,g_over_g0,shape,at_rest,d_m\n";
  for (int i = 0; i < 24; ++i) {
    const double a = 1.5 * std::pow(15.0, i / 23.0);
    const double h = 0.7 * std::pow(a, -0.8);
    s << a << "," << h << "," << h * a << "," << 1.5 * std::pow(a, 0.7) << ",0.5,1,circle,1,9e-4\n";
  }
  s << "3.0,0.9,2.7,0.5,0.5,1,circle,0,9e-4\n";
  return s.str();
}

// fits.csv's (beta, n) of a quantity in group "all".
std::pair<double, int> fitOf(const std::string& fits_csv, const std::string& quantity) {
  for (const auto& row : analysis::readColumns<3>(fits_csv, {"quantity", "group", "beta"}, {true, true, true}))
    if (row.fields[0] == quantity && row.fields[1] == "all") {
      for (const auto& n : analysis::readColumns<3>(fits_csv, {"quantity", "group", "n"}, {true, true, true}))
        if (n.line == row.line) return {std::stod(row.fields[2]), std::stoi(n.fields[2])};
    }
  return {NAN, 0};
}

TEST(ScalingEndToEnd, FindsTheKnownLawsOfAHandMadeSummary) {
  const std::string dir = test::tempDir();
  const std::string summary = test::writeFile(dir + "/summary.csv", knownSummary());
  auto r = test::runIn(dir, "analysis/scaling", {summary, "--out", dir + "/fits", "--no-pictures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectMentions(r.output, {"left out of the fits: 1 run not at rest", "line 26", "no break"});
  const auto [beta_h, n_h] = fitOf(dir + "/fits/fits.csv", "h_inf_over_h0");
  EXPECT_EQ(n_h, 24) << "every row without a run name is a column of its own; the run not at rest is out";
  EXPECT_NEAR(beta_h, -0.8, 1e-9);
  EXPECT_NEAR(fitOf(dir + "/fits/fits.csv", "x_star").first, 0.7, 1e-9);
  // r_inf / r0 = 1 + x* is not a power law of a when x* is: its exponent is smaller than x*'s.
  const double p_k = fitOf(dir + "/fits/fits.csv", "x_inf_over_x0").first;
  EXPECT_GT(p_k, 0.4);
  EXPECT_LT(p_k, 0.7);
  // Kept on request.
  r = test::runIn(dir, "analysis/scaling", {summary, "--out", dir + "/all", "--no-pictures", "--include-not-at-rest"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(fitOf(dir + "/all/fits.csv", "h_inf_over_h0").second, 25);
}

}  // namespace
}  // namespace gc
