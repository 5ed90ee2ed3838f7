#include "output/figures.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "output/csv_writer.hpp"

extern char** environ;

namespace gc {

std::string gnuplotString(const std::string& text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\n' || c == '\r') throw std::invalid_argument("a line break in a gnuplot string: " + text);
    s += c;
    if (c == '\'') s += '\'';
  }
  return s + "'";
}

namespace {

// gnuplot SCRIPT with stdout to /dev/null and stderr to LOG; its exit status (-1 if it could not start).
int spawnGnuplot(const std::string& script, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", argument = script;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool runGnuplot(const std::string& png_path, const std::string& script) {
  const std::string gp = png_path.substr(0, png_path.size() - 4) + ".gp";
  std::ostringstream full;
  // noenhanced: run names and column names are shown as written (no _ subscripts).
  full << "set terminal pngcairo size 1400,700 font 'sans,12' noenhanced\n"
       << "set output " << gnuplotString(png_path + ".part") << "\n"
       << script;
  writeFileAtomically(gp, full.str());
  if (spawnGnuplot(gp, gp + ".log") != 0) {
    std::fprintf(stderr, "warning: gnuplot could not draw %s (see %s.log; is gnuplot-nox installed?)\n",
                 png_path.c_str(), gp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::remove(gp + ".log", ec);
  std::filesystem::rename(png_path + ".part", png_path);
  // The script is kept pointing at the final name, for users who re-run it.
  std::string text = full.str();
  const std::string from = gnuplotString(png_path + ".part");
  text.replace(text.find(from), from.size(), gnuplotString(png_path));
  writeFileAtomically(gp, text);
  return true;
}

bool plotGrains(const std::string& png_path, const std::vector<CircleSample>& circles,
                const std::string& title, double max_speed) {
  std::ostringstream s;
  s << "set title " << gnuplotString(title) << "\n"
    << "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
    << "set palette defined (0 '#2040ff', 0.35 '#20c0ff', 0.6 '#40e040', 0.8 '#ffd020', 1 '#ff2010')\n"
    << "set cbrange [0:" << (max_speed > 0 ? max_speed : 1e-3) << "]\nset cblabel 'speed (m/s)'\n"
    << "set style fill solid 1.0 border rgb '#202020'\n$grains << EOD\n";  // thin outlines: contacts and voids show
  for (const CircleSample& c : circles)
    s << c.x_m << ' ' << c.y_m << ' ' << c.radius_m << ' ' << c.speed_m_s << '\n';
  s << "EOD\nplot $grains using 1:2:3:4 with circles lc palette lw 0.5 notitle\n";
  return runGnuplot(png_path, s.str());
}

bool plotHeightAndRunout(const std::string& png_path, const std::string& csv, const std::string& title) {
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\n"
    << "set multiplot layout 1,2 title " << gnuplotString(title) << "\n"
    << "set xlabel 'τ = t / √(2 h0 / g)'\nset grid\n"
    << "set ylabel 'h* = h_m / h0'\nset yrange [0:1.05]\n"
    << "plot " << gnuplotString(csv) << " using (column('tau')):(column('h_star')) with lines lw 2 title 'h*', "
    << "1 - x**2 with lines dt 2 lc rgb 'gray' title 'free fall 1 - τ²'\n"
    << "set ylabel 'x* = (x_f - x0) / x0'\nset yrange [*:*]\n"
    << "plot " << gnuplotString(csv) << " using (column('tau')):(column('x_star')) with lines lw 2 lc rgb '#c03020' title 'x*'\n"
    << "unset multiplot\n";
  return runGnuplot(png_path, s.str());
}

}  // namespace gc
