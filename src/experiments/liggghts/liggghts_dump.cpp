#include "experiments/liggghts/liggghts_dump.hpp"

#include <filesystem>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "output/csv_reader.hpp"

namespace gc {

namespace {

class DumpLines {
 public:
  explicit DumpLines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error("cannot open the LIGGGHTS dump " + path);
  }
  bool next(std::string* line) {
    if (!std::getline(in_, *line)) return false;
    ++line_;
    return true;
  }
  std::string expect(const std::string& what) {
    std::string l;
    if (!next(&l)) fail("ends before " + what + " (a truncated frame)");
    return l;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("the LIGGGHTS dump " + path_ + ", line " + std::to_string(line_) + ": " + why);
  }

 private:
  std::string path_;
  std::ifstream in_;
  long long line_ = 0;
};

double number(DumpLines& in, const std::string& text, const std::string& column) {
  double v = 0;
  if (!parseFiniteNumber(text, &v)) in.fail("column " + column + ": '" + text + "' is not a finite number");
  return v;
}

long long wholeNumber(DumpLines& in, const std::string& text, const std::string& what) {
  double v = number(in, text, what);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < 0) in.fail(what + " '" + text + "' is not a count");
  return static_cast<long long>(v);
}

}  // namespace

std::vector<LiggghtsFrame> readLiggghtsDump(const std::string& path) {
  DumpLines in(path);
  std::error_code ec;
  const double bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  std::vector<LiggghtsFrame> frames;
  std::string line;
  while (in.next(&line)) {
    if (line.empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) in.fail("expected 'ITEM: TIMESTEP', found '" + line + "'");
    LiggghtsFrame f;
    f.step = wholeNumber(in, in.expect("the time step"), "the time step");
    if (in.expect("ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      in.fail("expected 'ITEM: NUMBER OF ATOMS'");
    const long long n = wholeNumber(in, in.expect("the number of atoms"), "the number of atoms");
    // An atom's row holds seven numbers, 14 bytes at the least: a count the file cannot hold is
    // refused before anything is allocated for it.
    if (ec || static_cast<double>(n) * 14 > bytes)
      in.fail("NUMBER OF ATOMS " + std::to_string(n) + " cannot be: the file holds " +
              std::to_string(static_cast<long long>(bytes)) + " bytes, 14 or more per atom (a corrupt or foreign dump)");
    if (in.expect("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0) in.fail("expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) in.expect("the box bounds");
    const std::string header = in.expect("ITEM: ATOMS");
    if (header.rfind("ITEM: ATOMS", 0) != 0) in.fail("expected 'ITEM: ATOMS id x z vx vz omegay radius'");
    std::istringstream h(header.substr(11));
    std::vector<std::string> columns;
    for (std::string c; h >> c;) columns.push_back(c);
    const std::vector<std::string> needed = {"id", "x", "z", "vx", "vz", "omegay", "radius"};
    std::vector<int> at;
    for (const std::string& c : needed) {
      auto it = std::find(columns.begin(), columns.end(), c);
      if (it == columns.end()) in.fail("the frame of step " + std::to_string(f.step) + " has no column " + c);
      at.push_back(static_cast<int>(it - columns.begin()));
    }
    for (auto* v : {&f.x_m, &f.y_m, &f.vx_m_s, &f.vy_m_s, &f.omega_rad_s, &f.radius_m}) v->assign(n, 0.0);
    std::vector<char> seen(n, 0);
    std::vector<std::string> fields;
    for (long long a = 0; a < n; ++a) {
      std::istringstream row(in.expect("atom " + std::to_string(a + 1) + " of " + std::to_string(n)));
      fields.clear();
      for (std::string x; row >> x;) fields.push_back(x);
      if (fields.size() != columns.size())
        in.fail(std::to_string(fields.size()) + " values where the header names " + std::to_string(columns.size()));
      const long long id = wholeNumber(in, fields[at[0]], "the id");
      if (id < 1 || id > n || seen[id - 1]) in.fail("id " + fields[at[0]] + " is repeated or outside 1 ... " + std::to_string(n));
      seen[id - 1] = 1;
      const std::size_t i = id - 1;
      f.x_m[i] = number(in, fields[at[1]], "x");
      f.y_m[i] = number(in, fields[at[2]], "z");
      f.vx_m_s[i] = number(in, fields[at[3]], "vx");
      f.vy_m_s[i] = number(in, fields[at[4]], "vz");
      f.omega_rad_s[i] = -number(in, fields[at[5]], "omegay");  // LIGGGHTS's y axis points into this tool's plane
      f.radius_m[i] = number(in, fields[at[6]], "radius");
    }
    if (!frames.empty() && f.size() != frames.front().size())
      in.fail("the frame of step " + std::to_string(f.step) + " holds " + std::to_string(f.size()) + " grains, the first " +
              std::to_string(frames.front().size()) + ": LIGGGHTS lost grains beyond its box");
    if (!frames.empty() && f.step <= frames.back().step) in.fail("the steps do not increase");
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw std::runtime_error("the LIGGGHTS dump " + path + " holds no frame");
  return frames;
}

}  // namespace gc
