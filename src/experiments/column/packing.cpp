#include "experiments/column/packing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "engine/families/registry.hpp"
#include "output/csv_reader.hpp"
#include "output/csv_writer.hpp"
#include "scene/engine_scene.hpp"
#include "scene/table_reader.hpp"

namespace gc {

double Packing::height_m() const {
  double top = 0;
  for (const PackedGrain& g : grains) top = std::max(top, g.kind.top_m(g.diameter_m, g.x_m, g.y_m, g.angle_rad));
  return top;
}

namespace {

const char* releaseName(Release r) { return r == Release::Gate ? "gate" : "both_walls"; }

}  // namespace

void savePacking(const Packing& p, const std::string& path) {
  CsvWriter w(path, {"id", "shape", "spheres", "elongation", "diameter_m", "x_m", "y_m", "angle_rad", "x0_m",
                     "release"});
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackedGrain& g = p.grains[i];
    w << static_cast<long long>(i) << g.kind.name() << g.kind.spheres() << g.kind.lengthInDiameters() << g.diameter_m
      << g.x_m << g.y_m << g.angle_rad << p.half_width_m << releaseName(p.release);
    w.endRow();
  }
  w.commit();
}

namespace {

// What a settled column never holds (loadPacking's comment); `refuse` throws.
template <class Refuse>
void checkSettledStart(const Packing& p, const Refuse& refuse) {
  const ColumnGeometry column = p.geometry();
  const std::size_t n = p.grains.size();
  double reach = 0, dsum = 0;  // the largest bounding radius; the mean diameter
  for (const PackedGrain& g : p.grains) {
    reach = std::max(reach, 0.5 * g.diameter_m * g.kind.boundingInDiameters());
    dsum += g.diameter_m;
  }
  if (n == 0) return;
  const double d_mean = dsum / static_cast<double>(n);
  const double tol = 1e-12 * column.width_m();
  for (std::size_t i = 0; i < n; ++i)
    if (p.grains[i].x_m < column.backWall_m() - tol || p.grains[i].x_m > column.frontWall_m() + tol) {
      std::ostringstream s;
      s << "grain " << i << " has its centre at x = " << p.grains[i].x_m << " m, beyond the column's walls ["
        << column.backWall_m() << ", " << column.frontWall_m() << "] m";
      refuse(s.str());
    }
  // Neighbours through a grid of cells one search distance wide: reach + reach + one diameter.
  const double cell = 2 * reach + d_mean;
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  auto key = [&](long long cx, long long cy) { return cx * 1000003LL + cy; };
  auto cellOf = [&](double v) { return static_cast<long long>(std::floor(v / cell)); };
  for (std::size_t i = 0; i < n; ++i) cells[key(cellOf(p.grains[i].x_m), cellOf(p.grains[i].y_m))].push_back(i);
  for (std::size_t i = 0; i < n; ++i) {
    const PackedGrain& a = p.grains[i];
    const double ra = 0.5 * a.diameter_m * a.kind.boundingInDiameters();
    const bool circle_a = a.kind == circleKind();
    double nearest_gap = a.y_m - ra;  // the floor
    const long long cx = cellOf(a.x_m), cy = cellOf(a.y_m);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          if (j == i) continue;
          const PackedGrain& b = p.grains[j];
          const double rb = 0.5 * b.diameter_m * b.kind.boundingInDiameters();
          const double dist = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
          nearest_gap = std::min(nearest_gap, dist - ra - rb);  // a lower bound for elongated grains
          const bool circle_b = b.kind == circleKind();
          const double r_min = 0.5 * std::min(a.diameter_m, b.diameter_m);
          if (j > i && circle_a && circle_b && ra + rb - dist > kMaxInitialOverlap * r_min) {
            std::ostringstream s;
            s << "grains " << i << " and " << j << " overlap by " << (ra + rb - dist) / r_min
              << " of the smaller radius (at most " << kMaxInitialOverlap << " in a settled packing)";
            refuse(s.str());
          }
        }
      }
    if (nearest_gap > d_mean) {
      std::ostringstream s;
      s << "grain " << i << " at (" << a.x_m << ", " << a.y_m << ") m is " << nearest_gap / d_mean
        << " diameters from every other grain and the floor: a settled column has no grain in the air";
      refuse(s.str());
    }
  }
}

}  // namespace

