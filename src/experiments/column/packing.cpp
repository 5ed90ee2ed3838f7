#include "experiments/column/packing.hpp"


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "output/csv_reader.hpp"
#include "output/csv_writer.hpp"
#include "scene/table_reader.hpp"

namespace gc {

double Packing::height_m() const {
  double top = 0;
  for (const PackedGrain& g : grains) {
    // The top of a glued grain: the highest of its spheres.
    const double reach = 0.5 * (g.lengthInDiameters() - 1) * g.diameter_m * std::fabs(std::sin(g.angle_rad));
    top = std::max(top, g.y_m + reach + 0.5 * g.diameter_m);
  }
  return top;
}

void savePacking(const Packing& p, const std::string& path) {
  CsvWriter w(path, {"id", "shape", "spheres", "elongation", "diameter_m", "x_m", "y_m", "angle_rad", "x0_m",
                     "release"});
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackedGrain& g = p.grains[i];
    w << static_cast<long long>(i) << g.shape << g.spheres << g.elongation << g.diameter_m << g.x_m << g.y_m
      << g.angle_rad << p.half_width_m << (p.release == Release::Gate ? "gate" : "both_walls");
    w.endRow();
  }
  w.commit();
}

Packing loadPacking(const std::string& path, const ColumnSpec& expected) {
  Packing p;
  auto mismatch = [&](const std::string& what) {
    throw SceneError("the packing file " + path + " does not match the scene: " + what);
  };
  try {
    io::CSVReader<10, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(path);
    in.read_header(io::ignore_extra_column, "id", "shape", "spheres", "elongation", "diameter_m", "x_m", "y_m",
                   "angle_rad", "x0_m", "release");
    // Numbers are read as text and converted by parseFiniteNumber: a packing must load back to
    // the identical state.
    std::string id, spheres, elongation, diameter, x, y, angle, x0, release;
    PackedGrain g;
    int line = 1;
    while (in.read_row(id, g.shape, spheres, elongation, diameter, x, y, angle, x0, release)) {
      ++line;
      auto number = [&](const std::string& text, const char* column) {
        double v = 0;
        if (!parseFiniteNumber(text, &v))
          throw SceneError("the packing file " + path + ", line " + std::to_string(line) + ", column " +
                           column + ": '" + text + "' is not a number");
        return v;
      };
      g.spheres = static_cast<int>(number(spheres, "spheres"));
      g.elongation = number(elongation, "elongation");
      g.diameter_m = number(diameter, "diameter_m");
      g.x_m = number(x, "x_m");
      g.y_m = number(y, "y_m");
      g.angle_rad = number(angle, "angle_rad");
      p.half_width_m = number(x0, "x0_m");
      p.release = release == "gate" ? Release::Gate : Release::BothWalls;
      p.grains.push_back(g);
    }
  } catch (const io::error::base& e) {
    throw SceneError("cannot read the packing file " + path + ": " + e.what());
  }
  if (static_cast<int>(p.grains.size()) != expected.grains)
    mismatch("it holds " + std::to_string(p.grains.size()) + " grains, [column] grains = " +
             std::to_string(expected.grains));
  if (p.release != expected.release) mismatch("its release mode differs from [column] release");
  if (expected.half_width_m > 0 && std::fabs(p.half_width_m - expected.half_width_m) > 1e-12)
    mismatch("its x0 is " + std::to_string(p.half_width_m) + " m, [column] half_width_m = " +
             std::to_string(expected.half_width_m) + " m");
  const double dlo = expected.diameter_m * (1 - expected.polydispersity) * (1 - 1e-12);
  const double dhi = expected.diameter_m * (1 + expected.polydispersity) * (1 + 1e-12);
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackedGrain& g = p.grains[i];
    if (g.shape != expected.shape || g.lengthInDiameters() != expected.lengthInDiameters())
      mismatch("grain " + std::to_string(i) + " is " + g.shape + " of length " +
               std::to_string(g.lengthInDiameters()) + " d, the scene asks for " + expected.shape +
               " of length " + std::to_string(expected.lengthInDiameters()) + " d");
    if (g.diameter_m < dlo || g.diameter_m > dhi) {
      std::ostringstream s;
      s << "grain " << i << " has diameter " << g.diameter_m << " m, outside the scene's " << dlo << " ... "
        << dhi << " m";
      mismatch(s.str());
    }
    const double inner = p.release == Release::Gate ? 0.0 : -p.half_width_m;
    const double length = g.diameter_m * g.lengthInDiameters();
    if (g.x_m < inner - length || g.x_m > p.half_width_m + length)
      mismatch("grain " + std::to_string(i) + " lies outside the column walls");
  }
  return p;
}

}  // namespace gc
