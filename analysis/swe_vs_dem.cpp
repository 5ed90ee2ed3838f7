// swe_vs_dem --dem DIR --swe DIR --out DIR: the shallow-water model beside the DEM for the same
// column. Reads the DEM run's timeseries.csv, summary.csv and snapshots/grains_final.csv, and the
// swe run's front.csv and profiles.csv; writes front_comparison.png (x* and h* against tau),
// profile_comparison.png (the final deposits) and the profiles as CSV.
#include "output/command_line.hpp"
#include <CLI/CLI.hpp>

#include "output/output_folder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "csv_columns.hpp"
#include "output/csv_writer.hpp"
#include "output/figures.hpp"

using namespace gc::analysis;

int main(int argc, char** argv) {
  CLI::App app{"Plots the shallow-water model beside a DEM collapse of the same column."};
  std::string dem, swe, out;
  app.add_option("--dem", dem, "a collapse output folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--swe", swe, "a swe output folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "output folder")->required();
  GC_PARSE(app, argc, argv);
  try {
    // The DEM deposit's top profile, folded about the axis (both walls: symmetric) in bins of d.
    const auto summary = readColumns<3>(dem + "/summary.csv", {"d_m", "release", "x_inf_m"}, {true, true, true});
    const double d = toNumber(summary[0].fields[0], dem + "/summary.csv", summary[0].line, "d_m");
    if (!(d > 0 && std::isfinite(d)))
      throw CsvError(dem + "/summary.csv: d_m = " + summary[0].fields[0] + " is not a grain diameter (it must be > 0)");
    const bool fold = summary[0].fields[1] == "both_walls";
    // Grains beyond the main deposit's front (rolling away on the floor) are not the deposit.
    const double dem_front = toNumber(summary[0].fields[2], dem + "/summary.csv", summary[0].line, "x_inf_m");
    const auto swe_summary = readColumns<3>(swe + "/summary.csv", {"x_inf_m", "h0_m", "x0_m"}, {true, true, true});
    const double swe_front = toNumber(swe_summary[0].fields[0], swe + "/summary.csv", swe_summary[0].line, "x_inf_m");
    // Both folders must describe one column: h0 and x0 within 1% (the model takes them from the
    // DEM column's summary, swe_default_column.toml says how).
    const auto dem_column = readColumns<2>(dem + "/summary.csv", {"h0_m", "x0_m"}, {true, true});
    for (int k = 0; k < 2; ++k) {
      const char* name = k == 0 ? "h0_m" : "x0_m";
      const double a = toNumber(dem_column[0].fields[k], dem + "/summary.csv", dem_column[0].line, name);
      const double b = toNumber(swe_summary[0].fields[k + 1], swe + "/summary.csv", swe_summary[0].line, name);
      if (std::fabs(a / b - 1) > 0.01)
        throw CsvError("the DEM run (" + dem + ") and the model (" + swe + ") are not the same column: " + name + " = " +
                       std::to_string(a) + " m against " + std::to_string(b) + " m");
    }
    // The curves drawn below: a time series without them is an error, not a plot without them.
    readColumns<3>(dem + "/timeseries.csv", {"tau", "x_star", "h_star"}, {true, true, true});
    readColumns<3>(swe + "/front.csv", {"tau", "x_star", "h_star"}, {true, true, true});
    gc::OutputFolder folder(out, "swe_vs_dem", gc::FolderUse::Fresh);
    std::map<long, double> top;
    const std::string grains = dem + "/snapshots/grains_final.csv";
    for (const auto& row : readColumns<2>(grains, {"x_m", "y_m"}, {true, true})) {
      double x = toNumber(row.fields[0], grains, row.line, "x_m");
      const double y = toNumber(row.fields[1], grains, row.line, "y_m");
      if (fold) x = std::fabs(x);
      if (x > dem_front) continue;
      const long bin = static_cast<long>(std::floor(x / d));
      top[bin] = std::max(top[bin], y + 0.5 * d);
    }
    gc::CsvWriter dem_profile(out + "/dem_final_profile.csv", {"x_m", "h_m"});
    for (const auto& [bin, h] : top) {
      dem_profile << (bin + 0.5) * d << h;
      dem_profile.endRow();
    }
    dem_profile.commit();
    // The model's last profile.
    const std::string prof = swe + "/profiles.csv";
    const auto rows = readColumns<3>(prof, {"t_s", "x_m", "h_m"}, {true, true, true});
    const double t_last = toNumber(rows.back().fields[0], prof, rows.back().line, "t_s");
    gc::CsvWriter swe_profile(out + "/swe_final_profile.csv", {"x_m", "h_m"});
    for (const auto& r : rows) {
      if (toNumber(r.fields[0], prof, r.line, "t_s") != t_last) continue;
      swe_profile << toNumber(r.fields[1], prof, r.line, "x_m") << toNumber(r.fields[2], prof, r.line, "h_m");
      swe_profile.endRow();
    }
    swe_profile.commit();

    std::ostringstream f;
    f << "set datafile separator ','\nset datafile columnheaders\nset grid\nset multiplot layout 1,2\n"
      << "set xlabel 'τ = t / √(2 h0 / g)'\nset ylabel 'x*'\nset key left top\n"
      << "plot " << gc::gnuplotString(dem + "/timeseries.csv") << " using (column('tau')):(column('x_star')) with lines lw 2 title 'DEM', "
      << gc::gnuplotString(swe + "/front.csv") << " using (column('tau')):(column('x_star')) with lines lw 2 title 'shallow water'\n"
      << "set ylabel 'h*'\nset key right top\n"
      << "plot " << gc::gnuplotString(dem + "/timeseries.csv") << " using (column('tau')):(column('h_star')) with lines lw 2 title 'DEM', "
      << gc::gnuplotString(swe + "/front.csv") << " using (column('tau')):(column('h_star')) with lines lw 2 title 'shallow water'\n"
      << "unset multiplot\n";
    gc::runGnuplot(out + "/front_comparison.png", f.str());
    std::ostringstream p;
    p << "set datafile separator ','\nset datafile columnheaders\nset grid\nset xlabel 'x (m)'\n"
      << "set ylabel 'h (m)'\nset xrange [0:" << 1.1 * std::max(dem_front, swe_front) << "]\n"
      << "plot " << gc::gnuplotString(out + "/dem_final_profile.csv") << " using 1:2 with steps lw 2 title 'DEM deposit (top)', "
      << gc::gnuplotString(out + "/swe_final_profile.csv") << " using 1:2 with lines lw 2 title 'shallow water, at rest'\n";
    gc::runGnuplot(out + "/profile_comparison.png", p.str());
    std::printf("wrote %s/front_comparison.png, profile_comparison.png and the profiles as CSV\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