Packing loadPacking(const std::string& path, const ColumnSpec& expected, bool allow_initial_overlap) {
  Packing p;
  auto mismatch = [&](const std::string& what) {
    throw SceneError("the packing file " + path + " does not match the scene: " + what);
  };
  {
    // Bounded before it is read: a packing row is under 200 bytes.
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::is_regular_file(status))
      throw SceneError("cannot read the packing file " + path + ": " + (ec ? ec.message() : std::string("not a regular file")));
    const double limit = 1024.0 * (static_cast<double>(expected.grains) + 2);
    const double bytes = static_cast<double>(std::filesystem::file_size(path, ec));
    if (ec || bytes > limit)
      mismatch("it is " + std::to_string(static_cast<long long>(bytes)) + " bytes, more than " +
               std::to_string(expected.grains) + " grains take (at most " + std::to_string(static_cast<long long>(limit)) + ")");
  }
  try {
    io::CSVReader<10, io::trim_chars<' '>, io::double_quote_escape<',', '"'>> in(path);
    in.read_header(io::ignore_extra_column, "id", "shape", "spheres", "elongation", "diameter_m", "x_m", "y_m",
                   "angle_rad", "x0_m", "release");
    // Numbers are read as text and converted by parseFiniteNumber: a packing must load back to
    // the identical state.
    std::string id, shape, spheres, elongation, diameter, x, y, angle, x0, release;
    int line = 1;
    while (in.read_row(id, shape, spheres, elongation, diameter, x, y, angle, x0, release)) {
      ++line;
      auto bad = [&](const char* column, const std::string& text, const std::string& why) {
        throw SceneError("the packing file " + path + ", line " + std::to_string(line) + ", column " + column +
                         ": '" + text + "' " + why);
      };
      auto number = [&](const std::string& text, const char* column) {
        double v = 0;
        if (!parseFiniteNumber(text, &v)) bad(column, text, "is not a number");
        return v;
      };
      PackedGrain g;
      const double k = number(spheres, "spheres"), e = number(elongation, "elongation");
      try {
        // The kind's name; packings of version 0.1 wrote "glued" and "capsule" with the numbers.
        if (shape == "glued") {
          if (k != std::floor(k) || k < 2 || k > GluedKind::kMaxSpheres) bad("spheres", spheres, "is not a whole number in [2, 64]");
          g.kind = gluedKind(static_cast<int>(k));
        } else if (shape == "capsule") {
          g.kind = capsuleKind(e);
        } else {
          g.kind = GrainKind::parse(shape);
        }
      } catch (const std::invalid_argument& err) {
        bad("shape", shape, err.what());
      }
      const bool legacy = shape == "glued" || shape == "capsule";
      if (!legacy && k != g.kind.spheres()) bad("spheres", spheres, "disagrees with the grain kind " + g.kind.name());
      if (!legacy && e != g.kind.lengthInDiameters())
        bad("elongation", elongation, "disagrees with the grain kind " + g.kind.name());
      if (number(id, "id") != static_cast<double>(p.grains.size()))
        bad("id", id, "is out of order: ids run 0, 1, 2, ... from the first row");
      g.diameter_m = number(diameter, "diameter_m");
      g.x_m = number(x, "x_m");
      g.y_m = number(y, "y_m");
      g.angle_rad = number(angle, "angle_rad");
      const double row_x0 = number(x0, "x0_m");
      if (!(row_x0 > 0)) bad("x0_m", x0, "must be > 0");
      if (release != "gate" && release != "both_walls") bad("release", release, "is not \"both_walls\" or \"gate\"");
      const Release row_release = release == "gate" ? Release::Gate : Release::BothWalls;
      if (p.grains.empty()) {
        p.half_width_m = row_x0;
        p.release = row_release;
      } else if (row_x0 != p.half_width_m || row_release != p.release) {
        bad(row_x0 != p.half_width_m ? "x0_m" : "release", row_x0 != p.half_width_m ? x0 : release,
            "differs from the first row's: one packing is one column");
      }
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
  const ColumnGeometry column = p.geometry();
  // A settled grain cannot stand higher than the column could be tall: N grains stacked.
  const double highest = expected.grains * expected.diameter_m * (1 + expected.polydispersity) *
                         expected.grain.lengthInDiameters();
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    const PackedGrain& g = p.grains[i];
    if (g.kind != expected.grain)
      mismatch("grain " + std::to_string(i) + " is " + g.kind.name() + ", the scene asks for " + expected.grain.name());
    if (g.diameter_m < dlo || g.diameter_m > dhi) {
      std::ostringstream s;
      s << "grain " << i << " has diameter " << g.diameter_m << " m, outside the scene's " << dlo << " ... "
        << dhi << " m";
      mismatch(s.str());
    }
    const double length = g.diameter_m * g.kind.lengthInDiameters();
    if (g.x_m < column.backWall_m() - length || g.x_m > column.frontWall_m() + length)
      mismatch("grain " + std::to_string(i) + " lies outside the column walls");
    if (g.y_m < 0 || g.y_m > highest) {
      std::ostringstream s;
      s << "grain " << i << " stands at y = " << g.y_m << " m, outside [0, " << highest
        << "] m (the floor to N grains stacked)";
      mismatch(s.str());
    }
  }
  if (!allow_initial_overlap)
    checkSettledStart(p, [&](const std::string& why) {
      throw SceneError("the packing file " + path + " is not a settled column: " + why +
                       " (set [simulation] allow_initial_overlap = true to start from it all the same)");
    });
  return p;
}

}  // namespace gc
